// Regression tests for the bugs that fuzzing, the sanitizer build and the malformed corpus found
// (tests/malformed/, fuzz/). Each test is named after its bug; before the fix each one crashed,
// read outside a buffer under ASan, hit undefined behaviour, or accepted the file.
#include <gtest/gtest.h>

#include <cstring>
#include <fstream>
#include <type_traits>

#include <OpenImageIO/imageio.h>

#include <ppom/runtime.h>

#include "sample.h"
#include "test_util.h"

using namespace ppom;
namespace fs = std::filesystem;
using cook::Json;

namespace {

using test::readBytes;
using test::writeBytes;

uint32_t u32At(const std::vector<uint8_t>& b, size_t at)
{
    uint32_t v;
    std::memcpy(&v, b.data() + at, 4);
    return v;
}

void setU32(std::vector<uint8_t>& b, size_t at, uint32_t v) { std::memcpy(b.data() + at, &v, 4); }

// A GLB split into its JSON and BIN chunks, and put back together with consistent lengths.
struct Glb {
    Json doc;
    std::vector<uint8_t> bin;
    explicit Glb(const std::vector<uint8_t>& bytes)
    {
        uint32_t jsonLength = u32At(bytes, 12);
        doc = Json::parse(bytes.begin() + 20, bytes.begin() + 20 + jsonLength);
        size_t binAt = 20 + jsonLength;
        bin.assign(bytes.begin() + std::ptrdiff_t(binAt + 8), bytes.begin() + std::ptrdiff_t(binAt + 8 + u32At(bytes, binAt)));
    }
    std::vector<uint8_t> bytes() const
    {
        std::string json = doc.dump();
        json.resize((json.size() + 3) / 4 * 4, ' ');
        std::vector<uint8_t> b = bin;
        b.resize((b.size() + 3) / 4 * 4, 0);
        std::vector<uint8_t> out(20);
        std::memcpy(out.data(), "glTF", 4);
        setU32(out, 4, 2);
        setU32(out, 12, uint32_t(json.size()));
        std::memcpy(out.data() + 16, "JSON", 4);
        out.insert(out.end(), json.begin(), json.end());
        size_t binAt = out.size();
        out.resize(binAt + 8);
        setU32(out, binAt, uint32_t(b.size()));
        std::memcpy(out.data() + binAt + 4, "BIN\0", 4);
        out.insert(out.end(), b.begin(), b.end());
        setU32(out, 8, uint32_t(out.size()));
        return out;
    }
};

// A small plane as .glb in `dir`, a height map, and the settings that cook it.
cook::Settings planeInput(const test::TempDir& dir)
{
    cook::writeAsset(cook::meshAsset(samples::plane(4, 1.0f), "stone", {0.5f, 0.5f, 0.5f}), dir.file("in.glb"));
    samples::Height h = samples::bricks(32, 32, 4, 8);
    cook::HeightImage image;
    image.width = h.width, image.height = h.height, image.texels = h.texels;
    cook::saveHeightImagePng(image, dir.file("height.png"));
    cook::Settings s;
    s.input = dir.file("in.glb");
    s.output = dir.file("out.glb");
    s.heights = {{"", dir.file("height.png")}};
    s.heightScale = 0.1;
    return s;
}

// A one-channel image of `texels` (UINT8 or FLOAT), written by OpenImageIO in the format the
// name's extension gives.
template <typename T>
bool writeImage(const std::string& path, int width, int height, const std::vector<T>& texels)
{
    const OIIO::TypeDesc type = std::is_same_v<T, float> ? OIIO::TypeDesc::FLOAT : OIIO::TypeDesc::UINT8;
    auto out = OIIO::ImageOutput::create(path);
    return out && out->open(path, OIIO::ImageSpec(width, height, 1, type)) && out->write_image(type, texels.data()) &&
           out->close();
}

void expectRefused(const cook::Settings& s, const std::string& mentions)
{
    cook::CookResult r = cook::cook(s);
    EXPECT_EQ(r.status, cook::Status::Load) << r.message;
    EXPECT_NE(r.message.find(s.input), std::string::npos) << r.message;
    EXPECT_NE(r.message.find(mentions), std::string::npos) << r.message;
    EXPECT_FALSE(fs::exists(s.output));
    // The runtime shares the loader: the same file is an error there too.
    LoadResult loaded = loadCookedScene(s.input);
    EXPECT_FALSE(loaded.ok);
    EXPECT_NE(loaded.error.find(s.input), std::string::npos) << loaded.error;
}

// tinygltf 2.7 checks the BIN chunk's length against the file size without its 8-byte chunk
// header: a length up to 8 bytes too large was accepted and the buffer copied from past the end
// of the file's bytes (heap-buffer-overflow under ASan; silently garbage otherwise).
TEST(Regression, GlbBinChunkLengthCountedWithoutItsHeader)
{
    test::TempDir dir;
    cook::Settings s = planeInput(dir);
    const std::vector<uint8_t> original = readBytes(s.input);
    Glb glb(original);
    size_t realLength = glb.bin.size();
    glb.doc["buffers"][0]["byteLength"] = realLength + 8;  // the buffer claims the 8 bytes past the end
    std::vector<uint8_t> bytes = glb.bytes();
    setU32(bytes, 20 + u32At(bytes, 12), uint32_t(realLength + 8));
    writeBytes(s.input, bytes);
    expectRefused(s, "BIN chunk runs past the end of the file");
    // The same with the file truncated by 4 bytes and the total length patched to match.
    bytes = original;
    bytes.resize(bytes.size() - 4);
    setU32(bytes, 8, uint32_t(bytes.size()));
    writeBytes(s.input, bytes);
    expectRefused(s, "BIN chunk runs past the end of the file");
}

// tinygltf 2.7 hands an image's bufferView to the image callback as &buffer.data[byteOffset]
// with byteLength, never checked against the buffer: reading the signature crashed (offset
// 2^40) or read past the buffer (ASan).
TEST(Regression, ImageBufferViewOutsideItsBuffer)
{
    for (uint64_t offset : {uint64_t(1) << 40, uint64_t(0)}) {
        test::TempDir dir;
        cook::Settings s = planeInput(dir);
        Glb glb(readBytes(s.input));
        uint64_t length = offset ? 16 : glb.bin.size() + 4096;
        glb.doc["bufferViews"].push_back({{"buffer", 0}, {"byteOffset", offset}, {"byteLength", length}});
        glb.doc["images"] = Json::array({{{"bufferView", glb.doc["bufferViews"].size() - 1}, {"mimeType", "image/png"}}});
        writeBytes(s.input, glb.bytes());
        SCOPED_TRACE(offset);
        expectRefused(s, "lies outside its buffer");
    }
}

// An external image URI refused by the file callback (outside the input's folder) or missing
// was only a tinygltf warning: the file loaded, and a GLB output then embedded the image read
// from outside the folder (../secret.png ended up in the cooked file). The image is the material's
// base colour: the runtime reads (and refuses) only the images its materials sample.
TEST(Regression, ExternalImageOutsideTheFolderIsRefused)
{
    test::TempDir dir;
    cook::Settings s = planeInput(dir);
    fs::create_directories(dir.file("sub"));
    fs::copy_file(dir.file("height.png"), dir.file("secret.png"));
    Glb glb(readBytes(s.input));
    glb.doc["images"] = Json::array({{{"uri", "../secret.png"}}});
    glb.doc["textures"] = Json::array({{{"source", 0}}});
    glb.doc["materials"][0]["pbrMetallicRoughness"]["baseColorTexture"] = {{"index", 0}};
    s.input = dir.file("sub/in.glb");
    writeBytes(s.input, glb.bytes());
    expectRefused(s, "leaves the input's folder");
    s.allowExternalUris = true;
    cook::CookResult allowed = cook::cook(s);
    EXPECT_EQ(allowed.status, cook::Status::Ok) << allowed.message;

    s.allowExternalUris = false;
    fs::remove(s.output);
    glb.doc["images"] = Json::array({{{"uri", "missing.png"}}});
    writeBytes(s.input, glb.bytes());
    expectRefused(s, "image 0: cannot read 'missing.png'");
}

// Index accessors of float or signed type were read as doubles and converted to uint32_t:
// -1.0f or 1e10f has no uint32_t value (undefined behaviour; UBSan's float-cast-overflow), and
// signed bytes wrapped silently.
TEST(Regression, IndicesThatAreNotUnsignedIntegers)
{
    struct Case {
        int componentType;
        float value;
        bool normalized;
    };
    for (const Case& c : {Case{5126, -1.0f, false}, Case{5126, 1e10f, false}, Case{5120, 0.0f, false}, Case{5121, 0.0f, true}}) {
        test::TempDir dir;
        cook::Settings s = planeInput(dir);
        Glb glb(readBytes(s.input));
        int64_t indices = glb.doc["meshes"][0]["primitives"][0]["indices"].get<int64_t>();
        Json& accessor = glb.doc["accessors"][size_t(indices)];
        const Json& view = glb.doc["bufferViews"][accessor["bufferView"].get<size_t>()];
        size_t at = view.value("byteOffset", size_t(0)) + accessor.value("byteOffset", size_t(0));
        if (c.componentType == 5126) std::memcpy(glb.bin.data() + at + 4, &c.value, 4);
        if (c.componentType != 5126) accessor["count"] = 6;
        accessor["componentType"] = c.componentType;
        if (c.normalized) accessor["normalized"] = true;
        writeBytes(s.input, glb.bytes());
        SCOPED_TRACE(std::to_string(c.componentType) + " " + std::to_string(c.value));
        expectRefused(s, "is not UNSIGNED_BYTE, UNSIGNED_SHORT or UNSIGNED_INT");
    }
}

// The memory-budget check multiplied count * components * 8 in 64 bits: counts of 2^61 (VEC3)
// or 2^62 wrapped around to under the budget and the refusal came from std::vector instead
// ("cannot create std::vector larger than max_size()") - or from the allocator.
TEST(Regression, AccessorCountOverflowingTheBudgetCheck)
{
    for (uint64_t count : {uint64_t(1) << 61, uint64_t(1) << 62, (uint64_t(1) << 63) - 1}) {
        test::TempDir dir;
        cook::Settings s = planeInput(dir);
        Glb glb(readBytes(s.input));
        Json& positions = glb.doc["accessors"][glb.doc["meshes"][0]["primitives"][0]["attributes"]["POSITION"].get<size_t>()];
        positions.erase("bufferView");
        positions["count"] = count;
        writeBytes(s.input, glb.bytes());
        SCOPED_TRACE(count);
        expectRefused(s, "over the memory budget");
    }
}

// Copying or dumping nlohmann::json recurses once per nesting level: 100,000 nested arrays in
// "extras" (a 200 KB file) overflowed the stack in the loader (ASan: stack-overflow, found by
// fuzz_gltf) and in the writer. Nesting is now limited before parsing.
TEST(Regression, DeeplyNestedJsonOverflowedTheStack)
{
    test::TempDir dir;
    cook::Settings s = planeInput(dir);
    Glb glb(readBytes(s.input));
    std::string json = glb.doc.dump();
    json.pop_back();
    json += ",\"extras\":" + std::string(100000, '[') + std::string(100000, ']') + "}";
    glb.doc = Json::object();
    std::vector<uint8_t> bytes = glb.bytes();  // header + BIN; the JSON chunk is replaced below
    std::vector<uint8_t> chunk(json.begin(), json.end());
    chunk.resize((chunk.size() + 3) / 4 * 4, ' ');
    uint32_t oldLength = u32At(bytes, 12);
    bytes.erase(bytes.begin() + 20, bytes.begin() + 20 + oldLength);
    bytes.insert(bytes.begin() + 20, chunk.begin(), chunk.end());
    setU32(bytes, 12, uint32_t(chunk.size()));
    setU32(bytes, 8, uint32_t(bytes.size()));
    writeBytes(s.input, bytes);
    expectRefused(s, "JSON nested deeper than 256 levels");
    // Deep but legal nesting still loads.
    std::ofstream(dir.file("ok.gltf")) << R"({"asset":{"version":"2.0"},"extras":)" << std::string(200, '[')
                                       << std::string(200, ']') << "}";
    EXPECT_TRUE(loadCookedScene(dir.file("ok.gltf")).ok);
}

// The runtime walked the node graph recursively with only a cycle check: children shared by two
// parents were walked once per path (2^n for n nodes: 22 nodes took 17 s under ASan), and a long
// chain of nodes overflowed the stack (ASan: stack-overflow at 200,000 nodes).
TEST(Regression, NodeGraphWalkWasExponentialAndRecursive)
{
    test::TempDir dir;
    cook::Settings s = planeInput(dir);
    Glb glb(readBytes(s.input));
    Json dag = Json::array();
    for (int i = 0; i < 39; ++i) dag.push_back({{"children", {i + 1, i + 1}}});
    dag.push_back({{"mesh", 0}});
    glb.doc["nodes"] = dag;
    glb.doc["scenes"] = Json::array({{{"nodes", {0}}}});
    writeBytes(dir.file("dag.glb"), glb.bytes());
    LoadResult r = loadCookedScene(dir.file("dag.glb"));
    EXPECT_FALSE(r.ok);
    EXPECT_NE(r.error.find("shared node"), std::string::npos) << r.error;

    // Two parents of one child, and a root that is also a child: not trees either.
    glb.doc["nodes"] = Json::array({{{"children", {2}}}, {{"children", {2}}}, {{"mesh", 0}}});
    glb.doc["scenes"] = Json::array({{{"nodes", {0, 1}}}});
    writeBytes(dir.file("two-parents.glb"), glb.bytes());
    EXPECT_FALSE(loadCookedScene(dir.file("two-parents.glb")).ok);
    glb.doc["scenes"] = Json::array({{{"nodes", {0, 2}}}});
    writeBytes(dir.file("root-child.glb"), glb.bytes());
    EXPECT_FALSE(loadCookedScene(dir.file("root-child.glb")).ok);

    // A 200,000-node chain with the mesh at its end loads, with the chain's transform.
    Json chain = Json::array();
    const int n = 200000;
    for (int i = 0; i + 1 < n; ++i) chain.push_back({{"children", {i + 1}}, {"translation", {0.0, 0.0, 1.0}}});
    chain.push_back({{"mesh", 0}});
    glb.doc["nodes"] = chain;
    glb.doc["scenes"] = Json::array({{{"nodes", {0}}}});
    writeBytes(dir.file("chain.glb"), glb.bytes());
    r = loadCookedScene(dir.file("chain.glb"));
    ASSERT_TRUE(r.ok) << r.error;
    ASSERT_EQ(r.scene.instances.size(), 1u);
    EXPECT_EQ(r.scene.instances[0].model[14], float(n - 1));  // integer steps: exact in float

    // Depth-first order is kept: instances come in the order the recursive walk gave.
    glb.doc["meshes"].push_back(glb.doc["meshes"][0]);
    glb.doc["nodes"] = Json::array({{{"children", {1, 2}}}, {{"mesh", 1}}, {{"mesh", 0}}, {{"mesh", 1}}});
    glb.doc["scenes"] = Json::array({{{"nodes", {0, 3}}}});
    writeBytes(dir.file("order.glb"), glb.bytes());
    r = loadCookedScene(dir.file("order.glb"));
    ASSERT_TRUE(r.ok) << r.error;
    // Each mesh decoded once, in the order of its first instance.
    ASSERT_EQ(r.scene.primitives.size(), 2u);
    EXPECT_EQ(r.scene.primitives[0].mesh, 1);
    EXPECT_EQ(r.scene.primitives[1].mesh, 0);
    ASSERT_EQ(r.scene.instances.size(), 3u);
    EXPECT_EQ(r.scene.instances[0].primitive, 0u);
    EXPECT_EQ(r.scene.instances[1].primitive, 1u);
    EXPECT_EQ(r.scene.instances[2].primitive, 0u);
}

// OpenEXR 3.1 (through OpenImageIO) allocated a header attribute at its declared size before
// reading it: a 100-byte height map claiming a 2 GiB string attribute allocated 2 GiB whatever
// the memory budget (found by fuzz_heightmap as an out-of-memory). Now refused up front, also
// when the file is named .png (the first bytes pick the reader, not the name).
TEST(Regression, ExrHeaderAttributeLargerThanTheFile)
{
    for (const char* name : {"h.exr", "h.png"}) {
        test::TempDir dir;
        cook::Settings s = planeInput(dir);
        std::string header("\x76\x2f\x31\x01\x02\x00\x00\x00", 8);
        header += std::string("comments\0string\0", 16);
        int32_t size = 0x7FFFFFF0;
        header.append(reinterpret_cast<const char*>(&size), 4);
        header += std::string(64, 'x');
        std::ofstream(dir.file(name), std::ios::binary) << header;
        s.heights = {{"", dir.file(name)}};
        s.memoryBudget = 64ull << 20;
        cook::CookResult r = cook::cook(s);
        EXPECT_EQ(r.status, cook::Status::Load);
        EXPECT_NE(r.message.find(dir.file(name) + ": malformed OpenEXR header: attribute 'comments' claims 2147483632 bytes"),
                  std::string::npos)
            << r.message;
        EXPECT_FALSE(fs::exists(s.output));
    }
    // A well-formed EXR still loads.
    test::TempDir dir;
    std::vector<float> texels(16 * 8, 0.25f);
    texels[5] = 0.75f;
    ASSERT_TRUE(writeImage(dir.file("ok.exr"), 16, 8, texels));
    cook::HeightImage image = cook::loadHeightImage(dir.file("ok.exr"), 0, cook::Settings{});
    EXPECT_EQ(image.width, 16);
    EXPECT_EQ(image.texels[5], 65535);
}

// libpng allocated an ancillary chunk at its declared length: a 642-byte PNG whose third tEXt
// chunk claimed 1,761,607,811 bytes allocated 1.7 GB (fuzz_heightmap, libFuzzer out-of-memory).
// Now refused before decoding, named .png or .exr (the first bytes pick the reader, not the name).
TEST(Regression, PngChunkLargerThanTheFile)
{
    test::TempDir dir;
    ASSERT_TRUE(writeImage(dir.file("ok.png"), 16, 16, std::vector<uint8_t>(16 * 16, 100)));
    std::vector<uint8_t> good = readBytes(dir.file("ok.png"));
    // A tEXt chunk claiming 1,761,607,811 bytes after IHDR (8 + 25 bytes), then the rest.
    const uint8_t chunk[] = {0x69, 0x00, 0x00, 0x83, 't', 'E', 'X', 't', 'S', 'o', 'f', 't'};
    std::vector<uint8_t> bad;
    bad.reserve(good.size() + sizeof chunk);
    for (size_t i = 0; i < good.size(); ++i) {
        if (i == 33) bad.insert(bad.end(), std::begin(chunk), std::end(chunk));
        bad.push_back(good[i]);
    }
    for (const char* name : {"h.png", "h.exr"}) {
        cook::Settings s = planeInput(dir);
        writeBytes(dir.file(name), bad);
        s.heights = {{"", dir.file(name)}};
        cook::CookResult r = cook::cook(s);
        EXPECT_EQ(r.status, cook::Status::Load);
        const std::string expected = ": cannot read height map: malformed PNG: chunk 'tEXt' claims 1761607811 bytes";
        EXPECT_NE(r.message.find(dir.file(name) + expected), std::string::npos) << r.message;
        EXPECT_FALSE(fs::exists(s.output));
    }
    // The well-formed PNG still loads; one cut short before IEND is refused with its name.
    cook::HeightImage image = cook::loadHeightImage(dir.file("ok.png"), 0, cook::Settings{});
    EXPECT_EQ(image.width, 16);
    EXPECT_EQ(image.texels[7], 100 * 257);
    writeBytes(dir.file("cut.png"), std::vector<uint8_t>(good.begin(), good.end() - 12));
    try {
        cook::loadHeightImage(dir.file("cut.png"), 0, cook::Settings{});
        ADD_FAILURE() << "a PNG without IEND loaded";
    } catch (const cook::CookError& e) {
        const std::string expected = ": cannot read height map: malformed PNG: cut off before IEND";
        EXPECT_NE(e.message.find(dir.file("cut.png") + expected), std::string::npos) << e.message;
    }
}

// OpenImageIO tried each of its 28 readers on a file its extension's reader refused, so every
// decoder it has (LibRaw, FFmpeg, OpenJPEG, DICOM, ...) was between a build farm and a malformed
// file. The first bytes now pick the reader (PNG, OpenEXR, TIFF, JPEG) and nothing else is read.
TEST(Regression, HeightMapReaderComesFromTheFirstBytes)
{
    test::TempDir dir;
    const std::vector<uint8_t> texels(8 * 8, 200);
    ASSERT_TRUE(writeImage(dir.file("ok.png"), 8, 8, texels));
    // A PNG named .exr (or anything) loads as the PNG it is.
    fs::copy_file(dir.file("ok.png"), dir.file("named.exr"));
    EXPECT_EQ(cook::loadHeightImage(dir.file("named.exr"), 0, cook::Settings{}).texels[0], 200 * 257);
    // Formats OpenImageIO reads but the cooker does not take: a BMP and a TGA named .png.
    for (const char* format : {"bmp", "tga"}) {
        const std::string other = dir.file(std::string("other.") + format), named = dir.file(std::string(format) + ".png");
        ASSERT_TRUE(writeImage(other, 8, 8, texels));
        fs::copy_file(other, named);
        try {
            cook::loadHeightImage(named, 0, cook::Settings{});
            ADD_FAILURE() << format << " loaded as a height map";
        } catch (const cook::CookError& e) {
            EXPECT_NE(e.message.find(named + ": cannot read height map: not a PNG, OpenEXR, TIFF or JPEG file"), std::string::npos)
                << e.message;
        }
    }
}

// libjpeg allocates at the frame size the SOF marker declares when decoding starts (inside
// OpenImageIO's open): a progressive JPEG header claiming 65,500 x 65,500 texels is refused by
// the budget before any decoder runs.
TEST(Regression, JpegFrameLargerThanTheBudget)
{
    test::TempDir dir;
    // SOI, APP0 (JFIF, 16 bytes), SOF2 (progressive): 8-bit, 65500 x 65500, 3 components.
    const uint8_t jpeg[] = {0xFF, 0xD8, 0xFF, 0xE0, 0x00, 0x10, 'J', 'F', 'I', 'F', 0, 1, 1, 0, 0, 1, 0, 1, 0, 0,
                            0xFF, 0xC2, 0x00, 0x11, 8, 0xFF, 0xDC, 0xFF, 0xDC, 3, 1, 0x22, 0, 2, 0x11, 1, 3, 0x11, 1};
    writeBytes(dir.file("big.jpg"), std::vector<uint8_t>(std::begin(jpeg), std::end(jpeg)));
    try {
        cook::loadHeightImage(dir.file("big.jpg"), 0, cook::Settings{});
        ADD_FAILURE() << "a 65500x65500 JPEG header loaded";
    } catch (const cook::CookError& e) {
        EXPECT_NE(e.message.find(dir.file("big.jpg") + ": 65500x65500 height map exceeds the memory budget"), std::string::npos)
            << e.message;
    }
    // A real JPEG still loads.
    ASSERT_TRUE(writeImage(dir.file("ok.jpg"), 16, 16, std::vector<uint8_t>(16 * 16, 128)));
    EXPECT_EQ(cook::loadHeightImage(dir.file("ok.jpg"), 0, cook::Settings{}).width, 16);
}

}  // namespace
