// sample.cpp - the built-in sample: writes the sample meshes and height maps as ordinary input
// files, then cooks them through the same pipeline as any user asset.
#include <cstring>
#include <filesystem>

#include <OpenImageIO/imageio.h>

#include "sample.h"
#include "report.h"
#include "write.h"

namespace ppom::cook {
namespace fs = std::filesystem;

namespace {

template <typename T>
void append(std::vector<uint8_t>& bytes, const std::vector<T>& values)
{
    size_t at = bytes.size();
    bytes.resize(at + values.size() * sizeof(T));
    std::memcpy(bytes.data() + at, values.data(), values.size() * sizeof(T));
}

}  // namespace

Asset meshAsset(const samples::Mesh& mesh, const std::string& materialName, glm::vec3 color)
{
    Asset asset;
    std::vector<uint8_t> bytes;
    Json views = Json::array(), accessors = Json::array();
    auto addStream = [&](size_t offset, size_t length, int target, size_t count, int componentType, const char* type) {
        views.push_back({{"buffer", 0}, {"byteOffset", offset}, {"byteLength", length}, {"target", target}});
        accessors.push_back({{"bufferView", views.size() - 1}, {"componentType", componentType}, {"count", count}, {"type", type}});
    };
    glm::vec3 lo(INFINITY), hi(-INFINITY);
    for (const auto& p : mesh.positions) lo = glm::min(lo, p), hi = glm::max(hi, p);
    size_t n = mesh.positions.size();
    append(bytes, mesh.positions);
    addStream(0, n * 12, 34962, n, 5126, "VEC3");
    accessors.back()["min"] = {lo.x, lo.y, lo.z};
    accessors.back()["max"] = {hi.x, hi.y, hi.z};
    append(bytes, mesh.normals);
    addStream(n * 12, n * 12, 34962, n, 5126, "VEC3");
    append(bytes, mesh.uvs);
    addStream(n * 24, n * 8, 34962, n, 5126, "VEC2");
    append(bytes, mesh.indices);
    addStream(n * 32, mesh.indices.size() * 4, 34963, mesh.indices.size(), 5125, "SCALAR");
    const bool tangents = mesh.tangents.size() == n;
    if (tangents) {
        size_t offset = bytes.size();
        append(bytes, mesh.tangents);
        addStream(offset, n * 16, 34962, n, 5126, "VEC4");
    }

    asset.doc = {{"asset", {{"version", "2.0"}, {"generator", "ppom built-in sample"}}},
                 {"scene", 0},
                 {"scenes", {{{"nodes", {0}}}}},
                 {"nodes", {{{"mesh", 0}, {"name", materialName}}}},
                 {"materials",
                  {{{"name", materialName},
                    {"pbrMetallicRoughness", {{"baseColorFactor", {color.r, color.g, color.b, 1.0}}, {"metallicFactor", 0.0}, {"roughnessFactor", 0.8}}}}}},
                 {"meshes",
                  {{{"primitives",
                     {{{"attributes", {{"POSITION", 0}, {"NORMAL", 1}, {"TEXCOORD_0", 2}}}, {"indices", 3}, {"material", 0}}}}}}},
                 {"accessors", accessors},
                 {"bufferViews", views}};
    if (tangents) asset.doc["meshes"][0]["primitives"][0]["attributes"]["TANGENT"] = 4;
    asset.buffers.push_back(std::move(bytes));
    return asset;
}

void writeAsset(Asset asset, const std::string& path)
{
    OutputBuilder out(asset, path);
    writeOutputFiles(out.finish());
}

namespace {

HeightImage toImage(const samples::Height& height, const std::string& path)
{
    HeightImage image;
    image.path = path;
    image.width = height.width;
    image.height = height.height;
    image.texels = height.texels;
    return image;
}

struct SampleScene {
    const char* name;
    samples::Mesh mesh;
    const char* heightName;
    samples::Height height;
    double scale, offset;
    glm::vec3 color;
    std::vector<std::pair<std::string, samples::Rgba8>> maps;  // file name, image: the textured sample's
};

void saveRgba8Png(const samples::Rgba8& image, const std::string& path)
{
    auto output = OIIO::ImageOutput::create(path);
    OIIO::ImageSpec spec(image.width, image.height, 4, OIIO::TypeDesc::UINT8);
    if (!output || !output->open(path, spec) || !output->write_image(OIIO::TypeDesc::UINT8, image.texels.data()) ||
        !output->close())
        fail(Status::Write, path + ": cannot write material map");
}

// The textured sample: a 2 x 2 wall of bricks (samples::texturedBricks) whose colour, normal and
// occlusion-roughness-metallic maps come with its height map, as an artist's bricks would.
SampleScene texturedSample()
{
    const float scale = 0.06f, unitsPerUv = 2.0f;  // samples::plane(.., 1): 2 units per unit of UV
    samples::TexturedBricks bricks = samples::texturedBricks(512, 4, 8, scale, unitsPerUv);
    samples::Mesh wall = samples::plane(16, 1.0f);
    wall.tangents.assign(wall.positions.size(), glm::vec4(1.0f, 0.0f, 0.0f, 1.0f));  // a normal map wants TANGENT (the validator warns otherwise)
    SampleScene scene{"textured", wall, "textured_height", bricks.height, scale, 0.0, {1.0f, 1.0f, 1.0f}, {}};
    scene.maps = {{"textured_basecolor.png", bricks.baseColor},
                  {"textured_orm.png", bricks.occlusionRoughnessMetallic},
                  {"textured_normal.png", bricks.normal}};
    return scene;
}

// The sample's maps as the material's textures: base colour, metallic-roughness and occlusion
// from the one ORM image (glTF's packing), normal. Images by URI beside the source; the cooked
// GLB embeds them.
void addMaterialMaps(Asset& asset, const SampleScene& scene)
{
    if (scene.maps.empty()) return;
    Json& doc = asset.doc;
    for (const auto& [file, image] : scene.maps) {
        doc["images"].push_back({{"uri", file}});
        doc["textures"].push_back({{"source", doc["images"].size() - 1}, {"sampler", 0}});
    }
    doc["samplers"] = Json::array({{{"magFilter", 9729}, {"minFilter", 9987}, {"wrapS", 10497}, {"wrapT", 10497}}});
    Json& material = doc["materials"][0];
    material["pbrMetallicRoughness"] = {{"baseColorTexture", {{"index", 0}}}, {"metallicRoughnessTexture", {{"index", 1}}},
                                        {"metallicFactor", 1.0}, {"roughnessFactor", 1.0}};
    material["occlusionTexture"] = {{"index", 1}, {"strength", 1.0}};
    material["normalTexture"] = {{"index", 2}, {"scale", 1.0}};
}

}  // namespace

CookResult cookBuiltinSample(const Settings& settings)
{
    CookResult total;
    try {
        fs::create_directories(settings.output);
        std::vector<SampleScene> scenes;
        scenes.push_back({"sphere", samples::uvSphere(25, 11, 1.0f), "bricks", samples::bricks(512, 512, 8, 16), 0.08, -0.04,
                          {0.75f, 0.35f, 0.25f}});
        scenes.push_back({"cylinder", samples::cylinder(70, 50, 0.5f, 2.0f), "thin", samples::thinFeatures(512, 512), 0.05,
                          0.0, {0.6f, 0.6f, 0.65f}});
        scenes.push_back(texturedSample());
        for (const SampleScene& scene : scenes) {
            fs::path dir(settings.output);
            std::string source = (dir / (std::string(scene.name) + ".source.glb")).string();
            std::string heightPath = (dir / (std::string(scene.heightName) + ".png")).string();
            for (const auto& [file, image] : scene.maps) saveRgba8Png(image, (dir / file).string());
            Asset asset = meshAsset(scene.mesh, scene.name, scene.color);
            addMaterialMaps(asset, scene);
            asset.path = source;  // the maps' URIs resolve from here
            asset.baseDir = dir.string();
            writeAsset(std::move(asset), source);
            saveHeightImagePng(toImage(scene.height, heightPath), heightPath);

            Settings one = settings;
            one.input = source;
            one.output = (dir / (std::string(scene.name) + ".glb")).string();
            one.heights = {{"", heightPath}};
            one.heightScale = scene.scale;
            one.heightOffset = scene.offset;
            one.reportPath = settings.reportPath.empty() ? "" : (dir / (std::string(scene.name) + ".report.json")).string();
            one.depfilePath.clear();
            CookResult result = cookAndReport(one);
            total.warnings.insert(total.warnings.end(), result.warnings.begin(), result.warnings.end());
            if (result.status != Status::Ok) return result;
            if (settings.verbose) printStatistics(stdout, one, result);
        }
    } catch (const CookError& e) {
        total.status = e.status;
        total.message = e.message;
    } catch (const std::exception& e) {
        total.status = Status::Write;
        total.message = settings.output + ": " + e.what();
    }
    return total;
}

}  // namespace ppom::cook
