#version 450
// prism.vert - the prism hulls by vertex pulling (../frame/ppom_hull.h).
#extension GL_GOOGLE_include_directive : require
#include "../frame/ppom_hull.h"

layout(location = 0) out vec3 vObj;
layout(location = 1) flat out uint vPrism;

void main()
{
    vObj = ppomHullVertex(PPOM_VERTEX_INDEX, vPrism);
    // (precise: every variant rasterizes the same hull depth, as hidden-fragment culling tests one
    // variant's fragments against the depth another drew; render_plan.h Phase.)
    PPOM_PRECISE vec4 clip = ppomVertexClip(vObj);
    gl_Position = clip;
}
