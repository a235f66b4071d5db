#version 450
// resolve.vert - one triangle over the whole target, for hidden-fragment culling's resolve passes
// (resolve.frag).
#extension GL_GOOGLE_include_directive : require
#include "../core/ppom_lang.h"

void main()
{
    int v = int(PPOM_VERTEX_INDEX);
    gl_Position = vec4(v == 1 ? 3.0 : -1.0, v == 2 ? 3.0 : -1.0, 0.0, 1.0);
}
