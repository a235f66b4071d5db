#version 450
// base.vert - the base mesh by vertex pulling, for the baselines (../frame/ppom_hull.h).
#extension GL_GOOGLE_include_directive : require
#include "../frame/ppom_hull.h"

layout(location = 0) out vec3 vObj;
layout(location = 1) flat out uint vTriangle;
layout(location = 2) out vec3 vBary;

void main()
{
    vObj = ppomBaseVertex(PPOM_VERTEX_INDEX, vTriangle, vBary);
    gl_Position = ppomVertexClip(vObj);
}
