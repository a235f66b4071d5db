// meshopt.cpp - EXT_meshopt_compression read: every compressed bufferView decoded with
// meshoptimizer into a buffer of its own, so accessors.cpp reads it as a plain view. gltfpack's
// -c and -cc write such views over a fallback buffer without a URI (EXT_meshopt_compression
// "fallback": true), which holds no bytes and is never read.
#include "gltf_asset.h"

#include <meshoptimizer.h>

namespace ppom::gltf {
namespace {

constexpr const char* kMeshopt = "EXT_meshopt_compression";

uint64_t field(const Json& ext, const char* name, bool required, const std::string& where)
{
    auto it = ext.find(name);
    if (it == ext.end()) {
        if (required) fail(ErrorKind::Load, where + ": " + name + " is missing");
        return 0;
    }
    if (!it->is_number_unsigned()) fail(ErrorKind::Load, where + ": " + name + " is not a non-negative integer");
    return it->get<uint64_t>();
}

// The parameters the extension's spec allows, checked before any byte is decoded.
void checkLayout(const std::string& mode, const std::string& filter, uint64_t stride, uint64_t count, const std::string& where)
{
    if (mode == "ATTRIBUTES") {
        if (stride == 0 || stride % 4 != 0 || stride > 256) fail(ErrorKind::Load, where + ": ATTRIBUTES byteStride must be a multiple of 4 up to 256");
    } else if (mode == "TRIANGLES" || mode == "INDICES") {
        if (stride != 2 && stride != 4) fail(ErrorKind::Load, where + ": " + mode + " byteStride must be 2 or 4");
        if (mode == "TRIANGLES" && count % 3 != 0) fail(ErrorKind::Load, where + ": TRIANGLES count is not a multiple of 3");
    } else {
        fail(ErrorKind::Load, where + ": mode '" + mode + "' is not ATTRIBUTES, TRIANGLES or INDICES");
    }
    if (filter == "NONE") return;
    if (mode != "ATTRIBUTES") fail(ErrorKind::Load, where + ": a filter needs mode ATTRIBUTES");
    bool ok = (filter == "OCTAHEDRAL" && (stride == 4 || stride == 8)) || (filter == "QUATERNION" && stride == 8) ||
              (filter == "EXPONENTIAL" && stride % 4 == 0);
    if (!ok) fail(ErrorKind::Load, where + ": filter '" + filter + "' does not take byteStride " + std::to_string(stride));
}

std::vector<uint8_t> decodeView(const Asset& asset, const Json& ext, uint64_t declaredLength, const std::string& where)
{
    uint64_t source = field(ext, "buffer", true, where), offset = field(ext, "byteOffset", false, where);
    uint64_t length = field(ext, "byteLength", true, where), stride = field(ext, "byteStride", true, where);
    uint64_t count = field(ext, "count", true, where);
    std::string mode = ext.value("mode", std::string()), filter = ext.value("filter", std::string("NONE"));
    checkLayout(mode, filter, stride, count, where);
    if (source >= asset.buffers.size() || offset > asset.buffers[source].size() || length > asset.buffers[source].size() - offset)
        fail(ErrorKind::Load, where + ": the compressed bytes lie outside buffer " + std::to_string(source));
    if (count > asset.memoryBudget / stride || declaredLength > asset.memoryBudget)
        fail(ErrorKind::Load, where + ": decodes to more than the memory budget");
    // The view's own byteLength bounds what accessors may read; past the decoded data it reads zeros.
    std::vector<uint8_t> out(size_t(std::max(count * stride, declaredLength)), 0);
    const uint8_t* bytes = asset.buffers[source].data() + offset;
    int rc = mode == "ATTRIBUTES" ? meshopt_decodeVertexBuffer(out.data(), count, stride, bytes, length)
             : mode == "TRIANGLES" ? meshopt_decodeIndexBuffer(out.data(), count, stride, bytes, length)
                                   : meshopt_decodeIndexSequence(out.data(), count, stride, bytes, length);
    if (rc != 0) fail(ErrorKind::Load, where + ": the " + mode + " data does not decode (meshoptimizer error " + std::to_string(rc) + ")");
    if (filter == "OCTAHEDRAL") meshopt_decodeFilterOct(out.data(), count, stride);
    if (filter == "QUATERNION") meshopt_decodeFilterQuat(out.data(), count, stride);
    if (filter == "EXPONENTIAL") meshopt_decodeFilterExp(out.data(), count, stride);
    return out;
}

void dropExtensionName(Json& doc, const char* list)
{
    auto it = doc.find(list);
    if (it == doc.end() || !it->is_array()) return;
    Json kept = Json::array();
    for (const Json& name : *it)
        if (name != kMeshopt) kept.push_back(name);
    if (kept.empty()) doc.erase(list);
    else *it = kept;
}

}  // namespace

const Json* meshoptCompression(const Json& view)
{
    if (!view.is_object()) return nullptr;
    auto extensions = view.find("extensions");
    if (extensions == view.end() || !extensions->is_object()) return nullptr;
    auto ext = extensions->find(kMeshopt);
    return ext != extensions->end() && ext->is_object() ? &*ext : nullptr;
}

bool decodeMeshoptViews(Asset& asset)
{
    auto views = asset.doc.find("bufferViews");
    if (views == asset.doc.end() || !views->is_array()) return false;
    bool decoded = false;
    for (size_t i = 0; i < views->size(); ++i) {
        Json& view = (*views)[i];
        const Json* ext = meshoptCompression(view);
        if (!ext) continue;
        std::string where = asset.path + ": bufferView " + std::to_string(i) + " (" + kMeshopt + ")";
        uint64_t declared = view.value("byteLength", uint64_t(0));
        std::vector<uint8_t> bytes = decodeView(asset, *ext, declared, where);
        // The decoded bytes as a buffer of their own; the document gains its entry so that indices
        // stay consistent (the writer merges every buffer into one anyway).
        view["buffer"] = asset.buffers.size();
        view["byteOffset"] = 0;
        asset.doc["buffers"].push_back({{"byteLength", bytes.size()}});
        asset.buffers.push_back(std::move(bytes));
        view["extensions"].erase(kMeshopt);
        if (view["extensions"].empty()) view.erase("extensions");
        decoded = true;
    }
    if (decoded) {
        dropExtensionName(asset.doc, "extensionsUsed");
        dropExtensionName(asset.doc, "extensionsRequired");
    }
    return decoded;
}

}  // namespace ppom::gltf
