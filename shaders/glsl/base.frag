#version 450
// base.frag - baselines on the base mesh. Plain: base colour with the height map's shading
// normal. USE_POM: classic parallax occlusion mapping [3], which marches the same height field
// under the base triangle (no silhouette, depth of the base surface).
#extension GL_GOOGLE_include_directive : require
#include "../core/ppom_core.h"
#include "ppom_frame.glsl"

layout(location = 0) in vec3 vObj;
layout(location = 1) flat in uint vTriangle;
layout(location = 2) in vec3 vBary;
layout(location = 0) out vec4 oColor;

// The base triangle as a prism, with directions = the base vertex normals (extrusion data
// when the primitive has a shell) and the full height range of the material.
PpomPrism ppomBasePrism(uint tri)
{
    PpomPrism p;
    for (int k = 0; k < 3; ++k) {
        uint vtx = bIndices[tri * 3u + uint(k)];
        p.v[k] = ppomFetch3(vtx * 3u, false);
        p.n[k] = ppomFetch3(vtx * 3u, true);
        p.t[k] = ppomTransformUv(vec2(bUvs[vtx * 2u], bUvs[vtx * 2u + 1u]));
    }
    float w0 = uHeight.y, w1 = uHeight.x + uHeight.y;
    p.wlo = min(w0, w1);
    p.whi = max(w0, w1);
    return p;
}

void main()
{
    atomicAdd(bFragmentInvocations, 1u);
    PpomPrism p = ppomBasePrism(vTriangle);
    PpomMarchParams m = ppomMarchParams(ppomFade(vObj));
    vec3 bary = vBary;
    vec2 uv = ppomPrismUv(p, bary);
    float h = ppomHeightAt(uv, m);
#ifdef USE_POM
    // The ray enters the relief's top at this fragment and leaves its bottom further along the
    // view direction in texture space: classic POM's parallax offset over the height range.
    vec3 gu, gv;
    ppomUvGradients(p, gu, gv);
    vec3 n = normalize(bary.x * p.n[0] + bary.y * p.n[1] + bary.z * p.n[2]);
    vec3 d = normalize(vObj - uCameraObj.xyz);
    float dn = dot(d, n);
    if (dn < -1e-4) {
        float depth = p.whi - p.wlo;
        vec3 along = d * (depth / -dn);  // from the top to the bottom of the relief
        vec2 uvBottom = uv + vec2(dot(along, gu), dot(along, gv));
        int steps = 0;
        float s = ppomMarch(uv, p.whi, uvBottom, p.wlo, m, steps);
        atomicAdd(bMarchSteps, uint(steps));
        if (s >= 0.0) {
            uv = mix(uv, uvBottom, s);
            h = mix(p.whi, p.wlo, s);
        }
    }
#endif
    atomicAdd(bShadedFragments, 1u);
    oColor = ppomShade(p, bary, uv, h, m, ppomPixelRotation(gl_FragCoord.xy));
}
