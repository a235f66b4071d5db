// sample_scenes.h - the built-in sample geometry and procedural height maps (pure functions, no
// I/O): the paper's 500-triangle sphere and 7K-triangle cylinder, plus shapes the tests need.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include <glm/glm.hpp>

namespace ppom::samples {

struct Mesh {
    std::vector<glm::vec3> positions;
    std::vector<glm::vec3> normals;
    std::vector<glm::vec2> uvs;
    std::vector<uint32_t> indices;
    std::vector<glm::vec4> tangents;  // optional (glTF TANGENT: xyz toward +u, w the bitangent sign)
};

// Latitude-longitude sphere with a UV seam at u = 0/1 and split pole vertices:
// 2 * slices * (stacks - 1) triangles (25 x 11 gives the paper's 500).
Mesh uvSphere(int slices, int stacks, float radius);
// Open cylinder along +y with a UV seam: 2 * slices * rings triangles (70 x 50 gives 7,000).
Mesh cylinder(int slices, int rings, float radius, float height);
// Cube with hard normals: 24 vertices (4 per face), 12 triangles.
Mesh cube(float halfSize);
// Square grid in the xz-plane facing +y, UVs 0..1 across (u along +x, v along +z). No tangents
// (its glTF TANGENT would be (1, 0, 0, 1): the bitangent cross(N, T) = -z points toward decreasing v).
Mesh plane(int cells, float halfSize);
// Torus around +y: 2 * rings * sides triangles, UV seams on both circles.
Mesh torus(int rings, int sides, float majorRadius, float minorRadius);

struct Height {
    int width = 0, height = 0;
    std::vector<uint16_t> texels;  // row-major, row 0 = v 0
};

// Running-bond bricks with bevelled mortar grooves (mortar at 0, brick faces near the top).
Height bricks(int width, int height, int bricksAcross, int bricksDown);
// Thin raised ridges one or two texels wide and isolated spikes on a low base: the case that a
// fixed-step march steps over and max-mip skipping must not.
Height thinFeatures(int width, int height);
// Smooth value noise (a few octaves), seeded: no flat regions.
Height noise(int width, int height, uint32_t seed);
// A checker of steps: cells alternately low and high with vertical walls.
Height checker(int width, int height, int cells);

// An 8-bit RGBA image, row-major, row 0 = v 0 (the image's top row, glTF's UV origin).
struct Rgba8 {
    int width = 0, height = 0;
    std::vector<uint8_t> texels;  // width * height * 4
};

// A brick wall's material authored together with its height map, for the textured sample: base
// colour (sRGB; bricks in varied reds, mortar grey), the glTF occlusion-roughness-metallic map
// (R occlusion: darker in the grooves; G roughness: mortar rougher; B metallic 0) and a
// tangent-space normal map holding exactly the slopes of the relief: heightScale object units
// per unit height and unitsPerUv object units per unit of u and of v (an isotropic mapping).
struct TexturedBricks {
    Height height;
    Rgba8 baseColor, occlusionRoughnessMetallic, normal;
};
TexturedBricks texturedBricks(int size, int bricksAcross, int bricksDown, float heightScale, float unitsPerUv);

}  // namespace ppom::samples
