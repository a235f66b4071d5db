// write.h - assembling the output glTF/GLB (see write.cpp).
#pragma once

#include "cook.h"

namespace ppom::cook {

struct OutputFile {
    std::string path;
    std::vector<uint8_t> bytes;
};

// Takes the loaded asset's JSON and buffers and turns them into the output: one merged buffer,
// images carried into the GLB or re-pointed for the output folder, new streams appended.
class OutputBuilder {
public:
    OutputBuilder(Asset& asset, const std::string& outputPath);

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

    // The files to write: the .glb, or the .gltf plus its .bin unless embedded.
    std::vector<OutputFile> finish(bool embedBuffers);

private:
    void carryImages();

    Asset& asset_;
    std::string outputPath_;
    bool glb_ = false;
    std::vector<uint8_t> bin_;
};

// Writes every file to a temporary and renames them into place once all writes succeeded.
void writeOutputFiles(const std::vector<OutputFile>& files);

}  // namespace ppom::cook
