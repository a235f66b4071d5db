// draco_out.h - optional Draco compression of the output's base meshes.
#pragma once

#include <map>

#include "write.h"

namespace ppom::cook {

struct DracoPrimitive {
    size_t mesh = 0, primitive = 0;
    std::vector<uint8_t> bytes;
    std::map<std::string, int> attributeIds;  // glTF attribute name -> Draco unique id
};

// Encodes every eligible triangle primitive losslessly: float attributes without quantization and
// sequential encoding, so the decoded points and faces come back bit for bit in their order and
// the prism shell's per-vertex and per-triangle streams stay valid. Primitives that are not
// eligible (morph targets, integer attributes, accessors shared with other users, already Draco)
// stay as they are, with a warning. Must run before OutputBuilder takes the buffers.
std::vector<DracoPrimitive> encodeDraco(const Asset& asset, std::vector<std::string>& warnings);

// Points the primitives at their Draco streams, drops the accessors' plain data, and lists
// KHR_draco_mesh_compression as required.
void applyDraco(OutputBuilder& out, const std::vector<DracoPrimitive>& primitives);

}  // namespace ppom::cook
