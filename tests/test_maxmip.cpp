// Max-mip chain properties on seeded random maps of odd, even and non-square sizes, every wrap mode.
#include <gtest/gtest.h>

#include "test_util.h"

using namespace ppom;
using cook::Wrap;

namespace {

struct Case {
    int width, height;
    Wrap wrapS, wrapT;
};

void PrintTo(const Case& c, std::ostream* os) { *os << c.width << "x" << c.height; }

class MaxMip : public ::testing::TestWithParam<Case> {};

TEST_P(MaxMip, ChainHalvesDownToOneTexel)
{
    Case c = GetParam();
    auto levels = cook::buildMaxMip(test::randomLevel(c.width, c.height, 1), c.wrapS, c.wrapT, 2);
    for (size_t k = 1; k < levels.size(); ++k) {
        EXPECT_EQ(levels[k].width, std::max(1, levels[k - 1].width / 2));
        EXPECT_EQ(levels[k].height, std::max(1, levels[k - 1].height / 2));
    }
    EXPECT_EQ(levels.back().width, 1);
    EXPECT_EQ(levels.back().height, 1);
    // The top texel is the global maximum.
    const auto& t0 = levels[0].texels;
    EXPECT_EQ(levels.back().texels[0], *std::max_element(t0.begin(), t0.end()));
}

TEST_P(MaxMip, EveryTexelBoundsTheFinerTexelsItCovers)
{
    Case c = GetParam();
    auto levels = cook::buildMaxMip(test::randomLevel(c.width, c.height, 2), c.wrapS, c.wrapT, 2);
    for (size_t k = 1; k < levels.size(); ++k) {
        const auto& fine = levels[k - 1];
        const auto& coarse = levels[k];
        for (int y = 0; y < fine.height; ++y)
            for (int x = 0; x < fine.width; ++x) {
                // The coarse texel(s) whose footprint contains this fine texel's area.
                int cx0 = x * coarse.width / fine.width, cx1 = ((x + 1) * coarse.width - 1) / fine.width;
                int cy0 = y * coarse.height / fine.height, cy1 = ((y + 1) * coarse.height - 1) / fine.height;
                for (int cy = cy0; cy <= cy1; ++cy)
                    for (int cx = cx0; cx <= cx1; ++cx)
                        ASSERT_GE(coarse.texels[size_t(cy * coarse.width + cx)], fine.texels[size_t(y * fine.width + x)])
                            << "level " << k << " texel " << cx << "," << cy;
            }
    }
}

TEST_P(MaxMip, EveryTexelBoundsBilinearSamplesOfLevelZeroInItsFootprint)
{
    Case c = GetParam();
    auto levels = cook::buildMaxMip(test::randomLevel(c.width, c.height, 3), c.wrapS, c.wrapT, 2);
    std::mt19937 rng(4);
    std::uniform_real_distribution<double> unit(0.0, 1.0);
    size_t samples = 0;
    for (size_t k = 1; k < levels.size(); ++k) {
        const auto& coarse = levels[k];
        for (int cy = 0; cy < coarse.height; ++cy)
            for (int cx = 0; cx < coarse.width; ++cx)
                for (int s = 0; s < 24; ++s) {
                    // Include the footprint's edges, where the filter reaches the neighbours most.
                    double a = s < 4 ? double(s & 1) : unit(rng), b = s < 4 ? double(s >> 1) : unit(rng);
                    double u = (cx + a) / coarse.width, v = (cy + b) / coarse.height;
                    double h = test::bilinear(levels[0], c.wrapS, c.wrapT, u, v);
                    ASSERT_LE(h, coarse.texels[size_t(cy * coarse.width + cx)] + 1e-9)
                        << "level " << k << " texel " << cx << "," << cy << " at uv " << u << "," << v;
                    ++samples;
                }
    }
    EXPECT_GT(samples, 0u);
}

TEST(MaxMipDeterminism, SameOutputForAnyThreadCount)
{
    auto image = test::randomLevel(302, 518, 5);  // even sizes take the vectorised path
    auto one = cook::buildMaxMip(image, Wrap::Repeat, Wrap::Mirror, 1);
    auto many = cook::buildMaxMip(image, Wrap::Repeat, Wrap::Mirror, 7);
    ASSERT_EQ(one.size(), many.size());
    for (size_t k = 0; k < one.size(); ++k) EXPECT_EQ(one[k].texels, many[k].texels);
}

INSTANTIATE_TEST_SUITE_P(Sizes, MaxMip,
                         ::testing::Values(Case{64, 64, Wrap::Repeat, Wrap::Repeat}, Case{65, 33, Wrap::Clamp, Wrap::Clamp},
                                           Case{37, 91, Wrap::Mirror, Wrap::Repeat}, Case{1, 17, Wrap::Repeat, Wrap::Clamp},
                                           Case{128, 3, Wrap::Mirror, Wrap::Mirror}, Case{7, 7, Wrap::Repeat, Wrap::Repeat}));

}  // namespace
