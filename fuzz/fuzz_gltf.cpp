// fuzz_gltf.cpp - libFuzzer target for the cooker's input side: gltf::loadAsset on arbitrary
// bytes (GLB or JSON glTF, data URIs, buffers, images), then, the way the cooker and the runtime
// walk a file, loadGeometry on every triangle primitive (accessors, sparse, quantized, Draco) and
// readAccessorValues / bufferViewBytes on every accessor and bufferView.
//
// Every failure must be a gltf::Error (or a std::exception from nlohmann::json on JSON of the
// wrong type, which both callers turn into an error message); anything else (a sanitizer report,
// a crash, an allocation over libFuzzer's limit, a hang) is a finding.
#include <cstdint>

#include "fuzz_util.h"
#include "gltf_asset.h"

namespace {

using ppom::gltf::Json;

void walk(const ppom::gltf::Asset& asset)
{
    const Json& doc = asset.doc;
    auto meshes = doc.find("meshes");
    if (meshes != doc.end() && meshes->is_array())
        for (size_t m = 0; m < meshes->size(); ++m) {
            const Json& mesh = (*meshes)[m];
            if (!mesh.is_object()) continue;
            auto primitives = mesh.find("primitives");
            if (primitives == mesh.end() || !primitives->is_array()) continue;
            for (size_t p = 0; p < primitives->size(); ++p) {
                try {
                    ppom::gltf::Geometry g = ppom::gltf::loadGeometry(asset, int(m), int(p), int(p % 2));
                    // The invariants loadGeometry promises its callers.
                    if (g.indices.size() % 3 != 0) __builtin_trap();
                    for (uint32_t i : g.indices)
                        if (i >= g.positions.size()) __builtin_trap();
                    if (!g.normals.empty() && g.normals.size() != g.positions.size()) __builtin_trap();
                    if (!g.uvs.empty() && g.uvs.size() != g.positions.size()) __builtin_trap();
                } catch (const ppom::gltf::Error&) {
                } catch (const std::exception&) {
                }
            }
        }
    auto accessors = doc.find("accessors");
    if (accessors != doc.end() && accessors->is_array())
        for (size_t a = 0; a < accessors->size(); ++a) {
            try {
                int components = ppom::gltf::accessorComponents(asset, int64_t(a));
                if (components > 0) ppom::gltf::readAccessorValues(asset, int64_t(a), components);
            } catch (const ppom::gltf::Error&) {
            } catch (const std::exception&) {
            }
        }
    auto views = doc.find("bufferViews");
    if (views != doc.end() && views->is_array())
        for (size_t v = 0; v < views->size(); ++v) {
            try {
                ppom::gltf::BufferViewBytes bytes = ppom::gltf::bufferViewBytes(asset, int64_t(v));
                volatile uint8_t sink = 0;
                if (bytes.length > 0) sink = sink + bytes.data[0] + bytes.data[bytes.length - 1];
            } catch (const ppom::gltf::Error&) {
            } catch (const std::exception&) {
            }
        }
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size)
{
    // The cooker's CLI would take the same bytes from any file name: loadAsset tells GLB from
    // JSON by the magic, not by the extension.
    const std::string path = ppom::fuzz::scratch().write("input.gltf", data, size);
    ppom::gltf::LoadOptions options;
    options.memoryBudget = 64ull << 20;  // --memory-budget 64: well under libFuzzer's malloc limit
    try {
        ppom::gltf::Asset asset = ppom::gltf::loadAsset(path, options);
        walk(asset);
    } catch (const ppom::gltf::Error&) {
    } catch (const std::exception&) {
    }
    return 0;
}
