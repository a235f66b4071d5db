// load.cpp - cooked glTF -> CookedScene. Every value of the extension is checked before it is
// used as an index or a size; the shared gltf library bounds-checks every accessor read.
#include <algorithm>
#include <cmath>
#include <cstring>

#include <glm/gtc/matrix_transform.hpp>
#include <glm/gtc/quaternion.hpp>
#include <glm/gtc/type_ptr.hpp>

#include <ppom/format.h>
#include <ppom/runtime.h>

#include "gltf_asset.h"
#include "material_images.h"

namespace ppom {
namespace {

using gltf::Json;
namespace key = format::key;

struct Bad {
    std::string message;
};
[[noreturn]] void bad(const std::string& message) { throw Bad{message}; }

const Json& member(const Json& node, const char* name)
{
    static const Json empty;
    auto it = node.find(name);
    return it == node.end() ? empty : *it;
}

int64_t index(const Json& node, const char* name, int64_t limit, const std::string& where)
{
    const Json& v = member(node, name);
    if (!v.is_number_integer() || v.get<int64_t>() < 0 || v.get<int64_t>() >= limit)
        bad(where + ": '" + name + "' missing or out of range");
    return v.get<int64_t>();
}

float number(const Json& node, const char* name, float fallback, const std::string& where)
{
    const Json& v = member(node, name);
    if (v.is_null()) return fallback;
    if (!v.is_number() || !std::isfinite(v.get<double>())) bad(where + ": '" + name + "' is not a finite number");
    return v.get<float>();
}

Wrap wrapOf(const Json& node, const char* name, const std::string& where)
{
    const Json& v = member(node, name);
    if (v.is_null()) return Wrap::Repeat;
    if (v == format::kWrapRepeat) return Wrap::Repeat;
    if (v == format::kWrapClampToEdge) return Wrap::Clamp;
    if (v == format::kWrapMirroredRepeat) return Wrap::Mirror;
    bad(where + ": '" + name + "' is not a glTF wrap mode");
}

size_t arraySize(const Json& doc, const char* name)
{
    const Json& v = member(doc, name);
    return v.is_array() ? v.size() : 0;
}

HeightMap readHeightMap(const gltf::Asset& asset, const Json& entry, int version, const std::string& where)
{
    HeightMap map;
    const Json& texelFormat = member(entry, key::kFormat);
    bool r8 = texelFormat == format::kHeightFormatR8;
    if (!r8 && texelFormat != format::kHeightFormatR16) bad(where + ": format is neither R16_UNORM nor R8_UNORM");
    if (r8 && version < 2) bad(where + ": R8_UNORM levels need PPOM_prism_shell version 2 (the file says 1)");
    map.wrapS = wrapOf(entry, key::kWrapS, where);
    map.wrapT = wrapOf(entry, key::kWrapT, where);
    int64_t width = index(entry, key::kWidth, 1 << 16, where), height = index(entry, key::kHeight, 1 << 16, where);
    if (width == 0 || height == 0) bad(where + ": zero size");
    const Json& levels = member(entry, key::kLevels);
    if (!levels.is_array() || levels.empty() || levels.size() > 17) bad(where + ": levels missing or too many");
    size_t viewCount = arraySize(asset.doc, "bufferViews");
    for (size_t k = 0; k < levels.size(); ++k) {
        std::string at = where + " level " + std::to_string(k);
        HeightLevel level{uint32_t(width), uint32_t(height), {}};
        gltf::BufferViewBytes bytes = gltf::bufferViewBytes(asset, index(levels[k], key::kBufferView, int64_t(viewCount), at));
        size_t texels = size_t(width) * size_t(height), texelBytes = r8 ? 1 : 2;
        if (bytes.length != texels * texelBytes)
            bad(at + ": bufferView holds " + std::to_string(bytes.length) + " bytes, expected " + std::to_string(texels * texelBytes));
        level.texels.resize(texels);
        if (r8) {
            // Widened to 16-bit units on load: bounds, shaders and GPU textures see one format.
            for (size_t i = 0; i < texels; ++i) level.texels[i] = uint16_t(bytes.data[i] * format::kR8ToR16);
        } else {
            std::memcpy(level.texels.data(), bytes.data, bytes.length);
        }
        map.levels.push_back(std::move(level));
        if (width == 1 && height == 1 && k + 1 != levels.size()) bad(at + ": chain continues past 1x1");
        width = std::max<int64_t>(1, width / 2);
        height = std::max<int64_t>(1, height / 2);
    }
    const HeightLevel& last = map.levels.back();
    if (last.width != 1 || last.height != 1) bad(where + ": chain does not end at 1x1");
    return map;
}

// `n` finite numbers of the array member `name` into `out`, or `out` as it is when absent.
void numbers(const Json& node, const char* name, size_t n, float* out, const std::string& where)
{
    const Json& v = member(node, name);
    if (v.is_null()) return;
    if (!v.is_array() || v.size() != n) bad(where + ": '" + name + "' is not an array of " + std::to_string(n) + " numbers");
    for (size_t c = 0; c < n; ++c) out[c] = number(Json{{"v", v[c]}}, "v", 0.0f, where + " " + name);
}

UvTransform readUvTransform(const Json& t, const std::string& where)
{
    UvTransform out;
    numbers(t, key::kOffset, 2, out.offset, where);  // the extension's uvTransform and KHR_texture_transform alike
    numbers(t, key::kScale, 2, out.scale, where);
    out.rotation = number(t, key::kRotation, 0.0f, where);
    return out;
}

// glTF 2.0 section 5.50 (textureInfo) and KHR_texture_transform, whose texCoord overrides.
TextureSlot readTextureSlot(const Json& info, const char* scaleName, size_t textureCount, const std::string& where)
{
    TextureSlot out;
    if (info.is_null()) return out;
    out.texture = int(index(info, "index", int64_t(textureCount), where));
    if (!member(info, "texCoord").is_null()) out.texCoord = int(index(info, "texCoord", 64, where));
    if (scaleName) out.scale = number(info, scaleName, 1.0f, where);
    const Json& transform = member(member(info, "extensions"), "KHR_texture_transform");
    if (!transform.is_null()) {
        out.transform = readUvTransform(transform, where + " KHR_texture_transform");
        if (!member(transform, "texCoord").is_null()) out.texCoord = int(index(transform, "texCoord", 64, where));
    }
    return out;
}

void readMetallicRoughness(const Json& material, size_t textureCount, Material& out, const std::string& where)
{
    const Json& pbr = member(material, "pbrMetallicRoughness");
    numbers(pbr, "baseColorFactor", 4, out.baseColor, where);
    out.metallic = number(pbr, "metallicFactor", 1.0f, where);
    out.roughness = number(pbr, "roughnessFactor", 1.0f, where);
    out.baseColorTexture = readTextureSlot(member(pbr, "baseColorTexture"), nullptr, textureCount, where + " baseColorTexture");
    out.metallicRoughnessTexture =
        readTextureSlot(member(pbr, "metallicRoughnessTexture"), nullptr, textureCount, where + " metallicRoughnessTexture");
    out.normalTexture = readTextureSlot(member(material, "normalTexture"), "scale", textureCount, where + " normalTexture");
    out.occlusionTexture = readTextureSlot(member(material, "occlusionTexture"), "strength", textureCount, where + " occlusionTexture");
    out.emissiveTexture = readTextureSlot(member(material, "emissiveTexture"), nullptr, textureCount, where + " emissiveTexture");
    numbers(material, "emissiveFactor", 3, out.emissive, where);
    const Json& mode = member(material, "alphaMode");
    if (mode == "MASK") out.alphaMode = AlphaMode::Mask;
    else if (mode == "BLEND") out.alphaMode = AlphaMode::Blend;
    else if (!mode.is_null() && mode != "OPAQUE") bad(where + ": 'alphaMode' is not OPAQUE, MASK or BLEND");
    out.alphaCutoff = number(material, "alphaCutoff", 0.5f, where);
    const Json& doubleSided = member(material, "doubleSided");
    if (!doubleSided.is_null() && !doubleSided.is_boolean()) bad(where + ": 'doubleSided' is not a boolean");
    out.doubleSided = doubleSided.is_boolean() && doubleSided.get<bool>();
}

Material readMaterial(const Json& material, size_t textureCount, size_t heightMapCount, const std::string& where)
{
    Material out;
    readMetallicRoughness(material, textureCount, out, where);
    const Json& ext = member(member(material, "extensions"), format::kExtensionName);
    if (ext.is_null()) return out;
    out.heightMap = int(index(ext, key::kHeightMap, int64_t(heightMapCount), where));
    out.heightScale = number(ext, key::kHeightScale, 0.0f, where);
    out.heightOffset = number(ext, key::kHeightOffset, 0.0f, where);
    out.texCoord = int(index(ext, key::kTexCoord, 64, where));
    const Json& t = member(ext, key::kUvTransform);
    if (!t.is_null()) {
        const Json& offset = member(t, key::kOffset);
        const Json& scale = member(t, key::kScale);
        if (!offset.is_array() || offset.size() != 2 || !scale.is_array() || scale.size() != 2) bad(where + ": malformed uvTransform");
        out.uvTransform = readUvTransform(t, where);
    }
    return out;
}

// An extension stream, read as format::kPrimitiveStreams describes it: the accessor must have the
// stream's type and component type, plain (not normalized) values. Counts are checked with the
// rest of the scene (sceneProblems), so one load reports all of them.
std::vector<double> readStream(const gltf::Asset& asset, const Json& ext, const format::StreamLayout& layout,
                               const std::string& where)
{
    int64_t accessor = index(ext, layout.key, int64_t(arraySize(asset.doc, "accessors")), where);
    const Json& a = asset.doc["accessors"][size_t(accessor)];
    if (member(a, "componentType") != layout.componentType ||
        gltf::accessorComponents(asset, accessor) != int(layout.components()) || member(a, "normalized") == true)
        bad(where + ": " + layout.key + " has the wrong accessor type");
    return gltf::readAccessorValues(asset, accessor, int(layout.components()));
}

// Where each stream lands in a Primitive (runtime.h gives the layout of each array).
void storeStream(Primitive& out, format::Stream stream, const std::vector<double>& values)
{
    switch (stream) {
    case format::Stream::Extrusion: out.extrusion.assign(values.begin(), values.end()); return;
    case format::Stream::PrismTriangles: out.prismTriangles.assign(values.begin(), values.end()); return;
    case format::Stream::HeightBounds:
        out.bounds.resize(values.size() / 2);
        for (size_t p = 0; p < out.bounds.size(); ++p)
            out.bounds[p] = uint32_t(values[2 * p]) | (uint32_t(values[2 * p + 1]) << 16);
        return;
    case format::Stream::Neighbors: out.neighbors.assign(values.begin(), values.end()); return;
    case format::Stream::SlabDiagonals: out.diagonals.assign(values.begin(), values.end()); return;
    }
}

void readShell(const gltf::Asset& asset, const Json& ext, Primitive& out, const std::string& where)
{
    for (const format::StreamLayout& layout : format::kPrimitiveStreams)
        storeStream(out, layout.stream, readStream(asset, ext, layout, where));
}

void computeNormals(Primitive& p)
{
    p.normals.assign(p.positions.size(), 0.0f);
    auto at = [&](const std::vector<float>& v, uint32_t i) { return glm::vec3(v[i * 3], v[i * 3 + 1], v[i * 3 + 2]); };
    for (size_t t = 0; t + 2 < p.indices.size(); t += 3) {
        glm::vec3 n = glm::cross(at(p.positions, p.indices[t + 1]) - at(p.positions, p.indices[t]),
                                 at(p.positions, p.indices[t + 2]) - at(p.positions, p.indices[t]));
        for (int k = 0; k < 3; ++k)
            for (int c = 0; c < 3; ++c) p.normals[p.indices[t + size_t(k)] * 3 + size_t(c)] += n[c];
    }
    for (size_t v = 0; v < p.vertexCount(); ++v) {
        glm::vec3 n = at(p.normals, uint32_t(v));
        float len = glm::length(n);
        n = len > 0 ? n / len : glm::vec3(0, 0, 1);
        for (int c = 0; c < 3; ++c) p.normals[v * 3 + size_t(c)] = n[c];
    }
}

glm::mat4 localMatrix(const Json& node)
{
    const Json& m = member(node, "matrix");
    if (m.is_array() && m.size() == 16) {
        glm::mat4 out;
        for (int i = 0; i < 16; ++i) glm::value_ptr(out)[i] = m[size_t(i)].is_number() ? m[size_t(i)].get<float>() : 0.0f;
        return out;
    }
    glm::vec3 t(0.0f), s(1.0f);
    glm::quat r(1, 0, 0, 0);
    const Json& jt = member(node, "translation");
    const Json& jr = member(node, "rotation");
    const Json& js = member(node, "scale");
    if (jt.is_array() && jt.size() == 3) t = {jt[0].get<float>(), jt[1].get<float>(), jt[2].get<float>()};
    if (jr.is_array() && jr.size() == 4) r = glm::quat(jr[3].get<float>(), jr[0].get<float>(), jr[1].get<float>(), jr[2].get<float>());
    if (js.is_array() && js.size() == 3) s = {js[0].get<float>(), js[1].get<float>(), js[2].get<float>()};
    return glm::translate(glm::mat4(1.0f), t) * glm::mat4_cast(r) * glm::scale(glm::mat4(1.0f), s);
}

// Every (node, mesh) instance of the default scene with its world matrix, in depth-first order;
// meshes with no node when the file has no scenes. glTF 2.0 section 3.5.3: nodes form disjoint
// strict trees, so a node reached twice (a cycle, a child of two parents, a root listed twice or
// also a child) is an error. Shared children made the recursive walk exponential (22 nodes took
// 17 s, 40 would take years) and a 200,000-node chain overflowed the stack: the walk now uses an
// explicit stack and visits every node at most once.
std::vector<std::pair<size_t, glm::mat4>> meshInstances(const Json& doc)
{
    std::vector<std::pair<size_t, glm::mat4>> out;
    size_t nodeCount = arraySize(doc, "nodes"), meshCount = arraySize(doc, "meshes");
    std::vector<uint8_t> reached(nodeCount, 0);
    std::vector<std::pair<size_t, glm::mat4>> pending;  // node, parent's world matrix
    // Pushes a list of node indices in reverse, so they come off the stack in their order.
    auto pushAll = [&](const Json& list, const glm::mat4& parent) {
        if (list.is_null()) return;
        if (!list.is_array()) bad("node list is not an array");
        for (size_t k = list.size(); k-- > 0;) {
            const Json& n = list[k];
            size_t i = n.is_number_unsigned() ? n.get<size_t>() : nodeCount;
            if (i >= nodeCount || reached[i]) bad("node graph has a cycle, a shared node or a bad node index");
            reached[i] = 1;
            pending.emplace_back(i, parent);
        }
    };
    const Json& scenes = member(doc, "scenes");
    if (scenes.is_array() && !scenes.empty()) {
        size_t scene = member(doc, "scene").is_number_integer() ? doc["scene"].get<size_t>() : 0;
        if (scene >= scenes.size()) bad("'scene' out of range");
        pushAll(member(scenes[scene], "nodes"), glm::mat4(1.0f));
        while (!pending.empty()) {
            auto [n, parent] = pending.back();
            pending.pop_back();
            const Json& node = doc["nodes"][n];
            glm::mat4 world = parent * localMatrix(node);
            const Json& mesh = member(node, "mesh");
            if (mesh.is_number_integer() && mesh.get<int64_t>() >= 0 && size_t(mesh.get<int64_t>()) < meshCount)
                out.emplace_back(size_t(mesh.get<int64_t>()), world);
            pushAll(member(node, "children"), world);
        }
    } else {
        for (size_t m = 0; m < meshCount; ++m) out.emplace_back(m, glm::mat4(1.0f));
    }
    return out;
}

// Object-space box of a primitive's vertices, moved along their normals by the height range
// either way (the displaced surface and the shell lie inside).
struct Box {
    glm::vec3 lo{INFINITY}, hi{-INFINITY};
};
Box objectBox(const CookedScene& scene, const Primitive& p)
{
    float reach = 0.0f;
    if (p.material >= 0 && !p.prismTriangles.empty()) {
        const Material& m = scene.materials[size_t(p.material)];
        reach = std::max(std::abs(m.heightOffset), std::abs(m.heightScale + m.heightOffset));
    }
    Box box;
    for (size_t v = 0; v < p.vertexCount(); ++v) {
        glm::vec3 pos(p.positions[v * 3], p.positions[v * 3 + 1], p.positions[v * 3 + 2]);
        glm::vec3 dir(p.normals[v * 3], p.normals[v * 3 + 1], p.normals[v * 3 + 2]);
        for (glm::vec3 corner : {pos - reach * dir, pos + reach * dir}) {
            box.lo = glm::min(box.lo, corner);
            box.hi = glm::max(box.hi, corner);
        }
    }
    return box;
}

// The scene's world box from each instance's transformed object box: 8 corners per instance, so
// a file with many nodes on one large mesh costs nodes + vertices, not their product.
void sceneBounds(CookedScene& scene)
{
    std::vector<Box> boxes;
    for (const Primitive& p : scene.primitives) boxes.push_back(objectBox(scene, p));
    Box world;
    for (const Instance& instance : scene.instances) {
        const Box& box = boxes[instance.primitive];
        if (box.lo.x > box.hi.x) continue;  // no vertices
        glm::mat4 model = glm::make_mat4(instance.model);
        for (int corner = 0; corner < 8; ++corner) {
            glm::vec3 c(corner & 1 ? box.hi.x : box.lo.x, corner & 2 ? box.hi.y : box.lo.y, corner & 4 ? box.hi.z : box.lo.z);
            glm::vec3 w = glm::vec3(model * glm::vec4(c, 1.0f));
            world.lo = glm::min(world.lo, w);
            world.hi = glm::max(world.hi, w);
        }
    }
    if (world.lo.x > world.hi.x) world = Box{glm::vec3(0.0f), glm::vec3(0.0f)};
    std::memcpy(scene.boundsMin, glm::value_ptr(world.lo), sizeof scene.boundsMin);
    std::memcpy(scene.boundsMax, glm::value_ptr(world.hi), sizeof scene.boundsMax);
}

// The vertex streams a primitive's material shades with: the UV set of every texture slot,
// COLOR_0 (it multiplies the base colour with or without textures) and TANGENT where a normal
// map needs a tangent frame.
gltf::GeometryRequest materialStreams(const CookedScene& scene, int material)
{
    gltf::GeometryRequest request;
    request.color = true;
    if (material < 0) return request;
    const Material& m = scene.materials[size_t(material)];
    for (const TextureSlot* slot : {&m.baseColorTexture, &m.metallicRoughnessTexture, &m.normalTexture, &m.occlusionTexture,
                                    &m.emissiveTexture})
        if (slot->texture >= 0) request.texCoordMask |= uint64_t(1) << slot->texCoord;
    request.tangent = m.normalTexture.texture >= 0;
    return request;
}

Primitive readPrimitive(const gltf::Asset& asset, const CookedScene& scene, size_t mesh, size_t p,
                        const std::string& where)
{
    const Json& primitive = asset.doc["meshes"][mesh]["primitives"][p];
    Primitive out;
    out.mesh = int(mesh);
    out.primitive = int(p);
    if (!member(primitive, "material").is_null())
        out.material = int(index(primitive, "material", int64_t(scene.materials.size()), where));
    int texCoord = out.material >= 0 ? scene.materials[size_t(out.material)].texCoord : 0;
    gltf::Geometry g = gltf::loadGeometry(asset, int(mesh), int(p), texCoord, materialStreams(scene, out.material));
    for (const auto& v : g.positions) out.positions.insert(out.positions.end(), {v.x, v.y, v.z});
    for (const auto& v : g.normals) out.normals.insert(out.normals.end(), {v.x, v.y, v.z});
    for (const auto& v : g.uvs) out.uvs.insert(out.uvs.end(), {v.x, v.y});
    out.texCoords.resize(g.texCoordSets.size());
    for (size_t n = 0; n < g.texCoordSets.size(); ++n)
        for (const auto& v : g.texCoordSets[n]) out.texCoords[n].insert(out.texCoords[n].end(), {v.x, v.y});
    for (const auto& v : g.colors) out.colors.insert(out.colors.end(), {v.x, v.y, v.z, v.w});
    for (const auto& v : g.tangents) out.tangents.insert(out.tangents.end(), {v.x, v.y, v.z, v.w});
    if (out.uvs.empty()) out.uvs.assign(g.positions.size() * 2, 0.0f);
    out.indices = std::move(g.indices);
    if (out.normals.empty()) computeNormals(out);
    const Json& ext = member(member(primitive, "extensions"), format::kExtensionName);
    if (!ext.is_null()) {
        if (out.material < 0 || scene.materials[size_t(out.material)].heightMap < 0)
            bad(where + ": has a prism shell but its material has no height map");
        readShell(asset, ext, out, where);
    }
    return out;
}

bool isTriangles(const Json& primitive) { return !member(primitive, "mode").is_number() || primitive["mode"] == 4; }

// What the runtime draws: triangle lists with positions. glTF 2.0 section 3.7.2.1: a primitive
// without POSITION is skipped ("unless its positions are provided by other means"); the cooker
// passes such primitives through, so loading skips them too instead of refusing the file.
bool isDrawn(const Json& primitive) { return isTriangles(primitive) && !member(member(primitive, "attributes"), "POSITION").is_null(); }

// What the budget counts for one accessor: count x components x 4 bytes (every array the scene
// holds has 4-byte elements). A malformed accessor counts 0 here and is refused when read.
uint64_t accessorBytes(const Json& doc, const Json& index, uint64_t components)
{
    if (!index.is_number_unsigned() || index.get<uint64_t>() >= arraySize(doc, "accessors")) return 0;
    const Json& count = member(doc["accessors"][index.get<size_t>()], "count");
    return count.is_number_unsigned() ? count.get<uint64_t>() * components * 4 : 0;
}

// Bytes of the arrays one primitive decodes into: positions, normals, UVs (and the extrusion
// when it has a shell) per vertex, indices (3 per vertex without them), the material streams
// (every TEXCOORD_n, COLOR_0 and TANGENT it has, whether its material uses them or not: an upper
// bound), the shell's streams.
uint64_t primitiveBytes(const Json& doc, const Json& primitive)
{
    uint64_t streams = 0;
    for (const auto& [name, accessor] : member(primitive, "attributes").items()) {
        if (name.rfind("TEXCOORD_", 0) == 0) streams += accessorBytes(doc, accessor, 2);
        else if (name == "COLOR_0" || name == "TANGENT") streams += accessorBytes(doc, accessor, 4);
    }
    const Json& ext = member(member(primitive, "extensions"), format::kExtensionName);
    const uint64_t perVertex = ext.is_null() ? 3 + 3 + 2 : 3 + 3 + 2 + 3;
    const Json& position = member(member(primitive, "attributes"), "POSITION");
    uint64_t bytes = accessorBytes(doc, position, perVertex);
    bytes += primitive.contains("indices") ? accessorBytes(doc, primitive["indices"], 1) : accessorBytes(doc, position, 1);
    for (const format::StreamLayout& layout : format::kPrimitiveStreams)
        if (layout.stream != format::Stream::Extrusion) bytes += accessorBytes(doc, member(ext, layout.key), layout.components());
    return bytes + streams;
}

// Refuses a file whose decoded arrays would exceed the budget, from what it declares, before any
// array is decoded. Decoding holds a transient copy of each array, so they count twice. Returns
// the count (material images add to it).
uint64_t checkBudget(const Json& doc, const std::vector<std::pair<size_t, glm::mat4>>& instances, uint64_t budget)
{
    uint64_t bytes = 0;
    const Json& root = member(member(doc, "extensions"), format::kExtensionName);
    for (const Json& map : member(root, key::kHeightMaps)) {
        const Json &w = member(map, key::kWidth), &h = member(map, key::kHeight);
        if (w.is_number_unsigned() && h.is_number_unsigned() && w.get<uint64_t>() < (1u << 16) && h.get<uint64_t>() < (1u << 16))
            bytes += w.get<uint64_t>() * h.get<uint64_t>() * 2 * 4 / 3 + 2 * 17;  // the chain: < 4/3 of level 0
    }
    std::vector<uint8_t> counted(arraySize(doc, "meshes"), 0);
    for (const auto& [mesh, world] : instances) {
        const Json& primitives = member(doc["meshes"][mesh], "primitives");
        bytes += primitives.size() * sizeof(Instance);
        if (counted[mesh]) continue;
        counted[mesh] = 1;
        for (const Json& primitive : primitives)
            if (isDrawn(primitive)) bytes += 2 * primitiveBytes(doc, primitive);
    }
    if (bytes > budget)
        bad("needs " + std::to_string((bytes + (1u << 20) - 1) >> 20) + " MiB of decoded arrays, over the memory budget of " +
            std::to_string(budget >> 20) + " MiB (LoadOptions::memoryBudget, --memory-budget)");
    return bytes;
}

// Each mesh primitive decoded once, at its first instance (so primitives come in the order of
// first use), and one Instance per (node, triangle primitive). Problems local to one primitive's
// extension are collected in `problems` (the primitive is left out) so one load names them all.
void addInstances(const gltf::Asset& asset, const std::vector<std::pair<size_t, glm::mat4>>& instances, CookedScene& scene,
                  std::vector<std::string>& problems)
{
    constexpr uint32_t kNotRead = ~0u, kLeftOut = ~0u - 1;
    std::vector<std::vector<uint32_t>> decoded(arraySize(asset.doc, "meshes"));  // per mesh primitive: index in scene.primitives
    for (const auto& [mesh, world] : instances) {
        const Json& primitives = member(asset.doc["meshes"][mesh], "primitives");
        decoded[mesh].resize(primitives.size(), kNotRead);
        for (size_t p = 0; p < primitives.size(); ++p) {
            uint32_t& slot = decoded[mesh][p];
            if (slot == kNotRead) {
                slot = kLeftOut;
                std::string where = "meshes[" + std::to_string(mesh) + "].primitives[" + std::to_string(p) + "]";
                try {
                    // A primitive reading a buffer whose bytes are not in the file (the cooker
                    // passes it through) has nothing to draw.
                    if (isDrawn(primitives[p]) && gltf::datalessBufferRead(asset, primitives[p]) < 0) {
                        scene.primitives.push_back(readPrimitive(asset, scene, mesh, p, where));
                        slot = uint32_t(scene.primitives.size() - 1);
                    }
                } catch (const Bad& e) {
                    problems.push_back(e.message);
                }
            }
            if (slot == kLeftOut) continue;
            Instance instance;
            instance.primitive = slot;
            std::memcpy(instance.model, glm::value_ptr(world), sizeof instance.model);
            scene.instances.push_back(instance);
        }
    }
}

// Anything but a problem local to one primitive stops the load (a Bad or gltf::Error).
CookedScene loadScene(const gltf::Asset& asset, const LoadOptions& options, std::vector<std::string>& problems)
{
    CookedScene scene;
    const Json& doc = asset.doc;
    const std::vector<std::pair<size_t, glm::mat4>> instances = meshInstances(doc);
    const uint64_t arrayBytes = checkBudget(doc, instances, options.memoryBudget);
    const Json& root = member(member(doc, "extensions"), format::kExtensionName);
    if (!root.is_null()) {
        const Json& version = member(root, key::kVersion);
        if (!version.is_number_integer() || version.get<int64_t>() < format::kFormatVersionR16Only ||
            version.get<int64_t>() > format::kFormatVersion)
            bad("unsupported PPOM_prism_shell version (this reader takes 1 and 2)");
        const Json& maps = member(root, key::kHeightMaps);
        for (size_t i = 0; i < maps.size(); ++i) scene.heightMaps.push_back(readHeightMap(asset, maps[i], int(version.get<int64_t>()), "heightMaps[" + std::to_string(i) + "]"));
    }
    for (size_t m = 0; m < arraySize(doc, "materials"); ++m)
        scene.materials.push_back(readMaterial(doc["materials"][m], arraySize(doc, "textures"), scene.heightMaps.size(),
                                               "materials[" + std::to_string(m) + "]"));
    try {
        scene.textures = images::readTextures(doc);
        scene.images = images::decodeMaterialImages(asset, scene.materials, scene.textures, arrayBytes, options);
    } catch (const std::runtime_error& e) {
        bad(e.what());
    }
    addInstances(asset, instances, scene, problems);
    sceneBounds(scene);
    return scene;
}

}  // namespace

LoadResult loadCookedScene(const std::string& path, const LoadOptions& options)
{
    LoadResult result;
    try {
        gltf::LoadOptions gltfOptions;
        gltfOptions.memoryBudget = options.memoryBudget;
        gltfOptions.allowExternalUris = options.allowExternalUris;
        gltfOptions.checkImages = false;  // images::decodeMaterialImages reads and checks what materials sample
        gltf::Asset asset = gltf::loadAsset(path, gltfOptions);
        std::vector<std::string> problems;
        result.scene = loadScene(asset, options, problems);
        for (std::string& problem : sceneProblems(result.scene)) problems.push_back(std::move(problem));
        for (const std::string& problem : problems) result.problems.push_back(path + ": " + problem);
    } catch (const gltf::Error& e) {
        result.problems = {e.message};
        result.unsupported = e.kind == gltf::ErrorKind::Unsupported;
    } catch (const Bad& e) {
        result.problems = {path + ": " + e.message};
    } catch (const std::exception& e) {
        result.problems = {path + ": malformed glTF: " + e.what()};
    }
    result.ok = result.problems.empty();
    if (!result.ok) {
        result.error = result.problems.front();
        if (result.problems.size() > 1) result.error += " (and " + std::to_string(result.problems.size() - 1) + " more problems)";
        result.scene = CookedScene();
    }
    return result;
}

}  // namespace ppom
