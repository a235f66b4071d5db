#version 450
// prism.frag - prism POM: intersect the view ray with the true prism, march the height field
// between entry and exit, discard on a miss (the silhouette), write the hit's true depth.
#extension GL_GOOGLE_include_directive : require
#include "../core/ppom_core.h"
#include "ppom_frame.glsl"

layout(location = 0) in vec3 vObj;
layout(location = 1) flat in uint vPrism;
layout(location = 0) out vec4 oColor;
#ifndef PPOM_INSIDE_PASS
// The hull contains the prism, so the true hit is never in front of the rasterized hull: the
// written depth only grows, which keeps early depth rejection of hidden hull fragments valid.
// (Not in the inside pass, which rasterizes back faces: the hit lies in front of them.)
layout(depth_greater) out float gl_FragDepth;
#endif

// The ray's segment through prism `prism` and its march; s < 0: no crossing in this prism.
bool ppomTraceOne(uint prism, vec3 o, vec3 d, PpomMarchParams m, out PpomPrism p, out PpomPoint entry,
                  out PpomPoint exit_, out float s, inout int steps)
{
    p = ppomLoadPrism(prism);
    s = -1.0;
    if (!ppomPrismSegment(p, o, d, entry, exit_)) return false;
    s = ppomMarch(ppomPrismUv(p, entry.bary), entry.w, ppomPrismUv(p, exit_.bary), exit_.w, m, steps);
    // Entering through a slab already below the surface: across a shared edge the surface was hit
    // before (in the neighbour), but across a boundary (or towards a flat triangle) there is no
    // surface at all: the shell has no walls there.
    if (s == 0.0 && entry.face >= 2 && bNeighbors[prism * 3u + uint(entry.face - 2)] >= 0xFFFFFFFCu) s = -1.0;
    return true;
}

void main()
{
    atomicAdd(bFragmentInvocations, 1u);
#ifdef PPOM_SHOW_HULL
    oColor = vec4(1.0, 0.0, 1.0, 1.0);  // debug: the rasterized hull itself
    return;
#endif
    vec3 o = uCameraObj.xyz;
    vec3 d = normalize(vObj - o);
#ifdef PPOM_INSIDE_PASS
    // The camera is in the shell: the renderer draws the hulls' back faces too, and this pass
    // shades only the prism around the camera (its front faces lie behind the camera). The prisms
    // further along the ray are drawn by their front faces in the ordinary pass.
    vec3 startBary;
    float startW;
    if (!ppomPrismParameters(ppomLoadPrism(vPrism), o, 1e-4, startBary, startW)) discard;
#endif
    PpomMarchParams m = ppomMarchParams(ppomFade(vObj));
    int steps = 0;
    uint current = vPrism;
    PpomPrism p;
    PpomPoint entry, exit_;
    float s;
    bool inside = ppomTraceOne(current, o, d, m, p, entry, exit_, s, steps);
    // The rasterizer and the exact ray test round differently at shared edges (most at grazing
    // angles): a ray that misses its own prism entirely belongs to a neighbour.
    for (int k = 0; k < 3 && !inside; ++k) {
        uint link = bNeighbors[vPrism * 3u + uint(k)];
        if (link < 0xFFFFFFFCu) {
            current = link >> 2;
            inside = ppomTraceOne(current, o, d, m, p, entry, exit_, s, steps);
        }
    }
    // Optional traversal: follow the ray out through a slab into the neighbour, up to N prisms.
    for (int hop = 0; inside && s < 0.0 && hop < uWrap.z && exit_.face >= 2; ++hop) {
        uint link = bNeighbors[current * 3u + uint(exit_.face - 2)];
        if (link >= 0xFFFFFFFCu) break;
        current = link >> 2;
        inside = ppomTraceOne(current, o, d, m, p, entry, exit_, s, steps);
    }
    atomicAdd(bMarchSteps, uint(steps));
    if (!inside || s < 0.0) discard;
#ifdef PPOM_INSIDE_PASS
    // A camera below the surface sees it from behind, which a single-sided material does not show.
    if (s == 0.0 && entry.face < 0) discard;
#endif
    vec2 uv0 = ppomPrismUv(p, entry.bary), uv1 = ppomPrismUv(p, exit_.bary);
    vec3 bary = mix(entry.bary, exit_.bary, s);
    float w = mix(entry.w, exit_.w, s);
    vec3 hitObj = ppomPrismPoint(p, bary, w);
    vec4 clip = uViewProj * (uModel * vec4(hitObj, 1.0));
    gl_FragDepth = clamp(0.5 * clip.z / clip.w + 0.5, 0.0, 1.0);
    atomicAdd(bShadedFragments, 1u);
    oColor = ppomShade(p, bary, mix(uv0, uv1, s), w, m, ppomPixelRotation(gl_FragCoord.xy));
}
