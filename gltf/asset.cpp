// asset.cpp - reading a glTF/GLB file: tinygltf validates the structure and decodes buffers
// (GLB chunk, data URIs, external files); the JSON is kept as ordered_json so the writer can
// preserve everything it does not touch. Images are not decoded (the writer passes them through).
#include "gltf_asset.h"

#include <algorithm>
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

// A GLB's bytes up to its declared length. Bytes after it are valid glTF (the validator does not
// object): they are dropped with a warning. A declared length past the end is an error.
void dropGlbTrailingBytes(std::vector<uint8_t>& bytes, const std::string& path, std::vector<std::string>& warnings)
{
    if (bytes.size() < 12) return;  // glbJsonChunk names the problem
    uint32_t declared = readU32(bytes, 8);
    if (declared >= bytes.size() || declared < 12) return;
    warnings.push_back(path + ": " + std::to_string(bytes.size() - declared) + " bytes after the GLB's declared length of " +
                       std::to_string(declared) + " are ignored");
    bytes.resize(declared);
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

// The buffer a view reads its bytes from: an EXT_meshopt_compression view's compressed source,
// not its "buffer" (the fallback, which may hold no bytes at all); -1 when not a valid index.
int64_t sourceBuffer(const Json& view)
{
    const Json* meshopt = meshoptCompression(view);
    const Json& node = meshopt ? *meshopt : view;
    auto buffer = node.find("buffer");
    return buffer != node.end() && buffer->is_number_unsigned() ? int64_t(buffer->get<uint64_t>()) : -1;
}

// Which buffers a bufferView uses. Only those are read: an unused buffer may be a URI-less
// placeholder whose bytes are not in the file (the validator's valid_placeholder.glb, a
// meshopt fallback buffer), which tinygltf would refuse in a .gltf or fill from a GLB's BIN chunk.
std::vector<bool> usedBuffers(const Json& doc)
{
    auto buffers = doc.find("buffers");
    std::vector<bool> used(buffers != doc.end() && buffers->is_array() ? buffers->size() : 0, false);
    auto views = doc.find("bufferViews");
    if (views == doc.end() || !views->is_array()) return used;
    for (const Json& view : *views) {
        int64_t buffer = view.is_object() ? sourceBuffer(view) : -1;
        if (buffer >= 0 && uint64_t(buffer) < used.size()) used[size_t(buffer)] = true;
    }
    return used;
}

// The part of the document tinygltf loads: the asset, the used buffers (their original indices in
// `loaded`) and the bufferViews re-pointed at them. Images are left out: they are checked here,
// never decoded, and tinygltf reads a data URI of a media type it does not list as a file name.
Json tinygltfPart(const Json& doc, const std::vector<bool>& used, bool glb, const std::string& path,
                  std::vector<size_t>& loaded, std::vector<bool>& dataless, std::vector<std::string>& warnings)
{
    Json storage = Json::object();
    if (auto asset = doc.find("asset"); asset != doc.end()) storage["asset"] = *asset;
    std::vector<int64_t> remap(used.size(), -1);
    Json buffers = Json::array();
    for (size_t i = 0; i < used.size(); ++i) {
        if (!used[i]) continue;
        const Json& buffer = doc["buffers"][i];
        // glTF 2.0 section 4.4.3.3: only the first buffer may refer to the BIN chunk; tinygltf
        // would give any URI-less buffer the chunk's bytes.
        bool noUri = buffer.is_object() && !buffer.contains("uri");
        if (noUri && (!glb || i != 0)) {
            // Valid glTF (the validator's own samples do it): a .gltf has no BIN chunk, and in a
            // GLB only buffer 0 is the BIN chunk, so there is nothing to read. What reads it passes
            // through as it is.
            dataless[i] = true;
            warnings.push_back(path + ": buffer " + std::to_string(i) +
                               " has no uri, so its bytes are not in the file; what reads it is passed through as it is");
            continue;
        }
        remap[i] = int64_t(buffers.size());
        loaded.push_back(i);
        buffers.push_back(buffer);
    }
    if (!buffers.empty()) storage["buffers"] = buffers;
    // Not an array: tinygltf's error names it.
    if (auto all = doc.find("buffers"); all != doc.end() && !all->is_array()) storage["buffers"] = *all;
    if (auto views = doc.find("bufferViews"); views != doc.end()) {
        Json copy = *views;
        if (copy.is_array())
            for (Json& view : copy) {
                if (!view.is_object()) continue;
                if (const Json* meshopt = meshoptCompression(view)) {
                    // tinygltf sees the compressed bytes as a plain view; meshopt.cpp decodes them.
                    Json plain = {{"buffer", meshopt->value("buffer", Json(0))},
                                  {"byteOffset", meshopt->value("byteOffset", Json(0))},
                                  {"byteLength", meshopt->value("byteLength", Json(0))}};
                    view = plain;
                }
                auto buffer = view.find("buffer");
                if (buffer != view.end() && buffer->is_number_unsigned() && buffer->get<uint64_t>() < remap.size()) {
                    // A view of a dataless buffer points nowhere tinygltf could check: dropped
                    // here (only buffers come back from tinygltf, so no index shifts matter).
                    if (dataless[buffer->get<size_t>()]) view = nullptr;
                    else *buffer = remap[buffer->get<size_t>()];
                }
            }
        copy.erase(std::remove(copy.begin(), copy.end(), nullptr), copy.end());
        storage["bufferViews"] = copy;
    }
    return storage;
}

// An external image: must exist, stay inside the input's folder and fit the budget. Returns its
// first bytes (enough for a signature); the writer reads the rest when it embeds the image.
std::vector<uint8_t> externalImageHead(Asset& asset, const FileAccess& access, const std::string& uri,
                                       const std::string& where)
{
    fs::path file = imageFile(asset, uri, access.allowOutside, where);
    std::error_code ec;
    if (!fs::is_regular_file(file, ec)) fail(ErrorKind::Load, where + ": cannot read '" + uri + "'");
    uint64_t size = fs::file_size(file, ec);
    if (ec || size == 0) fail(ErrorKind::Load, where + ": '" + uri + "' is empty or unreadable");
    if (size > access.budget) fail(ErrorKind::Load, where + ": '" + uri + "' is " + std::to_string(size) + " bytes, over the memory budget");
    std::vector<uint8_t> head(size_t(std::min<uint64_t>(size, 16)));
    std::ifstream in(file, std::ios::binary);
    if (!in.read(reinterpret_cast<char*>(head.data()), std::streamsize(head.size())))
        fail(ErrorKind::Load, where + ": cannot read '" + uri + "'");
    asset.dependencies.push_back(file.string());
    return head;
}

// A data URI image must be base64 holding the format it declares: the validator calls anything
// else an invalid URI (an error), so such an input is refused rather than passed on.
void checkDataUriImage(const std::string& uri, const std::string& where)
{
    DataUri data;
    if (!decodeDataUri(uri, data)) fail(ErrorKind::Load, where + ": data URI is not base64 data");
    if (data.bytes.empty()) fail(ErrorKind::Load, where + ": data URI holds no bytes");
    std::string format = imageMimeType(data.bytes.data(), data.bytes.size());
    if (format.empty()) fail(ErrorKind::Load, where + " is not a PNG, JPEG, WebP or KTX2 file (data URI)");
    if (format != data.mimeType) fail(ErrorKind::Load, where + ": data URI declares '" + data.mimeType + "' but holds " + format);
}

// Images are never decoded (only height maps are): each is checked to exist, and one of no known
// format passes through with a warning, as the validator only warns about it.
void checkImages(Asset& asset, const FileAccess& access)
{
    auto images = asset.doc.find("images");
    if (images == asset.doc.end() || !images->is_array()) return;
    for (size_t i = 0; i < images->size(); ++i) {
        const Json& image = (*images)[i];
        std::string where = asset.path + ": image " + std::to_string(i);
        if (!image.is_object()) fail(ErrorKind::Load, where + " is not an object");
        std::vector<uint8_t> head;
        if (auto uri = image.find("uri"); uri != image.end()) {
            if (!uri->is_string()) fail(ErrorKind::Load, where + ": uri is not a string");
            if (isDataUri(*uri)) {
                checkDataUriImage(*uri, where);
                continue;
            }
            head = externalImageHead(asset, access, *uri, where);
        } else if (image.contains("bufferView")) {
            BufferViewBytes bytes = bufferViewBytes(asset, image["bufferView"].get<int64_t>());
            if (bytes.length == 0) fail(ErrorKind::Load, where + ": its bufferView is empty");
            head.assign(bytes.data, bytes.data + std::min<size_t>(bytes.length, 16));
        } else {
            continue;  // neither: a schema error the writer leaves as it is
        }
        if (imageMimeType(head.data(), head.size()).empty())
            asset.warnings.push_back(where + ": not a PNG, JPEG, WebP or KTX2 image; passed through as it is");
    }
}

}  // namespace

std::string imageFile(const Asset& asset, const std::string& uri, bool allowOutside, const std::string& where)
{
    fs::path root = asset.baseDir.empty() ? fs::path(".") : fs::path(asset.baseDir);
    fs::path file = root / percentDecode(uri);
    if (!allowOutside && !isInside(root, file))
        fail(ErrorKind::Load, where + ": URI '" + uri + "' leaves the input's folder (allowed only with --allow-external-uris)");
    return file.string();
}

Asset loadAsset(const std::string& path, const LoadOptions& options)
{
    Asset asset;
    asset.path = path;
    asset.baseDir = fs::path(path).parent_path().string();
    asset.memoryBudget = options.memoryBudget;
    std::vector<uint8_t> bytes = readInputFile(path, options.memoryBudget);
    asset.dependencies.push_back(path);
    asset.glb = bytes.size() >= 4 && std::memcmp(bytes.data(), "glTF", 4) == 0;
    if (asset.glb) dropGlbTrailingBytes(bytes, path, asset.warnings);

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

    // tinygltf loads the used buffers (GLB chunk, data URIs, external files). It sees only that
    // part: meshes and accessors are read by accessors.cpp with its own bounds checks, Draco
    // included, which tinygltf 2.7 decodes without checking its indices; images by checkImages().
    checkImageViews(asset.doc, path);
    std::vector<bool> used = usedBuffers(asset.doc);
    std::vector<size_t> loaded;
    asset.dataless.assign(used.size(), false);
    std::string storageJson = tinygltfPart(asset.doc, used, asset.glb, path, loaded, asset.dataless, asset.warnings).dump();
    tinygltf::TinyGLTF loader;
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
    asset.buffers.resize(used.size());
    for (size_t k = 0; k < loaded.size() && k < model.buffers.size(); ++k)
        asset.buffers[loaded[k]] = std::move(model.buffers[k].data);
    if (options.checkImages) checkImages(asset, access);
    asset.meshoptDecoded = decodeMeshoptViews(asset);
    if (asset.doc.contains("extensionsRequired"))
        for (const auto& ext : asset.doc["extensionsRequired"]) {
            // Texture formats need no reading: images pass through undecoded.
            if (ext != "KHR_draco_mesh_compression" && ext != "KHR_mesh_quantization" && ext != "KHR_texture_transform" &&
                ext != "EXT_texture_webp" && ext != "KHR_texture_basisu")
                fail(ErrorKind::Unsupported, path + ": requires extension " + ext.dump() + ", which the cooker cannot read");
        }
    return asset;
}

}  // namespace ppom::gltf
