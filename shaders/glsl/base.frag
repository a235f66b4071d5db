#version 450
// base.frag - the base mesh plain, or with classic POM (../frame/ppom_fragment.h).
#extension GL_GOOGLE_include_directive : require
#include "../frame/ppom_fragment.h"

layout(location = 0) in vec3 vObj;
layout(location = 1) flat in uint vTriangle;
layout(location = 2) in vec3 vBary;
layout(location = 0) out vec4 oColor;

void main()
{
    if (ppomLodDropped(gl_FragCoord.xy)) discard;
    PpomFragment f = ppomBaseFragment(vObj, vTriangle, vBary, gl_FragCoord);
    if (!f.covered) discard;  // alphaMode MASK
    oColor = f.color;
}
