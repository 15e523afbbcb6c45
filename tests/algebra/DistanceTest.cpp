#include "strata/algebra/Distance.hpp"

#include "algebra/OracleSupport.hpp"
#include "support/SyntheticModel.hpp"

#include "strata/core/VoxelConversion.hpp"
#include "strata/util/Error.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>

using namespace strata;
using namespace strata::algebra;
using namespace strata::test;

namespace {

constexpr double kTolM = 1e-9; // the index and the oracle compute the same faces in double

/// Brute force: distance from p to the nearest voxel box holding `material`.
double bruteDistance(const VoxelIds& v, const Grid2D& g, MaterialId material, const Point3& p) {
    double best2 = std::numeric_limits<double>::infinity();
    for (std::uint32_t k = 0; k < v.nz; ++k)
        for (std::uint32_t j = 0; j < v.ny; ++j)
            for (std::uint32_t i = 0; i < v.nx; ++i) {
                if (v.at(i, j, k) != material)
                    continue;
                const double x0 = g.x0 + double(i) * g.dx, x1 = g.x0 + double(i + 1) * g.dx;
                const double y0 = g.y0 + double(j) * g.dy, y1 = g.y0 + double(j + 1) * g.dy;
                const double z0 = v.zBase + double(k) * v.dz, z1 = v.zBase + double(k + 1) * v.dz;
                const double hx = std::max({0.0, x0 - p.x, p.x - x1});
                const double hy = std::max({0.0, y0 - p.y, p.y - y1});
                const double hz = std::max({0.0, z0 - p.z, p.z - z1});
                best2 = std::min(best2, hx * hx + hy * hy + hz * hz);
            }
    return std::sqrt(best2);
}

/// Every voxel centre of the model's voxels, plus points beyond every side of the grid.
std::vector<Point3> voxelCentresAndOutside(const VoxelIds& v, const Grid2D& g) {
    std::vector<Point3> pts;
    for (std::uint32_t k = 0; k < v.nz; ++k)
        for (std::uint32_t j = 0; j < v.ny; ++j)
            for (std::uint32_t i = 0; i < v.nx; ++i)
                pts.push_back({g.centreX(i), g.centreY(j), v.zBase + (k + 0.5) * v.dz});
    const double w = g.nx * g.dx, h = g.ny * g.dy, top = v.zBase + v.nz * v.dz;
    for (double fx : {-0.7, 0.3, 1.6})
        for (double fy : {-0.4, 0.5, 1.3})
            for (double z : {v.zBase - 3.0, 0.5 * (v.zBase + top), top + 2.0})
                pts.push_back({g.x0 + fx * w, g.y0 + fy * h, z});
    return pts;
}

/// Checks the index at voxel centres and outside, and distanceToMaterial at the
/// representative points, against brute force over the voxel boxes, for every material.
void expectMatchesBruteForce(const StackGrid& model, double dz) {
    const auto v = voxelIds(model, dz);
    const auto pts = voxelCentresAndOutside(v, model.grid());
    const auto reps = representativePoints(model);
    for (MaterialId m = 1; m < model.materials().size(); ++m) {
        SCOPED_TRACE("material " + model.materials().at(m).name);
        MaterialDistanceIndex index(model, m);
        if (index.isEmpty()) {
            EXPECT_THROW(distanceToMaterial(model, m), ValueError);
            continue;
        }
        for (const auto& p : pts)
            ASSERT_NEAR(index.distance(p), bruteDistance(v, model.grid(), m, p), kTolM)
                << p.x << " " << p.y << " " << p.z;
        auto f = distanceToMaterial(model, m);
        ASSERT_EQ(f.values.size(), model.intervalCount());
        for (std::size_t k = 0; k < f.values.size(); ++k) {
            ASSERT_NEAR(f.values[k], bruteDistance(v, model.grid(), m, reps[k]), kTolM) << k;
            if (model.materialIds()[k] == m) {
                ASSERT_EQ(f.values[k], 0.0);
            }
        }
    }
}

} // namespace

TEST(DistanceTest, representativePointsAreCellCentresAtMidHeight) {
    auto model = stacksOf(gridOf(2, 1, 2.0, 4.0, 100.0, 200.0), 10.0, tableOf({"a", "b"}),
                          {{{1, 2.0f}, {2, 6.0f}}, {{2, 1.0f}}});
    auto pts = representativePoints(model);
    ASSERT_EQ(pts.size(), 3u);
    EXPECT_EQ(pts[0].x, 101.0);
    EXPECT_EQ(pts[0].y, 202.0);
    EXPECT_EQ(pts[0].z, 11.0);
    EXPECT_EQ(pts[1].z, 14.0);
    EXPECT_EQ(pts[2].x, 103.0);
    EXPECT_EQ(pts[2].z, 10.5);
    auto f = distanceToPoint(model, {101.0, 202.0, 20.0});
    EXPECT_EQ(f.name, "distance");
    EXPECT_EQ(f.unit, "m");
    EXPECT_EQ(f.components, 1u);
    ASSERT_EQ(f.points.size(), pts.size());
    for (std::size_t k = 0; k < pts.size(); ++k)
        EXPECT_EQ(f.points[k].z, pts[k].z);
    EXPECT_EQ(f.values, (std::vector<double>{9.0, 6.0, std::sqrt(4.0 + 9.5 * 9.5)}));
}

TEST(DistanceTest, distanceToAPositionIsEuclideanOnASyntheticModel) {
    LayeredSpec s;
    s.nx = 8, s.ny = 5, s.nz = 20, s.dx = 30, s.dy = 70, s.dz = 0.5, s.nodata = 0;
    auto model = buildStacks(makeLayeredVolume(s));
    const Point3 target{s.x0 + 123.0, s.y0 - 45.0, s.zBase + 3.25};
    auto f = distanceToPoint(model, target);
    auto reps = representativePoints(model);
    ASSERT_EQ(f.values.size(), model.intervalCount());
    for (std::size_t k = 0; k < reps.size(); ++k)
        EXPECT_NEAR(f.values[k],
                    std::hypot(reps[k].x - target.x, reps[k].y - target.y, reps[k].z - target.z),
                    kTolM);
}

TEST(DistanceTest, nearestMaterialMatchesBruteForceOnAnisotropicSyntheticModels) {
    for (std::uint64_t seed : {1u, 2u}) {
        LayeredSpec s;
        s.nx = 7, s.ny = 5, s.nz = 16, s.dx = 3, s.dy = 7, s.dz = 0.5, s.zBase = 10;
        s.layers = 4, s.lenses = 3, s.nodata = 0, s.seed = seed;
        expectMatchesBruteForce(buildStacks(makeLayeredVolume(s)), s.dz);
    }
}

TEST(DistanceTest, nearestMaterialMatchesBruteForceExhaustivelyOnRandomGrids) {
    // Sparse and dense materials, unknown voxels inside stacks, grids from 1 x 1 to enough
    // columns for a deep tree; dz > dx in one case.
    struct Case {
        std::uint32_t nx, ny, nz;
        double dx, dy, dz;
        int labels;
        std::uint64_t seed;
    };
    for (const Case& c : {Case{1, 1, 9, 1, 1, 0.5, 3, 1}, Case{1, 9, 6, 2, 0.5, 0.25, 4, 2},
                          Case{9, 1, 6, 0.5, 2, 1, 3, 3}, Case{12, 10, 5, 4, 1.5, 0.125, 5, 4},
                          Case{6, 6, 4, 1, 1, 4, 9, 5}}) {
        SCOPED_TRACE("seed " + std::to_string(c.seed));
        auto grid = gridOf(c.nx, c.ny, c.dx, c.dy, -50.0, 75.0);
        expectMatchesBruteForce(buildStacks(randomVolume(grid, -3.0, c.dz, c.nz, c.labels, c.seed)),
                                c.dz);
    }
}

TEST(DistanceTest, aMaterialInOneFarCornerIsFoundAlongA1xNGrid) {
    // 1 x 9 cells of 2 x 3 m: the material fills (1, 2] m only in the last cell.
    std::vector<StackList> stacks(9, StackList{{1, 4.0f}});
    stacks[8] = {{1, 1.0f}, {2, 2.0f}, {1, 4.0f}};
    auto model = stacksOf(gridOf(1, 9, 2.0, 3.0), 0.0, tableOf({"clay", "sand"}), stacks);
    auto f = distanceToMaterial(model, 2);
    for (std::uint32_t j = 0; j < 8; ++j) {
        const double hy = (8.0 - j - 0.5) * 3.0; // centre of row j to the south face of row 8
        EXPECT_NEAR(f.values[j], std::hypot(hy, 0.0), kTolM) << j; // mid height 2: hz 0
    }
    EXPECT_NEAR(f.values[8], 0.5, kTolM);  // (0, 1] mid 0.5 to the run's bottom 1
    EXPECT_EQ(f.values[9], 0.0);           // the sand itself
    EXPECT_NEAR(f.values[10], 1.0, kTolM); // (2, 4] mid 3 to the run's top 2
}

TEST(DistanceTest, thousandsOfIntervalsInOneColumnAreSearchedInZ) {
    StackList column;
    for (int k = 1; k <= 5000; ++k)
        column.push_back({MaterialId(1 + k % 2), 0.5f * float(k)});
    auto model = stacksOf(gridOf(1, 1), 0.0, tableOf({"a", "b"}), {column});
    auto f = distanceToMaterial(model, 1);
    for (std::size_t k = 0; k < f.values.size(); ++k)
        EXPECT_EQ(f.values[k], model.materialIds()[k] == 1 ? 0.0 : 0.25) << k;
    // 600 of them in the middle of a 3 x 3 grid, against the brute force over 0.5 m voxels.
    std::vector<StackList> stacks(9, StackList{{3, 300.0f}});
    stacks[4].assign(column.begin(), column.begin() + 600);
    auto wide = stacksOf(gridOf(3, 3, 1.0, 2.0), 0.0, tableOf({"1", "2", "3"}), stacks);
    expectMatchesBruteForce(wide, 0.5);
}

TEST(DistanceTest, hairThinIntervalsAreTargets) {
    const float thin = std::nextafter(1.0f, 2.0f); // 1 + 1.2e-7 m
    auto model =
        stacksOf(gridOf(1, 1), 0.0, tableOf({"clay", "peat"}), {{{1, 1.0f}, {2, thin}, {1, 3.0f}}});
    auto f = distanceToMaterial(model, 2);
    ASSERT_EQ(f.values.size(), 3u);
    EXPECT_EQ(f.values[0], 0.5);
    EXPECT_EQ(f.values[1], 0.0);
    EXPECT_EQ(f.values[2], 0.5 * (double(thin) + 3.0) - double(thin));
    auto tiny = stacksOf(gridOf(1, 1), 0.0, tableOf({"peat", "clay"}), {{{1, 1e-7f}, {2, 1.0f}}});
    auto g = distanceToMaterial(tiny, 1);
    EXPECT_EQ(g.values[1], 0.5 * (1e-7f + 1.0) - double(1e-7f));
}

TEST(DistanceTest, resultsDoNotDependOnTheThreadCount) {
    LayeredSpec s;
    s.nx = 40, s.ny = 30, s.nz = 10, s.dx = 10, s.dy = 15, s.dz = 0.3, s.nodata = 0;
    auto model = buildStacks(makeLayeredVolume(s));
    for (MaterialId m : {MaterialId(1), MaterialId(4)}) {
        auto one = distanceToMaterial(model, m, {1});
        auto two = distanceToMaterial(model, m, {2});
        EXPECT_EQ(one.values, two.values); // bit-identical doubles, not merely close
    }
    EXPECT_EQ(distanceToPoint(model, {s.x0, s.y0, 0.0}, {1}).values,
              distanceToPoint(model, {s.x0, s.y0, 0.0}, {2}).values);
}

TEST(DistanceTest, distancesBecomeAPropertyColumn) {
    auto model =
        stacksOf(gridOf(2, 1), 0.0, tableOf({"a", "b"}), {{{1, 1.0f}, {2, 2.0f}}, {{1, 2.0f}}});
    model.addProperty({"distance", "m", {7.0f, 7.0f, 7.0f}});
    model.addProperty({"density", "kg/m3", {1.0f, 2.0f, 3.0f}});
    auto f = distanceToMaterial(model, 2);
    auto g = withIntervalColumn(model, f);
    ASSERT_EQ(g.properties().size(), 2u);
    EXPECT_EQ(g.properties()[0], model.properties()[1]);
    EXPECT_EQ(g.properties()[1].name, "distance");
    EXPECT_EQ(g.properties()[1].unit, "m");
    EXPECT_EQ(g.properties()[1].values, (std::vector<float>{0.5f, 0.0f, 0.5f}));
    EXPECT_TRUE(std::equal(model.tops().begin(), model.tops().end(), g.tops().begin()));
    EXPECT_TRUE(g.isCanonical());
    auto other = stacksOf(gridOf(1, 1), 0.0, tableOf({"a"}), {{{1, 1.0f}}});
    EXPECT_THROW(withIntervalColumn(other, f), ValueError);
}

TEST(DistanceTest, undefinedDistancesAreRefusedWithClearErrors) {
    auto model = stacksOf(gridOf(1, 1), 0.0, tableOf({"clay", "sand"}), {{{1, 1.0f}}});
    try {
        distanceToMaterial(model, 2);
        ADD_FAILURE();
    } catch (const ValueError& e) {
        EXPECT_NE(std::string(e.what()).find("no interval of \"sand\""), std::string::npos)
            << e.what();
    }
    MaterialDistanceIndex empty(model, 2);
    EXPECT_TRUE(empty.isEmpty());
    EXPECT_EQ(empty.distance({0, 0, 0}), std::numeric_limits<double>::infinity());
    EXPECT_THROW(distanceToMaterial(model, kUnknownMaterial), ValueError);
    EXPECT_THROW(distanceToMaterial(model, 9), ValueError);
    EXPECT_THROW(distanceToPoint(model, {0, std::nan(""), 0}), ValueError);
    auto geo = gridOf(1, 1);
    geo.srs = "EPSG:4326";
    auto inDegrees = stacksOf(geo, 0.0, tableOf({"clay"}), {{{1, 1.0f}}});
    EXPECT_THROW(distanceToPoint(inDegrees, {0, 0, 0}), UnsupportedError);
    EXPECT_THROW(distanceToMaterial(inDegrees, 1), UnsupportedError);
    auto projected = gridOf(1, 1);
    projected.srs = "EPSG:7415";
    auto rd = stacksOf(projected, 0.0, tableOf({"clay"}), {{{1, 1.0f}}});
    EXPECT_NO_THROW(distanceToMaterial(rd, 1));
}
