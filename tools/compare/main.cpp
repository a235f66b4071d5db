// ppom-compare: error metrics of a render against the reference render of the same view.
#include <cstdio>

#include <CLI/CLI.hpp>

#include "compare.h"
#include "ppom_cli/exit_codes.h"
#include "ppom_cli/version.h"

using ppom::cli::Exit;
using ppom::cli::exitStatus;

int main(int argc, char** argv)
{
    std::string refColor, refDepth, testColor, testDepth, diffPath;
    double heightScale = 0.0;
    bool json = false;
    CLI::App app{"ppom-compare: coverage mismatch, depth error (in units of the height scale), colour RMS/PSNR"};
    app.add_option("--reference", refColor, "reference colour PNG (ppom-reference -o)")->required();
    app.add_option("--reference-depth", refDepth, "reference depth EXR (ppom-reference --depth)")->required();
    app.add_option("--test", testColor, "colour PNG to judge (ppom-render -o)")->required();
    app.add_option("--test-depth", testDepth, "its depth EXR")->required();
    app.add_option("--height-scale", heightScale, "the displacement's height scale, object units")->required();
    app.add_option("--diff", diffPath, "write a difference image (red: only the reference covers, blue: only the test)");
    app.add_flag("--json", json, "print the metrics as JSON");
    app.set_version_flag("--version", ppom::cli::versionText("ppom-compare"), "print the tool and format versions");
    try {
        app.parse(argc, argv);
    } catch (const CLI::ParseError& e) {
        return exitStatus(app.exit(e) == 0 ? Exit::Ok : Exit::Usage);
    }
    if (!(heightScale > 0)) {
        std::fprintf(stderr, "Error: --height-scale must be positive\n");
        return exitStatus(Exit::Usage);
    }
    ppom::compare::Render ref, test;
    std::string error;
    if (!ppom::compare::readRender(refColor, refDepth, ref, error) || !ppom::compare::readRender(testColor, testDepth, test, error)) {
        std::fprintf(stderr, "Error: %s\n", error.c_str());
        return exitStatus(Exit::Load);
    }
    if (ref.width != test.width || ref.height != test.height) {
        std::fprintf(stderr, "Error: the images differ in size\n");
        return exitStatus(Exit::Load);
    }
    ppom::compare::Metrics m = ppom::compare::compareRenders(ref, test, heightScale);
    if (!diffPath.empty() && !ppom::compare::writeDifferencePng(diffPath, m, ref.width, ref.height)) {
        std::fprintf(stderr, "Error: %s: cannot write\n", diffPath.c_str());
        return exitStatus(Exit::Write);
    }
    if (json) {
        std::printf("{\"coverageMismatch\": %zu, \"silhouettePixels\": %zu, \"mismatchPerSilhouette\": %.4f, "
                    "\"bothCovered\": %zu, \"depthMean\": %.5f, \"depthP95\": %.5f, \"depthMax\": %.5f, "
                    "\"colorRms\": %.5f, \"psnr\": %.2f}\n",
                    m.coverageMismatch, m.silhouettePixels, m.mismatchPerSilhouette, m.bothCovered, m.depthMean, m.depthP95,
                    m.depthMax, m.colorRms, m.psnr);
        return exitStatus(Exit::Ok);
    }
    std::printf("coverage mismatch: %zu pixels (%.3f per silhouette pixel; reference %zu, test %zu covered)\n",
                m.coverageMismatch, m.mismatchPerSilhouette, m.referenceCovered, m.testCovered);
    std::printf("depth error over %zu pixels both cover, in height scales: mean %.4f, p95 %.4f, max %.4f\n", m.bothCovered,
                m.depthMean, m.depthP95, m.depthMax);
    std::printf("colour RMS %.4f, PSNR %.2f dB\n", m.colorRms, m.psnr);
    return exitStatus(Exit::Ok);
}
