// End-to-end cooking through the library: the built-in sample, round trip of unrelated content,
// determinism across thread counts, every GLB prefix rejected, malformed inputs, input features
// (Draco, KHR_mesh_quantization, KHR_texture_transform, per-material maps, missing normals), and
// issue 12's valid inputs: degenerate triangles, primitives passed through, --strict, images never
// decoded, unused buffers, no empty buffer written.
#include <gtest/gtest.h>

#include <cstring>
#include <fstream>

#include <OpenImageIO/imageio.h>
#include <draco/compression/encode.h>
#include <draco/mesh/triangle_soup_mesh_builder.h>

#include <ppom/format.h>

#include "report.h"
#include "sample.h"
#include "test_util.h"

using namespace ppom;
namespace fs = std::filesystem;
using cook::Json;

namespace {

using test::readBytes;
using test::writeBytes;

// A sample input plus a height map in `dir`; returns the settings to cook it.
cook::Settings sampleInput(const test::TempDir& dir, const samples::Mesh& mesh, const std::string& ext = ".glb")
{
    cook::writeAsset(cook::meshAsset(mesh, "stone", {0.5f, 0.5f, 0.5f}), dir.file("in" + ext));
    samples::Height h = samples::bricks(64, 64, 4, 8);
    cook::HeightImage image;
    image.width = h.width, image.height = h.height, image.texels = h.texels;
    cook::saveHeightImagePng(image, dir.file("height.png"));
    cook::Settings s;
    s.input = dir.file("in" + ext);
    s.output = dir.file("out.glb");
    s.heights = {{"", dir.file("height.png")}};
    s.heightScale = 0.1;
    s.heightOffset = -0.05;
    return s;
}

cook::CookResult cookOk(const cook::Settings& s)
{
    cook::CookResult r = cook::cook(s);
    EXPECT_EQ(r.status, cook::Status::Ok) << r.message;
    return r;
}

void expectFailsCleanly(const cook::Settings& s, cook::Status status, const std::string& mentions)
{
    cook::CookResult r = cook::cook(s);
    EXPECT_EQ(r.status, status) << r.message;
    EXPECT_NE(r.message.find(mentions), std::string::npos) << r.message;
    EXPECT_FALSE(fs::exists(s.output)) << "partial output left behind";
    for (const auto& e : fs::directory_iterator(fs::path(s.output).parent_path()))
        EXPECT_EQ(e.path().string().find(".tmp"), std::string::npos) << "temporary left behind: " << e.path();
}

const Json& primitiveExt(const cook::Asset& a, size_t mesh = 0, size_t prim = 0)
{
    return a.doc["meshes"][mesh]["primitives"][prim]["extensions"][format::kExtensionName];
}

TEST(BuiltinSample, CooksBothPaperScenes)
{
    test::TempDir dir;
    cook::Settings s;
    s.output = dir.path().string();
    cook::CookResult r = cook::cookBuiltinSample(s);
    ASSERT_EQ(r.status, cook::Status::Ok) << r.message;
    for (const char* name : {"sphere", "cylinder"}) {
        cook::Asset a = cook::loadAsset(dir.file(std::string(name) + ".glb"), s);
        cook::Geometry g = cook::loadGeometry(a, 0, 0, 0);
        EXPECT_EQ(g.indices.size() / 3, std::string(name) == "sphere" ? 500u : 7000u);
        const Json& ext = primitiveExt(a);
        ASSERT_TRUE(ext.is_object());
        EXPECT_EQ(a.doc["accessors"][ext["extrusion"].get<size_t>()]["count"], g.positions.size());
        EXPECT_TRUE(a.doc["extensions"][format::kExtensionName]["heightMaps"][0]["levels"].size() == 10u);
        EXPECT_EQ(a.doc["extensionsUsed"][0], format::kExtensionName);
        EXPECT_FALSE(a.doc.contains("extensionsRequired"));
    }
}

TEST(RoundTrip, EverythingUnrelatedIsKept)
{
    test::TempDir dir;
    cook::Settings s = sampleInput(dir, samples::uvSphere(25, 11, 1.0f));
    cookOk(s);
    cook::Asset in = cook::loadAsset(s.input, s), out = cook::loadAsset(s.output, s);
    for (const char* key : {"asset", "scene", "scenes", "nodes"}) EXPECT_EQ(in.doc[key], out.doc[key]) << key;
    Json material = out.doc["materials"][0];
    ASSERT_TRUE(material["extensions"].contains(format::kExtensionName));
    material.erase("extensions");
    EXPECT_EQ(material, in.doc["materials"][0]);
    Json primitive = out.doc["meshes"][0]["primitives"][0];
    primitive.erase("extensions");
    EXPECT_EQ(primitive, in.doc["meshes"][0]["primitives"][0]);
    cook::Geometry a = cook::loadGeometry(in, 0, 0, 0), b = cook::loadGeometry(out, 0, 0, 0);
    EXPECT_EQ(a.positions, b.positions);
    EXPECT_EQ(a.normals, b.normals);
    EXPECT_EQ(a.uvs, b.uvs);
    EXPECT_EQ(a.indices, b.indices);
    // The input's accessors keep their indices; the extension's come after them.
    for (size_t i = 0; i < in.doc["accessors"].size(); ++i) EXPECT_EQ(in.doc["accessors"][i], out.doc["accessors"][i]);
}

TEST(RoundTrip, GltfWithBinAndEmbedded)
{
    test::TempDir dir;
    cook::Settings s = sampleInput(dir, samples::cube(1.0f), ".gltf");
    s.output = dir.file("out.gltf");
    cookOk(s);
    EXPECT_TRUE(fs::exists(dir.file("out.bin")));
    cook::Asset a = cook::loadAsset(s.output, s);
    EXPECT_TRUE(primitiveExt(a).is_object());
    s.output = dir.file("embedded.gltf");
    s.embedBuffers = true;
    cookOk(s);
    EXPECT_FALSE(fs::exists(dir.file("embedded.bin")));
    cook::Asset e = cook::loadAsset(s.output, s);
    EXPECT_EQ(cook::loadGeometry(e, 0, 0, 0).positions, cook::loadGeometry(a, 0, 0, 0).positions);
}

TEST(Determinism, ByteIdenticalForOneAndManyThreads)
{
    test::TempDir dir;
    cook::Settings s = sampleInput(dir, samples::cylinder(70, 50, 0.5f, 2.0f));
    s.threads = 1;
    s.output = dir.file("one.glb");
    cookOk(s);
    s.threads = 8;
    s.output = dir.file("many.glb");
    cookOk(s);
    EXPECT_EQ(readBytes(dir.file("one.glb")), readBytes(dir.file("many.glb")));
}

TEST(Malformed, EveryPrefixOfAGlbIsRejectedCleanly)
{
    test::TempDir dir;
    cook::Settings s = sampleInput(dir, samples::uvSphere(12, 6, 1.0f));
    std::vector<uint8_t> whole = readBytes(s.input);
    s.input = dir.file("prefix.glb");
    size_t rejected = 0;
    for (size_t n = 0; n < whole.size(); ++n) {
        writeBytes(s.input, std::vector<uint8_t>(whole.begin(), whole.begin() + std::ptrdiff_t(n)));
        cook::CookResult r = cook::cook(s);
        ASSERT_NE(r.status, cook::Status::Ok) << "prefix of " << n << " bytes accepted";
        ASSERT_NE(r.message.find("prefix.glb"), std::string::npos) << r.message;
        ASSERT_FALSE(fs::exists(s.output));
        ++rejected;
    }
    EXPECT_EQ(rejected, whole.size());
}

// Edits the input's JSON (kept as a .gltf with an external .bin) and expects a clean failure.
void expectEditFails(const std::function<void(Json&)>& edit, const std::string& mentions)
{
    test::TempDir dir;
    cook::Settings s = sampleInput(dir, samples::plane(4, 1.0f), ".gltf");
    Json doc = Json::parse(std::ifstream(s.input));
    edit(doc);
    std::ofstream(s.input) << doc.dump();
    expectFailsCleanly(s, cook::Status::Load, mentions);
}

TEST(Malformed, BrokenJson)
{
    test::TempDir dir;
    cook::Settings s = sampleInput(dir, samples::plane(2, 1.0f), ".gltf");
    std::ofstream(s.input) << "{\"asset\": {\"version\": \"2.0\"}, \"meshes\": [";
    expectFailsCleanly(s, cook::Status::Load, "in.gltf");
}

TEST(Malformed, AccessorOutOfRange)
{
    expectEditFails([](Json& d) { d["meshes"][0]["primitives"][0]["attributes"]["POSITION"] = 99; }, "in.gltf");
}

TEST(Malformed, AccessorPastItsBufferView)
{
    expectEditFails([](Json& d) { d["accessors"][0]["count"] = 100000; }, "in.gltf");
}

TEST(Malformed, IndexOutOfRange)
{
    // Four vertices left for indices up to 24. (This test once read the bytes 0, 0, 0 as 8-bit
    // indices: a degenerate triangle, which now cooks with a warning.)
    expectEditFails([](Json& d) { for (int a : {0, 1, 2}) d["accessors"][a]["count"] = 4; }, "out of range");
}


TEST(Malformed, NaNPosition)
{
    test::TempDir dir;
    samples::Mesh m = samples::plane(2, 1.0f);
    m.positions[4].y = NAN;
    cook::Settings s = sampleInput(dir, m);
    expectFailsCleanly(s, cook::Status::Load, "NaN");
}


TEST(Malformed, MissingAndUnreadableHeightMaps)
{
    test::TempDir dir;
    cook::Settings s = sampleInput(dir, samples::plane(2, 1.0f));
    s.heights = {{"", dir.file("nope.png")}};
    expectFailsCleanly(s, cook::Status::Load, "nope.png");
    std::ofstream(dir.file("text.png")) << "this is not an image";
    s.heights = {{"", dir.file("text.png")}};
    expectFailsCleanly(s, cook::Status::Load, "text.png");
}

TEST(Malformed, MissingInputAndUnknownMaterial)
{
    test::TempDir dir;
    cook::Settings s = sampleInput(dir, samples::plane(2, 1.0f));
    s.heights = {{"granite", dir.file("height.png")}};
    expectFailsCleanly(s, cook::Status::Usage, "granite");
    s.input = dir.file("missing.glb");
    expectFailsCleanly(s, cook::Status::Load, "missing.glb");
}

TEST(Inputs, MissingNormalsAreComputedWithAWarning)
{
    test::TempDir dir;
    cook::Settings s = sampleInput(dir, samples::uvSphere(25, 11, 1.0f), ".gltf");
    Json doc = Json::parse(std::ifstream(s.input));
    doc["meshes"][0]["primitives"][0]["attributes"].erase("NORMAL");
    std::ofstream(s.input) << doc.dump();
    cook::CookResult r = cookOk(s);
    ASSERT_FALSE(r.warnings.empty());
    EXPECT_NE(r.warnings[0].find("no normals"), std::string::npos);
    EXPECT_EQ(r.stats.prisms, 500u);
}

TEST(Inputs, PerMaterialHeightMapsByNameAndIndex)
{
    test::TempDir dir;
    cook::Settings s = sampleInput(dir, samples::plane(4, 1.0f));
    s.heights = {{"stone", dir.file("height.png")}};
    EXPECT_EQ(cookOk(s).stats.primitivesCooked, 1u);
    s.heights = {{"0", dir.file("height.png")}};
    EXPECT_EQ(cookOk(s).stats.primitivesCooked, 1u);
}

TEST(Inputs, TextureTransformOfTheBaseColourIsHonoured)
{
    test::TempDir dir;
    cook::Settings s = sampleInput(dir, samples::plane(4, 1.0f), ".gltf");
    Json doc = Json::parse(std::ifstream(s.input));
    doc["materials"][0]["pbrMetallicRoughness"]["baseColorTexture"] = {
        {"index", 0}, {"extensions", {{"KHR_texture_transform", {{"offset", {0.5, 0.0}}, {"scale", {2.0, 2.0}}}}}}};
    doc["textures"] = {{{"source", 0}}};
    doc["images"] = {{{"uri", "height.png"}}};
    doc["extensionsUsed"] = {"KHR_texture_transform"};
    std::ofstream(s.input) << doc.dump();
    cookOk(s);
    cook::Asset a = cook::loadAsset(s.output, s);
    const Json& ext = a.doc["materials"][0]["extensions"][format::kExtensionName];
    EXPECT_EQ(ext["uvTransform"]["scale"][0], 2.0);
    EXPECT_EQ(ext["uvTransform"]["offset"][0], 0.5);
    // The GLB carries the external image inside its BIN chunk now.
    EXPECT_TRUE(a.doc["images"][0].contains("bufferView"));
}

TEST(Inputs, QuantizedMeshes)
{
    test::TempDir dir;
    cook::Settings s = sampleInput(dir, samples::plane(4, 1.0f), ".gltf");
    // Rewrite positions as non-normalized SHORT and UVs as normalized USHORT (KHR_mesh_quantization).
    samples::Mesh m = samples::plane(4, 1.0f);
    Json doc = Json::parse(std::ifstream(s.input));
    std::vector<int16_t> pos;
    std::vector<uint16_t> uv;
    for (auto& p : m.positions) pos.insert(pos.end(), {int16_t(p.x * 100), int16_t(p.y * 100), int16_t(p.z * 100), 0});
    for (auto& t : m.uvs) uv.insert(uv.end(), {uint16_t(t.x * 65535), uint16_t(t.y * 65535)});
    std::vector<uint8_t> bin = readBytes(dir.file("in.bin"));
    size_t posAt = bin.size();
    bin.insert(bin.end(), reinterpret_cast<uint8_t*>(pos.data()), reinterpret_cast<uint8_t*>(pos.data() + pos.size()));
    size_t uvAt = bin.size();
    bin.insert(bin.end(), reinterpret_cast<uint8_t*>(uv.data()), reinterpret_cast<uint8_t*>(uv.data() + uv.size()));
    writeBytes(dir.file("in.bin"), bin);
    doc["buffers"][0]["byteLength"] = bin.size();
    doc["bufferViews"].push_back({{"buffer", 0}, {"byteOffset", posAt}, {"byteLength", pos.size() * 2}, {"byteStride", 8}});
    doc["bufferViews"].push_back({{"buffer", 0}, {"byteOffset", uvAt}, {"byteLength", uv.size() * 2}});
    doc["accessors"][0] = {{"bufferView", 4}, {"componentType", 5122}, {"count", m.positions.size()}, {"type", "VEC3"},
                           {"min", {-100, 0, -100}}, {"max", {100, 0, 100}}};
    doc["accessors"][2] = {{"bufferView", 5}, {"componentType", 5123}, {"normalized", true}, {"count", m.uvs.size()}, {"type", "VEC2"}};
    doc["extensionsUsed"] = {"KHR_mesh_quantization"};
    doc["extensionsRequired"] = {"KHR_mesh_quantization"};
    std::ofstream(s.input) << doc.dump();
    cook::CookResult r = cookOk(s);
    EXPECT_EQ(r.stats.prisms, 32u);
    cook::Asset a = cook::loadAsset(s.output, s);
    cook::Geometry g = cook::loadGeometry(a, 0, 0, 0);
    EXPECT_EQ(g.positions[0], glm::vec3(-100, 0, -100));
    EXPECT_NEAR(g.uvs.back().x, 1.0f, 1e-4f);
    EXPECT_EQ(a.doc["extensionsRequired"][0], "KHR_mesh_quantization");
}

// Encodes the sample as a KHR_draco_mesh_compression primitive.
void writeDracoInput(const samples::Mesh& m, const std::string& path)
{
    draco::TriangleSoupMeshBuilder builder;
    const int faces = int(m.indices.size() / 3);
    builder.Start(faces);
    int pos = builder.AddAttribute(draco::GeometryAttribute::POSITION, 3, draco::DT_FLOAT32);
    int nrm = builder.AddAttribute(draco::GeometryAttribute::NORMAL, 3, draco::DT_FLOAT32);
    int tex = builder.AddAttribute(draco::GeometryAttribute::TEX_COORD, 2, draco::DT_FLOAT32);
    for (int f = 0; f < faces; ++f) {
        uint32_t i0 = m.indices[size_t(f) * 3], i1 = m.indices[size_t(f) * 3 + 1], i2 = m.indices[size_t(f) * 3 + 2];
        draco::FaceIndex fi(f);
        builder.SetAttributeValuesForFace(pos, fi, &m.positions[i0], &m.positions[i1], &m.positions[i2]);
        builder.SetAttributeValuesForFace(nrm, fi, &m.normals[i0], &m.normals[i1], &m.normals[i2]);
        builder.SetAttributeValuesForFace(tex, fi, &m.uvs[i0], &m.uvs[i1], &m.uvs[i2]);
    }
    std::unique_ptr<draco::Mesh> mesh = builder.Finalize();
    draco::Encoder encoder;
    encoder.SetAttributeQuantization(draco::GeometryAttribute::POSITION, 14);
    draco::EncoderBuffer buffer;
    ASSERT_TRUE(encoder.EncodeMeshToBuffer(*mesh, &buffer).ok());
    cook::Asset asset;
    asset.buffers.push_back(std::vector<uint8_t>(buffer.data(), buffer.data() + buffer.size()));
    size_t points = mesh->num_points();
    auto attrId = [&](int a) { return mesh->attribute(a)->unique_id(); };
    asset.doc = {{"asset", {{"version", "2.0"}}},
                 {"scenes", {{{"nodes", {0}}}}},
                 {"nodes", {{{"mesh", 0}}}},
                 {"meshes", {{{"primitives", {{{"attributes", {{"POSITION", 0}, {"NORMAL", 1}, {"TEXCOORD_0", 2}}}, {"indices", 3},
                                               {"extensions", {{"KHR_draco_mesh_compression", {{"bufferView", 0},
                                                 {"attributes", {{"POSITION", attrId(pos)}, {"NORMAL", attrId(nrm)}, {"TEXCOORD_0", attrId(tex)}}}}}}}}}}}}},
                 {"accessors", {{{"componentType", 5126}, {"count", points}, {"type", "VEC3"}, {"min", {-1, -1, -1}}, {"max", {1, 1, 1}}},
                                {{"componentType", 5126}, {"count", points}, {"type", "VEC3"}},
                                {{"componentType", 5126}, {"count", points}, {"type", "VEC2"}},
                                {{"componentType", 5125}, {"count", faces * 3}, {"type", "SCALAR"}}}},
                 {"bufferViews", {{{"buffer", 0}, {"byteLength", buffer.size()}}}},
                 {"extensionsUsed", {"KHR_draco_mesh_compression"}},
                 {"extensionsRequired", {"KHR_draco_mesh_compression"}}};
    cook::writeAsset(asset, path);
}

TEST(Inputs, DracoCompressedMeshes)
{
    test::TempDir dir;
    samples::Mesh m = samples::uvSphere(25, 11, 1.0f);
    cook::Settings s = sampleInput(dir, m);
    writeDracoInput(m, dir.file("draco.glb"));
    s.input = dir.file("draco.glb");
    cook::CookResult r = cookOk(s);
    EXPECT_EQ(r.stats.prisms, 500u);
    cook::Asset a = cook::loadAsset(s.output, s);
    EXPECT_TRUE(a.doc["meshes"][0]["primitives"][0]["extensions"].contains("KHR_draco_mesh_compression"));
    cook::Geometry g = cook::loadGeometry(a, 0, 0, 0);
    EXPECT_EQ(g.indices.size(), 1500u);
    const Json& ext = primitiveExt(a);
    EXPECT_EQ(a.doc["accessors"][ext["extrusion"].get<size_t>()]["count"], g.positions.size());
}

TEST(Outputs, DepfileAndReport)
{
    test::TempDir dir;
    cook::Settings s = sampleInput(dir, samples::plane(4, 1.0f));
    s.depfilePath = dir.file("out.d");
    s.reportPath = dir.file("report.json");
    cookOk(s);
    std::string dep((std::istreambuf_iterator<char>(std::ifstream(s.depfilePath).rdbuf())), {});
    EXPECT_EQ(dep.rfind(s.output + ":", 0), 0u) << dep;
    EXPECT_NE(dep.find("height.png"), std::string::npos);
    EXPECT_NE(dep.find("in.glb"), std::string::npos);
    Json report = Json::parse(std::ifstream(s.reportPath));
    EXPECT_EQ(report["prisms"], 32);
    EXPECT_EQ(report["bytesPrismStreams"], 32 * format::kBytesPerPrism);
    EXPECT_TRUE(report["secondsPerStage"].contains("shell"));
}

TEST(Outputs, RefusesToCookTwice)
{
    test::TempDir dir;
    cook::Settings s = sampleInput(dir, samples::plane(2, 1.0f));
    cookOk(s);
    s.input = s.output;
    s.output = dir.file("again.glb");
    expectFailsCleanly(s, cook::Status::Unsupported, "already cooked");
}

}  // namespace

namespace {

TEST(Outputs, DracoOutputRoundTripsLosslessly)
{
    test::TempDir dir;
    cook::Settings s = sampleInput(dir, samples::cylinder(70, 50, 0.5f, 2.0f));
    cookOk(s);
    cook::Settings d = s;
    d.output = dir.file("draco.glb");
    d.dracoOutput = true;
    cookOk(d);
    EXPECT_LT(fs::file_size(d.output), fs::file_size(s.output));
    cook::Asset plain = cook::loadAsset(s.output, s), compressed = cook::loadAsset(d.output, d);
    EXPECT_TRUE(compressed.doc["meshes"][0]["primitives"][0]["extensions"].contains("KHR_draco_mesh_compression"));
    EXPECT_EQ(compressed.doc["extensionsRequired"][0], "KHR_draco_mesh_compression");
    cook::Geometry a = cook::loadGeometry(plain, 0, 0, 0), b = cook::loadGeometry(compressed, 0, 0, 0);
    EXPECT_EQ(a.positions, b.positions);
    EXPECT_EQ(a.normals, b.normals);
    EXPECT_EQ(a.uvs, b.uvs);
    EXPECT_EQ(a.indices, b.indices);
    // The shell streams are the same bytes: read both extrusion accessors.
    auto extrusionOf = [](const cook::Asset& asset) {
        int64_t i = asset.doc["meshes"][0]["primitives"][0]["extensions"][format::kExtensionName]["extrusion"];
        return cook::readAccessorValues(asset, i, 3);
    };
    EXPECT_EQ(extrusionOf(plain), extrusionOf(compressed));
    // And the Draco file itself cooks again from its decoded mesh to the same shell (input side).
    cook::Settings again = s;
    again.input = dir.file("in-draco.glb");
    cook::Settings encodeOnly = s;
    encodeOnly.dracoOutput = true;
    encodeOnly.heights.clear();
    encodeOnly.output = again.input;
    cook::CookResult r = cook::cook(encodeOnly);
    ASSERT_EQ(r.status, cook::Status::Ok) << r.message;
    again.output = dir.file("again.glb");
    cookOk(again);
    EXPECT_EQ(extrusionOf(cook::loadAsset(again.output, again)), extrusionOf(plain));
}

}  // namespace

namespace {

// Regression: a primitive whose triangles are all flat once got an extension object with
// zero-count accessors (invalid glTF). It must pass through untouched.
TEST(Regression, AllFlatPrimitivePassesThrough)
{
    test::TempDir dir;
    cook::Settings s = sampleInput(dir, samples::plane(4, 1.0f));
    cook::HeightImage zero;
    zero.width = zero.height = 8;
    zero.texels.assign(64, 0);
    cook::saveHeightImagePng(zero, dir.file("zero.png"));
    s.heights = {{"", dir.file("zero.png")}};
    s.heightOffset = 0.0;
    cook::CookResult r = cookOk(s);
    EXPECT_EQ(r.stats.prisms, 0u);
    EXPECT_EQ(r.stats.flatTriangles, 32u);
    cook::Asset a = cook::loadAsset(s.output, s);
    EXPECT_FALSE(a.doc["meshes"][0]["primitives"][0].contains("extensions"));
    EXPECT_FALSE(a.doc.contains("extensionsUsed"));
}

// Regression: an 8-bit mid-grey map with offset -scale/2 sits exactly half a step from zero;
// whether it counted as flat depended on rounding of the scale.
TEST(Regression, EightBitMidGreyIsFlatForAnyScale)
{
    test::TempDir dir;
    cook::Settings s = sampleInput(dir, samples::plane(4, 1.0f));
    std::vector<uint8_t> grey(64, 128);
    auto out = OIIO::ImageOutput::create(dir.file("grey.png"));
    ASSERT_TRUE(out && out->open(dir.file("grey.png"), OIIO::ImageSpec(8, 8, 1, OIIO::TypeDesc::UINT8)));
    ASSERT_TRUE(out->write_image(OIIO::TypeDesc::UINT8, grey.data()) && out->close());
    s.heights = {{"", dir.file("grey.png")}};
    for (double scale : {0.05, 0.08, 0.1, 0.3, 1.0}) {
        s.heightScale = scale;
        s.heightOffset = -scale / 2;
        cook::CookResult r = cookOk(s);
        EXPECT_EQ(r.stats.flatTriangles, 32u) << "scale " << scale;
    }
}

}  // namespace

namespace {

// Several scenes, nodes, meshes, primitives and materials; one primitive without a material and
// one that is not a triangle list.
TEST(Inputs, SeveralMeshesMaterialsAndPrimitives)
{
    test::TempDir dir;
    cook::Settings s = sampleInput(dir, samples::plane(4, 1.0f), ".gltf");
    Json doc = Json::parse(std::ifstream(s.input));
    Json primitive = doc["meshes"][0]["primitives"][0];
    doc["materials"].push_back({{"name", "moss"}});
    Json second = primitive, bare = primitive, points = primitive;
    second["material"] = 1;
    bare.erase("material");
    points["mode"] = 0;
    doc["meshes"].push_back({{"primitives", {second, bare, points}}});
    doc["nodes"].push_back({{"mesh", 1}, {"extras", {{"keep", "me"}}}});
    doc["scenes"].push_back({{"nodes", {1}}});
    std::ofstream(s.input) << doc.dump();

    s.heights = {{"moss", dir.file("height.png")}};
    cook::CookResult r = cookOk(s);
    EXPECT_EQ(r.stats.primitivesCooked, 1u);
    cook::Asset a = cook::loadAsset(s.output, s);
    EXPECT_FALSE(a.doc["meshes"][0]["primitives"][0].contains("extensions"));
    EXPECT_TRUE(primitiveExt(a, 1, 0).is_object());
    EXPECT_FALSE(a.doc["meshes"][1]["primitives"][1].contains("extensions"));
    EXPECT_EQ(a.doc["nodes"][1]["extras"]["keep"], "me");
    EXPECT_EQ(a.doc["scenes"].size(), 2u);
    EXPECT_TRUE(a.doc["materials"][1]["extensions"].contains(format::kExtensionName));
    EXPECT_FALSE(a.doc["materials"][0].contains("extensions"));

    // A catch-all binding reaches the primitive without a material through an explicit default
    // material, and warns about the point primitive.
    s.heights = {{"", dir.file("height.png")}};
    r = cookOk(s);
    EXPECT_EQ(r.stats.primitivesCooked, 3u);
    bool warned = false;
    for (const auto& w : r.warnings) warned |= w.find("not a triangle list") != std::string::npos;
    EXPECT_TRUE(warned);
    a = cook::loadAsset(s.output, s);
    EXPECT_EQ(a.doc["meshes"][1]["primitives"][1]["material"], 2);
    EXPECT_EQ(a.doc["materials"][2].size(), 1u);  // only the extension: the glTF default material
}

}  // namespace

namespace {

TEST(Malformed, UrisLeavingTheInputFolderAreRefusedUnlessAllowed)
{
    test::TempDir dir;
    cook::Settings s = sampleInput(dir, samples::plane(2, 1.0f), ".gltf");
    fs::create_directories(dir.file("sub"));
    Json doc = Json::parse(std::ifstream(s.input));
    doc["buffers"][0]["uri"] = "../in.bin";
    std::ofstream(dir.file("sub/in.gltf")) << doc.dump();
    s.input = dir.file("sub/in.gltf");
    expectFailsCleanly(s, cook::Status::Load, "leaves the input's folder");
    s.allowExternalUris = true;
    cookOk(s);
}

TEST(Malformed, DeclaredSizesOverTheMemoryBudgetAreRefused)
{
    test::TempDir dir;
    cook::Settings s = sampleInput(dir, samples::plane(8, 1.0f));
    s.memoryBudget = 4096;  // bytes: smaller than the input file
    expectFailsCleanly(s, cook::Status::Load, "memory budget");
}

}  // namespace

// ---- issue 12: valid glTF the cooker refused, and outputs that were invalid ----------------------
namespace {

bool anyMentions(const std::vector<std::string>& lines, const std::string& text)
{
    for (const auto& line : lines)
        if (line.find(text) != std::string::npos) return true;
    return false;
}

// Writes `doc` as the input .gltf of `s` (beside the in.bin sampleInput wrote).
void rewriteInput(const cook::Settings& s, const Json& doc) { std::ofstream(s.input) << doc.dump(); }

TEST(Inputs, DegenerateTrianglesGetNoPrismWithAWarning)
{
    test::TempDir dir;
    samples::Mesh m = samples::plane(2, 1.0f);
    m.indices.insert(m.indices.end(), {1, 1, 2});
    cook::Settings s = sampleInput(dir, m);
    cook::CookResult r = cookOk(s);
    EXPECT_EQ(r.stats.degenerateTriangles, 1u);
    EXPECT_EQ(r.stats.prisms, 8u);
    EXPECT_TRUE(anyMentions(r.warnings, "1 degenerate triangles")) << ::testing::PrintToString(r.warnings);
    EXPECT_TRUE(anyMentions(r.warnings, "in.glb: mesh 0 primitive 0"));
}

TEST(Inputs, PrimitivesWithoutTheirUvSetOrPositionPassThroughWithAWarning)
{
    test::TempDir dir;
    cook::Settings s = sampleInput(dir, samples::plane(4, 1.0f), ".gltf");
    Json doc = Json::parse(std::ifstream(s.input));
    Json noUv = doc["meshes"][0]["primitives"][0], noPosition = noUv;
    noUv["attributes"].erase("TEXCOORD_0");
    noPosition["attributes"].erase("POSITION");
    doc["meshes"][0]["primitives"].push_back(noUv);
    doc["meshes"][0]["primitives"].push_back(noPosition);
    rewriteInput(s, doc);
    cook::CookResult r = cookOk(s);
    EXPECT_EQ(r.stats.primitivesCooked, 1u);
    EXPECT_EQ(r.stats.primitivesPassedThrough, 2u);
    EXPECT_TRUE(anyMentions(r.warnings, "primitive 1: has no TEXCOORD_0")) << ::testing::PrintToString(r.warnings);
    EXPECT_TRUE(anyMentions(r.warnings, "primitive 2: has no POSITION"));
    cook::Asset out = cook::loadAsset(s.output, s);
    EXPECT_EQ(out.doc["meshes"][0]["primitives"][1], noUv);
    EXPECT_EQ(out.doc["meshes"][0]["primitives"][2], noPosition);
}

TEST(Strict, EveryWarningIsAnErrorAndNothingIsWritten)
{
    test::TempDir dir;
    samples::Mesh m = samples::plane(2, 1.0f);
    m.indices.insert(m.indices.end(), {1, 1, 2});
    cook::Settings s = sampleInput(dir, m);
    s.strict = true;
    expectFailsCleanly(s, cook::Status::Unsupported, "--strict: 1 warning count as errors");
    s.reportPath = dir.file("report.json");  // written for a failed cook by cookAndReport (the CLI's path)
    EXPECT_EQ(cook::cookAndReport(s).status, cook::Status::Unsupported);
    EXPECT_FALSE(fs::exists(s.output));
    Json report = Json::parse(std::ifstream(dir.file("report.json")));
    EXPECT_EQ(report["status"], int(cook::Status::Unsupported));
    EXPECT_EQ(report["warnings"].size(), 1u);
    // Without a warning --strict changes nothing.
    cook::Settings clean = sampleInput(dir, samples::plane(2, 1.0f));
    clean.strict = true;
    EXPECT_TRUE(cookOk(clean).warnings.empty());
}

// Regression: an input without binary data was written with "buffers": [{"byteLength": 0}].
TEST(Regression, NoBufferWithoutBinaryData)
{
    test::TempDir dir;
    cook::Settings s = sampleInput(dir, samples::plane(2, 1.0f));
    std::ofstream(dir.file("empty.gltf")) << R"({"asset": {"version": "2.0"}, "nodes": [{"name": "n"}], "scenes": [{"nodes": [0]}]})";
    s.input = dir.file("empty.gltf");
    for (const char* name : {"empty.glb", "empty-out.gltf"}) {
        s.output = dir.file(name);
        cook::CookResult r = cookOk(s);
        EXPECT_TRUE(anyMentions(r.warnings, "no primitive got a prism shell"));
        cook::Asset a = cook::loadAsset(s.output, s);
        EXPECT_FALSE(a.doc.contains("buffers")) << name;
        EXPECT_FALSE(a.doc.contains("bufferViews")) << name;
    }
    // A GLB of JSON only: header and one chunk, no BIN chunk.
    std::vector<uint8_t> glb = readBytes(dir.file("empty.glb"));
    uint32_t jsonLength;
    std::memcpy(&jsonLength, glb.data() + 12, 4);
    EXPECT_EQ(glb.size(), 20u + jsonLength);
}

// Regression: external images into a GLB whose input had no bufferViews: adding the first one
// moved the images array, and the image's bufferView index was written into a bufferView object.
TEST(Regression, ExternalImagesIntoAGlbWithoutBufferViewsInTheInput)
{
    test::TempDir dir;
    cook::Settings s = sampleInput(dir, samples::plane(2, 1.0f));
    std::vector<uint8_t> png = readBytes(dir.file("height.png"));
    std::ofstream(dir.file("images.gltf")) << R"({"asset": {"version": "2.0"}, "images": [{"uri": "height.png"},
        {"uri": "height.png"}], "textures": [{"source": 0}, {"source": 1}], "materials": [{}]})";
    s.input = dir.file("images.gltf");
    s.output = dir.file("images.glb");
    cookOk(s);
    cook::Asset a = cook::loadAsset(s.output, s);
    ASSERT_EQ(a.doc["images"].size(), 2u);
    ASSERT_EQ(a.doc["bufferViews"].size(), 2u);
    for (size_t i = 0; i < 2; ++i) {
        const Json& image = a.doc["images"][i];
        EXPECT_FALSE(image.contains("uri"));
        EXPECT_EQ(image["mimeType"], "image/png");
        ASSERT_TRUE(image.contains("bufferView"));
        EXPECT_FALSE(a.doc["bufferViews"][i].contains("bufferView"));
        gltf::BufferViewBytes bytes = gltf::bufferViewBytes(a, image["bufferView"].get<int64_t>());
        EXPECT_EQ(std::vector<uint8_t>(bytes.data, bytes.data + bytes.length), png);
    }
}

TEST(Inputs, ImagesAreNeverDecoded)
{
    test::TempDir dir;
    cook::Settings s = sampleInput(dir, samples::plane(2, 1.0f), ".gltf");
    test::writeBytes(dir.file("mystery.img"), std::vector<uint8_t>(64, 7));
    Json doc = Json::parse(std::ifstream(s.input));
    // The smallest lossless WebP: tinygltf reads data URIs of media types it does not list as files.
    doc["images"] = {{{"uri", "data:image/webp;base64,UklGRhoAAABXRUJQVlA4TA0AAAAvAAAAEAcQERGIiP4HAA=="}},
                     {{"uri", "mystery.img"}}};
    rewriteInput(s, doc);
    s.output = dir.file("out.gltf");
    cook::CookResult r = cookOk(s);
    EXPECT_TRUE(anyMentions(r.warnings, "image 1: not a PNG, JPEG, WebP or KTX2 image")) << ::testing::PrintToString(r.warnings);
    cook::Asset a = cook::loadAsset(s.output, s);
    EXPECT_EQ(a.doc["images"][0], doc["images"][0]);
    EXPECT_EQ(a.doc["images"][1]["uri"], "mystery.img");
    // Into a GLB the WebP becomes a bufferView; the unknown file keeps its URI (it has no true mimeType).
    s.output = dir.file("out.glb");
    cookOk(s);
    cook::Asset g = cook::loadAsset(s.output, s);
    EXPECT_EQ(g.doc["images"][0]["mimeType"], "image/webp");
    EXPECT_TRUE(g.doc["images"][0].contains("bufferView"));
    EXPECT_EQ(g.doc["images"][1]["uri"], "mystery.img");
}

TEST(Inputs, UnusedBuffersWithoutUriAreNotRead)
{
    test::TempDir dir;
    cook::Settings s = sampleInput(dir, samples::plane(2, 1.0f), ".gltf");
    Json doc = Json::parse(std::ifstream(s.input));
    doc["buffers"].push_back({{"byteLength", 16}});
    rewriteInput(s, doc);
    cookOk(s);
    EXPECT_EQ(cook::loadAsset(s.output, s).doc["buffers"].size(), 1u);
}

// Valid glTF (four of the glTF-Validator's samples): a used buffer without uri holds no bytes. What
// reads it passes through with a warning; the buffer and its views are carried as they are.
TEST(Inputs, UsedBuffersWithoutUriPassThrough)
{
    test::TempDir dir;
    cook::Settings s = sampleInput(dir, samples::plane(2, 1.0f), ".gltf");
    Json doc = Json::parse(std::ifstream(s.input));
    doc["buffers"].push_back({{"byteLength", 48}});
    doc["bufferViews"].push_back({{"buffer", 1}, {"byteOffset", 0}, {"byteLength", 48}});
    doc["accessors"].push_back({{"bufferView", doc["bufferViews"].size() - 1}, {"componentType", 5126}, {"count", 4}, {"type", "VEC3"}});
    rewriteInput(s, doc);
    s.output = dir.file("out.glb");
    cook::CookResult r = cookOk(s);
    EXPECT_TRUE(anyMentions(r.warnings, "in.gltf: buffer 1 has no uri, so its bytes are not in the file"))
        << ::testing::PrintToString(r.warnings);
    EXPECT_GT(r.stats.prisms, 0u);
    cook::Asset out = cook::loadAsset(s.output, s);
    ASSERT_EQ(out.doc["buffers"].size(), 2u);
    EXPECT_EQ(out.doc["buffers"][1], Json({{"byteLength", 48}}));
    EXPECT_EQ(out.doc["bufferViews"][out.doc["accessors"][doc["accessors"].size() - 1]["bufferView"].get<size_t>()]["buffer"], 1);
}

}  // namespace

namespace {

// --meshopt is lossless: every bufferView of the compressed output decodes to the bytes of the same
// view in the plain output, and the views it compressed are what the spec calls required data.
TEST(Meshopt, OutputDecodesToThePlainOutputByteForByte)
{
    test::TempDir dir;
    cook::Settings s = sampleInput(dir, samples::uvSphere(24, 12, 1.0f));
    cookOk(s);
    s.meshoptOutput = true;
    s.output = dir.file("meshopt.glb");
    cook::CookResult r = cookOk(s);
    EXPECT_LT(fs::file_size(s.output), fs::file_size(dir.file("out.glb")));

    std::vector<uint8_t> glb = readBytes(s.output);
    uint32_t jsonLength;
    std::memcpy(&jsonLength, glb.data() + 12, 4);
    Json raw = Json::parse(glb.begin() + 20, glb.begin() + 20 + jsonLength);
    EXPECT_NE(std::find(raw["extensionsRequired"].begin(), raw["extensionsRequired"].end(), "EXT_meshopt_compression"),
              raw["extensionsRequired"].end());
    size_t compressed = 0;
    for (const Json& view : raw["bufferViews"])
        if (view.contains("extensions") && view["extensions"].contains("EXT_meshopt_compression")) {
            const Json& ext = view["extensions"]["EXT_meshopt_compression"];
            EXPECT_TRUE(ext.value("filter", "NONE") == "NONE");  // no lossy filter on anything
            EXPECT_EQ(ext["count"].get<size_t>() * ext["byteStride"].get<size_t>(), view["byteLength"].get<size_t>());
            ++compressed;
        }
    EXPECT_GT(compressed, 5u);  // base attributes and indices, the shell's streams, the levels

    cook::Asset plain = cook::loadAsset(dir.file("out.glb"), s), decoded = cook::loadAsset(s.output, s);
    ASSERT_EQ(plain.doc["bufferViews"].size(), decoded.doc["bufferViews"].size());
    for (size_t i = 0; i < plain.doc["bufferViews"].size(); ++i) {
        gltf::BufferViewBytes a = gltf::bufferViewBytes(plain, int64_t(i)), b = gltf::bufferViewBytes(decoded, int64_t(i));
        ASSERT_EQ(a.length, b.length) << "view " << i;
        EXPECT_EQ(std::memcmp(a.data, b.data, a.length), 0) << "view " << i;
    }
    // The report gives bytes before and after per stream; before sums to the plain file's views.
    uint64_t before = 0, after = 0;
    for (const cook::MeshoptStream& m : r.stats.meshopt) before += m.bytesBefore, after += m.bytesAfter;
    EXPECT_LT(after, before);
    EXPECT_TRUE(std::any_of(r.stats.meshopt.begin(), r.stats.meshopt.end(),
                            [](const cook::MeshoptStream& m) { return m.name == "shell height levels" && m.viewsCompressed > 0; }));
}

TEST(Meshopt, RefusedWithDraco)
{
    test::TempDir dir;
    cook::Settings s = sampleInput(dir, samples::plane(2, 1.0f));
    s.meshoptOutput = true;
    s.dracoOutput = true;
    expectFailsCleanly(s, cook::Status::Usage, "--meshopt");
}

}  // namespace
