// draco_out.cpp - see draco_out.h.
#include "draco_out.h"

#include <draco/compression/encode.h>
#include <draco/mesh/mesh.h>

namespace ppom::cook {
namespace {

draco::GeometryAttribute::Type dracoType(const std::string& name)
{
    if (name == "POSITION") return draco::GeometryAttribute::POSITION;
    if (name == "NORMAL") return draco::GeometryAttribute::NORMAL;
    if (name.rfind("TEXCOORD_", 0) == 0) return draco::GeometryAttribute::TEX_COORD;
    if (name.rfind("COLOR_", 0) == 0) return draco::GeometryAttribute::COLOR;
    return draco::GeometryAttribute::GENERIC;
}

// The member `key` of `node`, or an empty value: a reference, so range-for loops over it never
// iterate a destroyed temporary.
const Json& member(const Json& node, const char* key)
{
    static const Json empty;
    auto it = node.find(key);
    return it == node.end() ? empty : *it;
}

void countIndex(std::map<int64_t, int>& uses, const Json& value)
{
    if (value.is_number_integer()) uses[value.get<int64_t>()]++;
}

// How often each accessor is referenced: primitives (attributes, indices, targets), animation
// samplers and skins.
std::map<int64_t, int> accessorUses(const Json& doc)
{
    std::map<int64_t, int> uses;
    for (const Json& mesh : member(doc, "meshes"))
        for (const Json& primitive : member(mesh, "primitives")) {
            for (const Json& index : member(primitive, "attributes")) countIndex(uses, index);
            countIndex(uses, member(primitive, "indices"));
            for (const Json& target : member(primitive, "targets"))
                for (const Json& index : target) countIndex(uses, index);
        }
    for (const Json& animation : member(doc, "animations"))
        for (const Json& sampler : member(animation, "samplers")) {
            countIndex(uses, member(sampler, "input"));
            countIndex(uses, member(sampler, "output"));
        }
    for (const Json& skin : member(doc, "skins")) countIndex(uses, member(skin, "inverseBindMatrices"));
    return uses;
}

bool eligible(const Asset& asset, const Json& primitive, const std::map<int64_t, int>& uses, std::string& why)
{
    if (smallIntOr(primitive, "mode", 4) != 4) return why = "not a triangle list", false;
    if (primitive.contains("targets")) return why = "has morph targets", false;
    if (primitive.contains("extensions") && primitive["extensions"].contains("KHR_draco_mesh_compression"))
        return why = "already Draco", false;
    std::vector<int64_t> accessors;
    for (const auto& [name, index] : member(primitive, "attributes").items()) accessors.push_back(index.get<int64_t>());
    if (primitive.contains("indices")) accessors.push_back(primitive["indices"].get<int64_t>());
    for (size_t i = 0; i < accessors.size(); ++i) {
        const Json& accessor = asset.doc["accessors"][size_t(accessors[i])];
        bool isIndex = primitive.contains("indices") && i + 1 == accessors.size();
        if (!isIndex && accessor.value("componentType", 0) != 5126) return why = "has non-float attributes", false;
        if (accessor.contains("sparse")) return why = "has sparse accessors", false;
        if (uses.at(accessors[i]) != 1) return why = "shares accessors with other users", false;
    }
    // Draco decodes no mesh without faces ("Failed to decode geometry data"): found by fuzz_cook,
    // a primitive whose indices accessor lost its count cooked to a file the runtime refused.
    const Json& position = member(member(primitive, "attributes"), "POSITION");
    if (!position.is_number_integer()) return why = "has no POSITION", false;
    if (gltf::datalessBufferRead(asset, primitive) >= 0) return why = "reads a buffer whose bytes are not in the file", false;
    const Json& corners = member(asset.doc["accessors"][size_t(primitive.contains("indices") ? accessors.back() : position.get<int64_t>())], "count");
    if (!corners.is_number_integer() || corners.get<int64_t>() < 3) return why = "has no triangles", false;
    return true;
}

DracoPrimitive encodeOne(const Asset& asset, size_t m, size_t p)
{
    const Json& primitive = asset.doc["meshes"][m]["primitives"][p];
    DracoPrimitive out{m, p, {}, {}};
    draco::Mesh mesh;
    size_t points = 0;
    for (const auto& [name, index] : member(primitive, "attributes").items()) {
        int components = accessorComponents(asset, index.get<int64_t>());
        std::vector<double> values = readAccessorValues(asset, index.get<int64_t>(), components);
        size_t count = values.size() / size_t(components);
        if (mesh.num_attributes() == 0) mesh.set_num_points(uint32_t(points = count));
        if (count != points) fail(Status::Load, asset.path + ": mesh " + std::to_string(m) + " attributes differ in count");
        draco::GeometryAttribute ga;
        ga.Init(dracoType(name), nullptr, uint8_t(components), draco::DT_FLOAT32, false,
                int64_t(sizeof(float)) * components, 0);
        int id = mesh.AddAttribute(ga, true, uint32_t(count));
        draco::PointAttribute* attribute = mesh.attribute(id);
        std::vector<float> element(static_cast<size_t>(components));
        for (size_t i = 0; i < count; ++i) {
            for (int c = 0; c < components; ++c) element[size_t(c)] = float(values[i * size_t(components) + size_t(c)]);
            attribute->SetAttributeValue(draco::AttributeValueIndex(uint32_t(i)), element.data());
        }
        out.attributeIds[name] = int(attribute->unique_id());
    }
    std::vector<double> indices;
    if (primitive.contains("indices")) {
        indices = readAccessorValues(asset, primitive["indices"].get<int64_t>(), 1);
    } else {
        for (size_t i = 0; i + 2 < points; i += 3) indices.insert(indices.end(), {double(i), double(i + 1), double(i + 2)});
    }
    for (size_t i = 0; i + 2 < indices.size(); i += 3)
        mesh.AddFace({draco::PointIndex(uint32_t(indices[i])), draco::PointIndex(uint32_t(indices[i + 1])),
                      draco::PointIndex(uint32_t(indices[i + 2]))});
    draco::Encoder encoder;
    encoder.SetEncodingMethod(draco::MESH_SEQUENTIAL_ENCODING);
    draco::EncoderBuffer buffer;
    draco::Status status = encoder.EncodeMeshToBuffer(mesh, &buffer);
    if (!status.ok()) fail(Status::Write, asset.path + ": Draco encoding failed: " + status.error_msg_string());
    out.bytes.assign(buffer.data(), buffer.data() + buffer.size());
    return out;
}

}  // namespace

std::vector<DracoPrimitive> encodeDraco(const Asset& asset, std::vector<std::string>& warnings)
{
    std::vector<DracoPrimitive> encoded;
    std::map<int64_t, int> uses = accessorUses(asset.doc);
    const Json& meshes = member(asset.doc, "meshes");
    for (size_t m = 0; m < meshes.size(); ++m)
        for (size_t p = 0; p < meshes[m]["primitives"].size(); ++p) {
            std::string why;
            if (!eligible(asset, meshes[m]["primitives"][p], uses, why)) {
                warnings.push_back(asset.path + ": mesh " + std::to_string(m) + " primitive " + std::to_string(p) + " " +
                                   why + "; not Draco-compressed");
                continue;
            }
            encoded.push_back(encodeOne(asset, m, p));
        }
    return encoded;
}

void applyDraco(OutputBuilder& out, const std::vector<DracoPrimitive>& primitives)
{
    if (primitives.empty()) return;
    Json& doc = out.doc();
    for (const DracoPrimitive& d : primitives) {
        Json& primitive = doc["meshes"][d.mesh]["primitives"][d.primitive];
        Json attributes = Json::object();
        for (const auto& [name, id] : d.attributeIds) attributes[name] = id;
        primitive["extensions"]["KHR_draco_mesh_compression"] = {
            {"bufferView", out.addBufferView(d.bytes.data(), d.bytes.size(), 0)}, {"attributes", attributes}};
        std::vector<int64_t> accessors;
        for (const auto& [name, index] : member(primitive, "attributes").items()) accessors.push_back(index.get<int64_t>());
        if (primitive.contains("indices")) accessors.push_back(primitive["indices"].get<int64_t>());
        for (int64_t a : accessors) {
            doc["accessors"][size_t(a)].erase("bufferView");
            doc["accessors"][size_t(a)].erase("byteOffset");
        }
    }
    out.dropUnreferencedBufferViews();
    out.declareExtension("KHR_draco_mesh_compression");
    out.requireExtension("KHR_draco_mesh_compression");
}

}  // namespace ppom::cook
