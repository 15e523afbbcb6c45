#include "strata/algebra/ObjectOps.hpp"

#include "algebra/AlgebraOracle.hpp"
#include "strata/core/VoxelConversion.hpp"
#include "strata/util/Error.hpp"
#include "support/SyntheticModel.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <numeric>

using namespace strata;
using namespace strata::algebra;
using namespace strata::test;

namespace {

// Connected components of the voxels, numbered by their first voxel in (cell, k) order:
// 6-connectivity for Four, plus the horizontal diagonals (same layer) for Eight.
struct VoxelBodies {
    std::vector<std::uint32_t> id; // per voxel, 0 = not labelled
    std::vector<Geobody> bodies;
};

std::size_t findRoot(std::vector<std::size_t>& p, std::size_t k) {
    while (p[k] != k)
        k = p[k] = p[p[k]];
    return k;
}

VoxelBodies voxelBodies(const NameVolume& v, const std::string& only, Connectivity conn,
                        double zBase) {
    const auto& g = v.grid;
    const std::size_t n = v.labels.size();
    auto labelled = [&](std::size_t x) {
        return v.labels[x] != 0 && (only.empty() || v.names[v.labels[x]] == only);
    };
    std::vector<std::size_t> parent(n);
    std::iota(parent.begin(), parent.end(), std::size_t(0));
    auto join = [&](std::size_t a, std::size_t b) {
        if (!labelled(a) || v.labels[a] != v.labels[b])
            return;
        a = findRoot(parent, a);
        b = findRoot(parent, b);
        if (a != b)
            parent[std::max(a, b)] = std::min(a, b);
    };
    for (std::uint32_t j = 0; j < g.ny; ++j)
        for (std::uint32_t i = 0; i < g.nx; ++i) {
            const std::uint64_t c = g.cellNumber({i, j});
            for (std::uint32_t k = 0; k < v.nz; ++k) {
                const std::size_t x = c * v.nz + k;
                if (k + 1 < v.nz)
                    join(x, x + 1);
                for (int di = -1; di <= 1; ++di)
                    for (int dj = -1; dj <= 1; ++dj) {
                        if ((di == 0 && dj == 0) ||
                            (conn == Connectivity::Four && di != 0 && dj != 0))
                            continue;
                        const long ii = long(i) + di, jj = long(j) + dj;
                        if (ii < 0 || jj < 0 || ii >= long(g.nx) || jj >= long(g.ny))
                            continue;
                        join(x, g.cellNumber({std::uint32_t(ii), std::uint32_t(jj)}) * v.nz + k);
                    }
            }
        }
    VoxelBodies out;
    out.id.assign(n, 0);
    std::vector<std::uint64_t> lastCell;
    for (std::size_t x = 0; x < n; ++x) {
        if (!labelled(x))
            continue;
        const auto r = findRoot(parent, x);
        const auto c = x / v.nz;
        const auto k = std::uint32_t(x % v.nz);
        const double lo = zBase + k * v.dz, hi = lo + v.dz;
        if (r == x) {
            Geobody b;
            b.id = std::uint32_t(out.bodies.size() + 1);
            b.zMinM = lo;
            b.zMaxM = hi;
            b.firstCell = g.cellIndex(c);
            out.bodies.push_back(b);
            lastCell.push_back(UINT64_MAX);
        }
        out.id[x] = r == x ? out.bodies.back().id : out.id[r];
        auto& b = out.bodies[out.id[x] - 1];
        b.volumeM3 += g.dx * g.dy * v.dz;
        if (k == 0 || out.id[x - 1] != out.id[x])
            ++b.intervals;
        if (lastCell[b.id - 1] != c)
            lastCell[b.id - 1] = c, ++b.cells;
        b.zMinM = std::min(b.zMinM, lo);
        b.zMaxM = std::max(b.zMaxM, hi);
    }
    return out;
}

void expectOracle(const StackGrid& grid, const VoxelGeometry& g, const std::string& only,
                  Connectivity conn, unsigned threads = 0) {
    const auto r = only.empty() ? labelGeobodies(grid, std::nullopt, {conn, threads})
                                : labelGeobodies(grid, only, {conn, threads});
    const auto names = sampleNames(grid, g.zBase, g.dz, g.nz);
    const auto oracle = voxelBodies(names, only, conn, g.zBase);
    ASSERT_EQ(r.bodies.size(), oracle.bodies.size());
    ASSERT_EQ(r.grid.properties().back().name, "body");
    EXPECT_EQ(r.grid.intervalCount(), grid.intervalCount());
    const auto& body = r.grid.properties().back().values;
    for (std::uint64_t c = 0; c < grid.cellCount(); ++c) {
        const auto st = r.grid.stack(c);
        for (std::uint32_t k = 0; k < g.nz; ++k) {
            const auto at = st.intervalAt((k + 0.5) * g.dz);
            const float got = at == st.size() ? 0.0f : body[r.grid.offsets()[c] + at];
            ASSERT_EQ(got, float(oracle.id[c * g.nz + k])) << "cell " << c << " voxel " << k;
        }
    }
    for (std::size_t b = 0; b < r.bodies.size(); ++b) {
        const auto &x = r.bodies[b], &y = oracle.bodies[b];
        SCOPED_TRACE(b);
        EXPECT_EQ(x.id, b + 1);
        EXPECT_NEAR(x.volumeM3, y.volumeM3, 1e-9 * y.volumeM3);
        EXPECT_EQ(x.intervals, y.intervals);
        EXPECT_EQ(x.cells, y.cells);
        EXPECT_EQ(x.zMinM, y.zMinM);
        EXPECT_EQ(x.zMaxM, y.zMaxM);
        EXPECT_EQ(x.firstCell, y.firstCell);
    }
}

} // namespace

TEST(GeobodyTest, matchesVoxelComponentsOnASyntheticModel) {
    LayeredSpec s;
    s.nx = 12;
    s.ny = 9;
    s.nz = 30;
    s.lenses = 6;
    s.nodata = 255;
    const auto vol = makeLayeredVolume(s);
    const auto grid = buildStacks(vol);
    for (auto conn : {Connectivity::Four, Connectivity::Eight}) {
        expectOracle(grid, vol.geometry, "", conn);
        for (std::size_t id = 1; id < grid.materials().size(); ++id)
            expectOracle(grid, vol.geometry, grid.materials().at(MaterialId(id)).name, conn);
    }
}

TEST(GeobodyTest, matchesVoxelComponentsOnRandomRuns) {
    // Many small bodies, tens of thousands of intervals: the parallel neighbour scans run.
    const auto vol = randomRuns(60, 40, 90, 3, 3, 21);
    const auto grid = buildStacks(vol);
    ASSERT_GT(grid.intervalCount(), 65536u);
    for (auto conn : {Connectivity::Four, Connectivity::Eight})
        expectOracle(grid, vol.geometry, "", conn);
    EXPECT_EQ(labelGeobodies(grid, std::nullopt, {Connectivity::Eight, 1}).grid,
              labelGeobodies(grid, std::nullopt, {Connectivity::Eight, 2}).grid);
}

TEST(GeobodyTest, exhaustiveOnTwoByTwoCellsOfTwoVoxels) {
    SerialScope serial;
    for (std::uint64_t number = 0; number < 6561; ++number) {
        SCOPED_TRACE(number);
        const auto vol = enumeratedVolume(2, 2, 2, 2, number);
        const auto grid = buildStacks(vol);
        for (auto conn : {Connectivity::Four, Connectivity::Eight}) {
            expectOracle(grid, vol.geometry, "", conn);
            for (std::size_t id = 1; id < grid.materials().size(); ++id)
                expectOracle(grid, vol.geometry, grid.materials().at(MaterialId(id)).name, conn);
        }
        if (HasFailure())
            break;
    }
}

TEST(GeobodyTest, thousandsOfIntervalsAndThinGrids) {
    for (auto [nx, ny] : {std::pair{1u, 1u}, std::pair{1u, 4u}, std::pair{4u, 1u}}) {
        const auto vol = randomRuns(nx, ny, 5000, 2, 3, 31 * nx + ny);
        const auto grid = buildStacks(vol);
        ASSERT_GT(grid.maxStackSize(), 1000u);
        expectOracle(grid, vol.geometry, "", Connectivity::Four);
        expectOracle(grid, vol.geometry, "2", Connectivity::Eight);
    }
}

TEST(GeobodyTest, touchingAtOneHeightDoesNotConnectButAHairOfOverlapDoes) {
    Grid2D g{0, 0, 2, 3, 2, 1, ""};
    MaterialTable t = namedTable({"sand"});
    const auto touching = handGrid(g, 10.0, t, {{{1, 1.0f}}, {{0, 1.0f}, {1, 2.0f}}});
    const auto a = labelGeobodies(touching);
    ASSERT_EQ(a.bodies.size(), 2u);
    EXPECT_EQ(a.bodies[1].firstCell, (CellIndex{1, 0}));
    EXPECT_EQ(a.bodies[1].zMinM, 11.0);
    EXPECT_EQ(a.bodies[1].zMaxM, 12.0);
    EXPECT_DOUBLE_EQ(a.bodies[0].volumeM3, 6.0);
    const float hair = std::nextafter(1.0f, 0.0f); // about 6e-8 m of overlap
    const auto overlapping = handGrid(g, 10.0, t, {{{1, 1.0f}}, {{0, hair}, {1, 2.0f}}});
    const auto b = labelGeobodies(overlapping);
    ASSERT_EQ(b.bodies.size(), 1u);
    EXPECT_EQ(b.bodies[0].cells, 2u);
    EXPECT_EQ(b.bodies[0].intervals, 2u);
    EXPECT_NEAR(b.bodies[0].volumeM3, 6.0 * (1.0 + 2.0 - double(hair)), 1e-9);
}

TEST(GeobodyTest, cornersConnectOnlyWithEightNeighbours) {
    Grid2D g{0, 0, 1, 1, 2, 2, ""};
    MaterialTable t = namedTable({"sand", "clay"});
    const auto grid = handGrid(g, 0.0, t, {{{1, 1.0f}}, {{2, 1.0f}}, {{2, 1.0f}}, {{1, 1.0f}}});
    EXPECT_EQ(labelGeobodies(grid, std::nullopt, {Connectivity::Four, 0}).bodies.size(), 4u);
    const auto eight = labelGeobodies(grid, std::nullopt, {Connectivity::Eight, 0});
    ASSERT_EQ(eight.bodies.size(), 2u);
    EXPECT_EQ(eight.bodies[0].material, 1);
    EXPECT_EQ(eight.bodies[1].material, 2);
    EXPECT_EQ(eight.grid.properties()[0].values, (std::vector<float>{1, 2, 2, 1}));
    EXPECT_EQ(labelGeobodies(grid, "clay", {Connectivity::Eight, 0}).grid.properties()[0].values,
              (std::vector<float>{0, 1, 1, 0}));
}

TEST(GeobodyTest, relabellingReplacesTheBodyColumnAndKeepsOthers) {
    Grid2D g{0, 0, 1, 1, 1, 1, ""};
    const auto grid =
        handGrid(g, 0.0, namedTable({"sand"}), {{{1, 1.0f, {4.0f}}}}, {{"density", "kg/m3"}});
    const auto once = labelGeobodies(grid);
    const auto twice = labelGeobodies(once.grid);
    ASSERT_EQ(twice.grid.properties().size(), 2u);
    EXPECT_EQ(twice.grid.properties()[0].name, "density");
    EXPECT_EQ(twice.grid.properties()[1].name, "body");
    EXPECT_EQ(twice.grid, once.grid);
}

TEST(GeobodyTest, emptyModelsAndBadNames) {
    Grid2D g{0, 0, 1, 1, 3, 1, ""};
    const auto grid = handGrid(g, 0.0, namedTable({"sand"}), {{}, {}, {}});
    const auto r = labelGeobodies(grid);
    EXPECT_TRUE(r.bodies.empty());
    EXPECT_EQ(r.grid.intervalCount(), 0u);
    EXPECT_THROW(labelGeobodies(grid, "snd"), ValueError);
    EXPECT_THROW(labelGeobodies(grid, "unknown"), ValueError);
}
