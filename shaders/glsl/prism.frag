#version 450
// prism.frag - prism POM: intersect the view ray with the true prism, march the height field
// between entry and exit, discard on a miss (the silhouette), write the hit's true depth.
#extension GL_GOOGLE_include_directive : require
#include "../core/ppom_core.h"
#include "ppom_frame.glsl"

layout(location = 0) in vec3 vObj;
layout(location = 1) flat in uint vPrism;
layout(location = 0) out vec4 oColor;

void main()
{
    atomicAdd(bFragmentInvocations, 1u);
    PpomPrism p = ppomLoadPrism(vPrism);
    vec3 o = uCameraObj.xyz;
    vec3 d = normalize(vObj - o);
    PpomPoint entry, exit_;
    if (!ppomPrismSegment(p, o, d, entry, exit_)) discard;
    PpomMarchParams m = ppomMarchParams(ppomFade(vObj));
    int steps = 0;
    vec2 uv0 = ppomPrismUv(p, entry.bary), uv1 = ppomPrismUv(p, exit_.bary);
    float s = ppomMarch(uv0, entry.w, uv1, exit_.w, m, steps);
    atomicAdd(bMarchSteps, uint(steps));
    if (s < 0.0) discard;
    vec3 bary = mix(entry.bary, exit_.bary, s);
    float w = mix(entry.w, exit_.w, s);
    vec3 hitObj = ppomPrismPoint(p, bary, w);
    vec4 clip = uViewProj * (uModel * vec4(hitObj, 1.0));
    gl_FragDepth = clamp(0.5 * clip.z / clip.w + 0.5, 0.0, 1.0);
    atomicAdd(bShadedFragments, 1u);
    oColor = ppomShade(p, bary, mix(uv0, uv1, s), w, m, ppomPixelRotation(gl_FragCoord.xy));
}
