// The subset operators give the same result on one thread and on all, on grids big enough that
// their parallel loops really split; plus grids of thousands of intervals per stack and 1 x N
// grids, checked against f_m sampling.

#include "strata/algebra/Subset.hpp"

#include "algebra/SubsetTestUtil.hpp"

#include <omp.h>

#include <gtest/gtest.h>

#include <cmath>
#include <vector>

using namespace strata;
using namespace strata::algebra;
using strata::field::MapPoint;

namespace {

/// NaN-aware equality of two scalar rasters.
bool sameValues(const field::ScalarRaster& a, const field::ScalarRaster& b) {
    if (a.values.size() != b.values.size())
        return false;
    for (std::size_t k = 0; k < a.values.size(); ++k)
        if (!(a.values[k] == b.values[k] || (std::isnan(a.values[k]) && std::isnan(b.values[k]))))
            return false;
    return true;
}

struct Results {
    field::MaterialRaster section, slice;
    field::ScalarRaster top, thickness;
    StackGrid clipped;
};

Results runAll(const StackGrid& g, int threads) {
    omp_set_num_threads(threads);
    const Grid2D& gg = g.grid();
    std::vector<MapPoint> path{{gg.x0, gg.y0}, {gg.x0 + gg.nx * gg.dx, gg.y0 + gg.ny * gg.dy}};
    Results r{section(g, path, {.stepM = 5.0, .dzM = 0.1}), slice(g, g.zBase() + 7.3),
              surface(g, std::vector<MaterialId>{1, 2}, SurfaceKind::Top),
              surface(g, std::vector<MaterialId>{3}, SurfaceKind::Thickness),
              clip(g, {gg.x0 + 500, gg.y0 + 500, g.zBase() + 2, gg.x0 + 9000, gg.y0 + 7000,
                       g.zBase() + 15})};
    return r;
}

} // namespace

TEST(SubsetThreadsTest, oneThreadAndAllThreadsAgree) {
    const auto m = test::oracleModel(150, 120, 40, 9); // 18000 cells: past every threshold
    const int all = std::max(2, omp_get_max_threads());
    const auto one = runAll(m.grid, 1);
    const auto many = runAll(m.grid, all);
    omp_set_num_threads(all);
    EXPECT_GT(std::uint64_t(one.section.grid.nx) * one.section.grid.ny, 65536u);
    EXPECT_EQ(one.section, many.section);
    EXPECT_EQ(one.slice, many.slice);
    EXPECT_TRUE(sameValues(one.top, many.top));
    EXPECT_TRUE(sameValues(one.thickness, many.thickness));
    EXPECT_EQ(one.clipped, many.clipped);
}

TEST(SubsetThreadsTest, thousandsOfIntervalsAndOneRowGrids) {
    // A 1 x 5 grid whose stacks have 3000 intervals of 1 cm, shifted per cell.
    std::vector<std::vector<std::pair<MaterialId, float>>> stacks(5);
    for (std::size_t c = 0; c < 5; ++c)
        for (int k = 1; k <= 3000; ++k)
            stacks[c].push_back({MaterialId(1 + (k + int(c)) % 3), float(k) * 0.01f + float(c)});
    auto g = test::handGrid({0, 0, 2, 2, 5, 1, ""}, -20.0, 4, stacks);
    ASSERT_EQ(g.maxStackSize(), 3000u);
    for (double h : {-19.995, -15.0, -10.0, 14.0, 14.999}) {
        auto s = slice(g, h);
        for (std::uint32_t i = 0; i < 5; ++i)
            EXPECT_EQ(s.at(i, 0), g.sample({g.grid().centreX(i), 1.0, h})) << h << " " << i;
    }
    auto thick = surface(g, std::vector<MaterialId>{2}, SurfaceKind::Thickness);
    auto top = surface(g, std::vector<MaterialId>{2}, SurfaceKind::Top);
    for (std::uint32_t i = 0; i < 5; ++i) {
        // The naive walk over the input stack, interval by interval.
        const auto& in = stacks[i];
        double want = NAN, sum = 0.0, below = 0.0;
        for (auto [id, t] : in) {
            if (id == 2) {
                want = g.zBase() + t;
                sum += double(t) - below;
            }
            below = t;
        }
        EXPECT_NEAR(thick.at(i, 0), sum, 1e-9);
        EXPECT_GT(sum, 9.9);
        EXPECT_DOUBLE_EQ(top.at(i, 0), want);
    }
    auto c = clip(g, {0, 0, -12.345, 6, 2, -3.21});
    EXPECT_EQ(c.grid().nx, 3u);
    for (std::uint32_t i = 0; i < 3; ++i)
        for (double z = -12.5; z < -3.0; z += 0.0137)
            ASSERT_EQ(c.sample({c.grid().centreX(i), 1.0, z}),
                      z > -12.345 && z <= -3.21 ? g.sample({g.grid().centreX(i), 1.0, z})
                                                : kUnknownMaterial)
                << i << " " << z;
}
