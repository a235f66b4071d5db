// cook.cpp - the pipeline: load -> height maps -> max-mip -> shell per primitive -> write
// (write.cpp: the extension's JSON and the output files).
#include "cook.h"

#include <chrono>
#include <filesystem>
#include <optional>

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

// The height map is sampled like the material's baseColorTexture, so a height map authored
// alongside the colour map lines up with it.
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

// Half a quantisation step of the source map, in glTF units: a region stored at the "mid level"
// of an 8-bit map (128/255, not exactly 0.5) still counts as undisplaced.
double defaultFlatTolerance(const HeightImage& image, double combinedScale)
{
    // The margin keeps the decision off the knife edge: an 8-bit mid-grey with offset -scale/2
    // lies exactly half a step from zero, and rounding must not decide which side it falls on.
    return 0.5 * std::abs(combinedScale) / (image.sourceBits == 8 ? 255.0 : 65535.0) * (1.0 + 1e-6);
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

// ---- stages -------------------------------------------------------------------------------------

// Cooking a cooked file again would stack a second shell on the first: refused.
Asset loadUncookedAsset(const Settings& settings)
{
    Asset asset = loadAsset(settings.input, settings);
    const Json& doc = asset.doc;
    if (doc.contains("extensionsUsed"))
        for (const auto& e : doc["extensionsUsed"])
            if (e == format::kExtensionName)
                fail(Status::Unsupported, settings.input + ": already cooked (uses " + format::kExtensionName + ")");
    return asset;
}

std::vector<CookedHeightMap> decodeHeightMaps(const std::vector<std::string>& paths, const Settings& settings,
                                              Asset& asset)
{
    std::vector<CookedHeightMap> maps(paths.size());
    for (size_t i = 0; i < maps.size(); ++i) {
        maps[i].image = loadHeightImage(paths[i], settings.heightChannel, settings);
        asset.dependencies.push_back(paths[i]);
    }
    return maps;
}

void buildMaxMips(std::vector<CookedHeightMap>& maps, const Settings& settings, int threads)
{
    for (auto& map : maps)
        map.levels = buildMaxMip({map.image.width, map.image.height, std::move(map.image.texels)}, settings.wrapS,
                                 settings.wrapT, threads);
}

// The shell stage: a prism shell for every triangle primitive whose material has a height map.
class ShellStage {
public:
    ShellStage(Asset& asset, const std::vector<CookedHeightMap>& maps, const std::vector<int>& mapOfMaterial,
               const Settings& settings, int threads, CookResult& result)
        : asset_(asset), maps_(maps), mapOfMaterial_(mapOfMaterial), settings_(settings), threads_(threads),
          result_(result), materialCount_(asset.doc.contains("materials") ? asset.doc["materials"].size() : 0)
    {
    }

    std::vector<CookedPrimitive> run()
    {
        std::vector<CookedPrimitive> cooked;
        // Non-const: operator[] on a missing member must insert, not assert.
        Json& doc = asset_.doc;
        const size_t meshCount = doc.contains("meshes") ? doc["meshes"].size() : 0;
        Progress progress("shell", meshCount);
        for (size_t m = 0; m < meshCount; ++m, progress.advance()) {
            const Json& primitives = doc["meshes"][m]["primitives"];
            for (size_t p = 0; p < primitives.size(); ++p)
                if (std::optional<CookedPrimitive> c = cookPrimitive(m, p, primitives[p])) cooked.push_back(std::move(*c));
        }
        progress.finish();
        return cooked;
    }

private:
    // The primitive with its shell, or nothing when it passes through unchanged.
    std::optional<CookedPrimitive> cookPrimitive(size_t m, size_t p, const Json& primitive)
    {
        CookStats& stats = result_.stats;
        std::string where = settings_.input + ": mesh " + std::to_string(m) + " primitive " + std::to_string(p);
        size_t material = materialOf(primitive, where);
        int mapIndex = mapOfMaterial_[material == kNoMaterial ? materialCount_ : material];
        if (mapIndex < 0) {
            ++stats.primitivesPassedThrough;
            return std::nullopt;
        }
        const Json* materialJson = material == kNoMaterial ? nullptr : &asset_.doc["materials"][material];
        UvSource uv = uvSourceOf(materialJson, settings_.inheritUvTransform);
        if (std::string reason = passThroughReason(primitive, uv.texCoord); !reason.empty()) {
            result_.warnings.push_back(where + ": " + reason + "; passed through without a prism shell");
            ++stats.primitivesPassedThrough;
            return std::nullopt;
        }
        Geometry geometry = loadGeometry(asset_, int(m), int(p), uv.texCoord);
        if (geometry.normals.empty())
            result_.warnings.push_back(where + ": has no normals; extruding along computed vertex normals");
        const CookedHeightMap& map = maps_[size_t(mapIndex)];
        ShellParams params = shellParams(map, uv);
        Shell shell = buildShell(geometry, params, where, result_.warnings);
        addShellStats(stats, shell);
        if (shell.prismTriangles.empty()) {
            // Nothing displaced: the base mesh is the whole answer (and glTF forbids the empty
            // accessors an extension object would need).
            ++stats.primitivesPassedThrough;
            return std::nullopt;
        }
        ++stats.primitivesCooked;
        return CookedPrimitive{m, p, material, size_t(mapIndex), uv, params.valueScale, params.valueOffset, std::move(shell)};
    }

    // Why a primitive with a height map cannot have a shell although it is valid glTF (the
    // validator at most warns), or "" when it can.
    std::string passThroughReason(const Json& primitive, int texCoord) const
    {
        if (smallIntOr(primitive, "mode", 4) != 4) return "not a triangle list";
        const Json* attributes = primitive.contains("attributes") ? &primitive["attributes"] : nullptr;
        if (!attributes || !attributes->is_object() || !attributes->contains("POSITION")) return "has no POSITION";
        if (int64_t buffer = gltf::datalessBufferRead(asset_, primitive); buffer >= 0)
            return "reads buffer " + std::to_string(buffer) + ", whose bytes are not in the file";
        std::string uvName = "TEXCOORD_" + std::to_string(texCoord);
        if (!attributes->contains(uvName)) return "has no " + uvName + " (the height map's UV set)";
        // The validator warns about a triangle list whose index count is not a multiple of 3 (a GPU
        // drops the rest); a shell of its first triangles would disagree with other readers.
        if (primitive.contains("indices") && primitive["indices"].is_number_unsigned()) {
            size_t index = primitive["indices"].get<size_t>();
            auto accessors = asset_.doc.find("accessors");  // find: operator[] would add the key
            if (accessors != asset_.doc.end() && accessors->is_array() && index < accessors->size() &&
                (*accessors)[index].is_object() && (*accessors)[index].value("type", "") == "SCALAR") {
                // (Indices of another type are malformed: loadGeometry refuses them.)
                uint64_t count = (*accessors)[index].value("count", uint64_t(0));
                if (count % 3 != 0) return "index count " + std::to_string(count) + " is not a multiple of 3";
            }
        }
        return "";
    }

    size_t materialOf(const Json& primitive, const std::string& where) const
    {
        if (!primitive.contains("material")) return kNoMaterial;
        const Json& index = primitive["material"];
        if (!index.is_number_unsigned() || index.get<size_t>() >= materialCount_)
            fail(Status::Load, where + ": material index out of range");
        return index.get<size_t>();
    }

    ShellParams shellParams(const CookedHeightMap& map, const UvSource& uv) const
    {
        ShellParams params;
        params.level0 = &map.levels[0];
        params.wrapS = settings_.wrapS;
        params.wrapT = settings_.wrapT;
        params.uvTransform = uv.transform;
        params.valueScale = settings_.heightScale * map.image.valueScale;
        params.valueOffset = settings_.heightScale * map.image.valueOffset + settings_.heightOffset;
        params.flatTolerance = settings_.flatTolerance >= 0 ? settings_.flatTolerance
                                                            : defaultFlatTolerance(map.image, params.valueScale);
        params.weldTolerance = settings_.weldTolerance;
        params.skipDegenerate = settings_.skipDegenerate;
        params.threads = threads_;
        return params;
    }

    Asset& asset_;
    const std::vector<CookedHeightMap>& maps_;
    const std::vector<int>& mapOfMaterial_;
    const Settings& settings_;
    const int threads_;
    CookResult& result_;
    const size_t materialCount_;
};

void cookInto(const Settings& settings, CookResult& result)
{
    CookStats& stats = result.stats;
    StageTimer timer(stats);
    const int threads = resolveThreads(settings.threads);
    // Draco moves the base meshes into its own streams, meshopt compresses the views in place: one
    // codec per file keeps every reader's decode path to one extension.
    if (settings.dracoOutput && settings.meshoptOutput)
        fail(Status::Usage, settings.output + ": --meshopt and --draco exclude each other (choose one)");
    Asset asset = loadUncookedAsset(settings);
    result.warnings.insert(result.warnings.end(), asset.warnings.begin(), asset.warnings.end());
    timer.lap("load");

    std::vector<std::string> heightPaths;
    std::vector<int> mapOfMaterial = bindMaterials(asset.doc, settings, heightPaths);
    std::vector<CookedHeightMap> maps = decodeHeightMaps(heightPaths, settings, asset);
    timer.lap("height decode");
    buildMaxMips(maps, settings, threads);
    timer.lap("max-mip");

    // Before the writer takes the buffers.
    std::vector<CookedPrimitive> cooked = ShellStage(asset, maps, mapOfMaterial, settings, threads, result).run();
    timer.lap("shell");
    if (stats.primitivesCooked == 0) result.warnings.push_back(settings.input + ": no primitive got a prism shell");
    std::vector<DracoPrimitive> draco;
    if (settings.dracoOutput) {
        draco = encodeDraco(asset, result.warnings);
        timer.lap("draco");
    }

    // Every warning is known by now (writing adds none): --strict stops before anything is written.
    if (settings.strict && !result.warnings.empty())
        fail(Status::Unsupported, settings.input + ": --strict: " + std::to_string(result.warnings.size()) +
                                      (result.warnings.size() == 1 ? " warning" : " warnings") + " count as errors");
    std::vector<OutputFile> files = assembleOutput(asset, maps, cooked, draco, settings, stats);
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
