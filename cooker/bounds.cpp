// bounds.cpp - per-triangle height bounds, conservative under bilinear filtering.
//
// A bilinear sample at continuous texel coordinate (x, y) = (u W - 1/2, v H - 1/2) is a convex
// combination of the four texels at the corners of the cell (floor x, floor y). So the extremes
// of the filtered height over a UV triangle lie within the extremes of the corner texels of every
// cell the triangle overlaps: exact cell coverage gives bounds that are conservative and as tight
// as a per-cell argument allows (within one texel step of the true filtered extremes).
#include "cook.h"

#include <algorithm>
#include <cmath>

namespace ppom::cook {

glm::vec2 UvTransform::apply(glm::vec2 uv) const
{
    // KHR_texture_transform: T * R * S, with R = [cos sin; -sin cos].
    float c = std::cos(rotation), s = std::sin(rotation);
    glm::vec2 scaled = uv * scale;
    return {c * scaled.x + s * scaled.y + offset.x, -s * scaled.x + c * scaled.y + offset.y};
}

namespace {

// GPU interpolation of UVs is not exact; widening the footprint by this many texels keeps the
// bounds conservative for the samples a shader actually takes inside the triangle.
constexpr double kFootprintPadTexels = 1.0 / 256.0;

struct RowExtent {
    double lo, hi;
    bool empty() const { return lo > hi; }
};

// x-extent of the triangle inside the horizontal strip [y0, y1] (the triangle is convex, so the
// extent is spanned by its vertices inside the strip and its edges' crossings of y0 and y1).
RowExtent stripExtent(const glm::dvec2 p[3], double y0, double y1)
{
    RowExtent extent{INFINITY, -INFINITY};
    auto take = [&](double x) {
        extent.lo = std::min(extent.lo, x);
        extent.hi = std::max(extent.hi, x);
    };
    for (int k = 0; k < 3; ++k) {
        const glm::dvec2& a = p[k];
        const glm::dvec2& b = p[(k + 1) % 3];
        if (a.y >= y0 && a.y <= y1) take(a.x);
        for (double y : {y0, y1}) {
            if ((a.y < y && b.y > y) || (a.y > y && b.y < y)) take(a.x + (b.x - a.x) * (y - a.y) / (b.y - a.y));
        }
    }
    return extent;
}

}  // namespace

HeightBounds triangleHeightBounds(const MipLevel& level0, Wrap wrapS, Wrap wrapT, glm::vec2 uv0, glm::vec2 uv1,
                                  glm::vec2 uv2)
{
    const int W = level0.width, H = level0.height;
    glm::dvec2 p[3];
    const glm::vec2 uv[3] = {uv0, uv1, uv2};
    for (int k = 0; k < 3; ++k) p[k] = {double(uv[k].x) * W - 0.5, double(uv[k].y) * H - 0.5};
    double ymin = std::min({p[0].y, p[1].y, p[2].y}) - kFootprintPadTexels;
    double ymax = std::max({p[0].y, p[1].y, p[2].y}) + kFootprintPadTexels;

    uint16_t lo = UINT16_MAX, hi = 0;
    auto takeTexelRow = [&](int row, int c0, int c1) {
        const uint16_t* texels = level0.texels.data() + size_t(wrapTexel(row, H, wrapT)) * size_t(W);
        if (c1 - c0 + 1 >= 2 * W) {  // every column, whatever the wrap mode
            c0 = 0;
            c1 = W - 1;
        }
        for (int c = c0; c <= c1; ++c) {
            uint16_t t = texels[(c >= 0 && c < W) ? c : wrapTexel(c, W, wrapS)];
            lo = std::min(lo, t);
            hi = std::max(hi, t);
        }
    };

    // Footprints taller than two periods (or absurdly far out) read every row and column.
    double xmin = std::min({p[0].x, p[1].x, p[2].x}), xmax = std::max({p[0].x, p[1].x, p[2].x});
    if (!(ymax - ymin < 2.0 * H) || !(std::abs(xmin) < 1e9 && std::abs(xmax) < 1e9 && std::abs(ymin) < 1e9 && std::abs(ymax) < 1e9)) {
        for (int row = 0; row < H; ++row) takeTexelRow(row, 0, W - 1);
        return {lo, hi};
    }
    const int firstCellRow = int(std::floor(ymin));
    const int lastCellRow = int(std::floor(ymax));
    for (int cellRow = firstCellRow; cellRow <= lastCellRow; ++cellRow) {
        double y0 = std::max<double>(cellRow, ymin), y1 = std::min<double>(cellRow + 1, ymax);
        // Pad the strip in y as well as x, so a vertex just outside still counts.
        RowExtent extent = stripExtent(p, y0 - kFootprintPadTexels, y1 + kFootprintPadTexels);
        if (extent.empty()) continue;
        int c0 = int(std::floor(extent.lo - kFootprintPadTexels));
        int c1 = int(std::floor(extent.hi + kFootprintPadTexels)) + 1;
        takeTexelRow(cellRow, c0, c1);
        takeTexelRow(cellRow + 1, c0, c1);
    }
    if (lo > hi) {  // numerically empty (cannot happen for finite input); be conservative
        lo = 0;
        hi = UINT16_MAX;
    }
    return {lo, hi};
}

}  // namespace ppom::cook
