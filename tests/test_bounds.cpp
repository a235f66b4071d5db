// Per-triangle height bounds: conservative (every bilinear sample inside the triangle lies within)
// and tight (within the extremes of the filtered height over the footprint widened by one texel),
// over seeded random triangles, wrap modes and UV transforms.
#include <gtest/gtest.h>

#include "test_util.h"

using namespace ppom;
using cook::Wrap;

namespace {

struct Case {
    const char* name;
    int width, height;
    Wrap wrapS, wrapT;
    double uvRange;  // triangle corners anywhere in [-range, 1 + range]
    double size;     // triangle size in UV units
    cook::UvTransform transform;
};

void PrintTo(const Case& c, std::ostream* os) { *os << c.name; }

glm::dvec2 barycentricPoint(const glm::dvec2 p[3], double a, double b)
{
    if (a + b > 1) a = 1 - a, b = 1 - b;
    return p[0] + a * (p[1] - p[0]) + b * (p[2] - p[0]);
}

struct Extremes {
    double lo = INFINITY, hi = -INFINITY;
    void take(double h) { lo = std::min(lo, h), hi = std::max(hi, h); }
};

// Separating-axis test: does the axis-aligned square of half-size r around q meet the triangle?
bool squareMeetsTriangle(glm::dvec2 q, double r, const glm::dvec2 p[3])
{
    auto separated = [&](glm::dvec2 axis) {
        double lo = INFINITY, hi = -INFINITY;
        for (int k = 0; k < 3; ++k) {
            double d = glm::dot(p[k] - q, axis);
            lo = std::min(lo, d), hi = std::max(hi, d);
        }
        double extent = r * (std::abs(axis.x) + std::abs(axis.y));
        return lo > extent || hi < -extent;
    };
    if (separated({1, 0}) || separated({0, 1})) return false;
    for (int k = 0; k < 3; ++k) {
        glm::dvec2 e = p[(k + 1) % 3] - p[k];
        if (glm::length(e) > 0 && separated({-e.y, e.x})) return false;
    }
    return true;
}

// Extremes of the texels whose centres lie within one texel of the UV triangle.
Extremes nearbyTexels(const cook::MipLevel& level, Wrap wrapS, Wrap wrapT, const glm::dvec2 uv[3])
{
    glm::dvec2 p[3];
    for (int k = 0; k < 3; ++k) p[k] = {uv[k].x * level.width - 0.5, uv[k].y * level.height - 0.5};
    const double reach = 1.0 + 1.0 / 64.0;  // one texel plus the cooker's footprint padding
    Extremes e;
    int x0 = int(std::floor(std::min({p[0].x, p[1].x, p[2].x}) - 2)), x1 = int(std::ceil(std::max({p[0].x, p[1].x, p[2].x}) + 2));
    int y0 = int(std::floor(std::min({p[0].y, p[1].y, p[2].y}) - 2)), y1 = int(std::ceil(std::max({p[0].y, p[1].y, p[2].y}) + 2));
    for (int y = y0; y <= y1; ++y)
        for (int x = x0; x <= x1; ++x)
            if (squareMeetsTriangle({x, y}, reach, p))
                e.take(level.texels[size_t(cook::wrapTexel(y, level.height, wrapT)) * size_t(level.width) +
                                    size_t(cook::wrapTexel(x, level.width, wrapS))]);
    return e;
}

class Bounds : public ::testing::TestWithParam<Case> {};

TEST_P(Bounds, ConservativeAndWithinOneTexelOfTheSampledExtremes)
{
    const Case c = GetParam();
    // White noise: every texel differs, so a bound that reaches one texel too far shows.
    cook::MipLevel level = test::randomLevel(c.width, c.height, 11);
    std::mt19937 rng(12);
    std::uniform_real_distribution<double> unit(0.0, 1.0);
    for (int trial = 0; trial < 300; ++trial) {
        glm::dvec2 origin(-c.uvRange + unit(rng) * (1 + 2 * c.uvRange), -c.uvRange + unit(rng) * (1 + 2 * c.uvRange));
        glm::vec2 uv[3];
        glm::dvec2 transformed[3];
        for (int k = 0; k < 3; ++k) {
            uv[k] = glm::vec2(origin + c.size * glm::dvec2(unit(rng) - 0.5, unit(rng) - 0.5));
            transformed[k] = glm::dvec2(c.transform.apply(uv[k]));
        }
        if (trial % 50 == 0) uv[2] = uv[1], transformed[2] = transformed[1];  // zero-area UV triangle
        cook::HeightBounds b = cook::triangleHeightBounds(level, c.wrapS, c.wrapT, c.transform.apply(uv[0]),
                                                          c.transform.apply(uv[1]), c.transform.apply(uv[2]));
        ASSERT_LE(b.lo, b.hi);
        // Conservative: dense samples inside the triangle, corners and edges included.
        Extremes inside;
        for (int s = 0; s < 400; ++s) {
            double a = s < 3 ? double(s == 1) : unit(rng), bb = s < 3 ? double(s == 2) : unit(rng);
            glm::dvec2 p = barycentricPoint(transformed, a, bb);
            double h = test::bilinear(level, c.wrapS, c.wrapT, p.x, p.y);
            inside.take(h);
            ASSERT_GE(h, b.lo - 1e-6) << c.name << " trial " << trial;
            ASSERT_LE(h, b.hi + 1e-6) << c.name << " trial " << trial;
        }
        // Tight: no texel further than one texel (Chebyshev, between texel centres and the
        // footprint) may set the bounds. Found independently, by a square/triangle overlap test.
        Extremes reach = nearbyTexels(level, c.wrapS, c.wrapT, transformed);
        EXPECT_GE(double(b.lo), reach.lo) << c.name << " trial " << trial;
        EXPECT_LE(double(b.hi), reach.hi) << c.name << " trial " << trial;
    }
}

TEST(BoundsFullMap, HugeFootprintsTakeTheWholeMap)
{
    cook::MipLevel level = test::randomLevel(16, 16, 3);
    auto [lo, hi] = std::minmax_element(level.texels.begin(), level.texels.end());
    cook::HeightBounds b = cook::triangleHeightBounds(level, Wrap::Repeat, Wrap::Repeat, {0, 0}, {40, 0}, {0, 40});
    EXPECT_EQ(b.lo, *lo);
    EXPECT_EQ(b.hi, *hi);
}

TEST(BoundsConstant, ConstantMapGivesCollapsedBounds)
{
    cook::MipLevel level{8, 8, std::vector<uint16_t>(64, 1234)};
    cook::HeightBounds b = cook::triangleHeightBounds(level, Wrap::Clamp, Wrap::Clamp, {0.1f, 0.1f}, {0.9f, 0.2f}, {0.5f, 0.8f});
    EXPECT_EQ(b.lo, 1234);
    EXPECT_EQ(b.hi, 1234);
}

cook::UvTransform transform(glm::vec2 offset, float rotation, glm::vec2 scale)
{
    cook::UvTransform t;
    t.offset = offset;
    t.rotation = rotation;
    t.scale = scale;
    return t;
}

INSTANTIATE_TEST_SUITE_P(
    Footprints, Bounds,
    ::testing::Values(Case{"repeat-small", 64, 64, Wrap::Repeat, Wrap::Repeat, 0.0, 0.05, {}},
                      Case{"repeat-crossing-edges", 64, 48, Wrap::Repeat, Wrap::Repeat, 1.5, 0.2, {}},
                      Case{"clamp", 33, 65, Wrap::Clamp, Wrap::Clamp, 0.3, 0.1, {}},
                      Case{"mirror", 40, 40, Wrap::Mirror, Wrap::Mirror, 1.2, 0.15, {}},
                      Case{"mixed", 31, 17, Wrap::Repeat, Wrap::Mirror, 0.6, 0.3, {}},
                      Case{"subtexel", 16, 16, Wrap::Repeat, Wrap::Repeat, 0.0, 0.01, {}},
                      Case{"transform", 64, 64, Wrap::Repeat, Wrap::Repeat, 0.2, 0.08,
                           transform({0.25f, -0.5f}, 0.7f, {2.0f, 0.5f})}),
    [](const auto& testInfo) {
        std::string n = testInfo.param.name;
        std::replace(n.begin(), n.end(), '-', '_');
        return n;
    });

}  // namespace
