// main.cpp - ppom-cook: argv -> Settings -> cook(). Everything else lives in the stages.
#include <algorithm>
#include <cctype>
#include <cstdio>
#include <filesystem>

#include <CLI/CLI.hpp>

#include <ppom/format.h>

#include "cook.h"
#include "ppom_cli/exit_codes.h"
#include "ppom_cli/memory_budget.h"
#include "ppom_cli/version.h"
#include "report.h"

namespace {
using namespace ppom::cook;
using ppom::cli::Exit;
using ppom::cli::exitStatus;

// Status values are the shared exit codes (cook.h defines them from ppom_cli/exit_codes.h).
Exit exitOf(Status status) { return Exit(int(status)); }

const std::map<std::string, Wrap> kWraps = {{"repeat", Wrap::Repeat}, {"clamp", Wrap::Clamp}, {"mirror", Wrap::Mirror}};

HeightBinding parseBinding(const std::string& text)
{
    // MATERIAL=FILE binds one material (by name or index); a bare FILE binds every material.
    // A path containing '=' can be bound to all materials with an empty name: "=FILE".
    size_t eq = text.find('=');
    if (eq == std::string::npos) return {"", text};
    return {text.substr(0, eq), text.substr(eq + 1)};
}

// Without -i, -o names the folder the built-in sample is written into: a glTF file name there is
// a forgotten -i, not a folder to create.
std::string checkSampleSettings(const Settings& s, std::string ext)
{
    std::transform(ext.begin(), ext.end(), ext.begin(), [](unsigned char c) { return char(std::tolower(c)); });
    if (ext == ".gltf" || ext == ".glb")
        return "-o " + s.output + " names a glTF file, but there is no -i to cook into it (without -i, -o is the folder for the built-in sample)";
    std::error_code ec;
    if (std::filesystem::exists(s.output, ec) && !std::filesystem::is_directory(s.output, ec))
        return "-o " + s.output + " is a file, not a folder for the built-in sample";
    if (!s.heights.empty()) return "--height needs -i (the built-in sample brings its own height maps)";
    return "";
}

// Conflicts are refused before any work starts.
std::string checkSettings(const Settings& s)
{
    namespace fs = std::filesystem;
    if (s.output.empty()) return "-o is required";
    std::string ext = fs::path(s.output).extension().string();
    if (s.input.empty()) return checkSampleSettings(s, ext);
    if (ext != ".gltf" && ext != ".glb") return "output " + s.output + " must end in .gltf or .glb";
    if (s.embedBuffers && ext == ".glb") return "--embed applies to .gltf output only";
    if (s.heights.empty()) return "no height map given (--height FILE or --height MATERIAL=FILE)";
    for (const auto& h : s.heights)
        if (h.path.empty()) return "--height " + h.material + "= names no file";
    std::error_code ec;
    if (fs::equivalent(s.input, s.output, ec)) return "output would overwrite the input " + s.input;
    return "";
}

}  // namespace

int main(int argc, char** argv)
{
    Settings settings;
    std::vector<std::string> heights;
    std::string wrap, wrapS, wrapT;
    bool noUvInherit = false;

    CLI::App app{"ppom-cook: cooks glTF 2.0 assets and height maps into a prism shell for prism parallax occlusion "
                 "mapping (extension " +
                 std::string(ppom::format::kExtensionName) + ").\nWith no -i, writes and cooks the built-in sample into the folder -o."};
    app.add_option("-i,--input", settings.input, "input .gltf or .glb (Draco and quantized meshes included)");
    app.add_option("-o,--output", settings.output, "output .gltf or .glb; a folder for the built-in sample");
    app.add_option("--height", heights, "height map FILE for every material, or MATERIAL=FILE for one (name or index); repeatable")
        ->type_name("[MATERIAL=]FILE");
    app.add_option("--height-scale", settings.heightScale, "glTF units per unit of stored height (default 1)");
    app.add_option("--height-offset", settings.heightOffset, "glTF units added to every height; -scale/2 for a mid-level-0.5 map (default 0)");
    app.add_option("--height-channel", settings.heightChannel, "image channel holding the height (default 0)");
    app.add_option("--wrap", wrap, "height map wrap mode for both axes")->check(CLI::IsMember({"repeat", "clamp", "mirror"}));
    app.add_option("--wrap-s", wrapS, "wrap mode along u (overrides --wrap)")->check(CLI::IsMember({"repeat", "clamp", "mirror"}));
    app.add_option("--wrap-t", wrapT, "wrap mode along v (overrides --wrap)")->check(CLI::IsMember({"repeat", "clamp", "mirror"}));
    app.add_flag("--no-uv-inherit", noUvInherit,
                 "sample heights with TEXCOORD_0 untransformed instead of the baseColorTexture's texCoord and KHR_texture_transform");
    app.add_option("--flat-tolerance", settings.flatTolerance,
                   "glTF units within which a constant-height triangle counts as undisplaced and gets no prism "
                   "(default: half a step of the height map's bit depth)");
    app.add_option("--weld-tolerance", settings.weldTolerance,
                   "positions closer than REL times the primitive's bounding-box diagonal are one vertex for adjacency, "
                   "extrusion directions and degenerate triangles (the base mesh keeps its positions; 0: bit-equal only; "
                   "default 1e-6)")
        ->type_name("REL")
        ->check(CLI::Range(0.0, 1.0));
    bool skipDegenerate = false;  // the default now; the flag stays for scripts that pass it
    app.add_flag("--skip-degenerate", skipDegenerate, "(the default) degenerate triangles get no prism, with a warning");
    app.add_flag("--strict", settings.strict,
                 "every warning is an error (exit 3, nothing written): degenerate triangles, primitives passed through, "
                 "images of no known format, bad prisms");
    app.add_flag("--embed", settings.embedBuffers,
                 ".gltf output: embed the buffer and the images (of known formats) as data URIs instead of writing a .bin");
    app.add_flag("--draco", settings.dracoOutput,
                 "compress the base meshes with KHR_draco_mesh_compression (lossless: no quantization, so the shell stays exact)");
    app.add_flag("--meshopt", settings.meshoptOutput,
                 "compress the base meshes and the shell's streams and height levels with EXT_meshopt_compression "
                 "(lossless: no filters; the extension becomes required)")
        ->excludes("--draco");
    app.add_flag("--allow-external-uris", settings.allowExternalUris, "allow input URIs that point outside the input's folder");
    ppom::cli::addMemoryBudgetOption(app, settings.memoryBudget);
    app.add_option("-j,--threads", settings.threads, "worker threads (default: all cores; the output does not depend on it)");
    app.add_flag("-v,--verbose", settings.verbose, "print input:/output: statistics and time per stage");
    app.add_option("-r,--report", settings.reportPath,
                   "write a JSON report (statistics, warnings, time per stage; a failed cook's holds its status and message). "
                   "Without -i: NAME.report.json per sample scene in the folder");
    app.add_option("--depfile", settings.depfilePath, "write a Make/Ninja depfile listing every file read");
    app.set_version_flag("--version", ppom::cli::versionText("ppom-cook"), "print the tool and format versions");
    try {
        app.parse(argc, argv);
    } catch (const CLI::ParseError& e) {
        return exitStatus(app.exit(e) == 0 ? Exit::Ok : Exit::Usage);
    }
    for (const auto& h : heights) settings.heights.push_back(parseBinding(h));
    if (!wrap.empty()) settings.wrapS = settings.wrapT = kWraps.at(wrap);
    if (!wrapS.empty()) settings.wrapS = kWraps.at(wrapS);
    if (!wrapT.empty()) settings.wrapT = kWraps.at(wrapT);
    settings.inheritUvTransform = !noUvInherit;
    if (std::string problem = checkSettings(settings); !problem.empty()) {
        std::fprintf(stderr, "Error: %s\n", problem.c_str());
        return exitStatus(Exit::Usage);
    }

    CookResult result = settings.input.empty() ? cookBuiltinSample(settings) : cookAndReport(settings);
    for (const auto& w : result.warnings) std::fprintf(stderr, "Warning: %s\n", w.c_str());
    if (result.status != Status::Ok) {
        std::fprintf(stderr, "Error: %s\n", result.message.c_str());
        return exitStatus(exitOf(result.status));
    }
    if (settings.verbose && !settings.input.empty()) printStatistics(stdout, settings, result);
    return exitStatus(Exit::Ok);
}
