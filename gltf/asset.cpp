// asset.cpp - reading a glTF/GLB file: tinygltf validates the structure and decodes buffers
// (GLB chunk, data URIs, external files); the JSON is kept as ordered_json so the writer can
// preserve everything it does not touch. Images are not decoded (the writer passes them through).
#include "gltf_asset.h"

#include <cstring>
#include <filesystem>
#include <fstream>

#include <tiny_gltf.h>

namespace ppom::gltf {
namespace fs = std::filesystem;

void fail(ErrorKind kind, std::string message) { throw Error{kind, std::move(message)}; }

namespace {

struct FileAccess {
    fs::path root;  // the input's folder; URIs must stay inside unless allowed
    bool allowOutside = false;
    uint64_t budget = 0;
    std::vector<std::string>* dependencies = nullptr;
    std::string refusal;  // why the last read was refused
};

bool fileExists(const std::string& path, void*)
{
    std::error_code ec;
    return fs::is_regular_file(path, ec);
}

std::string keepPath(const std::string& path, void*) { return path; }  // no shell-style expansion

bool isInside(const fs::path& root, const fs::path& path)
{
    std::error_code ec;
    fs::path canonicalRoot = fs::weakly_canonical(root, ec);
    fs::path canonicalPath = fs::weakly_canonical(path, ec);
    auto mismatch = std::mismatch(canonicalRoot.begin(), canonicalRoot.end(), canonicalPath.begin(),
                                  canonicalPath.end());
    return mismatch.first == canonicalRoot.end();
}

bool readWholeFile(std::vector<unsigned char>* out, std::string* err, const std::string& path, void* user)
{
    auto* access = static_cast<FileAccess*>(user);
    if (!access->allowOutside && !isInside(access->root, path)) {
        access->refusal = "URI '" + path + "' leaves the input's folder (allowed only with --allow-external-uris)";
        if (err) *err += access->refusal + "\n";
        return false;
    }
    std::error_code ec;
    uint64_t size = fs::file_size(path, ec);
    if (ec) {
        if (err) *err += "cannot read '" + path + "'\n";
        return false;
    }
    if (size > access->budget) {
        access->refusal = "'" + path + "' is " + std::to_string(size) + " bytes, over the memory budget";
        if (err) *err += access->refusal + "\n";
        return false;
    }
    std::ifstream file(path, std::ios::binary);
    out->resize(size);
    if (!file.read(reinterpret_cast<char*>(out->data()), std::streamsize(size))) {
        if (err) *err += "cannot read '" + path + "'\n";
        return false;
    }
    if (access->dependencies) access->dependencies->push_back(path);
    return true;
}

bool writeNothing(std::string*, const std::string&, const std::vector<unsigned char>&, void*) { return false; }

// Images pass through undecoded; only their signature is checked, so a text file named .png is
// caught here and not by a viewer later.
bool checkImageSignature(tinygltf::Image* image, const int index, std::string* err, std::string*, int, int,
                         const unsigned char* bytes, int size, void*)
{
    auto starts = [&](const char* magic, size_t n) { return size_t(size) >= n && std::memcmp(bytes, magic, n) == 0; };
    bool png = starts("\x89PNG\r\n\x1a\n", 8);
    bool jpeg = starts("\xFF\xD8\xFF", 3);
    bool webp = size >= 12 && std::memcmp(bytes, "RIFF", 4) == 0 && std::memcmp(bytes + 8, "WEBP", 4) == 0;
    bool ktx2 = starts("\xABKTX 20\xBB", 8);
    if (!(png || jpeg || webp || ktx2)) {
        if (err) *err += "image " + std::to_string(index) + " is not a PNG, JPEG, WebP or KTX2 file\n";
        return false;
    }
    image->as_is = true;
    return true;
}

uint32_t readU32(const std::vector<uint8_t>& bytes, size_t offset)
{
    uint32_t value;
    std::memcpy(&value, bytes.data() + offset, 4);
    return value;
}

// The GLB header and JSON chunk (glTF 2.0 section 4.4), checked before anything is parsed.
std::string glbJsonChunk(const std::vector<uint8_t>& bytes, const std::string& path)
{
    if (bytes.size() < 20) fail(ErrorKind::Load, path + ": GLB shorter than its header");
    if (readU32(bytes, 4) != 2) fail(ErrorKind::Load, path + ": GLB version is not 2");
    if (readU32(bytes, 8) != bytes.size()) fail(ErrorKind::Load, path + ": GLB length field does not match the file size");
    uint32_t length = readU32(bytes, 12);
    if (readU32(bytes, 16) != 0x4E4F534A) fail(ErrorKind::Load, path + ": first GLB chunk is not JSON");
    if (length > bytes.size() - 20) fail(ErrorKind::Load, path + ": GLB JSON chunk runs past the end of the file");
    // The chunk after JSON (the BIN chunk): tinygltf 2.7 compares its length with the file size
    // without counting its 8-byte header, so a length up to 8 too large would read past the end.
    size_t next = 20 + size_t(length);
    if (next < bytes.size()) {
        if (bytes.size() - next < 8) fail(ErrorKind::Load, path + ": GLB chunk header after the JSON chunk is cut off");
        if (readU32(bytes, next) > bytes.size() - next - 8)
            fail(ErrorKind::Load, path + ": GLB BIN chunk runs past the end of the file");
    }
    return std::string(reinterpret_cast<const char*>(bytes.data()) + 20, length);
}

// A non-negative integer member of a JSON object, or `fallback` when it is absent.
uint64_t unsignedMember(const Json& object, const char* key, uint64_t fallback, const std::string& where)
{
    auto it = object.find(key);
    if (it == object.end()) return fallback;
    if (!it->is_number_unsigned()) fail(ErrorKind::Load, where + ": '" + key + "' is not a non-negative integer");
    return it->get<uint64_t>();
}

// tinygltf 2.7 passes an image's bufferView to the image callback as a pointer into its buffer
// without checking that the view lies inside the buffer. Checked here first: a buffer tinygltf
// loads always holds exactly its declared byteLength (it refuses any other size).
void checkImageViews(const Json& doc, const std::string& path)
{
    auto images = doc.find("images");
    if (images == doc.end() || !images->is_array()) return;
    auto entry = [&](const char* array, uint64_t index) -> const Json* {
        auto it = doc.find(array);
        if (it == doc.end() || !it->is_array() || index >= it->size() || !(*it)[size_t(index)].is_object()) return nullptr;
        return &(*it)[size_t(index)];
    };
    for (size_t i = 0; i < images->size(); ++i) {
        const Json& image = (*images)[i];
        if (!image.is_object() || !image.contains("bufferView")) continue;
        std::string where = path + ": image " + std::to_string(i);
        uint64_t viewIndex = unsignedMember(image, "bufferView", 0, where);
        const Json* view = entry("bufferViews", viewIndex);
        if (!view) fail(ErrorKind::Load, where + ": bufferView " + std::to_string(viewIndex) + " out of range");
        std::string at = where + ": bufferView " + std::to_string(viewIndex);
        const Json* buffer = entry("buffers", unsignedMember(*view, "buffer", UINT64_MAX, at));
        if (!buffer) fail(ErrorKind::Load, at + ": buffer out of range");
        uint64_t size = unsignedMember(*buffer, "byteLength", 0, at);
        uint64_t offset = unsignedMember(*view, "byteOffset", 0, at), length = unsignedMember(*view, "byteLength", 0, at);
        if (offset > size || length > size - offset) fail(ErrorKind::Load, at + " lies outside its buffer");
        if (length > uint64_t(INT32_MAX)) fail(ErrorKind::Load, where + " is larger than 2 GiB");
    }
}

// The same GLB with its JSON chunk replaced (the BIN chunk and anything after it kept).
std::vector<uint8_t> withJsonChunk(const std::vector<uint8_t>& bytes, const std::string& json)
{
    size_t oldEnd = 20 + size_t(readU32(bytes, 12));
    uint32_t length = uint32_t((json.size() + 3) / 4 * 4);
    std::vector<uint8_t> out(20 + length, ' ');
    std::memcpy(out.data(), bytes.data(), 12);
    std::memcpy(out.data() + 12, &length, 4);
    std::memcpy(out.data() + 16, bytes.data() + 16, 4);
    std::memcpy(out.data() + 20, json.data(), json.size());
    out.insert(out.end(), bytes.begin() + std::ptrdiff_t(std::min(oldEnd, bytes.size())), bytes.end());
    uint32_t total = uint32_t(out.size());
    std::memcpy(out.data() + 8, &total, 4);
    return out;
}

// nlohmann::json parses any depth (its parser keeps its own stack), but copying or dumping a value
// recurses once per level: 100,000 nested arrays in "extras" overflowed the stack when the loader
// copied the JSON for tinygltf or the writer dumped it. glTF itself needs fewer than ten levels.
constexpr int kMaxJsonDepth = 256;

void checkNesting(const std::string& json, const std::string& path)
{
    int depth = 0;
    bool inString = false, escaped = false;
    for (char c : json) {
        if (inString) {
            if (escaped) escaped = false;
            else if (c == '\\') escaped = true;
            else if (c == '"') inString = false;
        } else if (c == '"') {
            inString = true;
        } else if (c == '[' || c == '{') {
            if (++depth > kMaxJsonDepth)
                fail(ErrorKind::Load, path + ": JSON nested deeper than " + std::to_string(kMaxJsonDepth) + " levels");
        } else if (c == ']' || c == '}') {
            --depth;
        }
    }
}

std::vector<uint8_t> readInputFile(const std::string& path, uint64_t budget)
{
    std::error_code ec;
    if (!fs::is_regular_file(path, ec)) fail(ErrorKind::Load, path + ": no such file");
    uint64_t size = fs::file_size(path, ec);
    if (size > budget) fail(ErrorKind::Load, path + ": " + std::to_string(size) + " bytes, over the memory budget");
    std::vector<uint8_t> bytes(size);
    std::ifstream file(path, std::ios::binary);
    if (!file.read(reinterpret_cast<char*>(bytes.data()), std::streamsize(size)))
        fail(ErrorKind::Load, path + ": cannot read");
    return bytes;
}

}  // namespace

Asset loadAsset(const std::string& path, const LoadOptions& options)
{
    Asset asset;
    asset.path = path;
    asset.baseDir = fs::path(path).parent_path().string();
    asset.memoryBudget = options.memoryBudget;
    std::vector<uint8_t> bytes = readInputFile(path, options.memoryBudget);
    asset.dependencies.push_back(path);
    asset.glb = bytes.size() >= 4 && std::memcmp(bytes.data(), "glTF", 4) == 0;

    FileAccess access;
    access.root = asset.baseDir.empty() ? fs::path(".") : fs::path(asset.baseDir);
    access.allowOutside = options.allowExternalUris;
    access.budget = options.memoryBudget;
    access.dependencies = &asset.dependencies;

    try {
        std::string json = asset.glb ? glbJsonChunk(bytes, path) : std::string(bytes.begin(), bytes.end());
        checkNesting(json, path);
        asset.doc = Json::parse(json);
    } catch (const nlohmann::json::exception& e) {
        fail(ErrorKind::Load, path + ": " + e.what());
    }
    if (!asset.doc.is_object()) fail(ErrorKind::Load, path + ": the JSON is not an object");

    // tinygltf loads the buffers (GLB chunk, data URIs, external files) and checks that images
    // exist. It sees only the parts that concern it: meshes and accessors are read by
    // geometry.cpp with its own bounds checks, Draco included, which tinygltf 2.7 decodes
    // without checking its indices.
    Json storage = Json::object();
    for (const char* key : {"asset", "buffers", "bufferViews", "images"})
        if (asset.doc.contains(key)) storage[key] = asset.doc[key];
    checkImageViews(storage, path);
    std::string storageJson = storage.dump();
    tinygltf::TinyGLTF loader;
    loader.SetImageLoader(checkImageSignature, nullptr);
    loader.SetFsCallbacks({fileExists, keepPath, readWholeFile, writeNothing, &access});
    tinygltf::Model model;
    std::string err, warn;
    bool ok;
    if (asset.glb) {
        std::vector<uint8_t> glb = withJsonChunk(bytes, storageJson);
        ok = loader.LoadBinaryFromMemory(&model, &err, &warn, glb.data(), unsigned(glb.size()), asset.baseDir);
    } else {
        ok = loader.LoadASCIIFromString(&model, &err, &warn, storageJson.data(), unsigned(storageJson.size()),
                                        asset.baseDir);
    }
    if (!ok) {
        while (!err.empty() && err.back() == '\n') err.pop_back();
        fail(ErrorKind::Load, path + ": " + (err.empty() ? std::string("not a valid glTF file") : err));
    }
    // tinygltf treats an external image it cannot read (missing, or refused by readWholeFile:
    // outside the folder, over the budget) as a warning and loads on; the writer would then copy
    // that file into the output. Every external image must have been read and checked.
    for (size_t i = 0; i < model.images.size(); ++i)
        if (!model.images[i].as_is)
            fail(ErrorKind::Load, path + ": image " + std::to_string(i) + ": " +
                                      (access.refusal.empty() ? "cannot read '" + model.images[i].uri + "'" : access.refusal));
    for (auto& buffer : model.buffers) asset.buffers.push_back(std::move(buffer.data));
    if (asset.doc.contains("extensionsRequired"))
        for (const auto& ext : asset.doc["extensionsRequired"]) {
            if (ext != "KHR_draco_mesh_compression" && ext != "KHR_mesh_quantization" && ext != "KHR_texture_transform")
                fail(ErrorKind::Unsupported, path + ": requires extension " + ext.dump() + ", which the cooker cannot read");
        }
    return asset;
}

}  // namespace ppom::gltf
