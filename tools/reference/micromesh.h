// micromesh.h - the ground truth of DESIGN.md section 1, as geometry: every triangle micro-
// tessellated below a texel of its height map and displaced on the CPU (in double), P(b, H(uv(b))).
// Used by ppom-reference (rendered with the same camera, light and shading as ppom-render) and by
// ppom-bake (written out as a plain glTF fallback mesh, and the tessellation baseline of the
// benchmarks).
#pragma once

#include <ppom/runtime.h>

namespace ppom::reference {

enum class MicroLayout {
    // Each base triangle cut along the lines of a grid in texel space whose nodes include every
    // texel centre: spacing 1/k texel, the largest at most texelsPerEdge (1 from 1 texel up),
    // doubled where the cap demands it. The bilinear height is one bilinear patch per texel cell
    // and takes its extremes at the cell's corners, so the micro-mesh holds every texel's height
    // exactly: one-texel ridges and spikes keep their peaks at any spacing, and the mesh converges
    // on the true surface far faster. Both sides of a cut share its crossing points bit for bit.
    // The ground truth.
    TexelGrid,
    // The base triangle's barycentric grid, n segments per edge: what a tessellator draws (its
    // vertices fall between texel centres and clip one-texel peaks). ppom-bake's layout.
    Uniform,
};

struct MicroMeshOptions {
    double texelsPerEdge = 1.0;  // micro-triangle edges at most this many height texels long
    int maxSubdivision = 512;    // segments per base triangle edge (TexelGrid: grid steps along u or v)
    MicroLayout layout = MicroLayout::TexelGrid;
};

// A scene whose primitives are the displaced micro-meshes of `cooked`'s. Each vertex's normal
// (and extrusion, which the base shader reads as its normal) is the displaced surface's shading
// normal, computed with the same first-order formula the shaders use, so a base-mesh render of it
// differs from a prism POM render by geometry only. Materials lose their height maps and keep
// their textures: each micro-vertex carries the base triangle's UV sets, COLOR_0 and (for a normal
// map) its tangent frame, interpolated, so the reference shades the same material the same way.
CookedScene displacedMicroMesh(const CookedScene& cooked, const MicroMeshOptions& options, size_t* triangles = nullptr);

}  // namespace ppom::reference
