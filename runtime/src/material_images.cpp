// material_images.cpp - see material_images.h. stb_image (Debian libstb-dev, which ships the
// implementation) decodes; the runtime stays free of OpenImageIO, which only the tools link.
#include "material_images.h"

#include <cstdint>
#include <filesystem>
#include <fstream>
#include <stdexcept>

#include <stb_image.h>

#include <ppom/format.h>

namespace ppom::images {
namespace {

using gltf::Json;

[[noreturn]] void fail(const std::string& message) { throw std::runtime_error(message); }

Wrap wrapOf(const Json& sampler, const char* name, const std::string& where)
{
    auto it = sampler.find(name);
    if (it == sampler.end()) return Wrap::Repeat;
    if (*it == format::kWrapRepeat) return Wrap::Repeat;
    if (*it == format::kWrapClampToEdge) return Wrap::Clamp;
    if (*it == format::kWrapMirroredRepeat) return Wrap::Mirror;
    fail(where + ": '" + name + "' is not a glTF wrap mode");
}

int filterOf(const Json& sampler, const char* name, bool minification, const std::string& where)
{
    auto it = sampler.find(name);
    if (it == sampler.end()) return 0;
    int v = it->is_number_integer() ? it->get<int>() : -1;
    bool ok = v == 9728 || v == 9729 || (minification && v >= 9984 && v <= 9987);  // NEAREST, LINEAR, *_MIPMAP_*
    if (!ok) fail(where + ": '" + name + "' is not a glTF filter");
    return v;
}

int64_t indexOf(const Json& node, const char* name, size_t limit, const std::string& where)
{
    auto it = node.find(name);
    if (it == node.end()) return -1;
    if (!it->is_number_unsigned() || it->get<uint64_t>() >= limit) fail(where + ": '" + name + "' out of range");
    return it->get<int64_t>();
}

size_t arraySize(const Json& doc, const char* name)
{
    auto it = doc.find(name);
    return it != doc.end() && it->is_array() ? it->size() : 0;
}

// The encoded bytes of image i: its bufferView, its data URI, or its file beside the asset, which
// must stay inside the asset's folder (gltf::loadAsset checks no image for the runtime: an image no
// material samples, of whatever format wherever it points, does not stop a load).
std::vector<uint8_t> encodedBytes(const gltf::Asset& asset, const Json& image, bool allowOutside, const std::string& where)
{
    if (auto view = image.find("bufferView"); view != image.end()) {
        if (!view->is_number_unsigned()) fail(where + ": 'bufferView' is not an index");
        gltf::BufferViewBytes bytes = gltf::bufferViewBytes(asset, view->get<int64_t>());
        return {bytes.data, bytes.data + bytes.length};
    }
    auto uri = image.find("uri");
    if (uri == image.end() || !uri->is_string()) fail(where + ": has neither a bufferView nor a uri");
    if (gltf::isDataUri(*uri)) {
        gltf::DataUri data;
        if (!gltf::decodeDataUri(*uri, data)) fail(where + ": data URI is not base64 data");
        return std::move(data.bytes);
    }
    std::string file;
    try {
        file = gltf::imageFile(asset, *uri, allowOutside, where);
    } catch (const gltf::Error& e) {
        fail(e.message);
    }
    std::error_code ec;
    if (!std::filesystem::is_regular_file(file, ec)) fail(where + ": cannot read '" + uri->get<std::string>() + "'");
    if (uint64_t size = std::filesystem::file_size(file, ec); !ec && size > asset.memoryBudget)
        fail(where + ": " + std::to_string(size) + " bytes, over the memory budget");
    std::ifstream in(file, std::ios::binary);
    std::vector<uint8_t> bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    if (!in.good() && !in.eof()) fail(where + ": cannot read '" + uri->get<std::string>() + "'");
    return bytes;
}

Image decode(const std::vector<uint8_t>& bytes, uint64_t& bytesUsed, uint64_t budget, const std::string& where)
{
    std::string type = gltf::imageMimeType(bytes.data(), bytes.size());
    if (type != "image/png" && type != "image/jpeg")
        fail(where + ": " + (type.empty() ? std::string("not a PNG or JPEG file") : type + " is not supported for material textures (PNG and JPEG are)"));
    if (bytes.size() > size_t(INT32_MAX)) fail(where + ": too large");
    int w = 0, h = 0, channels = 0;
    if (!stbi_info_from_memory(bytes.data(), int(bytes.size()), &w, &h, &channels) || w <= 0 || h <= 0)
        fail(where + ": cannot be decoded (" + std::string(stbi_failure_reason() ? stbi_failure_reason() : "bad header") + ")");
    if (w > 16384 || h > 16384) fail(where + ": " + std::to_string(w) + "x" + std::to_string(h) + " is larger than 16384 texels a side");
    uint64_t size = uint64_t(w) * uint64_t(h) * 4;
    // The decoder's buffer and our copy exist at once while it is copied.
    if (bytesUsed + 2 * size > budget)
        fail(where + ": decoding it needs " + std::to_string((bytesUsed + 2 * size) >> 20) +
             " MiB in all, over the memory budget of " + std::to_string(budget >> 20) + " MiB (LoadOptions::memoryBudget, --memory-budget)");
    stbi_uc* texels = stbi_load_from_memory(bytes.data(), int(bytes.size()), &w, &h, &channels, 4);
    if (!texels) fail(where + ": cannot be decoded (" + std::string(stbi_failure_reason() ? stbi_failure_reason() : "corrupt data") + ")");
    Image image;
    image.width = uint32_t(w);
    image.height = uint32_t(h);
    image.rgba.assign(texels, texels + size);
    stbi_image_free(texels);
    bytesUsed += size;
    return image;
}

}  // namespace

std::vector<Texture> readTextures(const Json& doc)
{
    std::vector<Texture> out;
    const size_t images = arraySize(doc, "images"), samplers = arraySize(doc, "samplers");
    for (size_t t = 0; t < arraySize(doc, "textures"); ++t) {
        const Json& texture = doc["textures"][t];
        std::string where = "textures[" + std::to_string(t) + "]";
        if (!texture.is_object()) fail(where + ": is not an object");
        Texture tex;
        tex.image = int(indexOf(texture, "source", images, where));
        int64_t s = indexOf(texture, "sampler", samplers, where);
        if (s >= 0) {
            const Json& sampler = doc["samplers"][size_t(s)];
            std::string at = "samplers[" + std::to_string(s) + "]";
            if (!sampler.is_object()) fail(at + ": is not an object");
            tex.wrapS = wrapOf(sampler, "wrapS", at);
            tex.wrapT = wrapOf(sampler, "wrapT", at);
            tex.magFilter = filterOf(sampler, "magFilter", false, at);
            tex.minFilter = filterOf(sampler, "minFilter", true, at);
        }
        out.push_back(tex);
    }
    return out;
}

std::vector<Image> decodeMaterialImages(const gltf::Asset& asset, const std::vector<Material>& materials,
                                        const std::vector<Texture>& textures, uint64_t bytesUsed,
                                        const LoadOptions& options)
{
    std::vector<Image> out(arraySize(asset.doc, "images"));
    std::vector<uint8_t> used(out.size(), 0);
    for (const Material& m : materials)
        for (const TextureSlot* slot : {&m.baseColorTexture, &m.metallicRoughnessTexture, &m.normalTexture, &m.occlusionTexture,
                                        &m.emissiveTexture})
            if (slot->texture >= 0 && size_t(slot->texture) < textures.size() && textures[size_t(slot->texture)].image >= 0)
                used[size_t(textures[size_t(slot->texture)].image)] = 1;
    for (size_t i = 0; i < out.size(); ++i) {
        if (!used[i]) continue;
        std::string where = "images[" + std::to_string(i) + "]";
        const Json& image = asset.doc["images"][i];
        if (image.contains("name") && image["name"].is_string()) where += " '" + image["name"].get<std::string>() + "'";
        if (image.contains("uri") && image["uri"].is_string() && !gltf::isDataUri(image["uri"]))
            where += " (" + image["uri"].get<std::string>() + ")";
        out[i] = decode(encodedBytes(asset, image, options.allowExternalUris, where), bytesUsed, options.memoryBudget, where);
    }
    return out;
}

}  // namespace ppom::images
