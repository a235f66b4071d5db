// compare.h - error metrics between a render and the reference render of the same view:
// coverage (silhouette) mismatch, depth error over pixels both cover in units of the height scale,
// colour RMS and PSNR, and a difference image.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

namespace ppom::compare {

struct Render {
    int width = 0, height = 0;
    std::vector<uint8_t> rgba;      // rows top to bottom; alpha > 0 = covered
    std::vector<float> viewDepth;   // view-space depth along the camera axis, 0 = empty
    bool covered(size_t i) const { return rgba[i * 4 + 3] > 0; }
};

struct Metrics {
    size_t referenceCovered = 0, testCovered = 0;
    size_t coverageMismatch = 0;        // pixels covered by exactly one of the two
    size_t silhouettePixels = 0;        // reference-covered pixels with an uncovered 4-neighbour
    double mismatchPerSilhouette = 0;   // coverageMismatch / silhouettePixels
    size_t bothCovered = 0;
    double depthMean = 0, depthP95 = 0, depthMax = 0;  // |depth error| / height scale
    double colorRms = 0, psnr = 0;      // RGB in 0..1 over pixels either covers
    std::vector<uint8_t> difference;    // RGBA: red = only the reference covers, blue = only the test, grey = |colour| x 4
};

// Both renders must have the same size. heightScale > 0 (object units of the displacement).
Metrics compareRenders(const Render& reference, const Render& test, double heightScale);

// Reads a colour PNG (RGBA) and a depth EXR written by ppom-render/ppom-reference.
bool readRender(const std::string& colorPath, const std::string& depthPath, Render& out, std::string& error);
bool writeDifferencePng(const std::string& path, const Metrics& metrics, int width, int height);

}  // namespace ppom::compare
