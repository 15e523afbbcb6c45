#include "strata/algebra/ObjectOps.hpp"

#include "algebra/AlgebraOracle.hpp"
#include "strata/core/VoxelConversion.hpp"
#include "strata/util/Error.hpp"
#include "support/SyntheticModel.hpp"

#include <gtest/gtest.h>

#include <functional>

using namespace strata;
using namespace strata::algebra;
using namespace strata::test;

namespace {

// Extraction or removal done voxel by voxel on a dense sampling of the names.
StackGrid voxelKeep(const StackGrid& grid, const VoxelGeometry& g,
                    const std::function<bool(const std::string&)>& keep, bool collapse) {
    const auto in = sampleNames(grid, g.zBase, g.dz, g.nz);
    NameVolume out = in;
    out.names = {"unknown"};
    for (std::uint64_t c = 0; c < grid.cellCount(); ++c) {
        std::uint32_t to = 0;
        for (std::uint32_t k = 0; k < g.nz; ++k) {
            const std::string& name = in.at(c, k);
            if (keep(name)) {
                out.labels[c * g.nz + to++] = name == "unknown" ? 0 : out.intern(name);
            } else if (!collapse) {
                out.labels[c * g.nz + to++] = 0;
            }
        }
        for (; to < g.nz; ++to)
            out.labels[c * g.nz + to] = 0;
    }
    return stacksOf(out);
}

void expectOps(const StackGrid& grid, const VoxelGeometry& g, const std::string& name) {
    const auto extracted = extractMaterial(grid, name);
    EXPECT_TRUE(extracted.isCanonical());
    EXPECT_EQ(fieldDifference(extracted,
                              voxelKeep(
                                  grid, g, [&](const std::string& n) { return n == name; }, false)),
              "");
    EXPECT_LE(extracted.materials().size(), 2u);
    for (bool collapse : {false, true}) {
        SCOPED_TRACE(collapse ? "collapse" : "clear");
        const auto removed = removeMaterial(grid, name, {.collapse = collapse});
        EXPECT_TRUE(removed.isCanonical());
        EXPECT_NO_THROW(removed.validate());
        for (const auto& m : removed.materials().entries())
            EXPECT_NE(m.name, name);
        EXPECT_EQ(
            fieldDifference(
                removed, voxelKeep(
                             grid, g, [&](const std::string& n) { return n != name; }, collapse)),
            "");
    }
}

} // namespace

TEST(ObjectOpsTest, extractAndRemoveMatchTheVoxelOracleOnASyntheticModel) {
    LayeredSpec s;
    s.nx = 9;
    s.ny = 7;
    s.nz = 30;
    s.nodata = 255;
    const auto vol = makeLayeredVolume(s);
    const auto grid = buildStacks(vol);
    for (std::size_t id = 1; id < grid.materials().size(); ++id) {
        SCOPED_TRACE(id);
        expectOps(grid, vol.geometry, grid.materials().at(MaterialId(id)).name);
    }
}

TEST(ObjectOpsTest, exhaustiveOnTwoCellsOfThreeVoxels) {
    SerialScope serial;
    for (std::uint64_t number = 0; number < 729; ++number) {
        SCOPED_TRACE(number);
        const auto vol = enumeratedVolume(2, 1, 3, 2, number);
        const auto grid = buildStacks(vol);
        for (std::size_t id = 1; id < grid.materials().size(); ++id)
            expectOps(grid, vol.geometry, grid.materials().at(MaterialId(id)).name);
    }
}

TEST(ObjectOpsTest, thousandsOfIntervalsAndThinGrids) {
    for (auto [nx, ny] : {std::pair{1u, 1u}, std::pair{1u, 3u}, std::pair{3u, 1u}}) {
        const auto vol = randomRuns(nx, ny, 6000, 3, 2, 11 * nx + ny);
        const auto grid = buildStacks(vol);
        ASSERT_GT(grid.maxStackSize(), 1000u);
        expectOps(grid, vol.geometry, "2");
    }
}

TEST(ObjectOpsTest, keepsPropertiesAndCollapsesInDoublePrecision) {
    Grid2D g{0, 0, 1, 1, 1, 1, ""};
    MaterialTable t = namedTable({"clay", "peat", "sand"});
    const auto grid = handGrid(g, -3.0, t,
                               {{{1, 0.1f, {1.0f}},
                                 {2, 0.3f, {2.0f}},
                                 {0, 0.7f, {0.0f}},
                                 {3, 1.1f, {4.0f}},
                                 {2, 1.3f, {5.0f}},
                                 {1, 2.0f, {6.0f}}}},
                               {{"density", "kg/m3"}});
    const auto r = removeMaterial(grid, "peat", {.collapse = true});
    ASSERT_EQ(r.intervalCount(), 4u);
    EXPECT_EQ(r.materials().size(), 3u); // unknown, clay, sand
    EXPECT_EQ(r.zBase(), -3.0);
    const std::vector<float> tops(r.tops().begin(), r.tops().end());
    // The old top less the thickness cut below it, both from the float tops in double.
    const double cut1 = double(0.3f) - double(0.1f), cut2 = cut1 + double(1.3f) - double(1.1f);
    EXPECT_EQ(tops, (std::vector<float>{0.1f, float(double(0.7f) - cut1),
                                        float(double(1.1f) - cut1), float(2.0 - cut2)}));
    EXPECT_EQ(r.properties()[0].values, (std::vector<float>{1.0f, 0.0f, 4.0f, 6.0f}));
    const auto e = extractMaterial(grid, "sand");
    ASSERT_EQ(e.materials().size(), 2u);
    EXPECT_EQ(e.intervalCount(), 2u); // unknown below, sand
    EXPECT_EQ(e.properties()[0].values, (std::vector<float>{0.0f, 4.0f}));
}

TEST(ObjectOpsTest, anAbsentMaterialGivesAnEmptyExtraction) {
    Grid2D g{0, 0, 1, 1, 2, 1, ""};
    MaterialTable t = namedTable({"clay", "peat"});
    const auto grid = handGrid(g, 0.0, t, {{{1, 1.0f}}, {}});
    const auto e = extractMaterial(grid, "peat");
    EXPECT_EQ(e.intervalCount(), 0u);
    EXPECT_EQ(e.materials().size(), 1u);
    EXPECT_EQ(removeMaterial(grid, "clay").intervalCount(), 0u);
    EXPECT_EQ(removeMaterial(grid, "clay", {.collapse = true}).intervalCount(), 0u);
}

TEST(ObjectOpsTest, badNamesSayWhatIsWrong) {
    Grid2D g{0, 0, 1, 1, 1, 1, ""};
    const auto grid = handGrid(g, 0.0, namedTable({"clay"}), {{{1, 1.0f}}});
    EXPECT_THROW(extractMaterial(grid, "cley"), ValueError);
    EXPECT_THROW(removeMaterial(grid, "unknown"), ValueError);
    EXPECT_THROW(removeMaterial(grid, "sand"), ValueError);
}
