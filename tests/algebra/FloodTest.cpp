#include "strata/algebra/Flood.hpp"

#include "strata/algebra/MaterialRef.hpp"
#include "strata/core/StackBuilder.hpp"
#include "strata/core/VoxelConversion.hpp"
#include "strata/util/Error.hpp"
#include "support/SyntheticModel.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <functional>
#include <string>

using namespace strata;
using namespace strata::algebra;

namespace {

/// Stacks of "sand" up to ground(i, j) metres, on a grid of 1 m cells.
StackGrid terrain(std::uint32_t nx, std::uint32_t ny,
                  const std::function<double(std::uint32_t, std::uint32_t)>& ground) {
    StackBuildSpec spec;
    spec.grid = Grid2D{0.0, 0.0, 1.0, 1.0, nx, ny, ""};
    spec.materials.add({"sand", "1", std::nullopt});
    return buildStackGrid(spec, [&](std::uint64_t c, StackSink& s) {
        auto ci = spec.grid.cellIndex(c);
        s.push(1, float(ground(ci.i, ci.j)));
    });
}

double hashHeight(std::uint32_t i, std::uint32_t j) {
    std::uint64_t z = (std::uint64_t(i) << 32 | j) * 0x9E3779B97F4A7C15ull;
    z = (z ^ (z >> 29)) * 0xBF58476D1CE4E5B9ull;
    return 2.0 + double((z >> 40) % 1000) / 250.0; // 2 .. 6 m
}

} // namespace

TEST(FloodTest, aVShapedValleyFillsAtTheBottom) {
    // Ground 1 + |i - 7| m: 15 cells, 0.1 m of rain each = 1.5 m^3. The bottom cell fills to
    // the level of its neighbours (1 m^3), the rest spreads over those three cells.
    const auto grid =
        terrain(15, 1, [](std::uint32_t i, auto) { return 1.0 + std::abs(int(i) - 7); });
    FloodOptions o;
    o.rainM = 0.1;
    o.toleranceM = 1e-12;
    o.maxIterations = 100000;
    const auto r = flood(grid, o);
    // The residual against iterations and run time, for the log (not asserted on time).
    for (std::size_t k = 0; k < r.history.size();
         k += std::max<std::size_t>(1, r.history.size() / 8))
        std::printf("V valley: iteration %5u residual %.3e m after %.6f s\n",
                    r.history[k].iteration, r.history[k].residualM, r.history[k].elapsedS);
    std::printf("V valley: %u iterations, converged %d, final residual %.3e m\n", r.iterations,
                int(r.converged), r.history.back().residualM);
    ASSERT_TRUE(r.converged);
    EXPECT_NEAR(r.depth.values[7], 1.0 + 0.5 / 3, 1e-6);
    EXPECT_NEAR(r.depth.values[6], 0.5 / 3, 1e-6);
    EXPECT_NEAR(r.depth.values[8], 0.5 / 3, 1e-6);
    for (std::uint32_t i = 0; i < 15; ++i)
        if (i < 6 || i > 8) {
            EXPECT_NEAR(r.depth.values[i], 0.0, 1e-9) << i;
        }
    EXPECT_NEAR(r.volumeAfterM3, 1.5, 1.5e-9);
    // The stacks: sand, then water up to the pool level; the dry slopes have no water.
    const MaterialId water = resolveMaterial(r.grid.materials(), "water");
    const auto bottom = r.grid.stack(7);
    ASSERT_EQ(bottom.size(), 2u);
    EXPECT_EQ(bottom.material[1], water);
    EXPECT_NEAR(bottom.top[1], 2.0 + 0.5 / 3, 1e-6);
    EXPECT_EQ(r.grid.stack(0).size(), 1u);
    EXPECT_TRUE(r.grid.isCanonical());
}

TEST(FloodTest, aFlatPlaneStaysFlat) {
    const auto grid = terrain(6, 5, [](auto, auto) { return 5.0; });
    FloodOptions o;
    o.rainM = 0.25;
    o.neighbours = FloodNeighbours::Eight;
    const auto r = flood(grid, o);
    EXPECT_TRUE(r.converged);
    EXPECT_EQ(r.iterations, 1u);
    ASSERT_EQ(r.history.size(), 1u);
    EXPECT_EQ(r.history[0].residualM, 0.0);
    for (std::uint64_t c = 0; c < grid.cellCount(); ++c) {
        EXPECT_EQ(r.depth.values[c], 0.25);
        const auto s = r.grid.stack(c);
        ASSERT_EQ(s.size(), 2u);
        EXPECT_EQ(s.top[1], 5.25f);
    }
}

TEST(FloodTest, aClosedBasinConservesVolume) {
    const auto grid = terrain(20, 17, hashHeight);
    std::vector<double> depth(grid.cellCount());
    for (std::uint64_t c = 0; c < depth.size(); ++c)
        depth[c] = 0.01 * double(c % 7);
    for (auto nb : {FloodNeighbours::Four, FloodNeighbours::Eight}) {
        FloodOptions o;
        o.rainM = 0.3;
        o.depthM = depth;
        o.neighbours = nb;
        o.toleranceM = 0.0;
        o.maxIterations = 400;
        o.reportEvery = 50;
        const auto r = flood(grid, o);
        EXPECT_FALSE(r.converged);
        EXPECT_EQ(r.iterations, 400u);
        EXPECT_EQ(r.history.size(), 8u);
        EXPECT_EQ(r.history.back().iteration, 400u);
        EXPECT_EQ(r.outflowM3, 0.0);
        EXPECT_GT(r.volumeBeforeM3, 0.0);
        EXPECT_NEAR(r.volumeAfterM3 / r.volumeBeforeM3, 1.0, 1e-9);
        double sum = 0.0;
        for (double d : r.depth.values) {
            EXPECT_GE(d, 0.0);
            sum += d;
        }
        EXPECT_NEAR(sum / r.volumeBeforeM3, 1.0, 1e-9);
    }
}

TEST(FloodTest, anOpenBoundaryAccountsForTheOutflow) {
    const auto grid = terrain(12, 9, hashHeight);
    FloodOptions o;
    o.rainM = 0.2;
    o.boundary = FloodBoundary::Open;
    o.neighbours = FloodNeighbours::Eight;
    o.toleranceM = 1e-6;
    o.maxIterations = 5000;
    const auto r = flood(grid, o);
    EXPECT_GT(r.outflowM3, 0.0);
    EXPECT_NEAR((r.volumeAfterM3 + r.outflowM3) / r.volumeBeforeM3, 1.0, 1e-9);
    EXPECT_LT(r.volumeAfterM3, r.volumeBeforeM3);
}

TEST(FloodTest, aOneCellGridHoldsItsWaterOrLetsItGo) {
    const auto grid = terrain(1, 1, [](auto, auto) { return 3.0; });
    FloodOptions o;
    o.rainM = 1.0;
    auto closed = flood(grid, o);
    EXPECT_TRUE(closed.converged);
    EXPECT_EQ(closed.depth.values[0], 1.0);
    o.boundary = FloodBoundary::Open;
    o.toleranceM = 1e-6;
    auto open = flood(grid, o);
    EXPECT_TRUE(open.converged);
    // Each iteration sends 4/5 of the depth over the four edges.
    ASSERT_GE(open.history.size(), 2u);
    EXPECT_NEAR(open.history[0].residualM, 0.2, 1e-15);
    EXPECT_NEAR(open.depth.values[0], std::pow(0.2, open.iterations), 1e-15);
    EXPECT_NEAR(open.outflowM3 + open.volumeAfterM3, 1.0, 1e-12);
}

TEST(FloodTest, aTroughDrainsToItsLowEndAndTheResidualFalls) {
    // A 1 x 10 trough sloping down to i = 0, 0.05 m of rain.
    const auto grid = terrain(10, 1, [](std::uint32_t i, auto) { return 1.0 + 0.5 * i; });
    FloodOptions o;
    o.rainM = 0.05;
    o.toleranceM = 1e-10;
    o.maxIterations = 100000;
    const auto r = flood(grid, o);
    ASSERT_TRUE(r.converged);
    EXPECT_NEAR(r.depth.values[0], 0.5, 1e-9);
    for (std::uint32_t i = 1; i < 10; ++i)
        EXPECT_NEAR(r.depth.values[i], 0.0, 1e-9);
    ASSERT_GE(r.history.size(), 2u);
    EXPECT_LT(r.history.back().residualM, r.history.front().residualM);
    EXPECT_LT(r.history.back().residualM, o.toleranceM);
    for (std::size_t k = 1; k < r.history.size(); ++k) {
        EXPECT_EQ(r.history[k].iteration, r.history[k - 1].iteration + 1);
        EXPECT_GE(r.history[k].elapsedS, r.history[k - 1].elapsedS);
    }
}

TEST(FloodTest, theIterationCapIsRespected) {
    const auto grid = terrain(8, 8, hashHeight);
    FloodOptions o;
    o.rainM = 0.5;
    o.toleranceM = 1e-15;
    o.maxIterations = 5;
    const auto r = flood(grid, o);
    EXPECT_FALSE(r.converged);
    EXPECT_EQ(r.iterations, 5u);
    ASSERT_EQ(r.history.size(), 5u);
    o.maxIterations = 0;
    const auto none = flood(grid, o);
    EXPECT_EQ(none.iterations, 0u);
    EXPECT_TRUE(none.history.empty());
    for (double d : none.depth.values)
        EXPECT_EQ(d, 0.5);
}

TEST(FloodTest, theStacksMatchAVoxelByVoxelOverlay) {
    // A synthetic model with air (unknown) above the ground: every known material is ground.
    test::LayeredSpec spec;
    spec.nx = 9;
    spec.ny = 7;
    spec.nz = 30;
    spec.dz = 0.5;
    spec.layers = 4;
    spec.lenses = 2;
    spec.nodata = 0;
    const auto vol = test::makeLayeredVolume(spec);
    const auto grid = buildStacks(vol);
    FloodOptions o;
    o.rainM = 0.3;
    o.neighbours = FloodNeighbours::Eight;
    o.toleranceM = 1e-7;
    const auto r = flood(grid, o);
    const MaterialId water = resolveMaterial(r.grid.materials(), "water");
    // Naive: per voxel column, the ground is the highest non-nodata voxel; water fills from
    // its top to ground + depth; every other voxel keeps its label.
    const auto& g = grid.grid();
    for (std::uint32_t j = 0; j < g.ny; ++j)
        for (std::uint32_t i = 0; i < g.nx; ++i) {
            std::int64_t k = spec.nz - 1;
            while (k >= 0 && vol.label(i, j, std::uint32_t(k)) == 0)
                --k;
            const double groundH = double(k + 1) * spec.dz;
            const double depth = r.depth.at(i, j);
            ASSERT_TRUE(k >= 0);
            const double z0 = grid.zBase();
            const double x = g.centreX(i), y = g.centreY(j);
            for (std::uint32_t q = 0; q < spec.nz; ++q) {
                const double h = (q + 0.5) * spec.dz;
                const auto got = r.grid.sample({x, y, z0 + h});
                const auto label = vol.label(i, j, q);
                const MaterialId want = h <= groundH
                                            ? *grid.materials().findByCode(std::to_string(label))
                                        : h <= groundH + depth ? water
                                                               : kUnknownMaterial;
                ASSERT_EQ(got, want) << i << " " << j << " " << q;
            }
            if (depth > 1e-4) {
                EXPECT_EQ(r.grid.sample({x, y, z0 + groundH + depth - 1e-5}), water);
                EXPECT_EQ(r.grid.sample({x, y, z0 + groundH + depth + 1e-5}), kUnknownMaterial);
            }
        }
    EXPECT_NEAR(r.volumeAfterM3 / r.volumeBeforeM3, 1.0, 1e-9);
}

TEST(FloodTest, oldWaterCountsAndAirStaysAbove) {
    // Cell 0: sand to 1, water to 2, air to 5; cell 1: sand to 1, air to 5. Closed: the old
    // water spreads to 0.5 m on both; cell 0's old water place above 1.5 m becomes unknown.
    StackBuildSpec spec;
    spec.grid = Grid2D{0.0, 0.0, 1.0, 1.0, 2, 1, ""};
    spec.materials.add({"sand", "1", std::nullopt});
    spec.materials.add({"water", "2", std::nullopt});
    spec.materials.add({"air", "3", std::nullopt});
    const auto grid = buildStackGrid(spec, [](std::uint64_t c, StackSink& s) {
        s.push(1, 1.0f);
        if (c == 0)
            s.push(2, 2.0f);
        s.push(3, 5.0f);
    });
    FloodOptions o;
    o.toleranceM = 1e-12;
    o.maxIterations = 10000;
    const auto r = flood(grid, o);
    ASSERT_TRUE(r.converged);
    EXPECT_EQ(r.volumeBeforeM3, 1.0);
    EXPECT_NEAR(r.depth.values[0], 0.5, 1e-9);
    EXPECT_NEAR(r.depth.values[1], 0.5, 1e-9);
    EXPECT_EQ(r.grid.materials(), grid.materials()); // water was already there
    const auto a = r.grid.stack(0), b = r.grid.stack(1);
    ASSERT_EQ(a.size(), 4u);
    EXPECT_EQ(a.material[1], 2);
    EXPECT_NEAR(a.top[1], 1.5f, 1e-6);
    EXPECT_EQ(a.material[2], kUnknownMaterial);
    EXPECT_EQ(a.top[2], 2.0f);
    EXPECT_EQ(a.material[3], 3);
    ASSERT_EQ(b.size(), 3u);
    EXPECT_EQ(b.material[1], 2);
    EXPECT_EQ(b.material[2], 3);
}

TEST(FloodTest, cellsWithoutGroundAndNamedGroundMaterials) {
    // Cell 1 holds only clay; with ground = sand only, it is a wall (closed) or a sink (open).
    StackBuildSpec spec;
    spec.grid = Grid2D{0.0, 0.0, 1.0, 1.0, 3, 1, ""};
    spec.materials.add({"sand", "1", std::nullopt});
    spec.materials.add({"clay", "2", std::nullopt});
    const auto grid = buildStackGrid(
        spec, [](std::uint64_t c, StackSink& s) { s.push(MaterialId(c == 1 ? 2 : 1), 1.0f); });
    FloodOptions o;
    o.ground = {"sand"};
    o.rainM = 0.1;
    const auto closed = flood(grid, o);
    EXPECT_TRUE(std::isnan(closed.depth.values[1]));
    EXPECT_EQ(closed.depth.values[0], 0.1);
    EXPECT_EQ(closed.grid.stack(1).size(), 1u);
    o.boundary = FloodBoundary::Open;
    o.toleranceM = 1e-9;
    const auto open = flood(grid, o);
    EXPECT_NEAR(open.outflowM3, 0.2, 1e-9);
    // An empty grid of no stacks at all: nothing to flood.
    const auto empty = buildStackGrid(spec, [](std::uint64_t, StackSink&) {});
    const auto none = flood(empty, {});
    EXPECT_EQ(none.volumeBeforeM3, 0.0);
    EXPECT_EQ(none.grid.intervalCount(), 0u);
}

TEST(FloodTest, propertiesAndFlagsAreKept) {
    StackBuildSpec spec;
    spec.grid = Grid2D{0.0, 0.0, 1.0, 1.0, 2, 1, ""};
    spec.materials.add({"sand", "1", std::nullopt});
    spec.properties = {{"density", "kg/m3"}};
    spec.cellFlags = true;
    const auto grid = buildStackGrid(spec, [](std::uint64_t c, StackSink& s) {
        const float d[1] = {1800.0f + float(c)};
        s.push(1, 1.0f + float(c), d);
        s.setFlags(std::uint8_t(c ? kCellFlagBorehole : 0));
    });
    FloodOptions o;
    o.rainM = 0.1;
    o.maxIterations = 0;
    const auto r = flood(grid, o);
    ASSERT_EQ(r.grid.properties().size(), 1u);
    EXPECT_EQ(r.grid.properties()[0].name, "density");
    const auto& v = r.grid.properties()[0].values;
    ASSERT_EQ(v.size(), 4u);
    EXPECT_EQ(v[0], 1800.0f);
    EXPECT_TRUE(std::isnan(v[1]));
    EXPECT_EQ(v[2], 1801.0f);
    EXPECT_EQ(r.grid.cellFlags()[1], kCellFlagBorehole);
}

TEST(FloodTest, sameResultForAnyThreadCount) {
    // Large enough (> 16384 cells) for the parallel passes.
    const auto grid = terrain(140, 120, hashHeight);
    FloodOptions o;
    o.rainM = 0.2;
    o.maxIterations = 30;
    o.threads = 1;
    const auto one = flood(grid, o);
    o.threads = 3;
    const auto three = flood(grid, o);
    EXPECT_EQ(one.depth, three.depth);
    EXPECT_EQ(one.grid, three.grid);
    EXPECT_EQ(one.volumeAfterM3, three.volumeAfterM3);
}

TEST(FloodTest, badInputIsRefused) {
    const auto grid = terrain(2, 2, [](auto, auto) { return 1.0; });
    FloodOptions o;
    o.rainM = -1.0;
    EXPECT_THROW(flood(grid, o), ValueError);
    o.rainM = 0.0;
    o.toleranceM = std::nan("");
    EXPECT_THROW(flood(grid, o), ValueError);
    o.toleranceM = 1e-3;
    o.depthM = {1.0, 2.0};
    EXPECT_THROW(flood(grid, o), ValueError);
    o.depthM = {1.0, 2.0, INFINITY, 0.0};
    EXPECT_THROW(flood(grid, o), ValueError);
    o.depthM.clear();
    o.ground = {"snad"};
    try {
        flood(grid, o);
        FAIL();
    } catch (const ValueError& e) {
        EXPECT_NE(std::string(e.what()).find("sand"), std::string::npos) << e.what();
    }
    o.ground.clear();
    o.water = "unknown";
    EXPECT_THROW(flood(grid, o), ValueError);
}

TEST(FloodTest, thickStacksHairThinWaterAndNoWater) {
    // 2000 alternating intervals below the ground; a 1e-7 m film on a 1 x 3 flat strip.
    StackBuildSpec spec;
    spec.grid = Grid2D{0.0, 0.0, 1.0, 1.0, 3, 1, ""};
    spec.materials.add({"a", "1", std::nullopt});
    spec.materials.add({"b", "2", std::nullopt});
    const auto grid = buildStackGrid(spec, [](std::uint64_t, StackSink& s) {
        for (int k = 1; k <= 2000; ++k)
            s.push(MaterialId(1 + k % 2), float(k) * 1e-5f);
    });
    FloodOptions o;
    o.rainM = 1e-7;
    const auto r = flood(grid, o);
    EXPECT_TRUE(r.converged);
    for (std::uint64_t c = 0; c < 3; ++c) {
        const auto s = r.grid.stack(c);
        ASSERT_EQ(s.size(), 2001u);
        EXPECT_EQ(s.material[2000], resolveMaterial(r.grid.materials(), "water"));
        EXPECT_NEAR(double(s.top[2000]) - double(s.top[1999]), 1e-7, 1e-9);
    }
    // No water at all: the stacks come back as they were (the material table gains water).
    o.rainM = 0.0;
    const auto dry = flood(grid, o);
    EXPECT_EQ(dry.volumeAfterM3, 0.0);
    EXPECT_TRUE(std::equal(dry.grid.tops().begin(), dry.grid.tops().end(), grid.tops().begin(),
                           grid.tops().end()));
    EXPECT_TRUE(std::equal(dry.grid.materialIds().begin(), dry.grid.materialIds().end(),
                           grid.materialIds().begin(), grid.materialIds().end()));
}
