// write.cpp - the output file: the input's JSON with the extension added (its JSON built here from
// the cooked shells, streams laid out by format::kPrimitiveStreams), every buffer merged into one
// (the GLB BIN chunk or one .bin / data URI), images carried through, written to a temporary file
// and renamed so a failure never leaves a partial output.
#include "write.h"

#include "meshopt_out.h"

#include <cassert>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <map>

#include <unistd.h>

#include <ppom/format.h>

#include "draco_out.h"

namespace ppom::cook {
namespace fs = std::filesystem;

namespace {

size_t alignUp(size_t n, size_t a) { return (n + a - 1) / a * a; }

std::string base64(const uint8_t* data, size_t size)
{
    static const char* table = "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";
    std::string out;
    out.reserve((size + 2) / 3 * 4);
    for (size_t i = 0; i < size; i += 3) {
        uint32_t v = uint32_t(data[i]) << 16;
        if (i + 1 < size) v |= uint32_t(data[i + 1]) << 8;
        if (i + 2 < size) v |= data[i + 2];
        out += table[(v >> 18) & 63];
        out += table[(v >> 12) & 63];
        out += i + 1 < size ? table[(v >> 6) & 63] : '=';
        out += i + 2 < size ? table[v & 63] : '=';
    }
    return out;
}

std::string percentEncodePath(const std::string& path)
{
    std::string out;
    for (unsigned char c : path) {
        if (isalnum(c) || std::strchr("-._~/", c)) out += char(c);
        else {
            char buf[4];
            std::snprintf(buf, sizeof buf, "%%%02X", c);
            out += buf;
        }
    }
    return out;
}

std::vector<uint8_t> readFile(const fs::path& path)
{
    std::ifstream file(path, std::ios::binary);
    if (!file) fail(Status::Load, path.string() + ": cannot read image");
    return std::vector<uint8_t>(std::istreambuf_iterator<char>(file), {});
}

void appendGlbChunk(std::vector<uint8_t>& out, uint32_t type, const uint8_t* data, size_t size, uint8_t pad)
{
    uint32_t length = uint32_t(alignUp(size, 4));
    size_t at = out.size();
    out.resize(at + 8 + length, pad);
    std::memcpy(out.data() + at, &length, 4);
    std::memcpy(out.data() + at + 4, &type, 4);
    if (size) std::memcpy(out.data() + at + 8, data, size);
}

}  // namespace

OutputBuilder::OutputBuilder(Asset& asset, const std::string& outputPath, bool embed)
    : asset_(asset), outputPath_(outputPath), embed_(embed)
{
    glb_ = fs::path(outputPath).extension() == ".glb";
    // Merge every input buffer into one, keeping each at a 16-byte aligned offset so the
    // alignment of the accessors inside it is preserved.
    std::vector<size_t> base;
    std::vector<int64_t> datalessIndex(asset_.buffers.size(), -1);  // output index of each dataless buffer
    for (size_t b = 0; b < asset_.buffers.size(); ++b) {
        const auto& buffer = asset_.buffers[b];
        // An unused buffer was not read (gltf::loadAsset): it adds no bytes, not even padding.
        if (!buffer.empty()) bin_.resize(alignUp(bin_.size(), 16));
        base.push_back(bin_.size());
        bin_.insert(bin_.end(), buffer.begin(), buffer.end());
        if (b < asset_.dataless.size() && asset_.dataless[b]) {
            // Carried as it is, after the merged buffer: its views keep their offsets.
            datalessIndex[b] = int64_t(1 + extraBuffers_.size());
            extraBuffers_.push_back(asset_.doc["buffers"][b]);
        }
    }
    Json& doc = asset_.doc;
    if (doc.contains("bufferViews"))
        for (Json& view : doc["bufferViews"]) {
            size_t buffer = view.value("buffer", size_t(0));
            if (buffer < datalessIndex.size() && datalessIndex[buffer] >= 0) {
                view["buffer"] = datalessIndex[buffer];
                continue;
            }
            view["buffer"] = 0;
            view["byteOffset"] = view.value("byteOffset", size_t(0)) + (buffer < base.size() ? base[buffer] : 0);
        }
    asset_.buffers.clear();
    carryImages();
}

// Images are carried, never decoded. Into a GLB every image moves into the BIN chunk (a data URI
// there draws the validator's DATA_URI_GLB warning), except an external one of no known format
// and no declared mimeType, which keeps its URI: a bufferView image needs a true mimeType. Into a
// .gltf, external images are re-pointed from the output's folder, or with --embed become data URIs.
void OutputBuilder::carryImages()
{
    Json& doc = asset_.doc;
    if (!doc.contains("images")) return;
    const size_t count = doc["images"].size();
    for (size_t i = 0; i < count; ++i) {
        // By index, not by reference: adding a bufferView may insert "bufferViews" into the
        // document and move the images array.
        const Json& image = doc["images"][i];
        if (!image.contains("uri") || !image["uri"].is_string()) continue;
        std::string uri = image["uri"];
        if (gltf::isDataUri(uri)) {
            if (glb_) embedDataUri(i, uri);
        } else if (glb_ || embed_) {
            embedExternal(i, uri);
        } else {
            doc["images"][i]["uri"] = repointed(uri);
        }
    }
}

std::string OutputBuilder::repointed(const std::string& uri) const
{
    fs::path source = inputDir() / gltf::percentDecode(uri);
    fs::path outDir = fs::path(outputPath_).parent_path();
    if (outDir.empty()) outDir = ".";
    std::error_code ec;
    fs::path relative = fs::relative(fs::absolute(source), fs::absolute(outDir), ec);
    return !ec && !relative.empty() ? percentEncodePath(relative.generic_string()) : uri;
}

fs::path OutputBuilder::inputDir() const { return asset_.baseDir.empty() ? fs::path(".") : fs::path(asset_.baseDir); }

void OutputBuilder::embedDataUri(size_t i, const std::string& uri)
{
    gltf::DataUri data;
    if (!gltf::decodeDataUri(uri, data)) fail(Status::Load, asset_.path + ": image " + std::to_string(i) + ": data URI is not base64 data");
    int view = addBufferView(data.bytes.data(), data.bytes.size(), 0);
    Json& image = asset_.doc["images"][i];
    image.erase("uri");
    image["mimeType"] = data.mimeType;
    image["bufferView"] = view;
}

void OutputBuilder::embedExternal(size_t i, const std::string& uri)
{
    std::vector<uint8_t> bytes = readFile(inputDir() / gltf::percentDecode(uri));
    std::string sniffed = gltf::imageMimeType(bytes.data(), bytes.size());
    Json& image = asset_.doc["images"][i];
    if (!glb_) {
        // A data URI must hold the format it declares; one of no known format stays external.
        if (sniffed.empty()) image["uri"] = repointed(uri);
        else image["uri"] = "data:" + sniffed + ";base64," + base64(bytes.data(), bytes.size());
        return;
    }
    std::string mime = image.contains("mimeType") && image["mimeType"].is_string() ? image["mimeType"].get<std::string>() : sniffed;
    if (mime.empty()) {
        image["uri"] = repointed(uri);
        return;
    }
    int view = addBufferView(bytes.data(), bytes.size(), 0);
    Json& moved = asset_.doc["images"][i];
    moved.erase("uri");
    moved["mimeType"] = mime;
    moved["bufferView"] = view;
}

int OutputBuilder::addBufferView(const void* data, size_t size, int target)
{
    bin_.resize(alignUp(bin_.size(), 4));
    Json view = Json::object();
    view["buffer"] = 0;
    view["byteOffset"] = bin_.size();
    view["byteLength"] = size;
    if (target) view["target"] = target;
    const uint8_t* bytes = static_cast<const uint8_t*>(data);
    bin_.insert(bin_.end(), bytes, bytes + size);
    Json& views = asset_.doc["bufferViews"];
    views.push_back(view);
    return int(views.size() - 1);
}

int OutputBuilder::addAccessor(const void* data, size_t count, int componentType, const char* type, size_t elementSize)
{
    Json accessor = Json::object();
    accessor["bufferView"] = addBufferView(data, count * elementSize, 0);
    accessor["componentType"] = componentType;
    accessor["count"] = count;
    accessor["type"] = type;
    Json& accessors = asset_.doc["accessors"];
    accessors.push_back(accessor);
    return int(accessors.size() - 1);
}

int OutputBuilder::appendBuffer(Json buffer)
{
    extraBuffers_.push_back(std::move(buffer));
    return int(extraBuffers_.size());
}

void OutputBuilder::declareExtension(const char* name)
{
    Json& used = asset_.doc["extensionsUsed"];
    if (!used.is_array()) used = Json::array();
    for (const auto& e : used)
        if (e == name) return;
    used.push_back(name);
}

void OutputBuilder::requireExtension(const char* name)
{
    Json& required = asset_.doc["extensionsRequired"];
    if (!required.is_array()) required = Json::array();
    for (const auto& e : required)
        if (e == name) return;
    required.push_back(name);
}

namespace {
void forEachBufferViewReference(Json& node, const std::function<void(Json&)>& visit)
{
    if (node.is_object()) {
        for (auto& [key, value] : node.items()) {
            if (key == "bufferView" && value.is_number_integer()) visit(value);
            else forEachBufferViewReference(value, visit);
        }
    } else if (node.is_array()) {
        for (Json& element : node) forEachBufferViewReference(element, visit);
    }
}
}  // namespace

void OutputBuilder::dropUnreferencedBufferViews()
{
    Json& doc = asset_.doc;
    if (!doc.contains("bufferViews")) return;
    Json& views = doc["bufferViews"];
    std::vector<int64_t> remap(views.size(), -1);
    forEachBufferViewReference(doc, [&](Json& v) {
        int64_t i = v.get<int64_t>();
        if (i >= 0 && i < int64_t(remap.size())) remap[size_t(i)] = 0;
    });
    Json kept = Json::array();
    std::vector<uint8_t> bin;
    for (size_t i = 0; i < views.size(); ++i) {
        if (remap[i] < 0) continue;
        Json view = views[i];
        if (view.value("buffer", 0) != 0) {  // a dataless buffer's view: no bytes to move
            remap[i] = int64_t(kept.size());
            kept.push_back(view);
            continue;
        }
        size_t offset = view.value("byteOffset", size_t(0)), length = view.value("byteLength", size_t(0));
        bin.resize(alignUp(bin.size(), 16));
        view["byteOffset"] = bin.size();
        bin.insert(bin.end(), bin_.begin() + std::ptrdiff_t(offset), bin_.begin() + std::ptrdiff_t(offset + length));
        remap[i] = int64_t(kept.size());
        kept.push_back(view);
    }
    views = kept;
    bin_ = std::move(bin);
    forEachBufferViewReference(doc, [&](Json& v) {
        int64_t i = v.get<int64_t>();
        if (i >= 0 && i < int64_t(remap.size())) v = remap[size_t(i)];
    });
}

std::vector<OutputFile> OutputBuilder::finish()
{
    Json& doc = asset_.doc;
    Json buffer = Json::object();
    buffer["byteLength"] = bin_.size();
    std::vector<OutputFile> files;
    if (bin_.empty() && !extraBuffers_.empty()) {
        if (glb_) {
            // A GLB's URI-less buffer 0 must be its BIN chunk (else BUFFER_MISSING_GLB_DATA), so
            // the dataless buffers need one before them: four zero bytes.
            bin_.assign(4, 0);
            buffer["byteLength"] = bin_.size();
        } else {
            for (Json& view : doc["bufferViews"]) view["buffer"] = view["buffer"].get<int64_t>() - 1;
        }
    }
    // No bytes, no buffer: glTF requires byteLength >= 1 (an input without binary data, or whose
    // only buffers were unused placeholders).
    if (bin_.empty() && extraBuffers_.empty()) doc.erase("buffers");
    else if (bin_.empty()) doc["buffers"] = extraBuffers_;
    else {
        doc["buffers"] = Json::array({buffer});
        for (const Json& carried : extraBuffers_) doc["buffers"].push_back(carried);
    }
    if (glb_) {
        std::string json = doc.dump();
        std::vector<uint8_t> head(12);
        appendGlbChunk(head, 0x4E4F534A, reinterpret_cast<const uint8_t*>(json.data()), json.size(), ' ');
        std::vector<uint8_t> padding;
        if (!bin_.empty()) {
            // BIN chunk header here; its payload is bin_ itself, then zero padding to 4 bytes.
            uint32_t chunk[2] = {uint32_t(alignUp(bin_.size(), 4)), 0x004E4942};
            head.insert(head.end(), reinterpret_cast<uint8_t*>(chunk), reinterpret_cast<uint8_t*>(chunk) + 8);
            padding.assign(alignUp(bin_.size(), 4) - bin_.size(), 0);
        }
        uint64_t total = uint64_t(head.size()) + bin_.size() + padding.size();
        if (total > UINT32_MAX) fail(Status::Write, outputPath_ + ": GLB would exceed 4 GiB");
        uint32_t header[3] = {0x46546C67, 2, uint32_t(total)};
        std::memcpy(head.data(), header, 12);
        std::vector<std::vector<uint8_t>> pieces;
        pieces.push_back(std::move(head));
        pieces.push_back(std::move(bin_));
        pieces.push_back(std::move(padding));
        files.emplace_back(outputPath_, std::move(pieces));
        return files;
    }
    if (!bin_.empty()) {
        Json& out = doc["buffers"][0];
        if (embed_) {
            out["uri"] = "data:application/octet-stream;base64," + base64(bin_.data(), bin_.size());
        } else {
            fs::path binPath = fs::path(outputPath_).replace_extension(".bin");
            out["uri"] = percentEncodePath(binPath.filename().string());
            files.push_back({binPath.string(), std::move(bin_)});
        }
    }
    std::string json = doc.dump(2) + "\n";
    files.push_back({outputPath_, std::vector<uint8_t>(json.begin(), json.end())});
    return files;
}

// All files are written to temporaries first; renaming happens only once every write succeeded,
// the main file last, so a reader never sees a .gltf whose .bin is missing.
void writeOutputFiles(const std::vector<OutputFile>& files)
{
    std::vector<std::string> temporaries;
    auto cleanup = [&] {
        for (const auto& t : temporaries) std::remove(t.c_str());
    };
    for (const auto& file : files) {
        std::string temporary = file.path + ".tmp" + std::to_string(getpid());
        temporaries.push_back(temporary);
        std::ofstream out(temporary, std::ios::binary | std::ios::trunc);
        for (const auto& piece : file.pieces)
            out.write(reinterpret_cast<const char*>(piece.data()), std::streamsize(piece.size()));
        out.close();
        if (!out) {
            cleanup();
            fail(Status::Write, file.path + ": cannot write");
        }
    }
    for (size_t i = 0; i < files.size(); ++i) {
        std::error_code ec;
        fs::rename(temporaries[i], files[i].path, ec);
        if (ec) {
            cleanup();
            fail(Status::Write, files[i].path + ": cannot rename temporary file: " + ec.message());
        }
    }
}

// ---- the PPOM_prism_shell extension ------------------------------------------------------------

namespace {

// One stream of a Shell as raw elements, laid out as format::streamLayout(stream) says.
struct StreamElements {
    const void* data;
    size_t count;
};

static_assert(sizeof(glm::vec3) == format::streamLayout(format::Stream::Extrusion).elementBytes());
static_assert(sizeof(uint32_t) == format::streamLayout(format::Stream::PrismTriangles).elementBytes());
static_assert(sizeof(HeightBounds) == format::streamLayout(format::Stream::HeightBounds).elementBytes());
static_assert(3 * sizeof(uint32_t) == format::streamLayout(format::Stream::Neighbors).elementBytes());
static_assert(sizeof(uint8_t) == format::streamLayout(format::Stream::SlabDiagonals).elementBytes());

StreamElements streamElements(const Shell& shell, format::Stream stream)
{
    switch (stream) {
    case format::Stream::Extrusion: return {shell.extrusion.data(), shell.extrusion.size()};
    case format::Stream::PrismTriangles: return {shell.prismTriangles.data(), shell.prismTriangles.size()};
    case format::Stream::HeightBounds: return {shell.bounds.data(), shell.bounds.size()};
    case format::Stream::Neighbors: return {shell.neighbors.data(), shell.neighbors.size() / 3};
    case format::Stream::SlabDiagonals: return {shell.diagonals.data(), shell.diagonals.size()};
    }
    return {nullptr, 0};
}

[[maybe_unused]] size_t elementCount(const Shell& shell, format::StreamCount rule)
{
    return rule == format::StreamCount::Vertices ? shell.extrusion.size() : shell.prismTriangles.size();
}

Json primitiveJson(OutputBuilder& out, const Shell& shell, CookStats& stats)
{
    Json ext = Json::object();
    for (const format::StreamLayout& layout : format::kPrimitiveStreams) {
        StreamElements s = streamElements(shell, layout.stream);
        assert(s.count == elementCount(shell, layout.count));
        ext[layout.key] = out.addAccessor(s.data, s.count, layout.componentType, format::accessorTypeName(layout.type),
                                          layout.elementBytes());
        uint64_t& bytes = layout.count == format::StreamCount::Vertices ? stats.bytesExtrusion : stats.bytesPrismStreams;
        bytes += s.count * layout.elementBytes();
    }
    return ext;
}

// An 8-bit source keeps 8 bits a texel in the file: its 16-bit texels are v * 257, and so are the
// max-mip levels (each a maximum of such texels), which R8_UNORM stores exactly as v.
bool storesAsR8(const CookedHeightMap& map)
{
    if (map.image.sourceBits != 8) return false;
    for (const MipLevel& level : map.levels)
        for (uint16_t t : level.texels)
            if (t % format::kR8ToR16 != 0) return false;  // never, for what heightmap.cpp decodes
    return true;
}

Json heightMapJson(OutputBuilder& out, const CookedHeightMap& map, const Settings& settings, CookStats& stats)
{
    bool r8 = storesAsR8(map);
    Json entry = Json::object();
    entry[format::key::kWidth] = map.image.width;
    entry[format::key::kHeight] = map.image.height;
    entry[format::key::kFormat] = r8 ? format::kHeightFormatR8 : format::kHeightFormatR16;
    entry[format::key::kWrapS] = wrapGltfEnum(settings.wrapS);
    entry[format::key::kWrapT] = wrapGltfEnum(settings.wrapT);
    Json levels = Json::array();
    std::vector<uint8_t> narrow;
    for (const MipLevel& level : map.levels) {
        size_t bytes = level.texels.size() * (r8 ? 1 : sizeof(uint16_t));
        const void* data = level.texels.data();
        if (r8) {
            narrow.resize(level.texels.size());
            for (size_t i = 0; i < narrow.size(); ++i) narrow[i] = uint8_t(level.texels[i] / format::kR8ToR16);
            data = narrow.data();
        }
        levels.push_back({{format::key::kBufferView, out.addBufferView(data, bytes, 0)}});
        stats.bytesHeightLevels += bytes;
    }
    entry[format::key::kLevels] = levels;
    return entry;
}

Json materialJson(const CookedPrimitive& c, int heightMap)
{
    Json ext = {{format::key::kHeightMap, heightMap},
                {format::key::kHeightScale, c.heightScale},
                {format::key::kHeightOffset, c.heightOffset},
                {format::key::kTexCoord, c.uv.texCoord}};
    const UvTransform& t = c.uv.transform;
    if (!t.identity())
        ext[format::key::kUvTransform] = {{format::key::kOffset, {t.offset.x, t.offset.y}},
                                          {format::key::kRotation, t.rotation},
                                          {format::key::kScale, {t.scale.x, t.scale.y}}};
    return ext;
}

// Bytes and views the streams will add, so the merged buffer is allocated once.
size_t streamBytesEstimate(const std::vector<CookedHeightMap>& maps, const std::vector<CookedPrimitive>& cooked,
                           const std::vector<DracoPrimitive>& draco)
{
    size_t bytes = 0, views = 0;
    for (const CookedHeightMap& map : maps)
        for (const MipLevel& level : map.levels) bytes += level.texels.size() * sizeof(uint16_t), ++views;
    for (const CookedPrimitive& c : cooked) {
        bytes += c.shell.extrusion.size() * format::kBytesPerVertex + c.shell.prismTriangles.size() * format::kBytesPerPrism;
        views += format::kPrimitiveStreamCount;
    }
    for (const DracoPrimitive& d : draco) bytes += d.bytes.size(), ++views;
    const size_t alignmentSlack = 16;
    return bytes + views * alignmentSlack;
}

// Builds the extension objects as the cooked primitives are written, each height map on its first use.
class ExtensionWriter {
public:
    ExtensionWriter(OutputBuilder& out, std::vector<CookedHeightMap>& maps, const Settings& settings, CookStats& stats)
        : out_(out), maps_(maps), settings_(settings), stats_(stats)
    {
    }

    void add(CookedPrimitive& c)
    {
        int heightMap = heightMapIndex(maps_[c.map]);
        Json& primitive = out_.doc()["meshes"][c.mesh]["primitives"][c.primitive];
        if (c.material == kNoMaterial) {
            c.material = defaultMaterial();
            primitive["material"] = c.material;
        }
        materialExts_[c.material] = materialJson(c, heightMap);
        primitive["extensions"][format::kExtensionName] = primitiveJson(out_, c.shell, stats_);
        c.shell = Shell();  // release as we go
    }

    void finish()
    {
        Json& doc = out_.doc();
        for (auto& [material, ext] : materialExts_) doc["materials"][material]["extensions"][format::kExtensionName] = ext;
        if (heightMaps_.empty()) return;  // nothing cooked: the output is the input
        // Version 1 where nothing of version 2 is used: version-1 readers then keep the relief.
        bool r8 = false;
        for (const Json& map : heightMaps_) r8 |= map[format::key::kFormat] == format::kHeightFormatR8;
        doc["extensions"][format::kExtensionName] = {{format::key::kVersion, r8 ? format::kFormatVersion : format::kFormatVersionR16Only},
                                                     {format::key::kHeightMaps, heightMaps_}};
        out_.declareExtension(format::kExtensionName);
    }

private:
    int heightMapIndex(CookedHeightMap& map)
    {
        if (map.outputIndex >= 0) return map.outputIndex;
        map.outputIndex = int(heightMaps_.size());
        heightMaps_.push_back(heightMapJson(out_, map, settings_, stats_));
        stats_.heightMaps.push_back(map.image.path + " " + std::to_string(map.image.width) + "x" +
                                    std::to_string(map.image.height) + ", " + std::to_string(map.levels.size()) +
                                    " levels");
        map.levels = {};  // the writer holds its own copy now; keeps peak memory down
        return map.outputIndex;
    }

    // glTF's default material made explicit: the extension binds the height map to a material.
    size_t defaultMaterial()
    {
        if (defaultMaterial_ == kNoMaterial) {
            Json& materials = out_.doc()["materials"];
            materials.push_back(Json::object());
            defaultMaterial_ = materials.size() - 1;
        }
        return defaultMaterial_;
    }

    OutputBuilder& out_;
    std::vector<CookedHeightMap>& maps_;
    const Settings& settings_;
    CookStats& stats_;
    Json heightMaps_ = Json::array();
    std::map<size_t, Json> materialExts_;  // material index -> its extension object
    size_t defaultMaterial_ = kNoMaterial;
};

}  // namespace

std::vector<OutputFile> assembleOutput(Asset& asset, std::vector<CookedHeightMap>& maps,
                                       std::vector<CookedPrimitive>& cooked, const std::vector<DracoPrimitive>& draco,
                                       const Settings& settings, CookStats& stats)
{
    OutputBuilder out(asset, settings.output, settings.embedBuffers);
    // Decoded EXT_meshopt_compression input: its compressed bytes are in the merged buffer but no
    // view refers to them any more.
    if (asset.meshoptDecoded) out.dropUnreferencedBufferViews();
    out.reserve(streamBytesEstimate(maps, cooked, draco));
    applyDraco(out, draco);
    ExtensionWriter extension(out, maps, settings, stats);
    for (CookedPrimitive& c : cooked) extension.add(c);
    extension.finish();
    if (settings.meshoptOutput) applyMeshopt(out, stats);
    return out.finish();
}

}  // namespace ppom::cook
