// ppom/format.h - the PPOM_prism_shell glTF extension, defined once.
//
// The cooker writes through these definitions and the runtime reads through them; the spec in
// schemas/PPOM_prism_shell/README.md describes the same layout in prose. Changing a value here
// changes the file format: bump kFormatVersion.
#pragma once

#include <cstddef>
#include <cstdint>
#include <iterator>

namespace ppom::format {

// Vendor prefix "PPOM": the extension is one project's, not multi-vendor (EXT_) nor ratified (KHR_).
inline constexpr const char* kExtensionName = "PPOM_prism_shell";
// Version 2 adds 8-bit levels (kHeightFormatR8). The cooker writes version 1 when every height map
// is 16-bit, so that version-1 readers keep the relief; readers take both.
inline constexpr int kFormatVersion = 2;
inline constexpr int kFormatVersionR16Only = 1;

// Height maps are stored as unsigned normalized texels, row-major, first row = v 0 (glTF's image
// orientation), one bufferView per max-mip level: 16-bit little-endian (R16_UNORM), or, for 8-bit
// sources, one byte a texel (R8_UNORM, version 2). Everything else, the prisms' height bounds
// included, counts in 16-bit texel units: an 8-bit texel v is 257 * v there (v / 255 == 257 v / 65535).
inline constexpr const char* kHeightFormatR16 = "R16_UNORM";
inline constexpr const char* kHeightFormatR8 = "R8_UNORM";
inline constexpr uint32_t kHeightTexelMax = 65535;
inline constexpr uint32_t kR8ToR16 = 257;

// A height texel in object units: the material's heightScale and heightOffset applied to the
// unorm value. The one definition for C++ (float on the GPU path, double in the cooker); the
// shaders carry their own portable copy, which must compute the same.
template <typename Real, typename Texel>
constexpr Real heightOfTexel(Real scale, Real offset, Texel texel)
{
    return scale * Real(texel) / Real(kHeightTexelMax) + offset;
}

// Sentinels in the `neighbors` stream. A real link packs (prism index << 2) | edge index in the
// neighbor, so prism indices are below 2^30 - 1 and these values never collide with a link.
inline constexpr uint32_t kNeighborBoundary = 0xFFFFFFFFu;     // edge used by one triangle only
inline constexpr uint32_t kNeighborNonManifold = 0xFFFFFFFEu;  // edge used by three or more triangles
inline constexpr uint32_t kNeighborFlat = 0xFFFFFFFDu;         // the triangle across has no prism
inline constexpr uint32_t kMaxPrismCount = (1u << 30) - 1;

inline constexpr uint32_t packNeighbor(uint32_t prism, uint32_t edge) { return (prism << 2) | edge; }
inline constexpr bool isNeighborLink(uint32_t value) { return value < (kMaxPrismCount << 2); }
inline constexpr uint32_t neighborPrism(uint32_t value) { return value >> 2; }
inline constexpr uint32_t neighborEdge(uint32_t value) { return value & 3u; }

// `slabDiagonals` stream: bit k set means slab k (edge k = corners k -> (k+1)%3 of the base
// triangle) is split along bottom(k) -> top(k+1); clear means bottom(k+1) -> top(k).
inline constexpr uint8_t kDiagonalBits = 0x7;

// Property names, shared by writer, reader and schema.
namespace key {
inline constexpr const char* kHeightMaps = "heightMaps";
inline constexpr const char* kWidth = "width";
inline constexpr const char* kHeight = "height";
inline constexpr const char* kFormat = "format";
inline constexpr const char* kLevels = "levels";
inline constexpr const char* kBufferView = "bufferView";
inline constexpr const char* kVersion = "version";

inline constexpr const char* kHeightMap = "heightMap";
inline constexpr const char* kHeightScale = "heightScale";
inline constexpr const char* kHeightOffset = "heightOffset";
inline constexpr const char* kTexCoord = "texCoord";
inline constexpr const char* kWrapS = "wrapS";
inline constexpr const char* kWrapT = "wrapT";
inline constexpr const char* kUvTransform = "uvTransform";
inline constexpr const char* kOffset = "offset";
inline constexpr const char* kRotation = "rotation";
inline constexpr const char* kScale = "scale";

inline constexpr const char* kExtrusion = "extrusion";
inline constexpr const char* kPrismTriangles = "prismTriangles";
inline constexpr const char* kHeightBounds = "heightBounds";
inline constexpr const char* kNeighbors = "neighbors";
inline constexpr const char* kSlabDiagonals = "slabDiagonals";
}  // namespace key

// ---- the primitive's streams --------------------------------------------------------------------
// Each property of a primitive's extension object names an accessor. The table below is the one
// description of them: the cooker writes, and the runtime reads and checks, every stream through it.
// Adding a stream: a row here and its key above; then -Wswitch points at the switches over Stream
// that say where its data lives (cooker/write.cpp, runtime/src/load.cpp, runtime/src/validate.cpp).
// The spec, the JSON schema and scripts/check-extension-schema.py describe the layout separately.

// glTF accessor componentType values (glTF 2.0, 3.6.2.2).
inline constexpr int kUnsignedByte = 5121;
inline constexpr int kUnsignedShort = 5123;
inline constexpr int kUnsignedInt = 5125;
inline constexpr int kFloat = 5126;

constexpr uint32_t componentBytes(int componentType)
{
    return componentType == kUnsignedByte ? 1 : componentType == kUnsignedShort ? 2 : 4;
}

// glTF accessor types; the value is the number of components.
enum class AccessorType : uint32_t { Scalar = 1, Vec2 = 2, Vec3 = 3 };

constexpr const char* accessorTypeName(AccessorType type)
{
    return type == AccessorType::Scalar ? "SCALAR" : type == AccessorType::Vec2 ? "VEC2" : "VEC3";
}

// What an accessor's count must equal.
enum class StreamCount { Vertices, Prisms };

// Index of a stream in kPrimitiveStreams.
enum class Stream : uint32_t { Extrusion, PrismTriangles, HeightBounds, Neighbors, SlabDiagonals };

struct StreamLayout {
    Stream stream;
    const char* key;  // property of the primitive's extension object
    AccessorType type;
    int componentType;
    StreamCount count;

    constexpr uint32_t components() const { return uint32_t(type); }
    constexpr uint32_t elementBytes() const { return components() * componentBytes(componentType); }
};

// In file order: the cooker appends the accessors in this order.
inline constexpr StreamLayout kPrimitiveStreams[] = {
    // Welded extrusion direction per vertex (unit, or zero where the normals cancelled).
    {Stream::Extrusion, key::kExtrusion, AccessorType::Vec3, kFloat, StreamCount::Vertices},
    // The triangle each prism stands on, ascending; their number is the prism count.
    {Stream::PrismTriangles, key::kPrismTriangles, AccessorType::Scalar, kUnsignedInt, StreamCount::Prisms},
    // Lowest and highest height texel under the prism's triangle.
    {Stream::HeightBounds, key::kHeightBounds, AccessorType::Vec2, kUnsignedShort, StreamCount::Prisms},
    // Per edge: packNeighbor(prism, edge) across it, or a kNeighbor* sentinel.
    {Stream::Neighbors, key::kNeighbors, AccessorType::Vec3, kUnsignedInt, StreamCount::Prisms},
    // kDiagonalBits: how each side slab is split into triangles.
    {Stream::SlabDiagonals, key::kSlabDiagonals, AccessorType::Scalar, kUnsignedByte, StreamCount::Prisms},
};
inline constexpr size_t kPrimitiveStreamCount = std::size(kPrimitiveStreams);

constexpr const StreamLayout& streamLayout(Stream stream) { return kPrimitiveStreams[size_t(stream)]; }

constexpr bool streamTableIsInEnumOrder()
{
    for (size_t i = 0; i < kPrimitiveStreamCount; ++i)
        if (size_t(kPrimitiveStreams[i].stream) != i) return false;
    return true;
}
static_assert(streamTableIsInEnumOrder(), "streamLayout() indexes kPrimitiveStreams by Stream");

constexpr uint32_t bytesPerElementOf(StreamCount count)
{
    uint32_t bytes = 0;
    for (const StreamLayout& s : kPrimitiveStreams)
        if (s.count == count) bytes += s.elementBytes();
    return bytes;
}
// Bytes the cooker stores per prism and per vertex (statistics and buffer reservation).
inline constexpr uint32_t kBytesPerPrism = bytesPerElementOf(StreamCount::Prisms);
inline constexpr uint32_t kBytesPerVertex = bytesPerElementOf(StreamCount::Vertices);

// glTF sampler wrap enums, as in samplers[].wrapS.
inline constexpr int kWrapRepeat = 10497;
inline constexpr int kWrapClampToEdge = 33071;
inline constexpr int kWrapMirroredRepeat = 33648;

}  // namespace ppom::format
