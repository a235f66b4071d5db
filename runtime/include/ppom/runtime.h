// ppom/runtime.h - loading a cooked glTF's PPOM_prism_shell data into GPU-ready arrays.
//
// API-agnostic: the arrays map one to one onto GPU buffers (see gl_renderer.h for the OpenGL 4.5
// backend and shaders/ for the shaders that read them). Nothing here throws: failures come back
// as a LoadResult with a message that names the file and the problem.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

namespace ppom {

enum class Wrap : int { Repeat = 0, Clamp = 1, Mirror = 2 };

// One level of a height map's max-mip chain: 16-bit unorm texels, row-major, row 0 = v 0.
struct HeightLevel {
    uint32_t width = 0;
    uint32_t height = 0;
    std::vector<uint16_t> texels;  // width * height
};

// Level 0 is the height map (sampled bilinearly); each texel of level k >= 1 bounds the
// bilinearly filtered level 0 over its footprint (read unfiltered). Levels halve down to 1x1.
struct HeightMap {
    Wrap wrapS = Wrap::Repeat;
    Wrap wrapT = Wrap::Repeat;
    std::vector<HeightLevel> levels;
};

struct UvTransform {
    float offset[2] = {0.0f, 0.0f};
    float rotation = 0.0f;
    float scale[2] = {1.0f, 1.0f};
};

// A glTF textureInfo: the texture, its UV set and its KHR_texture_transform (whose texCoord,
// when given, is already in `texCoord`).
struct TextureSlot {
    int texture = -1;  // index into the file's "textures"; -1: none
    int texCoord = 0;  // TEXCOORD_n
    UvTransform transform;
    float scale = 1.0f;  // normalTexture.scale, occlusionTexture.strength; 1 for the other slots
};

enum class AlphaMode : int { Opaque = 0, Mask = 1, Blend = 2 };

// The glTF 2.0 metallic-roughness material with the glTF defaults, plus the extension's height
// map. The shader pack shades it (shaders/frame/ppom_material.h) for every method alike.
struct Material {
    float baseColor[4] = {1.0f, 1.0f, 1.0f, 1.0f};  // pbrMetallicRoughness.baseColorFactor
    float metallic = 1.0f, roughness = 1.0f;         // metallicFactor, roughnessFactor
    float emissive[3] = {0.0f, 0.0f, 0.0f};          // emissiveFactor
    TextureSlot baseColorTexture, metallicRoughnessTexture, normalTexture, occlusionTexture, emissiveTexture;
    AlphaMode alphaMode = AlphaMode::Opaque;
    float alphaCutoff = 0.5f;
    bool doubleSided = false;
    int heightMap = -1;                              // index into CookedScene::heightMaps; -1: none
    float heightScale = 0.0f;                        // object units: format::heightOfTexel(scale, offset, texel)
    float heightOffset = 0.0f;
    int texCoord = 0;
    UvTransform uvTransform;
};

// One triangle primitive of a mesh, with its prism shell when it has one (prism arrays empty
// otherwise), decoded once however many nodes instance it (see Instance). Invariants checked by
// the loader (and sceneProblems): every index < vertexCount(); every prism triangle < the
// triangle count and ascending; bounds lo <= hi; neighbour links in range and symmetric;
// diagonal bytes < 8; extrusion.size() == positions.size(); each material stream empty or one
// element per vertex.
struct Primitive {
    int mesh = 0;
    int primitive = 0;
    int material = -1;             // index into CookedScene::materials; -1: glTF default material
    std::vector<float> positions;  // 3 per vertex
    std::vector<float> normals;    // 3 per vertex (computed from faces when the file has none)
    std::vector<float> uvs;        // 2 per vertex: the material's height texCoord set (zeros if none)
    std::vector<uint32_t> indices; // 3 per triangle
    // The material's vertex streams, decoded only when its texture slots (texCoord) or shading
    // (COLOR_0, TANGENT for a normal map) use them; empty when absent or unused.
    std::vector<std::vector<float>> texCoords;  // [n]: TEXCOORD_n, 2 per vertex (raw; each slot transforms its own)
    std::vector<float> colors;                  // COLOR_0, 4 per vertex (RGBA, linear; VEC3 gets alpha 1)
    std::vector<float> tangents;                // TANGENT, 4 per vertex (xyz unit, w = bitangent sign +-1)

    std::vector<float> extrusion;        // 3 per vertex: welded extrusion directions
    std::vector<uint32_t> prismTriangles;  // per prism: its triangle
    std::vector<uint32_t> bounds;          // per prism: lo | hi << 16 (height texels)
    std::vector<uint32_t> neighbors;       // 3 per prism: format::packNeighbor or a sentinel
    std::vector<uint32_t> diagonals;       // per prism: slab split bits (widened to 32 bits for GPUs)

    size_t vertexCount() const { return positions.size() / 3; }
    size_t triangleCount() const { return indices.size() / 3; }
    size_t prismCount() const { return prismTriangles.size(); }
};

// One node's instance of a primitive: draw primitives[primitive] with this transform.
struct Instance {
    uint32_t primitive = 0;  // index into CookedScene::primitives
    float model[16] = {1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1};  // column-major object -> world
};

// A material image decoded to 8-bit RGBA (row 0 = the image's top row = v 0, as glTF's UV origin
// is the image's top-left corner). Only images a material slot uses are decoded; the others stay
// empty (width 0).
struct Image {
    uint32_t width = 0, height = 0;
    std::vector<uint8_t> rgba;  // width * height * 4
};

// glTF sampler filters and wraps (the GL enums glTF uses; 0 = unset: the renderer's choice,
// trilinear and linear).
struct Texture {
    int image = -1;  // index into CookedScene::images; -1: no source (the slot samples white)
    Wrap wrapS = Wrap::Repeat, wrapT = Wrap::Repeat;
    int magFilter = 0, minFilter = 0;
};

struct CookedScene {
    std::vector<HeightMap> heightMaps;
    std::vector<Material> materials;
    std::vector<Texture> textures;  // the file's "textures", indexed by TextureSlot::texture
    std::vector<Image> images;      // the file's "images"; decoded where a material uses them
    std::vector<Primitive> primitives;  // the triangle primitives the scene draws, each decoded once
    std::vector<Instance> instances;    // one per node instance of a primitive, depth-first node order
    // World-space box containing every instance, displacement included: each primitive's
    // object-space box, transformed (exact when the transforms are axis-aligned).
    float boundsMin[3] = {0, 0, 0};
    float boundsMax[3] = {0, 0, 0};
};

struct LoadOptions {
    // Bytes: the decoded arrays a file declares (vertices, indices, material streams, shell streams,
    // height levels, instances), counted from its accessor counts and sizes before any is decoded,
    // plus the decoded RGBA of each material image (from its header, before decoding). Larger
    // files are refused. The tools take --memory-budget in MiB.
    uint64_t memoryBudget = 4ull << 30;
    // Follow image URIs that leave the file's folder (a .gltf cooked into another folder points back
    // at the input's images). Off by default: a file from elsewhere reads only its own folder.
    bool allowExternalUris = false;
};

struct LoadResult {
    bool ok = false;
    std::string error;                  // when !ok: the first of `problems` (and how many more)
    std::vector<std::string> problems;  // when !ok: every problem found, each "<file>: <problem>"
    bool unsupported = false;           // the file needs a glTF feature the loader lacks
    CookedScene scene;                  // empty when !ok
};

// Loads a cooked .gltf/.glb (any glTF loads; primitives without the extension come without
// prisms). Every reference, count and range in the extension is checked before use. A file that
// is not valid glTF stops at its first problem; problems in the extension's data are all listed.
LoadResult loadCookedScene(const std::string& path, const LoadOptions& options = {});

// The same checks on a scene built or edited in memory: every problem found, one line each
// (a problem repeated over many prisms is one line); empty when consistent.
std::vector<std::string> sceneProblems(const CookedScene& scene);

// The first of sceneProblems(), or an empty string when consistent.
std::string validateScene(const CookedScene& scene);

// What a GPU backend uploads for a primitive besides its own arrays: the triangle lists the base
// pass draws (every triangle for classic POM and the base mesh; those without a prism for prism
// POM) and the object-space box of its shell (every prism at its full height range, and the base;
// empty, min > max, without prisms): a camera inside it may be inside a prism, whose front faces
// then lie behind it. `p` must belong to a scene that validateScene accepts.
struct DrawLists {
    std::vector<uint32_t> allTriangles;
    std::vector<uint32_t> flatTriangles;
    float shellMin[3] = {0, 0, 0};
    float shellMax[3] = {-1, -1, -1};
    // Object units: the farthest any prism's heights reach from the base surface along the unit
    // extrusion directions, max |height| over every prism's bounds (0 without prisms). The draw
    // plan's relief LOD projects it to pixels.
    float reliefExtent = 0.0f;
    // The boundary hull as an indexed triangle list: the faces of the 24-vertex draw that are not
    // empty (ppomHullFaceCorner, shaders/frame/ppom_hull.h), every prism's outer side, then (an
    // open shell) every prism's inner side, by hull vertex prism * 24 + slot (ppomHullSlotVertex).
    // A prism's corners are shared by its faces: about 5 to 6 vertices a prism instead of 24. A
    // face with an edge along a vertex line is split where other hull vertices lie on that edge (a
    // fan in its own plane), so the hull has no T-junctions; a triangle's first vertex is its
    // prism's. Empty without prisms, or beyond 2^32 / 24 prisms.
    std::vector<uint32_t> hullIndices;
    // Some prism has an edge without a neighbour (a boundary, or non-manifold): the space under
    // the surface is open to the camera, and the boundary hull draws the shell's inner side too.
    bool openShell = false;
};
DrawLists drawLists(const CookedScene& scene, const Primitive& p);

}  // namespace ppom
