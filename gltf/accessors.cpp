// accessors.cpp - decoding accessors and one triangle primitive to float positions, normals, UVs and indices.
// Every accessor read is bounds-checked against its bufferView and buffer (input files come from
// anywhere); integer components follow the glTF / KHR_mesh_quantization rules; Draco-compressed
// primitives are decoded with the Draco library in the point order the glTF spec defines.
#include "gltf_asset.h"

#include <cmath>
#include <cstring>
#include <memory>

#include <draco/compression/decode.h>

namespace ppom::gltf {

int componentCount(const std::string& type)
{
    if (type == "SCALAR") return 1;
    if (type == "VEC2") return 2;
    if (type == "VEC3") return 3;
    if (type == "VEC4") return 4;
    if (type == "MAT2") return 4;
    if (type == "MAT3") return 9;
    if (type == "MAT4") return 16;
    return 0;
}

int componentSize(int componentType)
{
    switch (componentType) {
    case 5120: case 5121: return 1;
    case 5122: case 5123: return 2;
    case 5125: case 5126: return 4;
    default: return 0;
    }
}

namespace {

struct Where {
    const std::string& file;
    std::string what;
    [[noreturn]] void error(const std::string& problem) const { fail(ErrorKind::Load, file + ": " + what + ": " + problem); }
};

// glTF 2.0 section 3.11: signed normalized values map c to max(c / (2^(b-1) - 1), -1).
double decodeComponent(const uint8_t* p, int componentType, bool normalized)
{
    switch (componentType) {
    case 5120: { int8_t v; std::memcpy(&v, p, 1); return normalized ? std::max(v / 127.0, -1.0) : v; }
    case 5121: { uint8_t v = *p; return normalized ? v / 255.0 : v; }
    case 5122: { int16_t v; std::memcpy(&v, p, 2); return normalized ? std::max(v / 32767.0, -1.0) : v; }
    case 5123: { uint16_t v; std::memcpy(&v, p, 2); return normalized ? v / 65535.0 : v; }
    case 5125: { uint32_t v; std::memcpy(&v, p, 4); return v; }
    default: { float v; std::memcpy(&v, p, 4); return v; }
    }
}

int64_t intField(const Json& object, const char* key, int64_t fallback, const Where& where)
{
    auto it = object.find(key);
    if (it == object.end()) return fallback;
    if (!it->is_number_integer() || it->get<int64_t>() < 0) where.error(std::string("'") + key + "' is not a non-negative integer");
    return it->get<int64_t>();
}

const Json& arrayEntry(const Json& doc, const char* array, int64_t index, const Where& where)
{
    auto it = doc.find(array);
    if (it == doc.end() || !it->is_array() || index < 0 || index >= int64_t(it->size()))
        where.error(std::string(array) + " index " + std::to_string(index) + " out of range");
    return (*it)[size_t(index)];
}

// The bytes of a bufferView, checked to lie inside its buffer.
struct ViewBytes {
    const uint8_t* data = nullptr;
    size_t length = 0;
    size_t stride = 0;
};

ViewBytes viewBytes(const Asset& asset, int64_t viewIndex, const Where& where)
{
    const Json& view = arrayEntry(asset.doc, "bufferViews", viewIndex, where);
    int64_t buffer = intField(view, "buffer", -1, where);
    if (buffer < 0 || buffer >= int64_t(asset.buffers.size())) where.error("bufferView's buffer out of range");
    if (size_t(buffer) < asset.dataless.size() && asset.dataless[size_t(buffer)])
        where.error("buffer " + std::to_string(buffer) + " has no uri: its bytes are not in the file");
    uint64_t offset = uint64_t(intField(view, "byteOffset", 0, where));
    uint64_t length = uint64_t(intField(view, "byteLength", 0, where));
    const auto& bytes = asset.buffers[size_t(buffer)];
    if (offset > bytes.size() || length > bytes.size() - offset)
        where.error("bufferView " + std::to_string(viewIndex) + " lies outside its buffer");
    return {bytes.data() + offset, size_t(length), size_t(intField(view, "byteStride", 0, where))};
}

// Reads `count` elements of `components` components from a typed array in a bufferView.
void readElements(const ViewBytes& view, uint64_t offset, uint64_t count, int components, int componentType,
                  bool normalized, size_t stride, std::vector<double>& out, const Where& where)
{
    size_t elementSize = size_t(components * componentSize(componentType));
    if (stride == 0) stride = elementSize;
    if (stride < elementSize) where.error("byteStride smaller than the element");
    if (count > 0 && (offset > view.length || (count - 1) > (view.length - offset) / stride ||
                      (count - 1) * stride + elementSize > view.length - offset))
        where.error("accessor reads past the end of its bufferView");
    out.resize(size_t(count) * size_t(components));
    for (uint64_t i = 0; i < count; ++i) {
        const uint8_t* element = view.data + offset + i * stride;
        for (int c = 0; c < components; ++c)
            out[size_t(i * components + c)] = decodeComponent(element + c * componentSize(componentType), componentType, normalized);
    }
}

// An accessor as doubles, sparse substitution applied. `components` must match its type.
std::vector<double> readAccessor(const Asset& asset, int64_t index, int components, uint64_t budget, const Where& where)
{
    const Json& accessor = arrayEntry(asset.doc, "accessors", index, where);
    auto typeIt = accessor.find("type");
    int count_components = typeIt != accessor.end() && typeIt->is_string() ? componentCount(typeIt->get<std::string>()) : 0;
    if (count_components != components)
        where.error("accessor " + std::to_string(index) + " has type with " + std::to_string(count_components) +
                    " components, expected " + std::to_string(components));
    int componentType = int(intField(accessor, "componentType", 0, where));
    if (componentSize(componentType) == 0) where.error("accessor " + std::to_string(index) + " has an invalid componentType");
    uint64_t count = uint64_t(intField(accessor, "count", 0, where));
    // Divided, not multiplied: count * components * 8 wraps around for counts from 2^57 up.
    if (count > budget / (uint64_t(components) * sizeof(double)))
        fail(ErrorKind::Load, where.file + ": " + where.what + ": accessor " + std::to_string(index) + " declares " +
                               std::to_string(count) + " elements, over the memory budget");
    bool normalized = accessor.value("normalized", false);
    std::vector<double> values;
    if (accessor.contains("bufferView")) {
        ViewBytes view = viewBytes(asset, intField(accessor, "bufferView", 0, where), where);
        readElements(view, uint64_t(intField(accessor, "byteOffset", 0, where)), count, components, componentType,
                     normalized, view.stride, values, where);
    } else {
        values.assign(size_t(count) * size_t(components), 0.0);
    }
    auto sparseIt = accessor.find("sparse");
    if (sparseIt != accessor.end()) {
        uint64_t sparseCount = uint64_t(intField(*sparseIt, "count", 0, where));
        if (sparseCount > count) where.error("sparse count exceeds accessor count");
        const Json& indices = sparseIt->at("indices");
        const Json& valuesJson = sparseIt->at("values");
        std::vector<double> sparseIndices, sparseValues;
        int indexType = int(intField(indices, "componentType", 0, where));
        if (indexType != 5121 && indexType != 5123 && indexType != 5125) where.error("sparse indices componentType invalid");
        readElements(viewBytes(asset, intField(indices, "bufferView", 0, where), where),
                     uint64_t(intField(indices, "byteOffset", 0, where)), sparseCount, 1, indexType, false, 0,
                     sparseIndices, where);
        readElements(viewBytes(asset, intField(valuesJson, "bufferView", 0, where), where),
                     uint64_t(intField(valuesJson, "byteOffset", 0, where)), sparseCount, components, componentType,
                     normalized, 0, sparseValues, where);
        for (uint64_t i = 0; i < sparseCount; ++i) {
            uint64_t target = uint64_t(sparseIndices[size_t(i)]);
            if (target >= count) where.error("sparse index out of range");
            for (int c = 0; c < components; ++c)
                values[size_t(target * components + c)] = sparseValues[size_t(i * components + c)];
        }
    }
    return values;
}

template <int N>
std::vector<glm::vec<N, float>> toVectors(const std::vector<double>& values, const Where& where, const char* name)
{
    std::vector<glm::vec<N, float>> out(values.size() / N);
    for (size_t i = 0; i < out.size(); ++i)
        for (int c = 0; c < N; ++c) {
            double v = values[i * N + size_t(c)];
            if (!std::isfinite(v)) where.error(std::string(name) + " holds NaN or infinity at element " + std::to_string(i));
            out[i][c] = float(v);
        }
    return out;
}

template <int N>
std::vector<glm::vec<N, float>> dracoAttribute(const draco::Mesh& mesh, const Json& attributes, const std::string& name,
                                               const Where& where)
{
    auto it = attributes.find(name);
    if (it == attributes.end()) return {};
    if (!it->is_number_integer()) where.error("Draco attribute id for " + name + " is not an integer");
    const draco::PointAttribute* attribute = mesh.GetAttributeByUniqueId(it->get<uint32_t>());
    if (!attribute || attribute->num_components() < N) where.error("Draco stream lacks attribute " + name);
    std::vector<double> values(mesh.num_points() * size_t(N));
    float element[4] = {};
    for (uint32_t p = 0; p < mesh.num_points(); ++p) {
        if (!attribute->ConvertValue<float>(attribute->mapped_index(draco::PointIndex(p)), N, element))
            where.error("Draco attribute " + name + " cannot be converted to float");
        for (int c = 0; c < N; ++c) values[p * N + size_t(c)] = element[c];
    }
    return toVectors<N>(values, where, name.c_str());
}

std::vector<glm::vec4> widenColors(const std::vector<glm::vec3>& rgb)
{
    std::vector<glm::vec4> out;
    out.reserve(rgb.size());
    for (const glm::vec3& c : rgb) out.emplace_back(c, 1.0f);
    return out;
}

Geometry decodeDraco(const Asset& asset, const Json& draco, const std::string& uvName, const GeometryRequest& extra,
                     const Where& where)
{
    ViewBytes view = viewBytes(asset, intField(draco, "bufferView", 0, where), where);
    draco::DecoderBuffer buffer;
    buffer.Init(reinterpret_cast<const char*>(view.data), view.length);
    draco::Decoder decoder;
    auto decoded = decoder.DecodeMeshFromBuffer(&buffer);
    if (!decoded.ok()) where.error("Draco stream does not decode: " + decoded.status().error_msg_string());
    const draco::Mesh& mesh = *decoded.value();
    const Json& attributes = draco.at("attributes");
    Geometry geometry;
    geometry.positions = dracoAttribute<3>(mesh, attributes, "POSITION", where);
    geometry.normals = dracoAttribute<3>(mesh, attributes, "NORMAL", where);
    geometry.uvs = dracoAttribute<2>(mesh, attributes, uvName, where);
    for (int n = 0; n < 64; ++n)
        if (extra.texCoordMask >> n & 1) {
            if (geometry.texCoordSets.size() <= size_t(n)) geometry.texCoordSets.resize(size_t(n) + 1);
            geometry.texCoordSets[size_t(n)] = dracoAttribute<2>(mesh, attributes, "TEXCOORD_" + std::to_string(n), where);
        }
    if (extra.tangent) geometry.tangents = dracoAttribute<4>(mesh, attributes, "TANGENT", where);
    if (extra.color && attributes.contains("COLOR_0")) {
        const draco::PointAttribute* a = attributes["COLOR_0"].is_number_integer()
                                             ? mesh.GetAttributeByUniqueId(attributes["COLOR_0"].get<uint32_t>()) : nullptr;
        int components = a ? int(a->num_components()) : 0;
        geometry.colors = components == 3 ? widenColors(dracoAttribute<3>(mesh, attributes, "COLOR_0", where))
                                           : dracoAttribute<4>(mesh, attributes, "COLOR_0", where);
    }
    geometry.indices.reserve(mesh.num_faces() * 3);
    for (draco::FaceIndex f(0); f < mesh.num_faces(); ++f)
        for (int k = 0; k < 3; ++k) geometry.indices.push_back(mesh.face(f)[k].value());
    return geometry;
}

}  // namespace

BufferViewBytes bufferViewBytes(const Asset& asset, int64_t index)
{
    Where where{asset.path, "bufferView " + std::to_string(index)};
    ViewBytes view = viewBytes(asset, index, where);
    return {view.data, view.length};
}

namespace {

// The buffer a bufferView index reads, or -1 for anything malformed (left to the readers' errors).
int64_t bufferOfView(const Json& doc, const Json& viewIndex)
{
    auto views = doc.find("bufferViews");
    if (!viewIndex.is_number_unsigned() || views == doc.end() || !views->is_array() ||
        viewIndex.get<uint64_t>() >= views->size())
        return -1;
    const Json& view = (*views)[viewIndex.get<size_t>()];
    auto buffer = view.is_object() ? view.find("buffer") : view.end();
    return buffer != view.end() && buffer->is_number_unsigned() ? buffer->get<int64_t>() : -1;
}

// The views an accessor reads: its own and its sparse indices and values.
std::vector<Json> viewsOfAccessor(const Json& doc, const Json& accessorIndex)
{
    auto accessors = doc.find("accessors");
    if (!accessorIndex.is_number_unsigned() || accessors == doc.end() || !accessors->is_array() ||
        accessorIndex.get<uint64_t>() >= accessors->size() || !(*accessors)[accessorIndex.get<size_t>()].is_object())
        return {};
    const Json& accessor = (*accessors)[accessorIndex.get<size_t>()];
    std::vector<Json> views;
    if (accessor.contains("bufferView")) views.push_back(accessor["bufferView"]);
    if (auto sparse = accessor.find("sparse"); sparse != accessor.end() && sparse->is_object())
        for (const char* part : {"indices", "values"})
            if (auto it = sparse->find(part); it != sparse->end() && it->is_object() && it->contains("bufferView"))
                views.push_back((*it)["bufferView"]);
    return views;
}

}  // namespace

int64_t datalessBufferRead(const Asset& asset, const Json& primitive)
{
    if (!primitive.is_object()) return -1;
    std::vector<Json> views;
    auto addAccessor = [&](const Json& index) {
        for (Json& view : viewsOfAccessor(asset.doc, index)) views.push_back(std::move(view));
    };
    if (auto attributes = primitive.find("attributes"); attributes != primitive.end() && attributes->is_object())
        for (const auto& [name, index] : attributes->items()) addAccessor(index);
    if (auto indices = primitive.find("indices"); indices != primitive.end()) addAccessor(*indices);
    if (auto targets = primitive.find("targets"); targets != primitive.end() && targets->is_array())
        for (const Json& target : *targets)
            if (target.is_object())
                for (const auto& [name, index] : target.items()) addAccessor(index);
    if (auto ext = primitive.find("extensions"); ext != primitive.end() && ext->is_object())
        if (auto draco = ext->find("KHR_draco_mesh_compression"); draco != ext->end() && draco->is_object() &&
                                                                   draco->contains("bufferView"))
            views.push_back((*draco)["bufferView"]);
    for (const Json& view : views) {
        int64_t buffer = bufferOfView(asset.doc, view);
        if (buffer >= 0 && size_t(buffer) < asset.dataless.size() && asset.dataless[size_t(buffer)]) return buffer;
    }
    return -1;
}

int accessorComponents(const Asset& asset, int64_t index)
{
    Where where{asset.path, "accessor " + std::to_string(index)};
    const Json& accessor = arrayEntry(asset.doc, "accessors", index, where);
    return accessor.contains("type") && accessor["type"].is_string() ? componentCount(accessor["type"].get<std::string>()) : 0;
}

std::vector<double> readAccessorValues(const Asset& asset, int64_t index, int components)
{
    Where where{asset.path, "accessor " + std::to_string(index)};
    return readAccessor(asset, index, components, asset.memoryBudget, where);
}

// The material's streams of a primitive without Draco: each TEXCOORD_n asked for, COLOR_0 (VEC3 or
// VEC4; float or normalized unsigned byte/short, glTF 2.0 section 3.7.2.1) and TANGENT (VEC4).
static void readMaterialStreams(const Asset& asset, const Json& attributes, const GeometryRequest& extra, Geometry& geometry,
                         const Where& where)
{
    auto accessorOf = [&](const std::string& name) -> int64_t {
        auto it = attributes.find(name);
        return it == attributes.end() ? -1 : intField(attributes, name.c_str(), -1, where);
    };
    const uint64_t limit = asset.memoryBudget;
    for (int n = 0; n < 64; ++n) {
        if (!(extra.texCoordMask >> n & 1)) continue;
        std::string name = "TEXCOORD_" + std::to_string(n);
        if (geometry.texCoordSets.size() <= size_t(n)) geometry.texCoordSets.resize(size_t(n) + 1);
        if (int64_t a = accessorOf(name); a >= 0)
            geometry.texCoordSets[size_t(n)] = toVectors<2>(readAccessor(asset, a, 2, limit, where), where, name.c_str());
    }
    if (int64_t a = extra.tangent ? accessorOf("TANGENT") : -1; a >= 0)
        geometry.tangents = toVectors<4>(readAccessor(asset, a, 4, limit, where), where, "TANGENT");
    if (int64_t a = extra.color ? accessorOf("COLOR_0") : -1; a >= 0) {
        const Json& accessor = arrayEntry(asset.doc, "accessors", a, where);
        int64_t type = intField(accessor, "componentType", 0, where);
        if (!(type == 5126 || ((type == 5121 || type == 5123) && accessor.value("normalized", false))))
            where.error("COLOR_0 is not float or normalized unsigned byte/short");
        std::string shape = accessor.value("type", std::string());
        if (shape == "VEC3") geometry.colors = widenColors(toVectors<3>(readAccessor(asset, a, 3, limit, where), where, "COLOR_0"));
        else if (shape == "VEC4") geometry.colors = toVectors<4>(readAccessor(asset, a, 4, limit, where), where, "COLOR_0");
        else where.error("COLOR_0 is neither VEC3 nor VEC4");
    }
}

Geometry loadGeometry(const Asset& asset, int meshIndex, int primitiveIndex, int texCoord, const GeometryRequest& extra)
{
    Where where{asset.path, "mesh " + std::to_string(meshIndex) + " primitive " + std::to_string(primitiveIndex)};
    const Json& primitive = asset.doc["meshes"][size_t(meshIndex)]["primitives"][size_t(primitiveIndex)];
    const std::string uvName = "TEXCOORD_" + std::to_string(texCoord);

    Geometry geometry;
    const Json* draco = nullptr;
    if (auto ext = primitive.find("extensions"); ext != primitive.end() && ext->is_object()) {
        auto it = ext->find("KHR_draco_mesh_compression");
        if (it != ext->end()) draco = &*it;
    }
    const Json& attributes = primitive.at("attributes");
    if (draco) {
        geometry = decodeDraco(asset, *draco, uvName, extra, where);
    } else {
        auto accessorOf = [&](const std::string& name) -> int64_t {
            auto it = attributes.find(name);
            return it == attributes.end() ? -1 : intField(attributes, name.c_str(), -1, where);
        };
        int64_t positions = accessorOf("POSITION");
        if (positions < 0) where.error("has no POSITION attribute");
        const uint64_t limit = asset.memoryBudget;
        geometry.positions = toVectors<3>(readAccessor(asset, positions, 3, limit, where), where, "POSITION");
        if (int64_t normals = accessorOf("NORMAL"); normals >= 0)
            geometry.normals = toVectors<3>(readAccessor(asset, normals, 3, limit, where), where, "NORMAL");
        if (int64_t uvs = accessorOf(uvName); uvs >= 0)
            geometry.uvs = toVectors<2>(readAccessor(asset, uvs, 2, limit, where), where, uvName.c_str());
        readMaterialStreams(asset, attributes, extra, geometry, where);
        if (primitive.contains("indices")) {
            // glTF 2.0 section 3.7.2.1: unsigned byte, short or int, not normalized. Anything else
            // (floats, signed types) could hold values that do not convert to uint32_t at all.
            int64_t indexAccessor = intField(primitive, "indices", 0, where);
            const Json& accessor = arrayEntry(asset.doc, "accessors", indexAccessor, where);
            int64_t indexType = intField(accessor, "componentType", 0, where);
            if ((indexType != 5121 && indexType != 5123 && indexType != 5125) || accessor.value("normalized", false))
                where.error("indices accessor " + std::to_string(indexAccessor) +
                            " is not UNSIGNED_BYTE, UNSIGNED_SHORT or UNSIGNED_INT (not normalized)");
            std::vector<double> indices = readAccessor(asset, indexAccessor, 1, limit, where);
            geometry.indices.assign(indices.begin(), indices.end());
        } else {
            geometry.indices.resize(geometry.positions.size() - geometry.positions.size() % 3);
            for (uint32_t i = 0; i < geometry.indices.size(); ++i) geometry.indices[i] = i;
        }
    }

    size_t vertexCount = geometry.positions.size();
    if (!geometry.normals.empty() && geometry.normals.size() != vertexCount) where.error("NORMAL count differs from POSITION count");
    if (!geometry.uvs.empty() && geometry.uvs.size() != vertexCount) where.error(uvName + " count differs from POSITION count");
    for (size_t n = 0; n < geometry.texCoordSets.size(); ++n)
        if (!geometry.texCoordSets[n].empty() && geometry.texCoordSets[n].size() != vertexCount)
            where.error("TEXCOORD_" + std::to_string(n) + " count differs from POSITION count");
    if (!geometry.colors.empty() && geometry.colors.size() != vertexCount) where.error("COLOR_0 count differs from POSITION count");
    if (!geometry.tangents.empty() && geometry.tangents.size() != vertexCount) where.error("TANGENT count differs from POSITION count");
    if (geometry.indices.size() % 3 != 0) where.error("index count is not a multiple of 3");
    for (size_t i = 0; i < geometry.indices.size(); ++i)
        if (geometry.indices[i] >= vertexCount)
            where.error("index " + std::to_string(geometry.indices[i]) + " at position " + std::to_string(i) +
                        " is out of range (" + std::to_string(vertexCount) + " vertices)");
    return geometry;
}

}  // namespace ppom::gltf
