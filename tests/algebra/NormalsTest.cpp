#include "strata/algebra/Normals.hpp"

#include "strata/core/StackBuilder.hpp"
#include "strata/core/VoxelConversion.hpp"
#include "strata/util/Error.hpp"
#include "support/SyntheticModel.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <functional>
#include <numbers>
#include <string>
#include <vector>

using namespace strata;
using namespace strata::algebra;

namespace {

/// The same kernel definition on a dense volume: f_m is a voxel lookup, the surface points
/// come from runs of voxel labels, the sums from one loop over all kernel cells.
struct VoxelOracle {
    const VoxelVolume& v;
    std::int64_t nodata;
    std::int64_t iso;

    std::int64_t at(double x, double y, double h) const {
        const auto& geo = v.geometry;
        auto c = geo.grid.cellAt(x, y);
        if (!c || !(h > 0.0))
            return nodata;
        // Voxel k spans (k dz, (k + 1) dz], the interval convention of the stacks.
        const double k = std::ceil(h / geo.dz) - 1.0;
        if (k >= double(geo.nz))
            return nodata;
        return v.label(c->i, c->j, std::uint32_t(k));
    }
    std::int64_t label(std::int64_t i, std::int64_t j, std::int64_t k) const {
        const auto& g = v.geometry;
        if (i < 0 || j < 0 || k < 0 || i >= g.grid.nx || j >= g.grid.ny || k >= g.nz)
            return nodata;
        return v.label(std::uint32_t(i), std::uint32_t(j), std::uint32_t(k));
    }
    bool solid(std::int64_t l) const { return l != iso && l != nodata; }

    field::PointField normals(std::uint32_t n, double kx, double ky, double kz,
                              std::uint64_t& zero) const {
        const auto& g = v.geometry.grid;
        const double dz = v.geometry.dz;
        field::PointField out;
        std::vector<std::array<double, 3>> pts; // x, y, h
        const std::array<std::array<int, 2>, 4> dirs{{{-1, 0}, {1, 0}, {0, -1}, {0, 1}}};
        for (std::uint32_t j = 0; j < g.ny; ++j)
            for (std::uint32_t i = 0; i < g.nx; ++i) {
                const double cx = g.centreX(i), cy = g.centreY(j);
                std::int64_t k0 = 0;
                const std::int64_t nz = v.geometry.nz;
                while (k0 < nz) {
                    std::int64_t k1 = k0 + 1;
                    const auto l = label(i, j, k0);
                    while (k1 < nz && label(i, j, k1) == l)
                        ++k1;
                    if (solid(l)) {
                        if (label(i, j, k0 - 1) == iso)
                            pts.push_back({cx, cy, double(k0) * dz});
                        for (auto d : dirs) {
                            const double fx = cx + 0.5 * d[0] * g.dx, fy = cy + 0.5 * d[1] * g.dy;
                            std::int64_t a = k0;
                            while (a < k1) {
                                if (label(i + d[0], j + d[1], a) != iso) {
                                    ++a;
                                    continue;
                                }
                                std::int64_t b = a;
                                while (b < k1 && label(i + d[0], j + d[1], b) == iso)
                                    ++b;
                                pts.push_back({fx, fy, 0.5 * double(a + b) * dz});
                                a = b;
                            }
                        }
                        if (label(i, j, k1) == iso)
                            pts.push_back({cx, cy, double(k1) * dz});
                    }
                    k0 = k1;
                }
            }
        const int half = int(n / 2);
        for (const auto& p : pts) {
            double s[3] = {0, 0, 0};
            for (int a = -half; a <= half; ++a)
                for (int b = -half; b <= half; ++b)
                    for (int c = -half; c <= half; ++c) {
                        if (!a && !b && !c)
                            continue;
                        const double d[3] = {a * kx, b * ky, c * kz};
                        if (at(p[0] + d[0], p[1] + d[1], p[2] + d[2]) != iso)
                            continue;
                        const double len = std::sqrt(d[0] * d[0] + d[1] * d[1] + d[2] * d[2]);
                        for (int q = 0; q < 3; ++q)
                            s[q] += d[q] / len;
                    }
            const double len = std::sqrt(s[0] * s[0] + s[1] * s[1] + s[2] * s[2]);
            if (len <= 1e-9) {
                ++zero;
                continue;
            }
            out.points.push_back({p[0], p[1], v.geometry.zBase + p[2]});
            for (double c : s)
                out.values.push_back(c / len);
        }
        return out;
    }
};

void expectSameField(const field::PointField& got, const field::PointField& want) {
    ASSERT_EQ(got.size(), want.size());
    ASSERT_EQ(got.values.size(), 3 * got.size());
    for (std::size_t p = 0; p < got.size(); ++p) {
        ASSERT_NEAR(got.points[p].x, want.points[p].x, 1e-9) << "point " << p;
        ASSERT_NEAR(got.points[p].y, want.points[p].y, 1e-9) << "point " << p;
        ASSERT_NEAR(got.points[p].z, want.points[p].z, 1e-9) << "point " << p;
        for (int q = 0; q < 3; ++q)
            ASSERT_NEAR(got.values[3 * p + q], want.values[3 * p + q], 1e-12) << "point " << p;
    }
}

test::LayeredSpec smallSpec(std::uint32_t nx, std::uint32_t ny, std::uint64_t seed) {
    test::LayeredSpec s;
    s.nx = nx;
    s.ny = ny;
    s.nz = 24;
    s.dz = 0.5;
    s.layers = 5;
    s.lenses = 2;
    s.nodata = 0; // air above the ground, so the ground has a surface
    s.seed = seed;
    return s;
}

/// A grid of single-material stacks with the given ground top per cell, plus "air" above to
/// `airTop` if positive.
StackGrid columns(std::uint32_t nx, std::uint32_t ny, double dx,
                  const std::function<double(std::uint32_t, std::uint32_t)>& top,
                  double airTop = 0.0) {
    StackBuildSpec spec;
    spec.grid = Grid2D{0.0, 0.0, dx, dx, nx, ny, ""};
    spec.materials.add({"sand", "1", std::nullopt});
    spec.materials.add({"air", "2", std::nullopt});
    return buildStackGrid(spec, [&](std::uint64_t c, StackSink& s) {
        auto ci = spec.grid.cellIndex(c);
        s.push(1, float(top(ci.i, ci.j)));
        if (airTop > 0)
            s.push(2, float(airTop));
    });
}

double angleDeg(const double* a, const std::array<double, 3>& b) {
    const double dot = a[0] * b[0] + a[1] * b[1] + a[2] * b[2];
    return std::acos(std::clamp(dot, -1.0, 1.0)) * 180.0 / std::numbers::pi;
}

} // namespace

TEST(NormalsTest, matchesTheVoxelOracleOnSyntheticModels) {
    for (std::uint64_t seed : {1u, 2u}) {
        const auto spec = smallSpec(7, 6, seed);
        const auto vol = test::makeLayeredVolume(spec);
        const auto grid = buildStacks(vol);
        const auto dense =
            toVoxels(grid, {spec.dz, spec.nz, VoxelType::UInt8, VoxelOrder::XFastest, 0});
        // Air (unknown) and an internal formation as isomaterials.
        for (std::string iso : {"unknown", "3"}) {
            const MaterialId id =
                iso == "unknown" ? kUnknownMaterial : *grid.materials().findByCode(iso);
            const std::int64_t isoLabel = iso == "unknown" ? 0 : std::stoll(iso);
            for (std::uint32_t n : {3u, 5u}) {
                NormalsOptions o;
                o.kernelSize = n;
                o.cellDzM = 0.5;
                const auto got = isosurfaceNormals(grid, id, o);
                std::uint64_t zero = 0;
                const auto want =
                    VoxelOracle{dense, 0, isoLabel}.normals(n, spec.dx, spec.dy, 0.5, zero);
                SCOPED_TRACE("seed " + std::to_string(seed) + " iso " + iso + " n " +
                             std::to_string(n));
                EXPECT_GT(got.normals.size(), 0u);
                EXPECT_EQ(got.zeroVectorPoints, zero);
                expectSameField(got.normals, want);
                EXPECT_EQ(got.normals.name, "normal");
                EXPECT_EQ(got.normals.components, 3u);
                EXPECT_EQ(got.normals.srs, spec.srs);
            }
        }
    }
}

TEST(NormalsTest, matchesTheVoxelOracleWithAnIsotropicKernelAndOnThinGrids) {
    // 1x1, 1xN and Nx1 grids: almost every point is near the edge, where outside is unknown.
    for (auto [nx, ny] :
         std::vector<std::pair<std::uint32_t, std::uint32_t>>{{1, 1}, {1, 6}, {6, 1}}) {
        const auto spec = smallSpec(nx, ny, 3);
        const auto vol = test::makeLayeredVolume(spec);
        const auto grid = buildStacks(vol);
        const auto dense =
            toVoxels(grid, {spec.dz, spec.nz, VoxelType::UInt8, VoxelOrder::XFastest, 0});
        NormalsOptions o;
        o.kernelSize = 3;
        o.cellDxM = o.cellDyM = o.cellDzM = 0.25;
        const auto got = isosurfaceNormals(grid, "unknown", o);
        std::uint64_t zero = 0;
        const auto want = VoxelOracle{dense, 0, 0}.normals(3, 0.25, 0.25, 0.25, zero);
        SCOPED_TRACE(std::to_string(nx) + "x" + std::to_string(ny));
        EXPECT_EQ(got.zeroVectorPoints, zero);
        expectSameField(got.normals, want);
    }
}

TEST(NormalsTest, aFlatGroundHasVerticalNormalsAwayFromTheEdges) {
    const auto grid = columns(
        9, 9, 1.0, [](auto, auto) { return 5.0; }, 10.0);
    for (std::uint32_t n : {3u, 5u, 7u}) {
        NormalsOptions o;
        o.kernelSize = n;
        o.cellDzM = 1.0;
        const auto r = isosurfaceNormals(grid, "air", o);
        // Only the top faces touch air; at the grid edge outside is unknown, not air.
        ASSERT_EQ(r.normals.size(), 81u);
        EXPECT_EQ(r.zeroVectorPoints, 0u);
        const double margin = double(n / 2);
        for (std::size_t p = 0; p < r.normals.size(); ++p) {
            const auto& pt = r.normals.points[p];
            EXPECT_DOUBLE_EQ(pt.z, 5.0);
            const double* v = &r.normals.values[3 * p];
            EXPECT_NEAR(v[0] * v[0] + v[1] * v[1] + v[2] * v[2], 1.0, 1e-12);
            if (pt.x > margin && pt.x < 9 - margin && pt.y > margin && pt.y < 9 - margin) {
                EXPECT_NEAR(v[0], 0.0, 1e-12);
                EXPECT_NEAR(v[1], 0.0, 1e-12);
                EXPECT_NEAR(v[2], 1.0, 1e-12);
            }
        }
    }
}

TEST(NormalsTest, unknownAsIsomaterialAlsoGivesTheOuterFacesOfTheModel) {
    const auto grid = columns(9, 9, 1.0, [](auto, auto) { return 5.0; });
    NormalsOptions o;
    o.kernelSize = 3;
    o.cellDzM = 1.0;
    const auto r = isosurfaceNormals(grid, kUnknownMaterial, o);
    // Per cell: bottom, top; plus one side face per cell on each of the four edges.
    ASSERT_EQ(r.normals.size(), 81u * 2 + 4 * 9);
    // Cell (4, 4): bottom face first (below the base is unknown), pointing down; top last.
    std::size_t first = 0;
    for (; first < r.normals.size(); ++first)
        if (r.normals.points[first].x == 4.5 && r.normals.points[first].y == 4.5)
            break;
    ASSERT_LT(first + 1, r.normals.size());
    EXPECT_DOUBLE_EQ(r.normals.points[first].z, 0.0);
    EXPECT_NEAR(r.normals.values[3 * first + 2], -1.0, 1e-12);
    EXPECT_DOUBLE_EQ(r.normals.points[first + 1].z, 5.0);
    EXPECT_NEAR(r.normals.values[3 * first + 5], 1.0, 1e-12);
    // The west face of cell (0, 4) points west, out of the model.
    for (std::size_t p = 0; p < r.normals.size(); ++p)
        if (r.normals.points[p].x == 0.0 && r.normals.points[p].y == 4.5) {
            EXPECT_NEAR(r.normals.values[3 * p], -1.0, 1e-12);
            EXPECT_DOUBLE_EQ(r.normals.points[p].z, 2.5);
        }
}

TEST(NormalsTest, aStairStepTiltedPlaneGivesNormalsNearThePlanes) {
    // Ground h = 0.3 x + 0.2 y + 4 quantised to 0.25 m steps on a 1 m grid.
    const double a = 0.3, b = 0.2;
    const std::uint32_t N = 32;
    const auto grid = columns(
        N, N, 1.0,
        [&](std::uint32_t i, std::uint32_t j) {
            return std::ceil((a * (i + 0.5) + b * (j + 0.5) + 4.0) / 0.25) * 0.25;
        },
        30.0);
    const double len = std::sqrt(a * a + b * b + 1.0);
    const std::array<double, 3> truth{-a / len, -b / len, 1.0 / len};
    double errorAt3 = 0.0, errorAt11 = 0.0;
    for (std::uint32_t n : {3u, 5u, 7u, 9u, 11u}) {
        NormalsOptions o;
        o.kernelSize = n;
        o.cellDxM = o.cellDyM = o.cellDzM = 0.5; // an isotropic kernel
        const auto r = isosurfaceNormals(grid, "air", o);
        double sum = 0.0, worst = 0.0;
        std::size_t count = 0;
        for (std::size_t p = 0; p < r.normals.size(); ++p) {
            const auto& pt = r.normals.points[p];
            if (pt.x < 8 || pt.x > N - 8 || pt.y < 8 || pt.y > N - 8)
                continue;
            const double e = angleDeg(&r.normals.values[3 * p], truth);
            sum += e;
            worst = std::max(worst, e);
            ++count;
        }
        ASSERT_GT(count, 0u);
        const double mean = sum / double(count);
        std::printf(
            "tilted plane: n = %2u, %zu interior points, mean error %.2f deg, worst %.2f deg\n", n,
            count, mean, worst);
        if (n == 3)
            errorAt3 = mean;
        if (n == 11)
            errorAt11 = mean;
        EXPECT_LT(mean, 20.0) << "n = " << n;
    }
    EXPECT_LT(errorAt11, errorAt3);
}

TEST(NormalsTest, edgeCasesThinThickAndEmpty) {
    StackBuildSpec spec;
    spec.grid = Grid2D{0.0, 0.0, 1.0, 1.0, 2, 1, ""};
    spec.materials.add({"a", "1", std::nullopt});
    spec.materials.add({"b", "2", std::nullopt});
    // Cell 0: 3000 alternating intervals of 1 cm; cell 1: a hair-thin layer of b.
    const auto grid = buildStackGrid(spec, [](std::uint64_t c, StackSink& s) {
        if (c == 0)
            for (int k = 1; k <= 3000; ++k)
                s.push(MaterialId(1 + k % 2), float(k) * 0.01f);
        else {
            s.push(1, 0.01f);
            s.push(2, 0.01f + 1e-7f);
            s.push(1, 0.02f);
        }
    });
    NormalsOptions o;
    o.kernelSize = 3;
    o.cellDzM = 0.01;
    const auto r = isosurfaceNormals(grid, "b", o);
    // Cell 0: 1500 "a" intervals, each with b below and all but the last with b above, and
    // one side face towards cell 1's hair-thin b; cell 1: the top and bottom faces of the
    // thin b and its face towards cell 0's lowest b.
    EXPECT_EQ(r.normals.size() + r.zeroVectorPoints, 1500u + 1499u + 1u + 3u);
    std::size_t cell1 = 0;
    for (const auto& p : r.normals.points)
        cell1 += p.x > 1.0;
    EXPECT_EQ(cell1, 2u);
    // Zero-thickness intervals of non-canonical input have no faces.
    OffsetArray off(2, OffsetWidth::Narrow32);
    off.set(1, 3);
    const StackGrid zero(Grid2D{0, 0, 1, 1, 1, 1, ""}, 0.0, spec.materials, off, {1, 2, 1},
                         {1.0f, 1.0f, 2.0f});
    EXPECT_EQ(isosurfaceNormals(zero, "b", o).normals.size(), 0u);
    // No isomaterial anywhere, and an all-unknown model: empty results.
    EXPECT_EQ(isosurfaceNormals(columns(3, 3, 1.0, [](auto, auto) { return 2.0; }), "air", o)
                  .normals.size(),
              0u);
    const auto empty = buildStackGrid(spec, [](std::uint64_t, StackSink&) {});
    EXPECT_EQ(isosurfaceNormals(empty, kUnknownMaterial, o).normals.size(), 0u);
}

TEST(NormalsTest, sameResultForAnyThreadCount) {
    const auto grid = buildStacks(test::makeLayeredVolume(smallSpec(24, 20, 5)));
    NormalsOptions o;
    o.threads = 1;
    const auto one = isosurfaceNormals(grid, kUnknownMaterial, o);
    o.threads = 3;
    const auto three = isosurfaceNormals(grid, kUnknownMaterial, o);
    // Bit for bit (PointField's operator== does not compile: Point3 has none).
    ASSERT_EQ(one.normals.size(), three.normals.size());
    for (std::size_t p = 0; p < one.normals.size(); ++p) {
        ASSERT_EQ(one.normals.points[p].x, three.normals.points[p].x);
        ASSERT_EQ(one.normals.points[p].y, three.normals.points[p].y);
        ASSERT_EQ(one.normals.points[p].z, three.normals.points[p].z);
    }
    EXPECT_EQ(one.normals.values, three.normals.values);
    EXPECT_GT(one.normals.size(), 24u * 20u);
}

TEST(NormalsTest, badKernelsAreRefused) {
    const auto grid = columns(2, 2, 1.0, [](auto, auto) { return 1.0; });
    for (std::uint32_t n : {0u, 1u, 2u, 4u}) {
        NormalsOptions o;
        o.kernelSize = n;
        EXPECT_THROW(isosurfaceNormals(grid, kUnknownMaterial, o), ValueError) << n;
    }
    NormalsOptions o;
    o.cellDzM = 0.0;
    EXPECT_THROW(isosurfaceNormals(grid, kUnknownMaterial, o), ValueError);
    o.cellDzM = std::nan("");
    EXPECT_THROW(isosurfaceNormals(grid, kUnknownMaterial, o), ValueError);
    EXPECT_THROW(isosurfaceNormals(grid, "granit", {}), ValueError);
    EXPECT_THROW(isosurfaceNormals(grid, MaterialId(99), {}), ValueError);
}

TEST(NormalsTest, defaultKernelHeightComesFromTheData) {
    const auto spec = smallSpec(4, 4, 1);
    EXPECT_DOUBLE_EQ(defaultKernelDz(buildStacks(test::makeLayeredVolume(spec))), 0.5);
    // Without a voxel source: the median thickness (here every interval is 2 m).
    EXPECT_DOUBLE_EQ(defaultKernelDz(columns(
                         3, 1, 1.0, [](auto, auto) { return 2.0; }, 4.0)),
                     2.0);
    StackBuildSpec none;
    none.grid = Grid2D{0, 0, 1, 1, 1, 1, ""};
    EXPECT_DOUBLE_EQ(defaultKernelDz(buildStackGrid(none, [](std::uint64_t, StackSink&) {})), 1.0);
}
