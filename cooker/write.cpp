// write.cpp - the output file: the input's JSON with the extension added, every buffer merged into
// one (the GLB BIN chunk or one .bin / data URI), images carried through, written to a temporary
// file and renamed so a failure never leaves a partial output.
#include "write.h"

#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>

#include <unistd.h>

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

std::string percentDecode(const std::string& uri)
{
    std::string out;
    for (size_t i = 0; i < uri.size(); ++i) {
        if (uri[i] == '%' && i + 2 < uri.size() && isxdigit(uri[i + 1]) && isxdigit(uri[i + 2])) {
            out += char(std::stoi(uri.substr(i + 1, 2), nullptr, 16));
            i += 2;
        } else {
            out += uri[i];
        }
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

bool isDataUri(const std::string& uri) { return uri.rfind("data:", 0) == 0; }

std::vector<uint8_t> readFile(const fs::path& path)
{
    std::ifstream file(path, std::ios::binary);
    if (!file) fail(Status::Load, path.string() + ": cannot read image");
    return std::vector<uint8_t>(std::istreambuf_iterator<char>(file), {});
}

std::string mimeTypeOf(const std::vector<uint8_t>& bytes)
{
    if (bytes.size() >= 3 && bytes[0] == 0xFF && bytes[1] == 0xD8) return "image/jpeg";
    if (bytes.size() >= 12 && std::memcmp(bytes.data() + 8, "WEBP", 4) == 0) return "image/webp";
    if (bytes.size() >= 8 && bytes[0] == 0xAB && bytes[1] == 'K') return "image/ktx2";
    return "image/png";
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

OutputBuilder::OutputBuilder(Asset& asset, const std::string& outputPath) : asset_(asset), outputPath_(outputPath)
{
    glb_ = fs::path(outputPath).extension() == ".glb";
    // Merge every input buffer into one, keeping each at a 16-byte aligned offset so the
    // alignment of the accessors inside it is preserved.
    std::vector<size_t> base;
    for (const auto& buffer : asset_.buffers) {
        bin_.resize(alignUp(bin_.size(), 16));
        base.push_back(bin_.size());
        bin_.insert(bin_.end(), buffer.begin(), buffer.end());
    }
    Json& doc = asset_.doc;
    if (doc.contains("bufferViews"))
        for (Json& view : doc["bufferViews"]) {
            size_t buffer = view.value("buffer", size_t(0));
            view["buffer"] = 0;
            view["byteOffset"] = view.value("byteOffset", size_t(0)) + (buffer < base.size() ? base[buffer] : 0);
        }
    asset_.buffers.clear();
    carryImages();
}

void OutputBuilder::carryImages()
{
    Json& doc = asset_.doc;
    if (!doc.contains("images")) return;
    fs::path inDir = asset_.baseDir.empty() ? fs::path(".") : fs::path(asset_.baseDir);
    fs::path outDir = fs::path(outputPath_).parent_path();
    if (outDir.empty()) outDir = ".";
    for (Json& image : doc["images"]) {
        if (!image.contains("uri") || !image["uri"].is_string()) continue;
        std::string uri = image["uri"];
        if (isDataUri(uri)) continue;
        fs::path source = inDir / percentDecode(uri);
        if (glb_) {
            // A GLB is one file: external images move into the BIN chunk.
            std::vector<uint8_t> bytes = readFile(source);
            image.erase("uri");
            image["mimeType"] = mimeTypeOf(bytes);
            image["bufferView"] = addBufferView(bytes.data(), bytes.size(), 0);
        } else {
            std::error_code ec;
            fs::path relative = fs::relative(fs::absolute(source), fs::absolute(outDir), ec);
            if (!ec && !relative.empty()) image["uri"] = percentEncodePath(relative.generic_string());
        }
    }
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

std::vector<OutputFile> OutputBuilder::finish(bool embedBuffers)
{
    Json& doc = asset_.doc;
    Json buffer = Json::object();
    buffer["byteLength"] = bin_.size();
    std::vector<OutputFile> files;
    if (glb_) {
        doc["buffers"] = Json::array({buffer});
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
        if (embedBuffers) {
            buffer["uri"] = "data:application/octet-stream;base64," + base64(bin_.data(), bin_.size());
        } else {
            fs::path binPath = fs::path(outputPath_).replace_extension(".bin");
            buffer["uri"] = percentEncodePath(binPath.filename().string());
            files.push_back({binPath.string(), std::move(bin_)});
        }
        doc["buffers"] = Json::array({buffer});
    } else {
        doc.erase("buffers");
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

}  // namespace ppom::cook
