// cook.h - the cooker's internal interface: settings, the data passed between stages, and one
// free function per stage (load -> weld/adjacency -> bounds -> max-mip -> write -> report).
// `cook()` runs them all; main.cpp only turns argv into Settings.
#pragma once

#include <cstdint>
#include <functional>
#include <string>
#include <vector>

#include <glm/glm.hpp>
#include <nlohmann/json.hpp>

#include "gltf_asset.h"
#include "ppom_cli/exit_codes.h"

namespace ppom::cook {

using Json = gltf::Json;

// A cook's outcome by class; each value is the exit code of the shared table (ppom_cli/exit_codes.h).
enum class Status : int {
    Ok = int(cli::Exit::Ok),
    Usage = int(cli::Exit::Usage),
    Load = int(cli::Exit::Load),
    Unsupported = int(cli::Exit::Unsupported),
    Write = int(cli::Exit::Write),
};

// A height map bound to materials: `material` empty means every material; otherwise a material
// name or a decimal index.
struct HeightBinding {
    std::string material;
    std::string path;
};

enum class Wrap { Repeat, Clamp, Mirror };

struct Settings {
    std::string input;   // empty: cook the built-in sample scenes into the folder `output`
    std::string output;  // .gltf or .glb (a folder for the built-in sample)
    std::vector<HeightBinding> heights;
    double heightScale = 1.0;   // glTF units per unit of stored height
    double heightOffset = 0.0;  // glTF units; -0.5 * scale for a mid-level-0.5 map
    int heightChannel = 0;
    Wrap wrapS = Wrap::Repeat;
    Wrap wrapT = Wrap::Repeat;
    bool inheritUvTransform = true;  // take texCoord/KHR_texture_transform from baseColorTexture
    double flatTolerance = -1.0;     // glTF units; < 0: half a step of the source map's bit depth
    double weldTolerance = 1e-6;     // kDefaultWeldTolerance: of each primitive's bounding-box diagonal; 0: exact
    bool skipDegenerate = true;      // degenerate triangles: warning and no prism (false: an error)
    bool strict = false;             // every warning is an error: nothing is written
    bool embedBuffers = false;       // .gltf output: data URIs instead of a .bin file
    bool dracoOutput = false;        // compress the base meshes with KHR_draco_mesh_compression
    bool meshoptOutput = false;      // compress every bufferView it can with EXT_meshopt_compression
    bool allowExternalUris = false;  // let input URIs leave the input's folder
    uint64_t memoryBudget = 4ull << 30;  // bytes; inputs declaring more are refused before allocating
    int threads = 0;                     // 0: hardware concurrency
    bool verbose = false;
    std::string reportPath;   // -r: JSON report
    std::string depfilePath;  // --depfile: Make/Ninja dependency file
};

// Failure with a message that names the file; thrown inside the cooker, caught by cook().
struct CookError {
    Status status;
    std::string message;
};
[[noreturn]] void fail(Status status, std::string message);

// ---- load (gltf/gltf_asset.h) ------------------------------------------------------------------

using gltf::Asset;
using gltf::Geometry;
using gltf::loadGeometry;
using gltf::accessorComponents;
using gltf::readAccessorValues;
gltf::LoadOptions loadOptions(const Settings& settings);
Asset loadAsset(const std::string& path, const Settings& settings);

// ---- height maps --------------------------------------------------------------------------------

struct HeightImage {
    std::string path;
    int width = 0;
    int height = 0;
    int sourceBits = 16;          // bit depth of the decoded file (8, 16, 32 for float)
    double valueScale = 1.0;      // stored height = format::heightOfTexel(valueScale, valueOffset, texel)
    double valueOffset = 0.0;     // (float maps are normalised to their range to keep precision)
    std::vector<uint16_t> texels;  // row-major, row 0 = v 0
};

HeightImage loadHeightImage(const std::string& path, int channel, const Settings& settings);
void saveHeightImagePng(const HeightImage& image, const std::string& path);

struct MipLevel {
    int width = 0;
    int height = 0;
    std::vector<uint16_t> texels;
};

// Max-mip chain down to 1x1. Level 0 is the image (moved in: no copy of the largest level). A texel of level k >= 1 is at least every
// texel of level k-1 it covers and every bilinear sample of level 0 inside its footprint.
// Texel index i wrapped into [0, n) the way the GPU sampler does for that wrap mode.
int wrapTexel(int i, int n, Wrap wrap);

std::vector<MipLevel> buildMaxMip(MipLevel level0, Wrap wrapS, Wrap wrapT, int threads);

// ---- shell --------------------------------------------------------------------------------------

struct UvTransform {
    glm::vec2 offset{0.0f};
    float rotation = 0.0f;
    glm::vec2 scale{1.0f};
    bool identity() const { return offset == glm::vec2(0.0f) && rotation == 0.0f && scale == glm::vec2(1.0f); }
    glm::vec2 apply(glm::vec2 uv) const;
};

struct HeightBounds {
    uint16_t lo = 0;
    uint16_t hi = 0;
};

// Min and max texel over every bilinear sample of `level0` inside the UV triangle: conservative
// under bilinear filtering with the given wrap modes, tight to the texel cells it touches.
HeightBounds triangleHeightBounds(const MipLevel& level0, Wrap wrapS, Wrap wrapT, glm::vec2 uv0, glm::vec2 uv1,
                                  glm::vec2 uv2);

// Welded extrusion directions: one unit direction per welded position, the normalised mean of
// the distinct input normals there (face normals where the input has none), so split vertices
// (UV seams, hard edges) extrude along one direction and the shell has no cracks.
//
// Positions weld with a tolerance (issue 21 item 4): `relativeTolerance` times the diagonal of the
// bounding box of the geometry's finite positions. Bit-equal positions (and -0/+0) are always one;
// then, in order of first use, each distinct position joins the nearest cluster representative
// within the tolerance (ties: the earliest) or becomes a representative. The rule is "within the
// tolerance of the representative", never "of some member": a chain of points each within the
// tolerance of the next does not merge further than that, and two positions of one cluster are at
// most twice the tolerance apart. The result depends only on the vertex order (not on hashing or
// threads); where no two distinct positions lie within the tolerance it equals the exact weld.
// Used for adjacency, directions and degeneracy only: the base mesh keeps its positions.
inline constexpr double kDefaultWeldTolerance = 1e-6;
struct Weld {
    std::vector<uint32_t> vertexToPosition;  // per vertex: welded position id
    std::vector<glm::vec3> directions;       // per vertex: welded direction
    std::vector<glm::vec3> positions;        // per welded position: its representative (first-used) position
    uint32_t positionCount = 0;
    uint32_t zeroDirections = 0;  // positions whose normals cancelled and fell back to face normals
    uint32_t toleranceMerges = 0; // distinct positions welded into another's cluster by the tolerance
};
Weld weldDirections(const Geometry& geometry, double relativeTolerance = kDefaultWeldTolerance);

// Triangle adjacency over welded positions: per triangle edge k (corner k -> k+1), the
// neighbouring triangle and its edge packed as format::packNeighbor, or a format sentinel.
// Triangles marked in `excluded` (one flag per triangle, or empty for none) take no part in edge
// matching and get only boundary sentinels: a degenerate triangle has no prism and no surface, and
// counting its edges made the real triangles beside it non-manifold (a UV sphere's collapsed pole
// quads, issue 12).
std::vector<uint32_t> triangleAdjacency(const Geometry& geometry, const Weld& weld,
                                        const std::vector<uint8_t>& excluded = {});

struct Shell {
    std::vector<uint32_t> prismTriangles;
    std::vector<HeightBounds> bounds;
    std::vector<uint32_t> neighbors;  // 3 per prism
    std::vector<uint8_t> diagonals;
    std::vector<glm::vec3> extrusion;  // per vertex
    uint32_t triangleCount = 0;
    uint32_t flatTriangles = 0;
    uint32_t degenerateTriangles = 0;
    uint32_t boundaryEdges = 0;
    uint32_t nonManifoldEdges = 0;
    uint32_t zeroDirections = 0;
    uint32_t toleranceMerges = 0;  // Weld::toleranceMerges
    // Bad prisms (schemas/PPOM_prism_shell/README.md, "Bad prisms"), each reported as a warning:
    uint32_t foldedPrisms = 0;    // height range crossed a fold of the extrusion: clamped
    uint32_t invertedPrisms = 0;  // a direction on or behind its triangle, or a fold no texel value
                                  // reaches below: kept, flagged
    uint32_t sliverTriangles = 0; // height below kSliverRatio of the longest edge: kept, flagged
    double largestFoldCut = 0.0;  // glTF units of height range removed by the clamp, worst prism
};

// Fold rule: a prism is regular while the Jacobian of P(b, w) keeps its sign, which (being linear
// in b) holds when det_k(w) = dot(cross(e1(w), e2(w)), n_k) > 0 at its three corners, with
// e1(w) = (v1 + w n1) - (v0 + w n0), e2(w) likewise. The range is clamped to this fraction of the
// first fold height on either side of the base.
inline constexpr double kFoldClampFraction = 0.9;
// A triangle whose smallest height is below this fraction of its longest edge is a sliver.
inline constexpr double kSliverRatio = 1e-3;

// The open interval of heights (wBelow < 0 < wAbove) around the base in which the prism over the
// triangle with positions v and directions n does not fold; infinite where it never folds.
// Returns false when the base itself is not regular (a direction on or behind the triangle).
bool foldFreeRange(const glm::dvec3 v[3], const glm::dvec3 n[3], double& wBelow, double& wAbove);

struct ShellParams {
    const MipLevel* level0 = nullptr;
    Wrap wrapS = Wrap::Repeat, wrapT = Wrap::Repeat;
    UvTransform uvTransform;
    double valueScale = 1.0, valueOffset = 0.0;  // texel -> glTF units: format::heightOfTexel
    double flatTolerance = 0.0;
    double weldTolerance = kDefaultWeldTolerance;  // relative to the bounding-box diagonal (weldDirections)
    bool skipDegenerate = true;  // false: a degenerate triangle fails the cook
    int threads = 1;
};

Shell buildShell(const Geometry& geometry, const ShellParams& params, const std::string& where,
                 std::vector<std::string>& warnings);

// ---- data the write stage turns into the extension -----------------------------------------------

// The UV set and transform a height map is sampled with (the material's baseColorTexture's).
struct UvSource {
    int texCoord = 0;
    UvTransform transform;
};

struct CookedHeightMap {
    HeightImage image;
    std::vector<MipLevel> levels;
    int outputIndex = -1;  // index in the root extension's heightMaps; -1 until written
};

// Marks a primitive without a material: the write stage gives it an explicit default material.
inline constexpr size_t kNoMaterial = SIZE_MAX;

struct CookedPrimitive {
    size_t mesh = 0, primitive = 0;
    size_t material = kNoMaterial;
    size_t map = 0;  // index of its CookedHeightMap
    UvSource uv;
    double heightScale = 1.0, heightOffset = 0.0;  // glTF units, as format::heightOfTexel takes them
    Shell shell;
};

// ---- write and report ---------------------------------------------------------------------------

// One stream's bytes before and after --meshopt (meshopt_out.cpp).
struct MeshoptStream {
    std::string name;  // "base POSITION", "shell neighbors", "shell height levels", ...
    uint64_t bytesBefore = 0, bytesAfter = 0, viewsCompressed = 0;
};

struct CookStats {
    uint64_t triangles = 0, prisms = 0, flatTriangles = 0, degenerateTriangles = 0;
    uint64_t boundaryEdges = 0, nonManifoldEdges = 0, zeroDirections = 0;
    uint64_t primitivesCooked = 0, primitivesPassedThrough = 0;
    uint64_t bytesPrismStreams = 0, bytesExtrusion = 0, bytesHeightLevels = 0, bytesOutput = 0;
    std::vector<std::pair<std::string, double>> stageSeconds;
    std::vector<std::string> heightMaps;  // "path WxH, N levels"
    std::vector<MeshoptStream> meshopt;   // --meshopt: per stream, in name order
};

struct CookResult {
    Status status = Status::Ok;
    std::string message;
    std::vector<std::string> warnings;
    CookStats stats;
};

// The whole pipeline for one input file. Never throws; a failure leaves no output file.
CookResult cook(const Settings& settings);

// The built-in sample: the paper's 500-triangle sphere and 7K-triangle cylinder with procedural
// height maps, cooked into the folder settings.output.
CookResult cookBuiltinSample(const Settings& settings);

// Utilities shared by stages.
int smallIntOr(const Json& object, const char* key, int fallback);
void parallelFor(size_t count, int threads, const std::function<void(size_t begin, size_t end)>& body);
int resolveThreads(int requested);
int wrapGltfEnum(Wrap wrap);

}  // namespace ppom::cook
