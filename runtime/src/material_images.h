// material_images.h - the glTF textures, samplers and images a scene's materials use (internal to
// the runtime): samplers read and checked, images decoded to RGBA8 (PNG and JPEG, by stb_image).
#pragma once

#include <ppom/runtime.h>

#include "gltf_asset.h"

namespace ppom::images {

// The file's "textures" with their sampler's wraps and filters. Throws std::runtime_error naming
// the texture on a bad reference or a value glTF does not define.
std::vector<Texture> readTextures(const gltf::Json& doc);

// Every image a material slot of `materials` uses, decoded to RGBA8; the others stay empty.
// `bytesUsed` is what the scene's arrays already take: each image adds width x height x 4 (its
// header is read first), and one that would take the total over `options.memoryBudget` is refused before it is
// decoded. An external file must stay inside the asset's folder unless `options.allowExternalUris`.
// Throws std::runtime_error naming the image (and its file when external) when it cannot be read.
std::vector<Image> decodeMaterialImages(const gltf::Asset& asset, const std::vector<Material>& materials,
                                        const std::vector<Texture>& textures, uint64_t bytesUsed,
                                        const LoadOptions& options);

}  // namespace ppom::images
