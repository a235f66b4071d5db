// meshopt_out.cpp - EXT_meshopt_compression output: each eligible bufferView of the merged buffer is
// encoded into a new merged buffer and re-pointed at a fallback buffer that holds no bytes, as
// gltfpack -c writes it (the runtime's reader, gltf/meshopt.cpp, decodes it back).
#include "meshopt_out.h"

#include <algorithm>
#include <cstring>
#include <map>
#include <set>

#include <meshoptimizer.h>

#include <ppom/format.h>

namespace ppom::cook {
namespace {

constexpr const char* kMeshopt = "EXT_meshopt_compression";

// What reads a view: the label its bytes are reported under, and how it may be encoded.
struct ViewUse {
    std::string label;          // report stream name; first user wins
    bool keepRaw = false;       // an image's or Draco's bytes: already compressed
    bool indices = false;       // every user is an index accessor
    std::vector<size_t> elementBytes;  // per accessor user
    size_t indexBytes = 0, indexCount = 0;
    size_t accessorUsers = 0;
};

// A glTF index: the cooker writes its own as signed JSON integers, the parser reads unsigned ones.
bool isGltfIndex(const Json& value) { return value.is_number_integer() && value.get<int64_t>() >= 0; }

// A member of a JSON object, or null (never a copy, unlike Json::value).
const Json& member(const Json& object, const char* key)
{
    static const Json none;
    if (!object.is_object()) return none;
    auto it = object.find(key);
    return it == object.end() ? none : *it;
}

// The elements of a JSON array (nothing for anything else).
const Json& elements(const Json& array)
{
    static const Json empty = Json::array();
    return array.is_array() ? array : empty;
}

class ViewUses {
public:
    explicit ViewUses(const Json& doc) : doc_(doc), uses_(doc.contains("bufferViews") ? doc["bufferViews"].size() : 0) {}

    void accessor(const Json& index, const std::string& label, bool isIndex)
    {
        if (!isGltfIndex(index) || !doc_.contains("accessors") || index.get<size_t>() >= doc_["accessors"].size()) return;
        if (!counted_.insert(index.get<size_t>()).second) return;  // an accessor shared by several users counts once
        const Json& a = doc_["accessors"][index.get<size_t>()];
        if (!a.contains("bufferView")) return;
        size_t element = size_t(gltf::componentCount(a.value("type", "")) * gltf::componentSize(a.value("componentType", 0)));
        ViewUse* use = at(a["bufferView"], label);
        if (!use) return;
        bool wasIndices = use->accessorUsers == 0 || use->indices;
        ++use->accessorUsers;
        use->elementBytes.push_back(element);
        use->indices = wasIndices && isIndex && a.value("byteOffset", 0) == 0;
        use->indexBytes = element;
        use->indexCount = a.value("count", size_t(0));
        // Sparse storage is read as plain arrays of its own layout: encoded as generic words.
        if (a.contains("sparse"))
            for (const char* part : {"indices", "values"})
                if (ViewUse* s = at(member(member(a["sparse"], part), "bufferView"), label + " (sparse)")) s->elementBytes.push_back(0);
    }

    void raw(const Json& view)
    {
        if (ViewUse* use = at(view, "images and Draco")) use->keepRaw = true;
    }

    void labelled(const Json& view, const std::string& label) { at(view, label); }

    std::vector<ViewUse>& uses() { return uses_; }

private:
    ViewUse* at(const Json& view, const std::string& label)
    {
        if (!isGltfIndex(view) || view.get<size_t>() >= uses_.size()) return nullptr;
        ViewUse& use = uses_[view.get<size_t>()];
        if (use.label.empty()) use.label = label;
        return &use;
    }

    const Json& doc_;
    std::vector<ViewUse> uses_;
    std::set<size_t> counted_;
};

// Every view's users, from the places glTF and PPOM_prism_shell refer to views.
std::vector<ViewUse> viewUses(const Json& doc)
{
    ViewUses uses(doc);
    for (const Json& image : elements(member(doc, "images"))) uses.raw(member(image, "bufferView"));
    for (const Json& mesh : elements(member(doc, "meshes")))
        for (const Json& primitive : elements(member(mesh, "primitives"))) {
            const Json& ext = member(primitive, "extensions");
            uses.raw(member(member(ext, "KHR_draco_mesh_compression"), "bufferView"));
            const Json& shell = member(ext, format::kExtensionName);
            for (const format::StreamLayout& layout : format::kPrimitiveStreams)
                uses.accessor(member(shell, layout.key), std::string("shell ") + layout.key, false);
            const Json& attributes = member(primitive, "attributes");
            if (attributes.is_object())
                for (const auto& [name, index] : attributes.items())
                    uses.accessor(index, "base " + (name.rfind("TEXCOORD_", 0) == 0 ? std::string("TEXCOORD_n") : name), false);
            uses.accessor(member(primitive, "indices"), "base indices", true);
            for (const Json& target : elements(member(primitive, "targets")))
                if (target.is_object())
                    for (const auto& [name, index] : target.items()) uses.accessor(index, "base morph targets", false);
        }
    const Json& root = member(member(doc, "extensions"), format::kExtensionName);
    for (const Json& map : elements(member(root, format::key::kHeightMaps)))
        for (const Json& level : elements(member(map, format::key::kLevels)))
            uses.labelled(member(level, format::key::kBufferView), "shell height levels");
    for (size_t a = 0; a < elements(member(doc, "accessors")).size(); ++a) uses.accessor(Json(a), "other", false);
    return uses.uses();
}

struct Encoding {
    std::string mode;  // "" : stays raw
    size_t stride = 0, count = 0;
};

// The mode, stride and count a view can be encoded with, or an empty mode.
Encoding chooseEncoding(const ViewUse& use, const Json& view, size_t length)
{
    if (use.keepRaw || length == 0) return {};
    if (use.indices && use.accessorUsers == 1 && (use.indexBytes == 2 || use.indexBytes == 4) &&
        use.indexCount * use.indexBytes == length)
        return {"INDICES", use.indexBytes, use.indexCount};
    size_t stride = view.value("byteStride", size_t(0));
    if (stride == 0 && !use.elementBytes.empty()) {
        stride = use.elementBytes.front();
        for (size_t e : use.elementBytes)
            if (e != stride) stride = 0;
    }
    if (stride == 0 || stride % 4 != 0 || stride > 256 || length % stride != 0) stride = 4;
    if (length % stride != 0) return {};
    return {"ATTRIBUTES", stride, length / stride};
}

std::vector<uint8_t> encode(const Encoding& e, const uint8_t* bytes)
{
    std::vector<uint8_t> out;
    if (e.mode == "INDICES") {
        std::vector<uint32_t> indices(e.count);
        for (size_t i = 0; i < e.count; ++i) {
            uint32_t v = 0;
            std::memcpy(&v, bytes + i * e.stride, e.stride);  // little-endian, 2 or 4 bytes
            indices[i] = v;
        }
        out.resize(meshopt_encodeIndexSequenceBound(e.count, e.count ? *std::max_element(indices.begin(), indices.end()) + 1 : 0));
        out.resize(meshopt_encodeIndexSequence(out.data(), out.size(), indices.data(), e.count));
    } else {
        out.resize(meshopt_encodeVertexBufferBound(e.count, e.stride));
        out.resize(meshopt_encodeVertexBuffer(out.data(), out.size(), bytes, e.count, e.stride));
    }
    return out;
}

size_t alignUp(size_t n, size_t a) { return (n + a - 1) / a * a; }

}  // namespace

void applyMeshopt(OutputBuilder& out, CookStats& stats)
{
    Json& doc = out.doc();
    if (!doc.contains("bufferViews")) return;
    // Version 0: what every decoder of EXT_meshopt_compression reads.
    meshopt_encodeVertexVersion(0);
    std::vector<ViewUse> uses = viewUses(doc);
    Json& views = doc["bufferViews"];
    const std::vector<uint8_t>& bin = out.bin();
    std::vector<uint8_t> packed;
    size_t fallbackBytes = 0;
    std::vector<size_t> compressedViews;
    std::map<std::string, MeshoptStream> streams;
    for (size_t i = 0; i < views.size(); ++i) {
        Json& view = views[i];
        if (view.value("buffer", 0) != 0) continue;  // a dataless buffer's view
        size_t offset = view.value("byteOffset", size_t(0)), length = view.value("byteLength", size_t(0));
        const uint8_t* bytes = bin.data() + offset;
        const ViewUse& use = uses[i];
        MeshoptStream& stream = streams[use.label.empty() ? std::string("other") : use.label];
        stream.bytesBefore += length;
        Encoding e = chooseEncoding(use, view, length);
        std::vector<uint8_t> encoded = e.mode.empty() ? std::vector<uint8_t>() : encode(e, bytes);
        if (e.mode.empty() || encoded.empty() || encoded.size() >= length) {
            // Raw, as before, 16-byte aligned so the accessors inside keep their alignment.
            packed.resize(alignUp(packed.size(), 16));
            view["byteOffset"] = packed.size();
            packed.insert(packed.end(), bytes, bytes + length);
            stream.bytesAfter += length;
            continue;
        }
        packed.resize(alignUp(packed.size(), 4));
        Json ext = {{"buffer", 0}, {"byteOffset", packed.size()}, {"byteLength", encoded.size()},
                    {"byteStride", e.stride}, {"count", e.count}, {"mode", e.mode}};
        packed.insert(packed.end(), encoded.begin(), encoded.end());
        fallbackBytes = alignUp(fallbackBytes, 16);
        view["byteOffset"] = fallbackBytes;
        view["extensions"][kMeshopt] = ext;
        fallbackBytes += length;
        compressedViews.push_back(i);
        stream.bytesAfter += encoded.size();
        ++stream.viewsCompressed;
    }
    out.bin() = std::move(packed);
    for (auto& [label, stream] : streams) {
        stream.name = label;
        stats.meshopt.push_back(stream);
    }
    if (compressedViews.empty()) return;
    // The raw views now lie in a buffer with no bytes: a reader without the extension cannot read
    // them, so the extension is required (as gltfpack -c writes it).
    int fallback = out.appendBuffer({{"byteLength", fallbackBytes}, {"extensions", {{kMeshopt, {{"fallback", true}}}}}});
    for (size_t i : compressedViews) views[i]["buffer"] = fallback;
    out.declareExtension(kMeshopt);
    out.requireExtension(kMeshopt);
}

}  // namespace ppom::cook
