// compare.cpp - see compare.h.
#include "compare.h"

#include <algorithm>
#include <cmath>

#include <OpenImageIO/imageio.h>

namespace ppom::compare {

Metrics compareRenders(const Render& ref, const Render& test, double heightScale)
{
    Metrics m;
    const size_t pixels = size_t(ref.width) * size_t(ref.height);
    m.difference.assign(pixels * 4, 0);
    std::vector<double> depthErrors;
    double colorSum = 0;
    size_t colorCount = 0;
    for (size_t i = 0; i < pixels; ++i) {
        bool r = ref.covered(i), t = test.covered(i);
        m.referenceCovered += r;
        m.testCovered += t;
        uint8_t* d = &m.difference[i * 4];
        d[3] = 255;
        if (r != t) {
            ++m.coverageMismatch;
            d[0] = r ? 255 : 0;
            d[2] = t ? 255 : 0;
        }
        if (r) {
            int x = int(i % size_t(ref.width)), y = int(i / size_t(ref.width));
            bool edge = x == 0 || y == 0 || x == ref.width - 1 || y == ref.height - 1 || !ref.covered(i - 1) ||
                        !ref.covered(i + 1) || !ref.covered(i - size_t(ref.width)) || !ref.covered(i + size_t(ref.width));
            m.silhouettePixels += edge;
        }
        if (r && t) {
            ++m.bothCovered;
            depthErrors.push_back(std::abs(double(ref.viewDepth[i]) - double(test.viewDepth[i])) / heightScale);
        }
        if (r || t) {
            double sq = 0, worst = 0;
            for (int c = 0; c < 3; ++c) {
                double e = (double(ref.rgba[i * 4 + size_t(c)]) - double(test.rgba[i * 4 + size_t(c)])) / 255.0;
                sq += e * e;
                worst = std::max(worst, std::abs(e));
            }
            colorSum += sq / 3.0;
            ++colorCount;
            if (r == t) d[0] = d[1] = d[2] = uint8_t(std::min(255.0, worst * 4.0 * 255.0));
        }
    }
    m.mismatchPerSilhouette = m.silhouettePixels ? double(m.coverageMismatch) / double(m.silhouettePixels) : 0.0;
    if (!depthErrors.empty()) {
        std::sort(depthErrors.begin(), depthErrors.end());
        double sum = 0;
        for (double e : depthErrors) sum += e;
        m.depthMean = sum / double(depthErrors.size());
        m.depthP95 = depthErrors[std::min(depthErrors.size() - 1, size_t(0.95 * double(depthErrors.size())))];
        m.depthMax = depthErrors.back();
    }
    m.colorRms = colorCount ? std::sqrt(colorSum / double(colorCount)) : 0.0;
    m.psnr = m.colorRms > 0 ? 20.0 * std::log10(1.0 / m.colorRms) : 99.0;
    return m;
}

bool readRender(const std::string& colorPath, const std::string& depthPath, Render& out, std::string& error)
{
    auto color = OIIO::ImageInput::open(colorPath);
    if (!color || color->spec().nchannels != 4) {
        error = colorPath + ": not an RGBA image";
        return false;
    }
    out.width = color->spec().width;
    out.height = color->spec().height;
    out.rgba.resize(size_t(out.width) * size_t(out.height) * 4);
    if (!color->read_image(0, 0, 0, 4, OIIO::TypeDesc::UINT8, out.rgba.data())) {
        error = colorPath + ": cannot decode";
        return false;
    }
    auto depth = OIIO::ImageInput::open(depthPath);
    if (!depth || depth->spec().width != out.width || depth->spec().height != out.height) {
        error = depthPath + ": missing or not the colour image's size";
        return false;
    }
    out.viewDepth.resize(size_t(out.width) * size_t(out.height));
    if (!depth->read_image(0, 0, 0, 1, OIIO::TypeDesc::FLOAT, out.viewDepth.data())) {
        error = depthPath + ": cannot decode";
        return false;
    }
    return true;
}

bool writeDifferencePng(const std::string& path, const Metrics& m, int width, int height)
{
    auto out = OIIO::ImageOutput::create(path);
    OIIO::ImageSpec spec(width, height, 4, OIIO::TypeDesc::UINT8);
    return out && out->open(path, spec) && out->write_image(OIIO::TypeDesc::UINT8, m.difference.data()) && out->close();
}

}  // namespace ppom::compare
