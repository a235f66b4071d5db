// ppom/format.h - the PPOM_prism_shell glTF extension, defined once.
//
// The cooker writes through these definitions and the runtime reads through them; the spec in
// schemas/PPOM_prism_shell/README.md describes the same layout in prose. Changing a value here
// changes the file format: bump kFormatVersion.
#pragma once

#include <cstdint>

namespace ppom::format {

// Vendor prefix "PPOM": the extension is one project's, not multi-vendor (EXT_) nor ratified (KHR_).
inline constexpr const char* kExtensionName = "PPOM_prism_shell";
inline constexpr int kFormatVersion = 1;

// Height maps are stored as 16-bit unsigned normalized texels, row-major, first row = v 0
// (glTF's image orientation), one bufferView per max-mip level.
inline constexpr const char* kHeightFormatR16 = "R16_UNORM";
inline constexpr uint32_t kHeightTexelMax = 65535;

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

// Bytes the cooker stores per prism: triangle index (4), height bounds (2 x 2), neighbors (3 x 4),
// diagonals (1). Plus 12 bytes per vertex for the welded extrusion direction.
inline constexpr uint32_t kBytesPerPrism = 4 + 4 + 12 + 1;
inline constexpr uint32_t kBytesPerVertex = 12;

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

// glTF sampler wrap enums, as in samplers[].wrapS.
inline constexpr int kWrapRepeat = 10497;
inline constexpr int kWrapClampToEdge = 33071;
inline constexpr int kWrapMirroredRepeat = 33648;

}  // namespace ppom::format
