// The one bilinear sampler: exact at centres, clamped edges, no-data left out, NaN outside.

#include "strata/core/GridSampling.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <vector>

namespace strata {
namespace {

TEST(GridSampling, BilinearBetweenCentresWithNoDataLeftOut) {
    const Grid2D g{0.0, 0.0, 10.0, 10.0, 3, 2, ""};
    const std::vector<double> v = {0, 10, 20, 30, 40, std::nan("")};
    EXPECT_DOUBLE_EQ(sampleBilinear(g, v, 5, 5), 0.0);
    EXPECT_DOUBLE_EQ(sampleBilinear(g, v, 10, 5), 5.0);
    EXPECT_DOUBLE_EQ(sampleBilinear(g, v, 1, 1), 0.0); // clamped in the edge half-cell
    EXPECT_NEAR(sampleBilinear(g, v, 19, 9), (0.36 * 10 + 0.24 * 20 + 0.24 * 40) / 0.84, 1e-12);
    EXPECT_TRUE(std::isnan(sampleBilinear(g, v, 25, 15))); // in the cell without data
    EXPECT_TRUE(std::isnan(sampleBilinear(g, v, -1, 5)));
    EXPECT_TRUE(std::isnan(sampleBilinear(g, v, std::nan(""), 5)));
    EXPECT_DOUBLE_EQ(sampleNearest(g, v, 12, 5), 10.0);
}

TEST(GridSampling, OneCellGridAndHugeCoordinates) {
    const Grid2D g{6.1e6, 2.5e5, 0.5, 0.5, 1, 1, ""};
    const std::vector<double> v = {-7.25};
    EXPECT_DOUBLE_EQ(sampleBilinear(g, v, 6.1e6 + 0.01, 2.5e5 + 0.49), -7.25);
    EXPECT_TRUE(std::isnan(sampleBilinear(g, v, 6.1e6 + 0.51, 2.5e5)));
}

} // namespace
} // namespace strata
