// ppom/render_plan.h - the draw plan: every decision a backend would otherwise make for itself,
// made once and with no graphics API. A backend uploads SceneResources once, asks planFrame for
// each frame's FramePlan and replays it: per draw, the frame block and the resources of set 0,
// the primitive's set 1; per pass, the variant, the fixed-function state and a vertex count. The
// OpenGL and Vulkan backends and the CPU tracer of the tests all consume it
// (docs/engine-integration.md walks through it).
#pragma once

#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

#include <glm/glm.hpp>

#include <ppom/frame_block.h>
#include <ppom/render.h>
#include <ppom/runtime.h>

namespace ppom {

// A program of shaders/ppom_variants.txt: "prism" or "base", its switches joined by "+" ("" for
// none), and whether the statistics counters are compiled in.
struct ShaderVariant {
    std::string program;
    std::string feature;
    bool counters = true;
    std::string probe;  // a cost probe (RenderSettings::costProbe), GLSL on OpenGL only; empty: none
};
bool operator==(const ShaderVariant& a, const ShaderVariant& b);
// The build's name of a variant's stage ("vert" or "frag"):
// "<program>.<stage>[.<feature>][.PPOM_USE_COUNTERS]", as cmake/PpomShaderVariants.cmake names it.
std::string variantFileName(const ShaderVariant& variant, const char* stage);

// ---- resources, uploaded once ------------------------------------------------------------------

enum class Filter { Nearest, Linear };
enum class MipFilter { None, Nearest, Linear };
// A texture's sampler in neutral terms (glTF's sampler, or the height map's own rule).
struct SamplerState {
    Filter magFilter = Filter::Linear;
    Filter minFilter = Filter::Linear;
    MipFilter mipFilter = MipFilter::Linear;
    Wrap wrapS = Wrap::Repeat, wrapT = Wrap::Repeat;
};
// glTF's sampler of `texture` (its filter codes; absent filters: trilinear).
SamplerState samplerOf(const Texture& texture);
// The height map's: level 0 bilinear (sampled and gathered), levels >= 1 nearest (max-mip texels
// are bounds, never blended), its own wrap modes.
SamplerState heightMapSampler(const HeightMap& map);

// The arrays of set 1 (ppom_bindings.h) and the two triangle lists of set 0, as bytes.
enum class PrimitiveBuffer { Positions, Extrusion, Uvs, Indices, Prisms, Bounds, Diagonals, Neighbors, MaterialStreams,
                             AllTriangles, FlatTriangles, Count };
constexpr int kPrimitiveBufferCount = int(PrimitiveBuffer::Count);

// Bytes to upload. Empty (size 0) still binds: a backend binds a 16-byte zero buffer, as an API
// allows no zero-sized buffer.
struct BufferBytes {
    const void* data = nullptr;
    size_t size = 0;
};

// A material image as a texture: RGBA8 with a full mip chain (each level the 2x2 box average of the
// one above), sRGB-decoded for the colour slots (base colour, emissive) so filtering sees linear
// values; one per (glTF texture, colour space).
struct MaterialTexture {
    int image = -1;  // into CookedScene::images
    SamplerState sampler;
    bool srgb = false;
};

struct PrimitiveResources {
    BufferBytes buffers[kPrimitiveBufferCount];
    core::PpomMaterial materialBlock{};  // uniform block MATERIAL
    int maps[PPOM_MATERIAL_SLOTS] = {-1, -1, -1, -1, -1};  // into SceneResources::textures; -1: bind 1x1 white
    int heightMap = -1;                   // into CookedScene::heightMaps; -1: flat (a 1x1 zero map)
    AlphaMode alphaMode = AlphaMode::Opaque;
    bool doubleSided = false;
    uint32_t prismCount = 0, triangleCount = 0, flatCount = 0;
    // Object-space boxes: the shell (every prism at its full heights, and the base; empty, min >
    // max, without prisms), which decides the inside pass; the base vertices', BLEND's sort key.
    glm::vec3 shellMin{0.0f}, shellMax{-1.0f}, boxMin{0.0f}, boxMax{0.0f};
    float reliefExtent = 0.0f;  // DrawLists::reliefExtent: what the relief LOD projects
    // Some prism has an edge without a neighbour (a boundary, or non-manifold): the space under
    // the surface is open to the camera, so the boundary hull draws the shell's inner side too.
    bool openShell = false;
    // Owned storage the buffers above point into.
    DrawLists lists;
    MaterialStreams streams;
};

struct SceneResources {
    std::vector<PrimitiveResources> primitives;  // as CookedScene::primitives
    std::vector<MaterialTexture> textures;
    std::vector<std::vector<uint32_t>> maxMip;   // per height map: the MAX_MIP buffer (packMaxMip)
    std::vector<SamplerState> heightMapSamplers;  // per height map
    std::vector<uint32_t> flatMaxMip;            // MAX_MIP for primitives without a height map
};

// Everything a backend uploads for `scene`, which must outlive the result (the buffers point into
// it and into the result itself: do not copy a PrimitiveResources).
SceneResources prepareScene(const CookedScene& scene);

// Primitive `p` of `scene` alone, as prepareScene makes it, into a fresh `out`: its textures are
// appended to `textures`, which its maps index. For callers that bind one primitive at a time.
void preparePrimitive(const CookedScene& scene, const Primitive& p, PrimitiveResources& out, std::vector<MaterialTexture>& textures);

// ---- the plan of one frame ---------------------------------------------------------------------

enum class CullMode { Back, Front, None };  // front faces wind counter-clockwise, as glTF's
// Opaque: blending off. Over: colour src * alpha + dst * (1 - alpha); alpha src + dst * (1 - alpha).
enum class BlendMode { Opaque, Over };
enum class TriangleList { None, All, Flat };  // what a pass binds at TRIANGLE_LIST
enum class DepthTest { Less, LessEqual, Always };

// One draw call: a variant, its state (Pass) and a triangle-list draw of vertexCount vertices with
// no vertex attributes: non-indexed, or (the boundary hull) indexed by the primitive's
// DrawLists::hullIndices, 32-bit, from the first.
//
// The frame's phases, drawn in this order, each over all draws. Only a plan with
// FramePlan::cullHiddenFragments has passes in phases other than Main and Blend. It culls hidden
// hull fragments by the depth test before the shader runs (ppom_fragment.h ppomRecordHit): the
// culling variants write no depth but record their hits' depth in the HIT_DEPTH buffer
// (ppom_bindings.h), whose first half the backend fills with 1.0f (0x3F800000) before the frame and
// its second half, the hull-fragment counts, with 0; the resolve
// passes (one triangle over the target, of the frame's last draw) move it into the depth buffer.
// After HullDepth the backend copies the depth buffer into NEAREST_HULL_DEPTH, after Main into
// FIRST_PASS_DEPTH; between phases, the fragment stage's buffer writes are made visible to the next.
enum class Phase {
    HullDepth,       // the prism hulls' depth, biased back, colour writes off, their fragments counted (PPOM_USE_CULL_HULL_DEPTH)
    Nearest,         // the nearest hull fragments, LEQUAL, no depth writes (PPOM_USE_CULL_NEAREST)
    ResolveNearest,  // depth := their hits
    Main,            // everything opaque (with culling: but the prisms' hulls)
    LimitBehind,     // depth := 0 where one hull fragment covers the pixel (it was the nearest)
    Behind,          // the other hull fragments in front of Main's depth, LESS, no writes at all: hits only (PPOM_USE_CULL_BEHIND)
    ResolveWinners,  // depth := the hit where one of them is nearer than Main's depth, else 0
    BehindShade,     // the same passes again, LEQUAL, colour on: only the nearest hit shades
    ResolveFinal,    // depth := the nearer of Main's and theirs
    Blend            // BLEND instances, back to front
};
constexpr Phase kPhases[] = {Phase::HullDepth, Phase::Nearest,        Phase::ResolveNearest, Phase::Main,
                             Phase::LimitBehind, Phase::Behind,        Phase::ResolveWinners, Phase::BehindShade,
                             Phase::ResolveFinal, Phase::Blend};

struct Pass {
    ShaderVariant variant;
    CullMode cull = CullMode::Back;
    BlendMode blend = BlendMode::Opaque;
    uint32_t vertexCount = 0;
    TriangleList triangles = TriangleList::None;
    bool hullIndexed = false;
    Phase phase = Phase::Main;
    bool colorWrites = true;
    DepthTest depthTest = DepthTest::Less;
    bool depthWrites = true;
    float depthBias = 0.0f;  // constant, in the depth format's minimum resolvable differences (glPolygonOffset units)
};

// An instance of a primitive: its set 0 (the frame block, the height map, its MAX_MIP buffer, the
// counters; TRIANGLE_LIST per pass) and set 1 (the primitive's), then its passes in order.
struct Draw {
    uint32_t instance = 0, primitive = 0;
    int heightMap = -1;  // as PrimitiveResources::heightMap
    core::PpomFrame frame{};
    std::vector<Pass> passes;
};

// A frame: clear colour to (0, 0, 0, 0) and depth to 1, then phase by phase (Phase) the draws'
// passes of that phase, the draws in order (opaque and masked first, front to back, then BLEND
// back to front).
struct FramePlan {
    glm::mat4 view{1.0f}, projection{1.0f};
    std::vector<Draw> draws;
    std::vector<ShaderVariant> variants;  // every variant the passes use, once each
    FrameStats counts;                    // prismsDrawn, trianglesDrawn, insidePasses
    bool cullHiddenFragments = false;     // some pass is in Phase::HullDepth (RenderSettings::cullHiddenFragments)
};

FramePlan planFrame(const CookedScene& scene, const SceneResources& resources, const Camera& camera,
                    const DirectionalLight& light, const RenderSettings& settings, int width, int height, ClipDepth depth);

// What the relief LOD measures: an instance's relief in pixels at its nearest point, on a target
// `height` pixels high. The object-space extent (PrimitiveResources::reliefExtent) scaled by the
// model's largest axis scale, over the distance from the eye to the world box of its shell (at
// least the near plane), times the focal length in pixels. Infinite with the eye in the box.
float projectedReliefPixels(const PrimitiveResources& p, const glm::mat4& model, const Camera& camera, int height);

// The camera's view, and its projection in the API's clip-depth convention (y up in clip space in
// both; a Vulkan backend flips its viewport).
glm::mat4 viewMatrix(const Camera& camera);
glm::mat4 projectionMatrix(const Camera& camera, float aspect, ClipDepth depth);

// The counter buffer's slots into `stats`.
void readShaderCounters(const uint32_t counters[PPOM_COUNTER_SLOTS], FrameStats& stats);

}  // namespace ppom
