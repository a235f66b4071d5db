#version 450
// prism.frag - prism POM per hull fragment (../frame/ppom_fragment.h).
#extension GL_GOOGLE_include_directive : require
#include "../frame/ppom_fragment.h"

layout(location = 0) in vec3 vObj;
layout(location = 1) flat in uint vPrism;
layout(location = 0) out vec4 oColor;
#if defined(PPOM_USE_CULL_NEAREST) || defined(PPOM_USE_CULL_BEHIND)
// Hidden-fragment culling: the depth test runs first and rejects hidden hull fragments before the
// shader; the hits' depth goes to the hit-depth buffer (ppomRecordHit), not to gl_FragDepth.
layout(early_fragment_tests) in;
#elif !defined(PPOM_USE_INSIDE_PASS)
// The hull contains the prism, so the true hit is never in front of the rasterized hull: the
// written depth only grows, which keeps early depth rejection of hidden hull fragments valid.
// (Not in the inside pass, which rasterizes back faces: the hit lies in front of them.)
layout(depth_greater) out float gl_FragDepth;
#endif

void main()
{
    if (ppomLodDropped(gl_FragCoord.xy) || ppomCulled(gl_FragCoord)) discard;  // first: a dropped block skips the rest
    PpomFragment f = ppomPrismFragment(vObj, vPrism, gl_FragCoord);
    if (!f.covered) discard;
    oColor = f.color;
#if !defined(PPOM_USE_CULL_NEAREST) && !defined(PPOM_USE_CULL_BEHIND)
    gl_FragDepth = f.depth;
#endif
}
