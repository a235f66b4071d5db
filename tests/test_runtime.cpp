// The runtime loader on cooked files and on corrupted ones: every inconsistency in the extension
// data is an error value naming the file, never a crash or an out-of-bounds read.
#include <gtest/gtest.h>

#include <algorithm>
#include <cstring>
#include <fstream>

#include <OpenImageIO/imageio.h>

#include <ppom/format.h>
#include <ppom/runtime.h>

#include "cook.h"
#include "test_util.h"

using namespace ppom;
using cook::Json;

namespace {

using test::readBytes;
using test::writeBytes;

// The built-in sphere cooked as .gltf + .bin, so tests can edit JSON and binary separately.
struct CookedSphere {
    test::TempDir dir;
    std::string gltf, bin;
    Json doc;
    CookedSphere()
    {
        cook::Settings s;
        s.output = dir.file("sample");
        EXPECT_EQ(cook::cookBuiltinSample(s).status, cook::Status::Ok);
        cook::Settings c;
        c.input = dir.file("sample/sphere.source.glb");
        c.output = gltf = dir.file("sphere.gltf");
        c.heights = {{"", dir.file("sample/bricks.png")}};
        c.heightScale = 0.08;
        c.heightOffset = -0.04;
        EXPECT_EQ(cook::cook(c).status, cook::Status::Ok);
        bin = dir.file("sphere.bin");
        doc = Json::parse(std::ifstream(gltf));
    }
    Json& ext() { return doc["meshes"][0]["primitives"][0]["extensions"][format::kExtensionName]; }
    void saveJson() { std::ofstream(gltf) << doc.dump(); }
    // Byte offset in the .bin of element `i` of accessor `a`.
    size_t offsetOf(int64_t a, size_t i, size_t elementSize)
    {
        const Json& accessor = doc["accessors"][size_t(a)];
        const Json& view = doc["bufferViews"][accessor["bufferView"].get<size_t>()];
        return view.value("byteOffset", size_t(0)) + accessor.value("byteOffset", size_t(0)) + i * elementSize;
    }
};

void expectRejected(const std::string& path, const std::string& mentions)
{
    LoadResult r = loadCookedScene(path);
    EXPECT_FALSE(r.ok);
    EXPECT_NE(r.error.find(path), std::string::npos) << r.error;
    EXPECT_NE(r.error.find(mentions), std::string::npos) << r.error;
    EXPECT_TRUE(r.scene.primitives.empty());
}

TEST(Runtime, LoadsTheCookedSampleWithEveryStream)
{
    CookedSphere s;
    LoadResult r = loadCookedScene(s.gltf);
    ASSERT_TRUE(r.ok) << r.error;
    ASSERT_EQ(r.scene.primitives.size(), 1u);
    const Primitive& p = r.scene.primitives[0];
    EXPECT_EQ(p.triangleCount(), 500u);
    EXPECT_EQ(p.prismCount(), 500u);
    EXPECT_EQ(p.extrusion.size(), p.positions.size());
    ASSERT_EQ(r.scene.heightMaps.size(), 1u);
    EXPECT_EQ(r.scene.heightMaps[0].levels.size(), 10u);
    EXPECT_EQ(r.scene.heightMaps[0].levels.back().width, 1u);
    EXPECT_FLOAT_EQ(r.scene.materials[0].heightScale, 0.08f);
    EXPECT_EQ(validateScene(r.scene), "");
    // A plain glTF (the uncooked input) loads too, without prisms.
    LoadResult plain = loadCookedScene(s.dir.file("sample/sphere.source.glb"));
    ASSERT_TRUE(plain.ok) << plain.error;
    EXPECT_EQ(plain.scene.primitives[0].prismCount(), 0u);
}

TEST(Runtime, RejectsCorruptedJson)
{
    struct Case {
        const char* name;
        std::function<void(CookedSphere&)> corrupt;
        const char* mentions;
    };
    std::vector<Case> cases = {
        {"height map index", [](CookedSphere& s) { s.doc["materials"][0]["extensions"][format::kExtensionName]["heightMap"] = 7; }, "heightMap"},
        {"version", [](CookedSphere& s) { s.doc["extensions"][format::kExtensionName]["version"] = 99; }, "version"},
        {"level size", [](CookedSphere& s) {
             Json& levels = s.doc["extensions"][format::kExtensionName]["heightMaps"][0]["levels"];
             std::swap(levels[0], levels[1]);
         }, "level 0"},
        {"chain end", [](CookedSphere& s) { s.doc["extensions"][format::kExtensionName]["heightMaps"][0]["levels"].erase(9); }, "1x1"},
        {"format", [](CookedSphere& s) { s.doc["extensions"][format::kExtensionName]["heightMaps"][0]["format"] = "R8"; }, "R16_UNORM"},
        {"stream type", [](CookedSphere& s) { s.ext()["prismTriangles"] = s.ext()["heightBounds"]; }, "wrong accessor type"},
        {"stream index", [](CookedSphere& s) { s.ext()["neighbors"] = 9999; }, "neighbors"},
        {"extrusion count", [](CookedSphere& s) { s.doc["accessors"][s.ext()["extrusion"].get<size_t>()]["count"] = 10; }, "extrusion"},
        {"stream counts", [](CookedSphere& s) { s.doc["accessors"][s.ext()["slabDiagonals"].get<size_t>()]["count"] = 499; }, "count"},
        {"accessor past view", [](CookedSphere& s) { s.doc["accessors"][s.ext()["neighbors"].get<size_t>()]["count"] = 100000; }, "past the end"},
        {"no height map", [](CookedSphere& s) { s.doc["materials"][0]["extensions"].erase(format::kExtensionName); }, "no height map"},
    };
    for (const Case& c : cases) {
        CookedSphere s;
        c.corrupt(s);
        s.saveJson();
        SCOPED_TRACE(c.name);
        expectRejected(s.gltf, c.mentions);
    }
}

TEST(Runtime, RejectsCorruptedStreams)
{
    struct Case {
        const char* name;
        const char* stream;
        size_t element, elementSize;
        uint32_t value;
        int bytes;
        const char* mentions;
    };
    std::vector<Case> cases = {
        {"triangle out of range", "prismTriangles", 3, 4, 0x00FFFFFFu, 4, "prism triangle out of range"},
        {"triangles not ascending", "prismTriangles", 10, 4, 2u, 4, "not ascending"},
        {"bounds lo > hi", "heightBounds", 5, 4, 0x0000FFFFu, 4, "lo > hi"},
        {"diagonal bits", "slabDiagonals", 7, 1, 0xFFu, 1, "diagonal bits"},
        {"neighbour out of range", "neighbors", 12, 4, format::packNeighbor(4000, 1), 4, "neighbor link"},
        {"neighbour asymmetric", "neighbors", 12, 4, format::packNeighbor(0, 0), 4, "not symmetric"},
        {"neighbour garbage", "neighbors", 13, 4, 0xFFFFFFFCu, 4, "neither a link nor a sentinel"},
    };
    for (const Case& c : cases) {
        CookedSphere s;
        std::vector<uint8_t> bin = readBytes(s.bin);
        size_t at = s.offsetOf(s.ext()[c.stream].get<int64_t>(), c.element, c.elementSize);
        std::memcpy(bin.data() + at, &c.value, size_t(c.bytes));
        writeBytes(s.bin, bin);
        SCOPED_TRACE(c.name);
        expectRejected(s.gltf, c.mentions);
    }
}

TEST(Runtime, NamesEveryProblemNotOnlyTheFirst)
{
    CookedSphere s;
    s.doc["accessors"][s.ext()["slabDiagonals"].get<size_t>()]["count"] = 499;
    s.saveJson();
    std::vector<uint8_t> bin = readBytes(s.bin);
    const uint32_t badTriangle = 0x00FFFFFFu, invertedBounds = 0x0000FFFFu;
    std::memcpy(bin.data() + s.offsetOf(s.ext()["prismTriangles"].get<int64_t>(), 3, 4), &badTriangle, 4);
    std::memcpy(bin.data() + s.offsetOf(s.ext()["heightBounds"].get<int64_t>(), 5, 4), &invertedBounds, 4);
    writeBytes(s.bin, bin);
    LoadResult r = loadCookedScene(s.gltf);
    ASSERT_FALSE(r.ok);
    auto named = [&](const std::string& problem) {
        for (const std::string& line : r.problems)
            if (line.find(s.gltf) == 0 && line.find(problem) != std::string::npos) return true;
        return false;
    };
    EXPECT_TRUE(named("slabDiagonals count 499 differs from the prism count 500"));
    EXPECT_TRUE(named("prism triangle out of range at prism 3"));
    EXPECT_TRUE(named("height bounds with lo > hi at prism 5"));
    EXPECT_EQ(r.error.find(r.problems.front()), 0u) << "error leads with the first problem";
}

TEST(Runtime, ValidateSceneReturnsTheFirstOfSceneProblems)
{
    CookedSphere s;
    LoadResult r = loadCookedScene(s.gltf);
    ASSERT_TRUE(r.ok) << r.error;
    EXPECT_TRUE(sceneProblems(r.scene).empty());
    Primitive& p = r.scene.primitives[0];
    p.diagonals[2] = 0xFF;
    p.extrusion.pop_back();
    std::vector<std::string> problems = sceneProblems(r.scene);
    ASSERT_EQ(problems.size(), 2u);
    EXPECT_NE(problems[0].find("extrusion has 935 values, expected 936 (the vertex count 312)"), std::string::npos) << problems[0];
    EXPECT_NE(problems[1].find("diagonal bits out of range at prism 2"), std::string::npos) << problems[1];
    EXPECT_EQ(validateScene(r.scene), problems[0]);
}

TEST(Format, TheCookedAccessorsFollowTheStreamTable)
{
    CookedSphere s;
    const Json& positions = s.doc["accessors"][s.doc["meshes"][0]["primitives"][0]["attributes"]["POSITION"].get<size_t>()];
    const size_t prisms = s.doc["accessors"][s.ext()[format::key::kPrismTriangles].get<size_t>()]["count"];
    ASSERT_EQ(s.ext().size(), format::kPrimitiveStreamCount);
    for (const format::StreamLayout& layout : format::kPrimitiveStreams) {
        SCOPED_TRACE(layout.key);
        const Json& accessor = s.doc["accessors"][s.ext()[layout.key].get<size_t>()];
        EXPECT_EQ(accessor["type"], format::accessorTypeName(layout.type));
        EXPECT_EQ(accessor["componentType"], layout.componentType);
        EXPECT_EQ(accessor["count"], layout.count == format::StreamCount::Vertices ? positions["count"].get<size_t>() : prisms);
    }
}

TEST(Format, HeightOfTexelSpansScaleFromOffset)
{
    static_assert(format::heightOfTexel(0.08, -0.04, 0) == -0.04);
    static_assert(format::heightOfTexel(2.0f, -1.0f, format::kHeightTexelMax) == 1.0f);
    EXPECT_DOUBLE_EQ(format::heightOfTexel(0.08, -0.04, 32768u), 0.08 * 32768.0 / 65535.0 - 0.04);
}

TEST(Runtime, RejectsTruncatedFiles)
{
    CookedSphere s;
    std::vector<uint8_t> bin = readBytes(s.bin);
    bin.resize(bin.size() / 2);
    writeBytes(s.bin, bin);
    LoadResult r = loadCookedScene(s.gltf);
    EXPECT_FALSE(r.ok);
    // Prefixes of the cooked GLB: 400 lengths spread over the file, every one an error.
    std::vector<uint8_t> glb = readBytes(s.dir.file("sample/sphere.glb"));
    std::string prefix = s.dir.file("prefix.glb");
    for (size_t k = 0; k < 400; ++k) {
        size_t n = glb.size() * k / 400 + k % 7;
        writeBytes(prefix, std::vector<uint8_t>(glb.begin(), glb.begin() + std::ptrdiff_t(n)));
        LoadResult p = loadCookedScene(prefix);
        ASSERT_FALSE(p.ok) << n << " bytes";
        ASSERT_NE(p.error.find("prefix.glb"), std::string::npos) << p.error;
    }
}

// Nodes that instance one mesh share its decoded arrays: each instance is a transform.
TEST(Runtime, InstancesShareOneDecodedMesh)
{
    CookedSphere s;
    const int n = 10000;
    s.doc["nodes"] = Json::array();
    for (int i = 0; i < n; ++i) s.doc["nodes"].push_back({{"mesh", 0}, {"translation", {3.0 * i, 0.0, 0.0}}});
    s.doc["scenes"] = Json::array({{{"nodes", Json::array()}}});
    for (int i = 0; i < n; ++i) s.doc["scenes"][0]["nodes"].push_back(i);
    s.saveJson();
    LoadResult r = loadCookedScene(s.gltf);
    ASSERT_TRUE(r.ok) << r.error;
    ASSERT_EQ(r.scene.primitives.size(), 1u);
    ASSERT_EQ(r.scene.instances.size(), size_t(n));
    for (int i = 0; i < n; ++i) {
        ASSERT_EQ(r.scene.instances[size_t(i)].primitive, 0u);
        ASSERT_EQ(r.scene.instances[size_t(i)].model[12], 3.0f * float(i));
    }
    // The box holds every instance: the last sphere (radius 1 plus the shell) ends past 3 (n - 1) + 1.
    EXPECT_GT(r.scene.boundsMax[0], 3.0f * float(n - 1) + 1.0f);
    EXPECT_LT(r.scene.boundsMin[0], -1.0f);
    EXPECT_EQ(validateScene(r.scene), "");
}

// The budget counts what a file declares (vertices, indices, shell streams, height levels,
// instances) and refuses it before decoding anything.
TEST(Runtime, FilesOverTheMemoryBudgetAreRefusedBeforeDecoding)
{
    CookedSphere s;
    ASSERT_TRUE(loadCookedScene(s.gltf, LoadOptions{1ull << 20}).ok);  // the sphere: under 1 MiB decoded
    // 100,000 instances of it: 100,000 x 68 bytes of transforms.
    s.doc["nodes"] = Json::array();
    for (int i = 0; i < 100000; ++i) s.doc["nodes"].push_back({{"mesh", 0}});
    s.doc["scenes"] = Json::array({{{"nodes", Json::array()}}});
    for (int i = 0; i < 100000; ++i) s.doc["scenes"][0]["nodes"].push_back(i);
    s.saveJson();
    LoadResult r = loadCookedScene(s.gltf, LoadOptions{4ull << 20});
    EXPECT_FALSE(r.ok);
    EXPECT_NE(r.error.find(s.gltf + ": needs 8 MiB of decoded arrays, over the memory budget of 4 MiB"), std::string::npos) << r.error;
    EXPECT_TRUE(r.scene.primitives.empty());
    EXPECT_TRUE(loadCookedScene(s.gltf).ok);  // the default budget, 4 GiB
    // A vertex count far beyond the file: refused by the budget, not by a failed allocation.
    s.doc["nodes"] = Json::array({{{"mesh", 0}}});
    s.doc["scenes"] = Json::array({{{"nodes", {0}}}});
    s.doc["accessors"][s.doc["meshes"][0]["primitives"][0]["attributes"]["POSITION"].get<size_t>()]["count"] = 1ull << 40;
    s.saveJson();
    r = loadCookedScene(s.gltf);
    EXPECT_FALSE(r.ok);
    EXPECT_NE(r.error.find("over the memory budget of 4096 MiB"), std::string::npos) << r.error;
}

// The glTF metallic-roughness material as the file gives it (defaults where it is silent), each
// texture with its own UV set and KHR_texture_transform; a texture index out of range is refused.
TEST(Runtime, ReadsTheMetallicRoughnessMaterial)
{
    CookedSphere s;
    LoadResult plain = loadCookedScene(s.gltf);
    ASSERT_TRUE(plain.ok) << plain.error;
    const Material& d = plain.scene.materials[0];
    EXPECT_EQ(d.baseColorTexture.texture, -1);
    EXPECT_EQ(d.alphaMode, AlphaMode::Opaque);
    EXPECT_FLOAT_EQ(d.alphaCutoff, 0.5f);
    EXPECT_FALSE(d.doubleSided);

    s.doc["samplers"] = Json::array({Json::object()});
    s.doc["images"] = Json::array({{{"uri", "sample/bricks.png"}}});
    s.doc["textures"] = Json::array({{{"source", 0}}, {{"source", 0}, {"sampler", 0}}});
    Json& m = s.doc["materials"][0];
    m["pbrMetallicRoughness"]["baseColorTexture"] = {
        {"index", 1}, {"extensions", {{"KHR_texture_transform", {{"offset", {0.5, 0.25}}, {"rotation", 0.5}, {"scale", {2.0, 3.0}}, {"texCoord", 1}}}}}};
    m["pbrMetallicRoughness"]["metallicFactor"] = 0.25;
    m["pbrMetallicRoughness"]["metallicRoughnessTexture"] = {{"index", 0}, {"texCoord", 1}};
    m["normalTexture"] = {{"index", 0}, {"scale", 0.5}};
    m["occlusionTexture"] = {{"index", 1}, {"strength", 0.75}};
    m["emissiveTexture"] = {{"index", 0}};
    m["emissiveFactor"] = {1.0, 0.5, 0.25};
    m["alphaMode"] = "MASK";
    m["alphaCutoff"] = 0.3;
    m["doubleSided"] = true;
    s.saveJson();
    LoadResult r = loadCookedScene(s.gltf);
    ASSERT_TRUE(r.ok) << r.error;
    const Material& t = r.scene.materials[0];
    EXPECT_EQ(t.baseColorTexture.texture, 1);
    EXPECT_EQ(t.baseColorTexture.texCoord, 1);  // KHR_texture_transform's texCoord overrides
    EXPECT_FLOAT_EQ(t.baseColorTexture.transform.offset[1], 0.25f);
    EXPECT_FLOAT_EQ(t.baseColorTexture.transform.rotation, 0.5f);
    EXPECT_FLOAT_EQ(t.baseColorTexture.transform.scale[1], 3.0f);
    EXPECT_FLOAT_EQ(t.metallic, 0.25f);
    EXPECT_FLOAT_EQ(t.roughness, 0.8f);  // the sample's factor
    EXPECT_EQ(t.metallicRoughnessTexture.texCoord, 1);
    EXPECT_FLOAT_EQ(t.normalTexture.scale, 0.5f);
    EXPECT_FLOAT_EQ(t.occlusionTexture.scale, 0.75f);
    EXPECT_EQ(t.emissiveTexture.texture, 0);
    EXPECT_FLOAT_EQ(t.emissive[1], 0.5f);
    EXPECT_EQ(t.alphaMode, AlphaMode::Mask);
    EXPECT_FLOAT_EQ(t.alphaCutoff, 0.3f);
    EXPECT_TRUE(t.doubleSided);
    EXPECT_GE(t.heightMap, 0);  // the extension's part is still read

    m["occlusionTexture"]["index"] = 2;
    s.saveJson();
    expectRejected(s.gltf, "materials[0] occlusionTexture: 'index' missing or out of range");
    m["occlusionTexture"]["index"] = 1;
    m["alphaMode"] = "CLIP";
    s.saveJson();
    expectRejected(s.gltf, "'alphaMode' is not OPAQUE, MASK or BLEND");
}

}  // namespace

namespace {

// Appends `values` to the .bin as a new accessor (and bufferView); returns the accessor index.
template <typename T>
size_t appendAccessor(CookedSphere& s, const std::vector<T>& values, int componentType, const char* type, size_t count,
                      bool normalized = false)
{
    std::vector<uint8_t> bin = readBytes(s.bin);
    while (bin.size() % 4) bin.push_back(0);
    size_t offset = bin.size();
    bin.resize(offset + values.size() * sizeof(T));
    std::memcpy(bin.data() + offset, values.data(), values.size() * sizeof(T));
    writeBytes(s.bin, bin);
    s.doc["buffers"][0]["byteLength"] = bin.size();
    s.doc["bufferViews"].push_back({{"buffer", 0}, {"byteOffset", offset}, {"byteLength", values.size() * sizeof(T)}});
    Json accessor = {{"bufferView", s.doc["bufferViews"].size() - 1}, {"componentType", componentType}, {"count", count}, {"type", type}};
    if (normalized) accessor["normalized"] = true;
    s.doc["accessors"].push_back(accessor);
    return s.doc["accessors"].size() - 1;
}

// Issue 12 part 1's data: each TEXCOORD_n a slot uses, COLOR_0 (here normalized unsigned bytes,
// VEC3) and TANGENT decoded per vertex; the images the slots use decoded to RGBA8 with their
// samplers, the unused ones left alone; an undecodable one named; images count in the budget.
TEST(Runtime, DecodesTheMaterialStreamsAndImages)
{
    CookedSphere s;
    Json& attributes = s.doc["meshes"][0]["primitives"][0]["attributes"];
    const size_t n = s.doc["accessors"][attributes["POSITION"].get<size_t>()]["count"];
    std::vector<float> uv1(n * 2), tangents(n * 4);
    std::vector<uint8_t> colors(n * 3);
    for (size_t v = 0; v < n; ++v) {
        uv1[v * 2] = float(v), uv1[v * 2 + 1] = 0.5f;
        tangents[v * 4] = 1.0f, tangents[v * 4 + 3] = v % 2 ? -1.0f : 1.0f;
        colors[v * 3] = 255, colors[v * 3 + 1] = 51, colors[v * 3 + 2] = 0;
    }
    attributes["TEXCOORD_1"] = appendAccessor(s, uv1, 5126, "VEC2", n);
    attributes["TANGENT"] = appendAccessor(s, tangents, 5126, "VEC4", n);
    attributes["COLOR_0"] = appendAccessor(s, colors, 5121, "VEC3", n, true);
    writeBytes(s.dir.file("unused.png"), {0x89, 'P', 'N', 'G', 0x0D, 0x0A, 0x1A, 0x0A, 1, 2, 3});
    s.doc["images"] = Json::array({{{"uri", "sample/bricks.png"}, {"name", "bricks"}}, {{"uri", "unused.png"}}});
    s.doc["samplers"] = Json::array({{{"wrapS", 33071}, {"magFilter", 9728}}});
    s.doc["textures"] = Json::array({{{"source", 0}, {"sampler", 0}}, {{"source", 1}}});
    Json& m = s.doc["materials"][0];
    m["pbrMetallicRoughness"]["baseColorTexture"] = {{"index", 0}, {"texCoord", 1}};
    m["normalTexture"] = {{"index", 0}, {"texCoord", 1}};
    s.saveJson();
    LoadResult r = loadCookedScene(s.gltf);
    ASSERT_TRUE(r.ok) << r.error;
    const Primitive& p = r.scene.primitives[0];
    ASSERT_EQ(p.texCoords.size(), 2u);
    EXPECT_TRUE(p.texCoords[0].empty()) << "no slot uses TEXCOORD_0";
    ASSERT_EQ(p.texCoords[1].size(), n * 2);
    EXPECT_FLOAT_EQ(p.texCoords[1][2 * 7], 7.0f);
    ASSERT_EQ(p.colors.size(), n * 4);
    EXPECT_FLOAT_EQ(p.colors[1], 0.2f);
    EXPECT_FLOAT_EQ(p.colors[3], 1.0f);  // VEC3: alpha 1
    ASSERT_EQ(p.tangents.size(), n * 4);
    EXPECT_FLOAT_EQ(p.tangents[4 + 3], -1.0f);
    ASSERT_EQ(r.scene.textures.size(), 2u);
    EXPECT_EQ(r.scene.textures[0].wrapS, Wrap::Clamp);
    EXPECT_EQ(r.scene.textures[0].wrapT, Wrap::Repeat);
    EXPECT_EQ(r.scene.textures[0].magFilter, 9728);
    ASSERT_EQ(r.scene.images.size(), 2u);
    EXPECT_EQ(r.scene.images[0].width, 512u);
    EXPECT_EQ(r.scene.images[0].rgba.size(), size_t(512) * 512 * 4);
    EXPECT_EQ(r.scene.images[1].width, 0u) << "an image no slot uses is not decoded";
    EXPECT_EQ(validateScene(r.scene), "");

    // The budget counts the decoded image: enough for the arrays, not for 512 x 512 x 4 bytes twice.
    LoadOptions tight;
    tight.memoryBudget = 1u << 20;
    LoadResult over = loadCookedScene(s.gltf, tight);
    EXPECT_FALSE(over.ok);
    EXPECT_NE(over.error.find("images[0] 'bricks'"), std::string::npos) << over.error;
    EXPECT_NE(over.error.find("memory budget"), std::string::npos) << over.error;

    m["emissiveTexture"] = {{"index", 1}};  // now the broken image is used
    s.saveJson();
    expectRejected(s.gltf, "images[1] (unused.png): cannot be decoded");
    writeBytes(s.dir.file("unused.png"), {'G', 'I', 'F', '8', '9', 'a', 0, 0});
    expectRejected(s.gltf, "images[1] (unused.png): not a PNG or JPEG file");
}

// sceneProblems checks the material streams' sizes and the material references.
TEST(Runtime, SceneProblemsCheckTheMaterialStreams)
{
    CookedSphere s;
    LoadResult r = loadCookedScene(s.gltf);
    ASSERT_TRUE(r.ok) << r.error;
    CookedScene scene = r.scene;
    scene.primitives[0].colors.assign(8, 1.0f);
    scene.primitives[0].texCoords = {{}, {0.0f, 1.0f}};
    scene.primitives[0].tangents.assign(4, 0.0f);
    scene.textures.push_back({3, Wrap::Repeat, Wrap::Repeat, 0, 0});
    std::vector<std::string> problems = sceneProblems(scene);
    auto mentions = [&](const std::string& what) {
        return std::any_of(problems.begin(), problems.end(), [&](const std::string& p) { return p.find(what) != std::string::npos; });
    };
    EXPECT_TRUE(mentions("COLOR_0 has 8 values")) << ::testing::PrintToString(problems);
    EXPECT_TRUE(mentions("TEXCOORD_1 has 2 values"));
    EXPECT_TRUE(mentions("TANGENT has 4 values"));
    EXPECT_TRUE(mentions("texture 0: image out of range"));
}

}  // namespace

namespace {

// The sample sphere's bricks quantized to 8 bits, saved as an 8-bit PNG and as the same values in a
// 16-bit PNG (v * 257), each cooked to .gltf + .bin.
struct EightBitPair {
    test::TempDir dir;
    std::string eight, sixteen;
    EightBitPair()
    {
        cook::Settings s;
        s.output = dir.file("sample");
        EXPECT_EQ(cook::cookBuiltinSample(s).status, cook::Status::Ok);
        cook::HeightImage wide;
        wide = cook::loadHeightImage(dir.file("sample/bricks.png"), 0, s);
        std::vector<uint8_t> narrow(wide.texels.size());
        for (size_t i = 0; i < narrow.size(); ++i) {
            narrow[i] = uint8_t((wide.texels[i] + 128) / 257);
            wide.texels[i] = uint16_t(narrow[i] * 257);
        }
        auto out = OIIO::ImageOutput::create(dir.file("h8.png"));
        EXPECT_TRUE(out && out->open(dir.file("h8.png"), OIIO::ImageSpec(wide.width, wide.height, 1, OIIO::TypeDesc::UINT8)));
        EXPECT_TRUE(out->write_image(OIIO::TypeDesc::UINT8, narrow.data()) && out->close());
        cook::saveHeightImagePng(wide, dir.file("h16.png"));
        eight = cookWith(dir.file("h8.png"), "eight.gltf");
        sixteen = cookWith(dir.file("h16.png"), "sixteen.gltf");
    }
    std::string cookWith(const std::string& height, const std::string& name)
    {
        cook::Settings c;
        c.input = dir.file("sample/sphere.source.glb");
        c.output = dir.file(name);
        c.heights = {{"", height}};
        c.heightScale = 0.08;
        c.heightOffset = -0.04;
        EXPECT_EQ(cook::cook(c).status, cook::Status::Ok);
        return c.output;
    }
};

const Json& heightMapOf(const Json& doc) { return doc["extensions"][format::kExtensionName]["heightMaps"][0]; }

TEST(Format, EightBitSourcesStoreEightBitLevelsThatLoadAsTheSixteenBitOnes)
{
    EightBitPair pair;
    Json eight = Json::parse(std::ifstream(pair.eight)), sixteen = Json::parse(std::ifstream(pair.sixteen));
    EXPECT_EQ(eight["extensions"][format::kExtensionName]["version"], 2);
    EXPECT_EQ(sixteen["extensions"][format::kExtensionName]["version"], 1);  // nothing of version 2 used
    EXPECT_EQ(heightMapOf(eight)["format"], "R8_UNORM");
    EXPECT_EQ(heightMapOf(sixteen)["format"], "R16_UNORM");
    size_t w = heightMapOf(eight)["width"], h = heightMapOf(eight)["height"], levelBytes8 = 0, levelBytes16 = 0;
    for (size_t k = 0; k < heightMapOf(eight)["levels"].size(); ++k) {
        const Json& v8 = eight["bufferViews"][heightMapOf(eight)["levels"][k]["bufferView"].get<size_t>()];
        const Json& v16 = sixteen["bufferViews"][heightMapOf(sixteen)["levels"][k]["bufferView"].get<size_t>()];
        EXPECT_EQ(v8["byteLength"], w * h) << "level " << k;
        EXPECT_EQ(v16["byteLength"], 2 * w * h) << "level " << k;
        levelBytes8 += v8["byteLength"].get<size_t>();
        levelBytes16 += v16["byteLength"].get<size_t>();
        w = std::max<size_t>(1, w / 2), h = std::max<size_t>(1, h / 2);
    }
    EXPECT_EQ(2 * levelBytes8, levelBytes16);
    // Loaded, the two are the same scene: levels, bounds, every stream.
    LoadResult a = loadCookedScene(pair.eight), b = loadCookedScene(pair.sixteen);
    ASSERT_TRUE(a.ok) << a.error;
    ASSERT_TRUE(b.ok) << b.error;
    ASSERT_EQ(a.scene.heightMaps.size(), 1u);
    ASSERT_EQ(a.scene.heightMaps[0].levels.size(), b.scene.heightMaps[0].levels.size());
    for (size_t k = 0; k < a.scene.heightMaps[0].levels.size(); ++k)
        EXPECT_EQ(a.scene.heightMaps[0].levels[k].texels, b.scene.heightMaps[0].levels[k].texels) << "level " << k;
    EXPECT_EQ(a.scene.primitives[0].bounds, b.scene.primitives[0].bounds);
    EXPECT_EQ(a.scene.primitives[0].prismTriangles, b.scene.primitives[0].prismTriangles);
    EXPECT_EQ(a.scene.primitives[0].neighbors, b.scene.primitives[0].neighbors);
}

TEST(Format, EightBitLevelsAreCheckedLikeSixteenBitOnes)
{
    EightBitPair pair;
    Json doc = Json::parse(std::ifstream(pair.eight));
    doc["extensions"][format::kExtensionName]["version"] = 1;
    std::ofstream(pair.eight) << doc.dump();
    expectRejected(pair.eight, "R8_UNORM levels need PPOM_prism_shell version 2");
    doc["extensions"][format::kExtensionName]["version"] = 2;
    size_t view = heightMapOf(doc)["levels"][0]["bufferView"];
    doc["bufferViews"][view]["byteLength"] = doc["bufferViews"][view]["byteLength"].get<size_t>() / 2;
    std::ofstream(pair.eight) << doc.dump();
    expectRejected(pair.eight, "expected");
    doc["extensions"][format::kExtensionName]["version"] = 3;
    std::ofstream(pair.eight) << doc.dump();
    expectRejected(pair.eight, "unsupported PPOM_prism_shell version");
}

}  // namespace

namespace {

// glTF 2.0 section 3.7.2.1: a primitive without POSITION is skipped. The cooker passes such a
// primitive through (with a warning), so the runtime draws the file's other primitives instead of
// refusing it: the sphere with a second primitive that has only TEXCOORD_0 loads as the sphere.
TEST(Runtime, PrimitivesWithoutPositionAreSkippedNotRefused)
{
    CookedSphere s;
    Json& primitives = s.doc["meshes"][0]["primitives"];
    Json uvOnly = {{"attributes", {{"TEXCOORD_0", primitives[0]["attributes"]["TEXCOORD_0"]}}}};
    primitives.push_back(uvOnly);
    s.saveJson();
    LoadResult r = loadCookedScene(s.gltf);
    ASSERT_TRUE(r.ok) << r.error;
    ASSERT_EQ(r.scene.primitives.size(), 1u);
    EXPECT_EQ(r.scene.primitives[0].prismCount(), 500u);
    EXPECT_EQ(r.scene.instances.size(), 1u);
}

}  // namespace
