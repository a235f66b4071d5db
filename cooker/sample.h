// sample.h - turning sample meshes into input assets (the built-in sample and the tests use it).
#pragma once

#include "sample_scenes.h"
#include "cook.h"

namespace ppom::cook {

// A one-node, one-mesh glTF document for `mesh` with one material named `name`.
Asset meshAsset(const samples::Mesh& mesh, const std::string& name, glm::vec3 color);
// Writes an asset as .glb or .gltf (by extension), through the cooker's writer.
void writeAsset(Asset asset, const std::string& path);

}  // namespace ppom::cook
