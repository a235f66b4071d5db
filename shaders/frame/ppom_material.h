// ppom_material.h - the glTF 2.0 metallic-roughness material at a surface point, written once for
// GLSL, HLSL and C++ and called by every method (prism POM at the hit, classic POM at its offset
// UV, the base mesh), so image comparisons between them and the reference stay fair.
//
// What a point gets (glTF 2.0 section 3.9; BRDF in ../core/ppom_brdf.h):
// - base colour = baseColorFactor x baseColorTexture x COLOR_0; alpha tested under MASK (the
//   caller discards), kept under BLEND, 1 under OPAQUE;
// - metallic, roughness = the factors x the texture's B, G channels;
// - normal: with a normalTexture, the map in the base triangle's tangent frame (TANGENT, or else
//   a per-triangle frame from the UV gradients: MikkTSpace's convention as glTF specifies it, the
//   bitangent cross(N, T) x sign toward decreasing v); without one, the height field's normal
//   (ppomDisplacedNormal). Never both: a normal map authored with the height map already holds
//   the relief (schemas/PPOM_prism_shell/README.md, implementation notes);
// - light: the directional light with the horizon shadow, plus a uniform ambient x horizon AO x
//   occlusionTexture (strength); plus emissiveFactor x emissiveTexture.
// Every texture is sampled at its own texCoord and KHR_texture_transform, with UV derivatives
// from the base triangle: the screen-space derivatives of the rasterized point (hull or base, a
// smooth varying) projected through the triangle's UV gradients, never derivatives of the hit's
// UV, which jumps where the relief occludes itself and would pick the coarsest mip there.
#ifndef PPOM_MATERIAL_H
#define PPOM_MATERIAL_H

#include "../core/ppom_brdf.h"
#include "ppom_frame.h"

PPOM_CORE_BEGIN

// Light units: the directional light's radiance x pi and the ambient's radiance, chosen so a white
// rough dielectric keeps the earlier shading's weights (0.75 n.l + 0.25).
#define PPOM_LIGHT_RADIANCE (0.75f * PPOM_PI)
#define PPOM_AMBIENT_RADIANCE 0.25f

// One texture slot's UV at a point with its screen-space derivatives, and the raw UV set's
// surface gradients on the base triangle (the tangent frame's source).
struct PpomSlotUv {
    vec2 uv;
    vec2 dx;
    vec2 dy;
    vec3 gu;
    vec3 gv;
};

PPOM_INLINE int ppomSlotStream(int slot) { return slot < 4 ? ppomMaterial.streams[slot] : ppomMaterial.streams2.x; }

PPOM_INLINE vec2 ppomStreamUv(int offset, uint vtx)
{
    if (offset < 0) return PPOM_VEC2(0.0f);
    uint b = uint(offset) + vtx * 2u;
    return vec2(PPOM_LOAD(bMaterialStreams, b), PPOM_LOAD(bMaterialStreams, b + 1u));
}

PPOM_INLINE vec4 ppomStream4(int offset, uint vtx)
{
    uint b = uint(offset) + vtx * 4u;
    return vec4(PPOM_LOAD(bMaterialStreams, b), PPOM_LOAD(bMaterialStreams, b + 1u), PPOM_LOAD(bMaterialStreams, b + 2u), PPOM_LOAD(bMaterialStreams, b + 3u));
}

// A per-vertex RGBA stream at barycentrics `bary` of triangle `tri`; `fallback` when absent.
PPOM_INLINE vec4 ppomInterpolate4(int offset, uint tri, vec3 bary, vec4 fallback)
{
    if (offset < 0) return fallback;
    return bary.x * ppomStream4(offset, PPOM_LOAD(bIndices, tri * 3u)) + bary.y * ppomStream4(offset, PPOM_LOAD(bIndices, tri * 3u + 1u)) +
           bary.z * ppomStream4(offset, PPOM_LOAD(bIndices, tri * 3u + 2u));
}

// Slot `slot`'s transformed UV at barycentrics `bary` of p's base triangle. dPdx, dPdy: the
// screen-space derivatives of the rasterized object-space point.
PPOM_INLINE PpomSlotUv ppomSlotUv(PpomPrism p, int slot, vec3 bary, vec3 dPdx, vec3 dPdy)
{
    int offset = ppomSlotStream(slot);
    PpomPrism q = p;
    for (int k = 0; k < 3; ++k) q.t[k] = ppomStreamUv(offset, PPOM_LOAD(bIndices, p.tri * 3u + uint(k)));
    PpomSlotUv s;
    ppomUvGradients(q, s.gu, s.gv);
    vec2 uv = ppomPrismUv(q, bary);
    vec2 dx = vec2(dot(dPdx, s.gu), dot(dPdx, s.gv));
    vec2 dy = vec2(dot(dPdy, s.gu), dot(dPdy, s.gv));
    vec4 r0 = ppomMaterial.uvRow[2 * slot];
    vec4 r1 = ppomMaterial.uvRow[2 * slot + 1];
    s.uv = vec2(r0.x * uv.x + r0.y * uv.y + r0.z, r1.x * uv.x + r1.y * uv.y + r1.z);
    s.dx = vec2(r0.x * dx.x + r0.y * dx.y, r1.x * dx.x + r1.y * dx.y);
    s.dy = vec2(r0.x * dy.x + r0.y * dy.y, r1.x * dy.x + r1.y * dy.y);
    return s;
}

// The slot's texture at its UV (an absent slot's 1x1 white on the GPU; white unbound in C++).
// One call per texture name: HLSL samples through the texture's own sampler object.
PPOM_INLINE vec4 ppomSampleSlot(int slot, PpomSlotUv s)
{
    if (slot == 0) return PPOM_SAMPLE_GRAD(uBaseColorMap, s.uv, s.dx, s.dy);
    if (slot == 1) return PPOM_SAMPLE_GRAD(uMetallicRoughnessMap, s.uv, s.dx, s.dy);
    if (slot == 2) return PPOM_SAMPLE_GRAD(uNormalMap, s.uv, s.dx, s.dy);
    if (slot == 3) return PPOM_SAMPLE_GRAD(uOcclusionMap, s.uv, s.dx, s.dy);
    return PPOM_SAMPLE_GRAD(uEmissiveMap, s.uv, s.dx, s.dy);
}

// A slot without a texture reads white without the UV work or the sample (what its 1x1 white
// would give): on a GPU the branch is uniform and skips it; llvmpipe runs it anyway (the material
// shading added about 5 % to the sphere's prism POM frame and doubled the base mesh's).
PPOM_INLINE vec4 ppomMaterialTexel(PpomPrism p, int slot, vec3 bary, vec3 dPdx, vec3 dPdy)
{
    if ((ppomTexturedSlots() & (1 << slot)) == 0) return PPOM_VEC4(1.0f);
    return ppomSampleSlot(slot, ppomSlotUv(p, slot, bary, dPdx, dPdy));
}

// The normal map's normal in the base triangle's tangent frame around unit normal n.
PPOM_INLINE vec3 ppomMappedNormal(PpomPrism p, vec3 n, vec3 bary, vec3 dPdx, vec3 dPdy)
{
    PpomSlotUv s = ppomSlotUv(p, 2, bary, dPdx, dPdy);
    vec3 t = s.gu;
    float handed = dot(cross(n, s.gu), s.gv) <= 0.0f ? 1.0f : -1.0f;  // bitangent toward decreasing v
    if (ppomTangentStream() >= 0) {
        vec4 tangent = ppomInterpolate4(ppomTangentStream(), p.tri, bary, vec4(1.0f, 0.0f, 0.0f, 1.0f));
        t = PPOM_XYZ(tangent);
        handed = tangent.w < 0.0f ? -1.0f : 1.0f;
    }
    t = t - dot(t, n) * n;
    float tl = length(t);
    if (!(tl > 0.0f)) return n;  // no tangent frame (degenerate UVs): the geometric normal
    t = t / tl;
    vec3 b = cross(n, t) * handed;
    vec3 texel = PPOM_XYZ(ppomSampleSlot(2, s)) * 2.0f - PPOM_VEC3(1.0f);
    texel = vec3(texel.x * ppomNormalScale(), texel.y * ppomNormalScale(), texel.z);
    vec3 mapped = texel.x * t + texel.y * b + texel.z * n;
    float ml = length(mapped);
    return ml > 0.0f ? mapped / ml : n;
}

// Barycentrics (extrapolated past the triangle where need be) of height-map UV `uv` on p's base
// triangle: where classic POM's offset UV lies, so the material's texture sets move with it.
// `fallback` for a triangle with degenerate UVs.
PPOM_INLINE vec3 ppomBaryOfUv(PpomPrism p, vec2 uv, vec3 fallback)
{
    vec2 d1 = p.t[1] - p.t[0], d2 = p.t[2] - p.t[0], e = uv - p.t[0];
    float det = d1.x * d2.y - d1.y * d2.x;
    if (!(abs(det) > 0.0f)) return fallback;
    float b1 = (e.x * d2.y - e.y * d2.x) / det;
    float b2 = (d1.x * e.y - d1.y * e.x) / det;
    return vec3(1.0f - b1 - b2, b1, b2);
}

// What every lighting of the material starts from at one point: the surface, the normals, the view.
struct PpomShadingPoint {
    vec4 base;            // base colour and alpha (factor, map, COLOR_0)
    PpomSurface surface;
    vec3 gu, gv;          // object-space UV gradients of the triangle
    vec3 n;               // interpolated normal (flipped when seen from behind)
    vec3 v;               // toward the camera
    vec3 shading;         // the normal the lights see: normal map or the height field's
    bool back;            // a double-sided base triangle seen from behind
    bool keep;            // false where MASK cuts the point away (the caller discards)
};

// Point `pointObj` (barycentrics bary, height-map uv) of prism or base triangle p. onBase: a
// base-mesh fragment (the only kind drawn from behind, for a double-sided material).
PPOM_INLINE PpomShadingPoint ppomShadingPoint(PpomPrism p, vec3 bary, vec2 uv, PpomMarchParams m, vec3 pointObj, vec3 dPdx,
                                              vec3 dPdy, bool onBase)
{
    PpomShadingPoint s;
    s.base = ppomMaterial.baseColor * ppomMaterialTexel(p, 0, bary, dPdx, dPdy) *
             ppomInterpolate4(ppomColorStream(), p.tri, bary, PPOM_VEC4(1.0f));
    s.keep = !(ppomAlphaMode() == 1 && s.base.w < ppomAlphaCutoff());
    vec4 mr = ppomMaterialTexel(p, 1, bary, dPdx, dPdy);
    s.surface.baseColor = PPOM_XYZ(s.base);
    s.surface.metallic = clamp(ppomMetallicFactor() * mr.z, 0.0f, 1.0f);
    s.surface.roughness = clamp(ppomRoughnessFactor() * mr.y, 0.0f, 1.0f);
    ppomUvGradients(p, s.gu, s.gv);
    s.n = normalize(bary.x * p.n[0] + bary.y * p.n[1] + bary.z * p.n[2]);
    s.v = normalize(ppomCameraObj() - pointObj);
    // A double-sided material seen from behind (only base triangles: the renderer culls back faces
    // otherwise) is shaded with the flipped normal and without the relief's shadow and AO.
    s.back = onBase && dot(cross(p.v[1] - p.v[0], p.v[2] - p.v[0]), s.v) < 0.0f;
    if (s.back) s.n = -s.n;
    s.shading = ppomHasNormalMap() ? ppomMappedNormal(p, s.n, bary, dPdx, dPdy) : ppomDisplacedNormal(s.n, s.gu, s.gv, uv, m);
    return s;
}

// The ambient light's factors at the point: x the relief's horizon AO, y the material's occlusion
// map (kept apart: callers multiply them in this order onto their irradiance).
PPOM_INLINE vec2 ppomAmbientFactors(PpomShadingPoint s, PpomPrism p, vec3 bary, vec2 uv, float h, PpomMarchParams m,
                                    float pixelRotation, vec3 dPdx, vec3 dPdy)
{
    float ao = 1.0f;
    if (ppomAmbientOcclusionOn() && !s.back)
        ao = ppomHorizonOcclusion(uv, h, s.n, s.gu, s.gv, ppomAoDirections(), pixelRotation, ppomHorizonSamples(), m);
    float occlusion = 1.0f + ppomOcclusionStrength() * (ppomMaterialTexel(p, 3, bary, dPdx, dPdy).x - 1.0f);
    return vec2(ao, occlusion);
}

// A directional light of `radiance` toward `l` (object space) at the point, the relief's horizon
// shadow applied.
PPOM_INLINE vec3 ppomDirectLight(PpomShadingPoint s, vec3 l, vec3 radiance, vec2 uv, float h, PpomMarchParams m)
{
    vec3 direct = ppomBrdfDirect(s.surface, s.shading, l, s.v) * radiance;
    if (ppomShadowsOn() && !s.back && dot(s.shading, l) > 0.0f)
        direct = direct * ppomHorizonShadow(uv, h, s.n, l, s.gu, s.gv, ppomHorizonSamples(), ppomShadowSoftness(), m);
    return direct;
}

// The material's emission at the point.
PPOM_INLINE vec3 ppomEmission(PpomPrism p, vec3 bary, vec3 dPdx, vec3 dPdy)
{
    return ppomEmissiveFactor() * PPOM_XYZ(ppomMaterialTexel(p, 4, bary, dPdx, dPdy));
}

// The material shaded at point `pointObj` (barycentrics bary, height-map uv and height h) of
// prism or base triangle p, under the frame's one directional light and ambient. onBase: a
// base-mesh fragment. keep: false where MASK cuts the point away (the caller discards).
PPOM_INLINE vec4 ppomShade(PpomPrism p, vec3 bary, vec2 uv, float h, PpomMarchParams m, float pixelRotation, vec3 pointObj,
                           vec3 dPdx, vec3 dPdy, bool onBase, PPOM_OUT(bool) keep)
{
    PpomShadingPoint s = ppomShadingPoint(p, bary, uv, m, pointObj, dPdx, dPdy, onBase);
    keep = s.keep;
    vec3 direct = ppomDirectLight(s, ppomLightObj(), PPOM_VEC3(PPOM_LIGHT_RADIANCE), uv, h, m);
    vec2 ambientFactors = ppomAmbientFactors(s, p, bary, uv, h, m, pixelRotation, dPdx, dPdy);
    vec3 ambient = ppomBrdfAmbient(s.surface) * (PPOM_AMBIENT_RADIANCE * ambientFactors.x * ambientFactors.y);
    return vec4(direct + ambient + ppomEmission(p, bary, dPdx, dPdy), ppomAlphaMode() == 2 ? s.base.w : 1.0f);
}

PPOM_CORE_END

#endif
