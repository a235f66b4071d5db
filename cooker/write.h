// write.h - assembling the output glTF/GLB (see write.cpp).
#pragma once

#include <filesystem>

#include "cook.h"

namespace ppom::cook {

// A file to write, as pieces written back to back (so a GLB's BIN chunk is written from the
// buffer it was built in, not from a copy).
struct OutputFile {
    std::string path;
    std::vector<std::vector<uint8_t>> pieces;
    OutputFile(std::string p, std::vector<uint8_t> bytes) : path(std::move(p)) { pieces.push_back(std::move(bytes)); }
    OutputFile(std::string p, std::vector<std::vector<uint8_t>> parts) : path(std::move(p)), pieces(std::move(parts)) {}
    size_t size() const
    {
        size_t n = 0;
        for (const auto& piece : pieces) n += piece.size();
        return n;
    }
};

// Takes the loaded asset's JSON and buffers and turns them into the output: one merged buffer
// (none when there are no bytes: glTF forbids a buffer of byteLength 0), images carried into the
// GLB or re-pointed for the output folder (embedded as data URIs with `embed`), new streams appended.
class OutputBuilder {
public:
    // `embed`: a .gltf output holds its buffer and its images as data URIs, with no other file.
    OutputBuilder(Asset& asset, const std::string& outputPath, bool embed = false);

    // Reserves room for `bytes` more bytes of streams, so appending never reallocates (and
    // briefly doubles) a buffer of hundreds of megabytes.
    void reserve(size_t bytes) { bin_.reserve(bin_.size() + bytes); }
    // Appends bytes as a new bufferView (4-byte aligned); returns its index.
    int addBufferView(const void* data, size_t size, int target);
    // Appends a tightly packed accessor; returns its index.
    int addAccessor(const void* data, size_t count, int componentType, const char* type, size_t elementSize);
    // Lists an extension in extensionsUsed (never in extensionsRequired: the base mesh is the fallback).
    void declareExtension(const char* name);
    // Lists an extension in extensionsRequired too (Draco output: there is no fallback data).
    void requireExtension(const char* name);
    // Drops bufferViews nothing refers to any more (any "bufferView" key anywhere in the JSON
    // counts as a reference), renumbers the rest and repacks the buffer.
    void dropUnreferencedBufferViews();
    Json& doc() { return asset_.doc; }
    // The merged buffer (buffer 0) as it stands; a stage that re-lays it out re-points every view.
    std::vector<uint8_t>& bin() { return bin_; }
    // Adds a buffer after the merged one (and the input's dataless ones); returns its output index.
    int appendBuffer(Json buffer);

    // The files to write: the .glb, or the .gltf plus its .bin unless embedded.
    std::vector<OutputFile> finish();

private:
    void carryImages();
    void embedDataUri(size_t image, const std::string& uri);
    void embedExternal(size_t image, const std::string& uri);
    std::string repointed(const std::string& uri) const;  // the URI as seen from the output's folder
    std::filesystem::path inputDir() const;

    Asset& asset_;
    std::string outputPath_;
    bool glb_ = false;
    bool embed_ = false;
    std::vector<uint8_t> bin_;
    // Buffers after the merged one: the input's dataless buffers (gltf::Asset::dataless), carried as
    // they are, then any appendBuffer() adds (the meshopt fallback).
    Json extraBuffers_ = Json::array();
};

// Writes every file to a temporary and renames them into place once all writes succeeded.
void writeOutputFiles(const std::vector<OutputFile>& files);

struct DracoPrimitive;

// The write stage: the input's content with the PPOM_prism_shell extension added (the root's
// height maps, each material's binding, each primitive's streams in format::kPrimitiveStreams
// order), Draco applied when asked, as the files to write. Releases the levels and shells as it
// goes; `cooked` primitives without a material get an explicit default material.
std::vector<OutputFile> assembleOutput(Asset& asset, std::vector<CookedHeightMap>& maps,
                                       std::vector<CookedPrimitive>& cooked, const std::vector<DracoPrimitive>& draco,
                                       const Settings& settings, CookStats& stats);

}  // namespace ppom::cook
