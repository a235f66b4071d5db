// validate.cpp - the invariants runtime.h promises, checked on a loaded or hand-built scene. Every
// problem is reported, not only the first (ppom-validate names them all); a problem found in many
// elements is one line naming the first of them and how many there are.
#include <algorithm>
#include <cmath>

#include <ppom/format.h>
#include <ppom/runtime.h>

namespace ppom {
namespace {

// The values a Primitive holds for a stream, and how many of them make one element: runtime.h
// packs a prism's two 16-bit height bounds into one uint32.
struct StreamValues {
    size_t values;
    size_t perElement;
};

StreamValues streamValues(const Primitive& p, format::Stream stream)
{
    switch (stream) {
    case format::Stream::Extrusion: return {p.extrusion.size(), 3};
    case format::Stream::PrismTriangles: return {p.prismTriangles.size(), 1};
    case format::Stream::HeightBounds: return {p.bounds.size(), 1};
    case format::Stream::Neighbors: return {p.neighbors.size(), 3};
    case format::Stream::SlabDiagonals: return {p.diagonals.size(), 1};
    }
    return {0, 1};
}

// Problems of one primitive, each kind counted over the elements it occurs in.
class Tally {
public:
    explicit Tally(std::string where) : where_(std::move(where)) {}

    void note(const std::string& problem) { note(problem, "", 0); }
    void note(const std::string& problem, const char* element, size_t at)
    {
        for (Entry& e : entries_)
            if (e.problem == problem) {
                ++e.count;
                return;
            }
        entries_.push_back({problem, element, at, 1});
    }

    void appendTo(std::vector<std::string>& out) const
    {
        for (const Entry& e : entries_) {
            std::string line = where_ + e.problem;
            if (*e.element) line += std::string(" at ") + e.element + " " + std::to_string(e.first);
            if (e.count > 1) line += " (" + std::to_string(e.count) + " in all)";
            out.push_back(line);
        }
    }

private:
    struct Entry {
        std::string problem;
        const char* element;
        size_t first, count;
    };
    std::string where_;
    std::vector<Entry> entries_;
};

void checkVertexArrays(const Primitive& p, Tally& tally)
{
    if (p.positions.size() % 3 || p.normals.size() != p.positions.size() || p.uvs.size() != p.vertexCount() * 2 ||
        p.indices.size() % 3)
        tally.note("vertex arrays have inconsistent sizes");
    for (size_t i = 0; i < p.indices.size(); ++i)
        if (p.indices[i] >= p.vertexCount()) tally.note("index out of range", "index", i);
    // The material streams: each empty or one element per vertex.
    for (size_t n = 0; n < p.texCoords.size(); ++n)
        if (!p.texCoords[n].empty() && p.texCoords[n].size() != p.vertexCount() * 2)
            tally.note("TEXCOORD_" + std::to_string(n) + " has " + std::to_string(p.texCoords[n].size()) + " values, expected " +
                       std::to_string(p.vertexCount() * 2));
    if (!p.colors.empty() && p.colors.size() != p.vertexCount() * 4)
        tally.note("COLOR_0 has " + std::to_string(p.colors.size()) + " values, expected " + std::to_string(p.vertexCount() * 4));
    if (!p.tangents.empty() && p.tangents.size() != p.vertexCount() * 4)
        tally.note("TANGENT has " + std::to_string(p.tangents.size()) + " values, expected " + std::to_string(p.vertexCount() * 4));
}

// Each stream's count against its count rule (format::kPrimitiveStreams).
void checkStreamCounts(const Primitive& p, Tally& tally)
{
    for (const format::StreamLayout& layout : format::kPrimitiveStreams) {
        bool perVertex = layout.count == format::StreamCount::Vertices;
        size_t expected = perVertex ? p.vertexCount() : p.prismCount();
        StreamValues v = streamValues(p, layout.stream);
        if (v.values == expected * v.perElement) continue;
        std::string rule = std::string(perVertex ? "the vertex" : "the prism") + " count " + std::to_string(expected);
        if (v.values % v.perElement)
            tally.note(std::string(layout.key) + " has " + std::to_string(v.values) + " values, expected " +
                       std::to_string(expected * v.perElement) + " (" + rule + ")");
        else
            tally.note(std::string(layout.key) + " count " + std::to_string(v.values / v.perElement) + " differs from " + rule);
    }
}

void checkNeighbors(const Primitive& p, size_t k, Tally& tally)
{
    const size_t prisms = p.prismCount();
    for (uint32_t e = 0; e < 3; ++e) {
        uint32_t link = p.neighbors[k * 3 + e];
        if (!format::isNeighborLink(link)) {
            if (link < format::kNeighborFlat) tally.note("neighbor value is neither a link nor a sentinel", "prism", k);
            continue;
        }
        uint32_t q = format::neighborPrism(link), qe = format::neighborEdge(link);
        size_t back = size_t(q) * 3 + qe;  // size_t: q * 3 overflows 32 bits for large prism counts
        if (q >= prisms || qe > 2 || back >= p.neighbors.size()) {
            tally.note("neighbor link out of range", "prism", k);
            continue;
        }
        if (p.neighbors[back] != format::packNeighbor(uint32_t(k), e)) tally.note("neighbor links not symmetric", "prism", k);
    }
}

// Per-prism invariants, over the elements each stream has (a short stream was reported already).
void checkPrisms(const Primitive& p, Tally& tally)
{
    const size_t prisms = p.prismCount();
    for (size_t k = 0; k < prisms; ++k) {
        if (p.prismTriangles[k] >= p.triangleCount()) tally.note("prism triangle out of range", "prism", k);
        if (k > 0 && p.prismTriangles[k] <= p.prismTriangles[k - 1]) tally.note("prism triangles not ascending", "prism", k);
        if (k < p.bounds.size() && (p.bounds[k] & 0xFFFFu) > (p.bounds[k] >> 16)) tally.note("height bounds with lo > hi", "prism", k);
        if (k < p.diagonals.size() && p.diagonals[k] > format::kDiagonalBits) tally.note("diagonal bits out of range", "prism", k);
        if (k * 3 + 2 < p.neighbors.size()) checkNeighbors(p, k, tally);
    }
}

void checkPrimitive(const CookedScene& scene, size_t i, std::vector<std::string>& out)
{
    const Primitive& p = scene.primitives[i];
    Tally tally("primitive " + std::to_string(i) + " (meshes[" + std::to_string(p.mesh) + "].primitives[" +
                std::to_string(p.primitive) + "]): ");
    checkVertexArrays(p, tally);
    if (p.material >= int(scene.materials.size())) tally.note("material out of range");
    else if (!p.prismTriangles.empty()) {
        int map = p.material < 0 ? -1 : scene.materials[size_t(p.material)].heightMap;
        if (map < 0 || map >= int(scene.heightMaps.size())) tally.note("prisms without a height map");
        if (p.prismCount() > format::kMaxPrismCount) tally.note("too many prisms");
        checkStreamCounts(p, tally);
        checkPrisms(p, tally);
    }
    tally.appendTo(out);
}

// Material references: textures name images in range, materials name textures in range, images
// hold width x height x 4 bytes.
void checkMaterials(const CookedScene& scene, std::vector<std::string>& out)
{
    for (size_t i = 0; i < scene.images.size(); ++i)
        if (scene.images[i].rgba.size() != size_t(scene.images[i].width) * scene.images[i].height * 4)
            out.push_back("image " + std::to_string(i) + ": RGBA size mismatch");
    for (size_t t = 0; t < scene.textures.size(); ++t)
        if (scene.textures[t].image >= int(scene.images.size()))
            out.push_back("texture " + std::to_string(t) + ": image out of range");
    for (size_t m = 0; m < scene.materials.size(); ++m) {
        const Material& mat = scene.materials[m];
        for (const TextureSlot* slot : {&mat.baseColorTexture, &mat.metallicRoughnessTexture, &mat.normalTexture,
                                        &mat.occlusionTexture, &mat.emissiveTexture})
            if (slot->texture >= int(scene.textures.size()) || slot->texCoord < 0)
                out.push_back("material " + std::to_string(m) + ": texture slot out of range");
    }
}

void checkHeightMap(const HeightMap& map, size_t i, std::vector<std::string>& out)
{
    std::string where = "height map " + std::to_string(i) + ": ";
    if (map.levels.empty()) out.push_back(where + "no levels");
    for (size_t k = 0; k < map.levels.size(); ++k) {
        const HeightLevel& level = map.levels[k];
        if (level.texels.size() != size_t(level.width) * level.height)
            out.push_back(where + "level " + std::to_string(k) + " size mismatch");
    }
}

// Instances index the primitives; a transform with NaN or infinity would draw nothing or garbage.
void checkInstances(const CookedScene& scene, std::vector<std::string>& out)
{
    size_t badIndex = 0, badMatrix = 0;
    for (const Instance& instance : scene.instances) {
        badIndex += instance.primitive >= scene.primitives.size();
        badMatrix += !std::all_of(std::begin(instance.model), std::end(instance.model), [](float v) { return std::isfinite(v); });
    }
    if (badIndex) out.push_back(std::to_string(badIndex) + " instances name a primitive out of range");
    if (badMatrix) out.push_back(std::to_string(badMatrix) + " instances have a transform that is not finite");
}

}  // namespace

std::vector<std::string> sceneProblems(const CookedScene& scene)
{
    std::vector<std::string> problems;
    for (size_t i = 0; i < scene.primitives.size(); ++i) checkPrimitive(scene, i, problems);
    for (size_t i = 0; i < scene.heightMaps.size(); ++i) checkHeightMap(scene.heightMaps[i], i, problems);
    checkMaterials(scene, problems);
    checkInstances(scene, problems);
    return problems;
}

std::string validateScene(const CookedScene& scene)
{
    std::vector<std::string> problems = sceneProblems(scene);
    return problems.empty() ? std::string() : problems.front();
}

}  // namespace ppom
