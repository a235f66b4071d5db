// cook.cpp - the pipeline: load -> height maps -> max-mip -> shell per primitive -> write.
#include "cook.h"

#include <chrono>
#include <filesystem>
#include <map>

#include <ppom/format.h>

#include "draco_out.h"
#include "progress.h"
#include "report.h"
#include "write.h"

namespace ppom::cook {
namespace fs = std::filesystem;

void fail(Status status, std::string message) { throw CookError{status, std::move(message)}; }

gltf::LoadOptions loadOptions(const Settings& settings) { return {settings.memoryBudget, settings.allowExternalUris}; }

Asset loadAsset(const std::string& path, const Settings& settings) { return gltf::loadAsset(path, loadOptions(settings)); }

namespace {

class StageTimer {
public:
    explicit StageTimer(CookStats& stats) : stats_(stats) {}
    void lap(const char* stage)
    {
        auto now = std::chrono::steady_clock::now();
        stats_.stageSeconds.emplace_back(stage, std::chrono::duration<double>(now - last_).count());
        last_ = now;
    }

private:
    CookStats& stats_;
    std::chrono::steady_clock::time_point last_ = std::chrono::steady_clock::now();
};

// Which height map each material uses: a binding by name or index wins over the catch-all.
std::vector<int> bindMaterials(const Json& doc, const Settings& settings, std::vector<std::string>& paths)
{
    size_t materialCount = doc.contains("materials") ? doc["materials"].size() : 0;
    // One extra slot for primitives without a material (index materialCount).
    std::vector<int> pathOfMaterial(materialCount + 1, -1);
    auto pathIndex = [&](const std::string& path) {
        for (size_t i = 0; i < paths.size(); ++i)
            if (paths[i] == path) return int(i);
        paths.push_back(path);
        return int(paths.size() - 1);
    };
    for (const auto& binding : settings.heights)
        if (binding.material.empty()) std::fill(pathOfMaterial.begin(), pathOfMaterial.end(), pathIndex(binding.path));
    for (const auto& binding : settings.heights) {
        if (binding.material.empty()) continue;
        bool found = false;
        for (size_t m = 0; m < materialCount; ++m) {
            const Json& material = doc["materials"][m];
            bool byName = material.contains("name") && material["name"] == binding.material;
            bool byIndex = binding.material == std::to_string(m);
            if (byName || byIndex) {
                pathOfMaterial[m] = pathIndex(binding.path);
                found = true;
            }
        }
        if (!found) fail(Status::Usage, settings.input + ": no material named or numbered '" + binding.material + "'");
    }
    return pathOfMaterial;
}

// The UV set and transform the height map is sampled with: the material's baseColorTexture's,
// so a height map authored alongside the colour map lines up with it.
struct UvSource {
    int texCoord = 0;
    UvTransform transform;
};

UvSource uvSourceOf(const Json* material, bool inherit)
{
    UvSource source;
    if (!inherit || !material) return source;
    auto pbr = material->find("pbrMetallicRoughness");
    if (pbr == material->end() || !pbr->contains("baseColorTexture")) return source;
    const Json& info = (*pbr)["baseColorTexture"];
    source.texCoord = smallIntOr(info, "texCoord", 0);
    if (info.contains("extensions") && info["extensions"].contains("KHR_texture_transform")) {
        const Json& t = info["extensions"]["KHR_texture_transform"];
        if (t.contains("offset")) source.transform.offset = {t["offset"][0].get<float>(), t["offset"][1].get<float>()};
        if (t.contains("scale")) source.transform.scale = {t["scale"][0].get<float>(), t["scale"][1].get<float>()};
        source.transform.rotation = t.value("rotation", 0.0f);
        source.texCoord = smallIntOr(t, "texCoord", source.texCoord);
    }
    return source;
}

struct CookedHeightMap {
    HeightImage image;
    std::vector<MipLevel> levels;
    int outputIndex = -1;  // index in the root extension's heightMaps
};

// Half a quantisation step of the source map, in glTF units: a region stored at the "mid level"
// of an 8-bit map (128/255, not exactly 0.5) still counts as undisplaced.
double defaultFlatTolerance(const HeightImage& image, double combinedScale)
{
    // The margin keeps the decision off the knife edge: an 8-bit mid-grey with offset -scale/2
    // lies exactly half a step from zero, and rounding must not decide which side it falls on.
    return 0.5 * std::abs(combinedScale) / (image.sourceBits == 8 ? 255.0 : 65535.0) * (1.0 + 1e-6);
}

Json heightMapJson(OutputBuilder& out, const CookedHeightMap& map, const Settings& settings, CookStats& stats)
{
    Json entry = Json::object();
    entry[format::key::kWidth] = map.image.width;
    entry[format::key::kHeight] = map.image.height;
    entry[format::key::kFormat] = format::kHeightFormatR16;
    entry[format::key::kWrapS] = wrapGltfEnum(settings.wrapS);
    entry[format::key::kWrapT] = wrapGltfEnum(settings.wrapT);
    Json levels = Json::array();
    for (const MipLevel& level : map.levels) {
        size_t bytes = level.texels.size() * sizeof(uint16_t);
        levels.push_back({{format::key::kBufferView, out.addBufferView(level.texels.data(), bytes, 0)}});
        stats.bytesHeightLevels += bytes;
    }
    entry[format::key::kLevels] = levels;
    return entry;
}

Json primitiveJson(OutputBuilder& out, const Shell& shell, CookStats& stats)
{
    size_t prisms = shell.prismTriangles.size();
    Json ext = Json::object();
    ext[format::key::kExtrusion] = out.addAccessor(shell.extrusion.data(), shell.extrusion.size(), 5126, "VEC3", 12);
    ext[format::key::kPrismTriangles] = out.addAccessor(shell.prismTriangles.data(), prisms, 5125, "SCALAR", 4);
    ext[format::key::kHeightBounds] = out.addAccessor(shell.bounds.data(), prisms, 5123, "VEC2", 4);
    ext[format::key::kNeighbors] = out.addAccessor(shell.neighbors.data(), prisms, 5125, "VEC3", 12);
    ext[format::key::kSlabDiagonals] = out.addAccessor(shell.diagonals.data(), prisms, 5121, "SCALAR", 1);
    stats.bytesExtrusion += shell.extrusion.size() * 12;
    stats.bytesPrismStreams += prisms * format::kBytesPerPrism;
    return ext;
}

void addShellStats(CookStats& stats, const Shell& shell)
{
    stats.triangles += shell.triangleCount;
    stats.prisms += shell.prismTriangles.size();
    stats.flatTriangles += shell.flatTriangles;
    stats.degenerateTriangles += shell.degenerateTriangles;
    stats.boundaryEdges += shell.boundaryEdges;
    stats.nonManifoldEdges += shell.nonManifoldEdges;
    stats.zeroDirections += shell.zeroDirections;
}

void cookInto(const Settings& settings, CookResult& result)
{
    CookStats& stats = result.stats;
    StageTimer timer(stats);
    const int threads = resolveThreads(settings.threads);
    Asset asset = loadAsset(settings.input, settings);
    Json& doc = asset.doc;
    if (doc.contains("extensionsUsed"))
        for (const auto& e : doc["extensionsUsed"])
            if (e == format::kExtensionName)
                fail(Status::Unsupported, settings.input + ": already cooked (uses " + format::kExtensionName + ")");
    timer.lap("load");

    std::vector<std::string> heightPaths;
    std::vector<int> pathOfMaterial = bindMaterials(doc, settings, heightPaths);
    std::vector<CookedHeightMap> maps(heightPaths.size());
    for (size_t i = 0; i < maps.size(); ++i) {
        maps[i].image = loadHeightImage(heightPaths[i], settings.heightChannel, settings);
        asset.dependencies.push_back(heightPaths[i]);
    }
    timer.lap("height decode");
    for (auto& map : maps)
        map.levels = buildMaxMip({map.image.width, map.image.height, std::move(map.image.texels)}, settings.wrapS,
                                 settings.wrapT, threads);
    timer.lap("max-mip");

    // Shell stage: every primitive with a height map, before the writer takes the buffers.
    struct CookedPrimitive {
        size_t mesh, primitive, material;
        size_t map;
        UvSource uv;
        double heightScale, heightOffset;
        Shell shell;
    };
    std::vector<CookedPrimitive> cooked;
    const size_t materialCount = doc.contains("materials") ? doc["materials"].size() : 0;
    const size_t meshCount = doc.contains("meshes") ? doc["meshes"].size() : 0;
    Progress progress("shell", meshCount);
    for (size_t m = 0; m < meshCount; ++m, progress.advance()) {
        const Json& primitives = doc["meshes"][m]["primitives"];
        for (size_t p = 0; p < primitives.size(); ++p) {
            const Json& primitive = primitives[p];
            std::string where = settings.input + ": mesh " + std::to_string(m) + " primitive " + std::to_string(p);
            size_t material = materialCount;  // the slot for "no material"
            if (primitive.contains("material")) {
                const Json& index = primitive["material"];
                if (!index.is_number_unsigned() || index.get<size_t>() >= materialCount)
                    fail(Status::Load, where + ": material index out of range");
                material = index.get<size_t>();
            }
            int pathIndex = pathOfMaterial[material];
            if (pathIndex < 0) {
                ++stats.primitivesPassedThrough;
                continue;
            }
            if (smallIntOr(primitive, "mode", 4) != 4) {
                result.warnings.push_back(where + ": not a triangle list; passed through without a prism shell");
                ++stats.primitivesPassedThrough;
                continue;
            }
            const Json* materialJson = material < materialCount ? &doc["materials"][material] : nullptr;
            UvSource uv = uvSourceOf(materialJson, settings.inheritUvTransform);
            Geometry geometry = loadGeometry(asset, int(m), int(p), uv.texCoord);
            if (geometry.normals.empty())
                result.warnings.push_back(where + ": has no normals; extruding along computed vertex normals");

            const CookedHeightMap& map = maps[size_t(pathIndex)];
            ShellParams params;
            params.level0 = &map.levels[0];
            params.wrapS = settings.wrapS;
            params.wrapT = settings.wrapT;
            params.uvTransform = uv.transform;
            params.valueScale = settings.heightScale * map.image.valueScale;
            params.valueOffset = settings.heightScale * map.image.valueOffset + settings.heightOffset;
            params.flatTolerance = settings.flatTolerance >= 0 ? settings.flatTolerance
                                                               : defaultFlatTolerance(map.image, params.valueScale);
            params.skipDegenerate = settings.skipDegenerate;
            params.threads = threads;
            Shell shell = buildShell(geometry, params, where, result.warnings);
            addShellStats(stats, shell);
            if (shell.prismTriangles.empty()) {
                // Nothing displaced: the base mesh is the whole answer (and glTF forbids the
                // empty accessors an extension object would need).
                ++stats.primitivesPassedThrough;
                continue;
            }
            ++stats.primitivesCooked;
            cooked.push_back({m, p, material, size_t(pathIndex), uv, params.valueScale, params.valueOffset, std::move(shell)});
        }
    }
    progress.finish();
    timer.lap("shell");
    if (stats.primitivesCooked == 0) result.warnings.push_back(settings.input + ": no primitive got a prism shell");

    std::vector<DracoPrimitive> draco;
    if (settings.dracoOutput) {
        draco = encodeDraco(asset, result.warnings);
        timer.lap("draco");
    }

    // Write stage: the extension objects and streams, appended to the input's content.
    OutputBuilder out(asset, settings.output);
    size_t streamBytes = 0, views = 0;
    for (const CookedHeightMap& map : maps)
        for (const MipLevel& level : map.levels) streamBytes += level.texels.size() * 2, ++views;
    for (const CookedPrimitive& c : cooked)
        streamBytes += c.shell.extrusion.size() * 12 + c.shell.prismTriangles.size() * format::kBytesPerPrism, views += 5;
    for (const DracoPrimitive& d : draco) streamBytes += d.bytes.size(), ++views;
    out.reserve(streamBytes + views * 16);
    applyDraco(out, draco);
    Json rootExt = {{format::key::kVersion, format::kFormatVersion}, {format::key::kHeightMaps, Json::array()}};
    std::map<size_t, Json> materialExts;  // material index -> its extension object
    int defaultMaterial = -1;             // created for primitives without a material
    for (CookedPrimitive& c : cooked) {
        CookedHeightMap& map = maps[c.map];
        if (map.outputIndex < 0) {
            map.outputIndex = int(rootExt[format::key::kHeightMaps].size());
            rootExt[format::key::kHeightMaps].push_back(heightMapJson(out, map, settings, stats));
            stats.heightMaps.push_back(map.image.path + " " + std::to_string(map.image.width) + "x" +
                                       std::to_string(map.image.height) + ", " + std::to_string(map.levels.size()) +
                                       " levels");
            map.levels = {};  // the writer holds its own copy now; keeps peak memory down
        }
        Json& primitive = doc["meshes"][c.mesh]["primitives"][c.primitive];
        if (c.material == materialCount) {
            if (defaultMaterial < 0) {
                doc["materials"].push_back(Json::object());  // the glTF default material, made explicit
                defaultMaterial = int(doc["materials"].size() - 1);
            }
            primitive["material"] = defaultMaterial;
            c.material = size_t(defaultMaterial);
        }
        Json materialExt = {{format::key::kHeightMap, map.outputIndex},
                            {format::key::kHeightScale, c.heightScale},
                            {format::key::kHeightOffset, c.heightOffset},
                            {format::key::kTexCoord, c.uv.texCoord}};
        if (!c.uv.transform.identity())
            materialExt[format::key::kUvTransform] = {
                {format::key::kOffset, {c.uv.transform.offset.x, c.uv.transform.offset.y}},
                {format::key::kRotation, c.uv.transform.rotation},
                {format::key::kScale, {c.uv.transform.scale.x, c.uv.transform.scale.y}}};
        materialExts[c.material] = materialExt;
        primitive["extensions"][format::kExtensionName] = primitiveJson(out, c.shell, stats);
        c.shell = Shell();  // release as we go
    }
    for (auto& [material, ext] : materialExts) doc["materials"][material]["extensions"][format::kExtensionName] = ext;
    if (stats.primitivesCooked > 0) {
        doc["extensions"][format::kExtensionName] = rootExt;
        out.declareExtension(format::kExtensionName);
    }
    std::vector<OutputFile> files = out.finish(settings.embedBuffers);
    for (const auto& f : files) stats.bytesOutput += f.size();
    writeOutputFiles(files);
    timer.lap("write");
    if (!settings.depfilePath.empty()) writeDepfile(settings.depfilePath, settings.output, asset.dependencies);
    if (!settings.reportPath.empty()) writeReport(settings.reportPath, settings, result);
}

}  // namespace

CookResult cook(const Settings& settings)
{
    CookResult result;
    try {
        cookInto(settings, result);
    } catch (const CookError& e) {
        result.status = e.status;
        result.message = e.message;
    } catch (const gltf::Error& e) {
        result.status = e.kind == gltf::ErrorKind::Unsupported ? Status::Unsupported : Status::Load;
        result.message = e.message;
    } catch (const std::bad_alloc&) {
        result.status = Status::Load;
        result.message = settings.input + ": out of memory";
    } catch (const std::exception& e) {
        // nlohmann::json type errors on malformed (but JSON-valid) input land here.
        result.status = Status::Load;
        result.message = settings.input + ": malformed glTF: " + e.what();
    }
    return result;
}

}  // namespace ppom::cook
