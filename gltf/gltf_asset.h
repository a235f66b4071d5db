// gltf_asset.h - reading glTF 2.0 files for the cooker and the runtime: the JSON kept as
// ordered_json (so a writer can preserve what it does not touch), every buffer decoded, and
// bounds-checked accessor reads (normalized integers, KHR_mesh_quantization, sparse, Draco).
// Internal to ppom: engines bring their own glTF loader and use the runtime's public API.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include <glm/glm.hpp>
#include <nlohmann/json.hpp>

namespace ppom::gltf {

using Json = nlohmann::ordered_json;

// What went wrong, by class: the cooker maps these to its exit codes.
enum class ErrorKind { Load, Unsupported };
struct Error {
    ErrorKind kind;
    std::string message;  // names the file
};
[[noreturn]] void fail(ErrorKind kind, std::string message);

struct LoadOptions {
    uint64_t memoryBudget = 4ull << 30;  // bytes; larger declared sizes are refused before allocating
    bool allowExternalUris = false;      // let URIs leave the file's folder
    // Vet every image (exists, stays inside the folder, known format: a warning if not). The
    // runtime turns it off: it reads only the images its materials sample, and checks those itself
    // (imageFile), so an image nothing draws cannot make a drawable file unloadable.
    bool checkImages = true;
};

struct Asset {
    std::string path;      // as given
    std::string baseDir;   // for relative URIs
    bool glb = false;
    uint64_t memoryBudget = 0;
    Json doc;              // the JSON, key order kept
    std::vector<std::vector<uint8_t>> buffers;  // decoded bytes of every buffer; empty for one no bufferView uses
    std::vector<bool> dataless;                 // per buffer: used, but its bytes are not in the file (a .gltf
                                                // buffer without uri, valid glTF): what reads it passes through
    std::vector<std::string> dependencies;      // files read (depfiles)
    std::vector<std::string> warnings;          // valid but doubtful content (naming the file), e.g. an
                                                // image of no known format
    bool meshoptDecoded = false;                // EXT_meshopt_compression views were decoded (meshopt.cpp):
                                                // the compressed bytes are referenced by no view any more
};

// ---- EXT_meshopt_compression (meshopt.cpp) ---------------------------------------------------------

// The view's EXT_meshopt_compression object, or null.
const Json* meshoptCompression(const Json& view);
// Decodes every compressed view into a buffer of its own (appended to `asset.buffers` and the
// document's "buffers"), re-points the view at it and drops the extension from the view and from
// extensionsUsed/Required. Throws Error on malformed or undecodable data. True when any was.
bool decodeMeshoptViews(Asset& asset);

// Throws Error on anything malformed. Buffers no bufferView uses are not read (they may be
// URI-less placeholders whose data is not in the file). Images are never decoded: external ones
// must exist and stay inside the input's folder, data URIs must be base64 holding the format they
// declare, and an image of no known format is a warning (the validator's IMAGE_UNRECOGNIZED_FORMAT).
Asset loadAsset(const std::string& path, const LoadOptions& options);

// ---- URIs and images (uri.cpp) --------------------------------------------------------------------

// The file an external URI names, resolved against the asset's folder. Throws Error (naming
// `where`) when it leaves that folder and `allowOutside` is false.
std::string imageFile(const Asset& asset, const std::string& uri, bool allowOutside, const std::string& where);

std::string percentDecode(const std::string& uri);
bool isDataUri(const std::string& uri);
struct DataUri {
    std::string mimeType;  // as declared, e.g. "image/webp"
    std::vector<uint8_t> bytes;
};
// A base64 data URI decoded; false when it is not one or its base64 is broken.
bool decodeDataUri(const std::string& uri, DataUri& out);
// "image/png", "image/jpeg", "image/webp" or "image/ktx2" by signature; "" for anything else.
std::string imageMimeType(const uint8_t* bytes, size_t size);

// One triangle primitive's geometry, decoded to float (quantized and Draco meshes included).
struct Geometry {
    std::vector<glm::vec3> positions;
    std::vector<glm::vec3> normals;  // empty when the primitive has none
    std::vector<glm::vec2> uvs;      // the requested texCoord set, empty when missing
    std::vector<uint32_t> indices;   // three per triangle
    // Only what a GeometryRequest asks for (empty otherwise, and when the primitive lacks it):
    std::vector<std::vector<glm::vec2>> texCoordSets;  // [n]: TEXCOORD_n, for each n the request names
    std::vector<glm::vec4> colors;    // COLOR_0 as RGBA (VEC3 gets alpha 1; normalized integers decoded)
    std::vector<glm::vec4> tangents;  // TANGENT: xyz and the bitangent sign w
};

// The material's vertex streams (issue 12): which TEXCOORD_n sets (bit n of texCoordMask), and
// whether COLOR_0 and TANGENT are wanted.
struct GeometryRequest {
    uint64_t texCoordMask = 0;
    bool color = false;
    bool tangent = false;
};

Geometry loadGeometry(const Asset& asset, int mesh, int primitive, int texCoord, const GeometryRequest& extra = {});

// A bufferView's bytes, checked to lie inside its buffer.
struct BufferViewBytes {
    const uint8_t* data = nullptr;
    size_t length = 0;
};
BufferViewBytes bufferViewBytes(const Asset& asset, int64_t bufferView);

// The first dataless buffer (Asset::dataless) the primitive's accessors, sparse storage or Draco
// data read, or -1 when all its bytes are in the file. Such a primitive cannot be decoded: the
// cooker and the runtime pass it through.
int64_t datalessBufferRead(const Asset& asset, const Json& primitive);

// Components per element of an accessor type ("VEC3": 3; 0 for none) and bytes per component of a
// componentType (0 for none), glTF 2.0 section 3.6.2.
int componentCount(const std::string& type);
int componentSize(int componentType);

// Any accessor as doubles (normalized integers decoded, sparse applied), bounds-checked.
int accessorComponents(const Asset& asset, int64_t accessor);
std::vector<double> readAccessorValues(const Asset& asset, int64_t accessor, int components);

}  // namespace ppom::gltf
