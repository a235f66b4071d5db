#version 450
// resolve.frag - hidden-fragment culling's resolve passes: the depth buffer from the hits the
// culling phases recorded (ppomResolvedDepth, ../frame/ppom_fragment.h; render_plan.h Phase).
#extension GL_GOOGLE_include_directive : require
#define PPOM_USE_RESOLVE 1
#include "../frame/ppom_fragment.h"

void main()
{
    if (ppomResolveKeeps(gl_FragCoord)) discard;
    gl_FragDepth = ppomResolvedDepth(gl_FragCoord);
}
