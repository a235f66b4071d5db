// ppom_frame.h - the layer between the math (../core/ppom_core.h) and the entry points, written
// once for GLSL, HLSL and C++: prism fetch and texel decode, wrap and UV transform, the height
// callbacks the core reads, the march settings, distance fade (shading: ppom_material.h).
//
// Include order in an entry point: ppom_core.h, then this file (it includes the resources).
#ifndef PPOM_FRAME_H
#define PPOM_FRAME_H

#include "../core/ppom_core.h"
#include "ppom_resources.h"

PPOM_CORE_BEGIN

// Stored texel -> object units: scale * texel / 65535 + offset, as ppom::format::heightOfTexel
// (runtime/include/ppom/format.h; a test checks that the two agree).
PPOM_INLINE float ppomHeightOfTexel(float scale, float offset, uint texel) { return scale * float(texel) / 65535.0f + offset; }

// An if, not ?: - HLSL's ?: evaluates both sides, and only the chosen buffer may be read.
PPOM_INLINE vec3 ppomFetch3(uint base, bool extrusion)
{
    if (extrusion) return vec3(PPOM_LOAD(bExtrusion, base), PPOM_LOAD(bExtrusion, base + 1u), PPOM_LOAD(bExtrusion, base + 2u));
    return vec3(PPOM_LOAD(bPositions, base), PPOM_LOAD(bPositions, base + 1u), PPOM_LOAD(bPositions, base + 2u));
}

// KHR_texture_transform: T * R * S.
PPOM_INLINE vec2 ppomTransformUv(vec2 uv)
{
    vec2 s = uv * ppomUvScale();
    float c = cos(ppomUvRotation()), n = sin(ppomUvRotation());
    return vec2(c * s.x + n * s.y, -n * s.x + c * s.y) + ppomUvOffset();
}

// Corner k of triangle `tri` into p (position, extrusion direction, transformed UV).
PPOM_INLINE void ppomLoadCorner(uint tri, int k, PPOM_INOUT(PpomPrism) p)
{
    uint vtx = PPOM_LOAD(bIndices, tri * 3u + uint(k));
    p.v[k] = ppomFetch3(vtx * 3u, false);
    p.n[k] = ppomFetch3(vtx * 3u, true);
    p.t[k] = ppomTransformUv(vec2(PPOM_LOAD(bUvs, vtx * 2u), PPOM_LOAD(bUvs, vtx * 2u + 1u)));
}

// Height range (wlo, whi) of prism `prism` in object units; a negative height scale swaps the
// stored bounds.
PPOM_INLINE vec2 ppomPrismRange(uint prism)
{
    uint b = PPOM_LOAD(bBounds, prism);
    float w0 = ppomHeightOfTexel(ppomHeightScale(), ppomHeightOffset(), b & 0xFFFFu);
    float w1 = ppomHeightOfTexel(ppomHeightScale(), ppomHeightOffset(), b >> 16);
    return vec2(min(w0, w1), max(w0, w1));
}

PPOM_INLINE PpomPrism ppomLoadPrism(uint prism)
{
    PpomPrism p;
    uint tri = PPOM_LOAD(bPrismTriangles, prism);
    for (int k = 0; k < 3; ++k) ppomLoadCorner(tri, k, p);
    vec2 range = ppomPrismRange(prism);
    p.wlo = range.x;
    p.whi = range.y;
    p.tri = tri;
    return p;
}

// The base triangle as a prism over the material's full height range (classic POM's frame), with
// directions = the extrusion data (the vertex normals when the primitive has no shell).
PPOM_INLINE PpomPrism ppomLoadBaseTriangle(uint tri)
{
    PpomPrism p;
    for (int k = 0; k < 3; ++k) ppomLoadCorner(tri, k, p);
    float w0 = ppomHeightOffset(), w1 = ppomHeightScale() + ppomHeightOffset();
    p.wlo = min(w0, w1);
    p.whi = max(w0, w1);
    p.tri = tri;
    return p;
}

// Neighbour link of `prism` across slab k, or a sentinel (>= PPOM_NEIGHBOR_SENTINELS).
#define PPOM_NEIGHBOR_SENTINELS 0xFFFFFFFCu
#define PPOM_NEIGHBOR_NONE 0xFFFFFFFFu  // a sentinel: no prism to go on to
PPOM_INLINE uint ppomNeighbor(uint prism, int k) { return PPOM_LOAD(bNeighbors, prism * 3u + uint(k)); }

// ---- the height callbacks of ppom_core.h ----

PPOM_INLINE float ppomSampleHeight(vec2 uv) { return PPOM_SAMPLE_LOD(uHeightMap, uv, 0.0f).r; }

PPOM_INLINE float ppomFilteredMaxHeight(vec2 uv, int level) { return PPOM_SAMPLE_LOD(uHeightMap, uv, float(level)).r; }

// The max-mip levels >= 1 again, as a buffer (PPOM_BINDING_MAX_MIP), for the exact hit's bounds:
// a fragment shader's textureLod and texelFetch take one level per 2x2 quad on llvmpipe (measured:
// 44 % of the reads of a quad whose pixels ask for different levels came back wrong), and the
// traversal's neighbouring pixels are at different levels. Words 0..31: level k's first texel;
// words 32..63: level k's width | height << 16 (level 0: only for a one-level, 1x1 map); from word
// 64, the 16-bit texels of levels >= 1, two to a word, low half first. Filled by ppom::packMaxMip
// (runtime/src/frame_block.h).
#define PPOM_MAX_MIP_TEXELS 64u
PPOM_INLINE ivec2 ppomLevelSize(int level)
{
    uint sizes = PPOM_LOAD(bMaxMip, 32u + uint(level));
    return ivec2(int(sizes & 0xFFFFu), int(sizes >> 16));
}

// Texel i of n wrapped by `mode` (0 repeat, 1 clamp, 2 mirror): one floor division serves all
// three, and selects choose (a software rasterizer runs every branch: branches on the mode cost
// the sphere's frame about a quarter). The division takes non-negative operands only (GLSL leaves
// negative ones undefined).
PPOM_INLINE int ppomWrap(int i, int n, int mode)
{
    int q = i >= 0 ? i / n : -((n - 1 - i) / n);  // floor(i / n)
    int r = i - q * n;
    int mirrored = (q & 1) != 0 ? n - 1 - r : r;
    return mode == 1 ? clamp(i, 0, n - 1) : (mode == 2 ? mirrored : r);
}

// The exact hit's reads. The four level-0 texels of a patch in one gather through the sampler (so
// its wrap modes apply; exact 16-bit values), reordered from the gather's (0,1) (1,1) (1,0) (0,0).
PPOM_INLINE vec4 ppomPatchTexels(ivec2 corner)
{
    vec4 g = PPOM_GATHER_RED(uHeightMap, (vec2(corner) + PPOM_VEC2(1.0f)) / ppomHeightMapSize());
    return vec4(g.w, g.z, g.x, g.y);
}

// A bound from the buffer, wrapped as the height map wraps.
PPOM_INLINE float ppomBoundTexel(ivec2 texel, int level)
{
    ivec2 size = ppomLevelSize(level);
    uint x = uint(ppomWrap(texel.x, size.x, ppomWrapS())), y = uint(ppomWrap(texel.y, size.y, ppomWrapT()));
    uint index = PPOM_LOAD(bMaxMip, uint(level)) + y * uint(size.x) + x;
    uint word = PPOM_LOAD(bMaxMip, PPOM_MAX_MIP_TEXELS + index / 2u);
    return float((index & 1u) != 0u ? word >> 16 : word & 0xFFFFu) / 65535.0f;
}

// ---- march, shading, fade ----

PPOM_INLINE PpomMarchParams ppomMarchParams(float fade)
{
    PpomMarchParams m;
    m.heightScale = ppomHeightScale() * fade;
    m.heightOffset = ppomHeightOffset() * fade;
    m.texSize = ppomHeightMapSize();
    m.minSteps = float(ppomMinSteps());
    m.maxSteps = float(ppomMaxSteps());
    m.stepsPerTexel = ppomStepsPerTexel();
    m.refineSteps = ppomRefinementSteps();
    m.mipLevels = ppomMipLevels();
    m.hitTolerance = 1e-5f * abs(ppomHeightScale()) * fade;
    m.linearMarch = ppomLinearMarchOn();
    return m;
}

// The fragment's window position with y counted from the bottom row as OpenGL's gl_FragCoord counts
// it (Vulkan's and Direct3D's count from the top), so that every API hashes a pixel alike.
PPOM_INLINE vec2 ppomPixelFromBottom(vec2 fragCoord)
{
#if defined(PPOM_API_VULKAN) || defined(PPOM_API_D3D12)
    return vec2(fragCoord.x, ppomTargetHeight() - fragCoord.y);
#else
    return fragCoord;
#endif
}

// Interleaved gradient noise of a position, in [0, 1).
PPOM_INLINE float ppomGradientNoise(vec2 p) { return fract(52.9829189f * fract(dot(p, vec2(0.06711056f, 0.00583715f)))); }

// Per-pixel rotation for the AO directions.
PPOM_INLINE float ppomPixelRotation(vec2 fragCoord) { return 6.2831853f * ppomGradientNoise(ppomPixelFromBottom(fragCoord)); }

// The relief LOD's fade band (runtime/src/render_plan.cpp): an instance between two methods is
// drawn by both, each in its share of 4x4-pixel blocks. Whole blocks, so that a block of a
// software rasterizer (or a GPU's wave) leaves the shader together instead of running the
// dearer method for the pixels it then drops. A block's threshold in [0, 1) is interleaved
// gradient noise of its position (blocks counted from the bottom row in every API); this draw
// keeps the thresholds in [z, 1 - w) of uvScale.
PPOM_INLINE bool ppomLodDropped(vec2 fragCoord)
{
    float below = ppomFrame.uvScale.z, above = ppomFrame.uvScale.w;
    if (below <= 0.0f && above <= 0.0f) return false;
    float threshold = ppomGradientNoise(floor(ppomPixelFromBottom(fragCoord) * 0.25f));
    return threshold < below || threshold >= 1.0f - above;
}

// clip = viewProj * model * point.
PPOM_INLINE vec4 ppomClipOf(vec3 pointObj) { return PPOM_MUL(ppomFrame.viewProj, PPOM_MUL(ppomFrame.model, vec4(pointObj, 1.0f))); }

// Height fade with distance (engines' "fade distance"): full relief up to 80 % of the distance,
// none beyond it; 0 disables fading.
PPOM_INLINE float ppomFade(vec3 pointObj)
{
    if (ppomFadeDistance() <= 0.0f) return 1.0f;
    // (No local named "point": a keyword in HLSL.)
    vec3 pointWorld = PPOM_XYZ(PPOM_MUL(ppomFrame.model, vec4(pointObj, 1.0f)));
    vec3 cameraWorld = PPOM_XYZ(PPOM_MUL(ppomFrame.model, vec4(ppomCameraObj(), 1.0f)));
    return clamp((ppomFadeDistance() - length(pointWorld - cameraWorld)) / (0.2f * ppomFadeDistance()), 0.0f, 1.0f);
}

// Counted only where PPOM_USE_COUNTERS is defined: the atomics serialize fragments on one cache
// line, which distorts timings.
#ifdef PPOM_USE_COUNTERS
#define PPOM_COUNT(slot, n) PPOM_ATOMIC_ADD(bCounters, slot, n)
void ppomCountWork(int cellTests, int patchSolves)
{
    PPOM_COUNT(PPOM_COUNTER_CELL_TESTS, uint(cellTests));
    PPOM_COUNT(PPOM_COUNTER_PATCH_SOLVES, uint(patchSolves));
}
#else
#define PPOM_COUNT(slot, n)
#endif

PPOM_CORE_END

#endif
