// ppom-validate: checks cooked .gltf/.glb files the way the runtime loads them and names every
// problem found, so a broken cook is diagnosed in one run instead of one problem per fix.
#include <cstdio>
#include <string>
#include <vector>

#include <CLI/CLI.hpp>

#include <ppom/format.h>
#include <ppom/runtime.h>

#include "ppom_cli/exit_codes.h"
#include "ppom_cli/memory_budget.h"
#include "ppom_cli/version.h"

namespace {

using ppom::cli::Exit;
constexpr int kExitOk = ppom::cli::exitStatus(Exit::Ok);
constexpr int kExitUsage = ppom::cli::exitStatus(Exit::Usage);
constexpr int kExitLoad = ppom::cli::exitStatus(Exit::Load);                // missing, malformed or inconsistent
constexpr int kExitUnsupported = ppom::cli::exitStatus(Exit::Unsupported);  // needs a glTF feature the loader lacks

// Returns the file's exit class; prints each problem as "Error: FILE: problem" on stderr.
int validateFile(const std::string& path, const ppom::LoadOptions& options, bool verbose)
{
    ppom::LoadResult loaded = ppom::loadCookedScene(path, options);
    if (loaded.ok) {
        if (verbose) {
            size_t prisms = 0;
            for (const ppom::Primitive& p : loaded.scene.primitives) prisms += p.prismCount();
            std::printf("%s: valid: %zu primitives (%zu instances), %zu prisms, %zu height maps\n", path.c_str(),
                        loaded.scene.primitives.size(), loaded.scene.instances.size(), prisms, loaded.scene.heightMaps.size());
        }
        return kExitOk;
    }
    for (const std::string& problem : loaded.problems) std::fprintf(stderr, "Error: %s\n", problem.c_str());
    return loaded.unsupported ? kExitUnsupported : kExitLoad;
}

}  // namespace

int main(int argc, char** argv)
{
    std::vector<std::string> files;
    bool verbose = false;
    CLI::App app{"ppom-validate: checks cooked glTF files (extension " + std::string(ppom::format::kExtensionName) +
                 ") as the runtime loads them and names every problem. Exit code 0: all valid."};
    app.add_option("files", files, "cooked .gltf or .glb files")->required()->type_name("FILE");
    app.add_flag("-v,--verbose", verbose, "print a summary line for each valid file");
    ppom::LoadOptions options;
    ppom::cli::addMemoryBudgetOption(app, options.memoryBudget);
    app.set_version_flag("--version", ppom::cli::versionText("ppom-validate"), "print the tool and format versions");
    try {
        app.parse(argc, argv);
    } catch (const CLI::ParseError& e) {
        return app.exit(e) == 0 ? kExitOk : kExitUsage;
    }
    // Over several files, a broken file outranks one that is merely unsupported.
    bool anyBroken = false, anyUnsupported = false;
    for (const std::string& file : files) {
        int status = validateFile(file, options, verbose);
        anyBroken |= status == kExitLoad;
        anyUnsupported |= status == kExitUnsupported;
    }
    return anyBroken ? kExitLoad : anyUnsupported ? kExitUnsupported : kExitOk;
}
