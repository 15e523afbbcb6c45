#include "strata/algebra/Subset.hpp"

#include "algebra/SubsetTestUtil.hpp"
#include "strata/util/Error.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <vector>

using namespace strata;
using namespace strata::algebra;
using strata::field::MapPoint;

namespace {

/// The map point at distance s along a polyline (the test's own walk, not the operator's).
MapPoint along(const std::vector<MapPoint>& path, double s) {
    for (std::size_t k = 0; k + 1 < path.size(); ++k) {
        const double len = std::hypot(path[k + 1].x - path[k].x, path[k + 1].y - path[k].y);
        if (s <= len || k + 2 == path.size()) {
            const double t = len > 0 ? s / len : 0;
            return {path[k].x + t * (path[k + 1].x - path[k].x),
                    path[k].y + t * (path[k + 1].y - path[k].y)};
        }
        s -= len;
    }
    return path.back();
}

/// Every pixel equals f_m of the grid at the pixel centre; returns the number of mismatches.
int mismatchesAgainstSampling(const StackGrid& g, const field::MaterialRaster& r) {
    int bad = 0;
    for (std::uint32_t c = 0; c < r.grid.nx; ++c) {
        const MapPoint p = along(r.path, r.grid.centreX(c));
        for (std::uint32_t k = 0; k < r.grid.ny; ++k)
            if (r.at(c, k) != g.sample({p.x, p.y, r.grid.centreY(k)}))
                ++bad;
    }
    return bad;
}

} // namespace

TEST(SubsetSectionTest, aSectionWithVoxelRowsEqualsTheVoxelsUnderThePath) {
    const auto m = test::oracleModel(12, 9, 40, 3);
    const Grid2D& g = m.grid.grid();
    // A polyline crossing the model diagonally then along x, vertices inside cells.
    std::vector<MapPoint> path{
        {g.x0 + 50, g.y0 + 30}, {g.x0 + 1130, g.y0 + 870}, {g.x0 + 250, g.y0 + 870}};
    const double dz = m.volume.geometry.dz;
    auto s = section(m.grid, path, {.stepM = 25.0, .dzM = dz});
    EXPECT_EQ(s.plane, field::RasterPlane::Vertical);
    EXPECT_EQ(s.grid.x0, 0.0);
    EXPECT_EQ(s.grid.y0, m.grid.zBase());
    EXPECT_DOUBLE_EQ(s.grid.nx * s.grid.dx,
                     std::hypot(1080.0, 840.0) + 880.0); // columns cover the whole path
    ASSERT_GE(s.grid.ny, 1u);
    int bad = 0;
    for (std::uint32_t c = 0; c < s.grid.nx; ++c) {
        const MapPoint p = along(path, s.grid.centreX(c));
        auto cell = *g.cellAt(p.x, p.y);
        for (std::uint32_t k = 0; k < s.grid.ny; ++k) {
            const MaterialId want = k < m.volume.geometry.nz ? m.idAt(cell.i, cell.j, k) : 0;
            if (s.at(c, k) != want)
                ++bad;
        }
    }
    EXPECT_EQ(bad, 0);
}

TEST(SubsetSectionTest, theDefaultStepAndDzMatchSamplingAtPixelCentres) {
    for (std::uint64_t seed = 1; seed <= 4; ++seed) {
        const auto m = test::oracleModel(7, 5, 30, seed);
        const Grid2D& g = m.grid.grid();
        std::vector<MapPoint> path{{g.x0 - 120, g.y0 + 10}, {g.x0 + 820, g.y0 + 480}};
        auto s = section(m.grid, path);
        EXPECT_DOUBLE_EQ(s.grid.dx, std::hypot(940.0, 470.0) / s.grid.nx);
        EXPECT_LE(s.grid.dx, 50.0);
        EXPECT_GE(s.grid.ny, 64u);
        EXPECT_LE(s.grid.ny, 4096u);
        EXPECT_EQ(mismatchesAgainstSampling(m.grid, s), 0) << "seed " << seed;
        // The path starts outside the grid: its first columns are unknown.
        EXPECT_EQ(s.at(0, 0), kUnknownMaterial);
    }
}

TEST(SubsetSectionTest, aPathAlongTheGridEdgesSamplesTheEdgeCells) {
    const auto m = test::oracleModel(6, 4, 20, 2);
    const Grid2D& g = m.grid.grid();
    const double east = g.x0 + g.nx * g.dx, north = g.y0 + g.ny * g.dy;
    // South edge (inside: cells are closed below), then up the closed east edge, then north.
    std::vector<MapPoint> path{{g.x0, g.y0}, {east, g.y0}, {east, north}, {g.x0, north}};
    auto s = section(m.grid, path, {.stepM = 10.0, .dzM = 0.5});
    EXPECT_EQ(mismatchesAgainstSampling(m.grid, s), 0);
    int known = 0;
    for (auto v : s.values)
        known += v != kUnknownMaterial;
    EXPECT_GT(known, 0);
}

TEST(SubsetSectionTest, oneCellAndOneRowGrids) {
    const auto one = test::oracleModel(1, 1, 25);
    const Grid2D& g1 = one.grid.grid();
    std::vector<MapPoint> path{{g1.x0 + 10, g1.y0 + 10}, {g1.x0 + 90, g1.y0 + 60}};
    auto s = section(one.grid, path, {.stepM = 7.0, .dzM = 0.5});
    for (std::uint32_t c = 0; c < s.grid.nx; ++c)
        for (std::uint32_t k = 0; k < s.grid.ny; ++k)
            ASSERT_EQ(s.at(c, k), k < 25 ? one.idAt(0, 0, k) : 0) << c << " " << k;
    const auto row = test::oracleModel(9, 1, 25, 5);
    const Grid2D& g = row.grid.grid();
    auto r = section(row.grid, std::vector<MapPoint>{{g.x0, g.y0 + 50}, {g.x0 + 900, g.y0 + 50}});
    EXPECT_EQ(mismatchesAgainstSampling(row.grid, r), 0);
    // A path shorter than one step still has one column.
    auto tiny =
        section(row.grid, std::vector<MapPoint>{{g.x0 + 1, g.y0 + 1}, {g.x0 + 2, g.y0 + 1}});
    EXPECT_EQ(tiny.grid.nx, 1u);
    EXPECT_EQ(mismatchesAgainstSampling(row.grid, tiny), 0);
}

TEST(SubsetSectionTest, thousandsOfThinIntervalsAreFilledExactly) {
    std::vector<std::pair<MaterialId, float>> stack;
    for (int k = 1; k <= 5000; ++k)
        stack.push_back({MaterialId(1 + k % 3), float(k) * 0.01f});
    auto g = test::handGrid({0, 0, 10, 10, 2, 1, ""}, 100.0, 4, {stack, {{2, 0.5f}}});
    ASSERT_EQ(g.stack(0).size(), 5000u);
    auto s = section(g, std::vector<MapPoint>{{0, 5}, {20, 5}}, {.stepM = 5.0, .dzM = 0.003});
    EXPECT_EQ(s.grid.ny, std::uint32_t(std::ceil(50.0 / 0.003)));
    EXPECT_EQ(mismatchesAgainstSampling(g, s), 0);
    // Auto dz: clamped so 5000 intervals in 50 m give at most 4096 rows.
    auto a = section(g, std::vector<MapPoint>{{0, 5}, {20, 5}});
    EXPECT_EQ(a.grid.ny, 4096u);
    EXPECT_EQ(mismatchesAgainstSampling(g, a), 0);
}

TEST(SubsetSectionTest, hairThinIntervalsDoNotBlowUpTheAutomaticRows) {
    auto g =
        test::handGrid({0, 0, 1, 1, 1, 1, ""}, 0.0, 3, {{{1, 0.01f}, {2, 0.0100001f}, {1, 2.0f}}});
    auto s = section(g, std::vector<MapPoint>{{0, 0.5}, {1, 0.5}});
    EXPECT_EQ(s.grid.ny, 4096u);
    EXPECT_EQ(mismatchesAgainstSampling(g, s), 0);
}

TEST(SubsetSectionTest, emptyStacksGiveOneUnknownRow) {
    auto g = test::handGrid({0, 0, 1, 1, 3, 1, ""}, 5.0, 2, {{}, {}, {}});
    auto s = section(g, std::vector<MapPoint>{{0, 0.5}, {3, 0.5}});
    EXPECT_EQ(s.grid.ny, 1u);
    for (auto v : s.values)
        EXPECT_EQ(v, kUnknownMaterial);
}

TEST(SubsetSectionTest, badPathsAndStepsAreRefused) {
    auto g = test::handGrid({0, 0, 1, 1, 1, 1, ""}, 0.0, 2, {{{1, 1.0f}}});
    EXPECT_THROW(section(g, std::vector<MapPoint>{{0, 0}}), ValueError);
    EXPECT_THROW(section(g, std::vector<MapPoint>{{0, 0}, {0, 0}}), ValueError);
    EXPECT_THROW(section(g, std::vector<MapPoint>{{0, 0}, {NAN, 0}}), ValueError);
    EXPECT_THROW(section(g, std::vector<MapPoint>{{0, 0}, {1, 0}}, {.stepM = -1}), ValueError);
    EXPECT_THROW(section(g, std::vector<MapPoint>{{0, 0}, {1, 0}}, {.dzM = -1}), ValueError);
    EXPECT_THROW(section(g, std::vector<MapPoint>{{0, 0}, {1e9, 0}}, {.stepM = 1e-3}), ValueError);
}
