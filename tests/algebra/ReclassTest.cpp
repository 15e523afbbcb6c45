#include "strata/algebra/Reclass.hpp"

#include "algebra/AlgebraOracle.hpp"
#include "strata/core/VoxelConversion.hpp"
#include "strata/util/Error.hpp"
#include "support/SyntheticModel.hpp"

#include <gtest/gtest.h>

#include <functional>
#include <map>

using namespace strata;
using namespace strata::algebra;
using namespace strata::test;

namespace {

// The same reclassification done voxel by voxel on the names of a dense sampling.
StackGrid voxelReclass(const StackGrid& grid, const VoxelGeometry& g,
                       const std::map<std::string, std::string>& mapping,
                       const std::optional<std::string>& defaultTo) {
    auto names = sampleNames(grid, g.zBase, g.dz, g.nz);
    NameVolume out = names;
    out.names = {"unknown"};
    for (auto& label : out.labels) {
        const std::string& name = names.names[label];
        auto it = mapping.find(name);
        std::string to = it != mapping.end()               ? it->second
                         : name == "unknown" || !defaultTo ? name
                                                           : *defaultTo;
        label = to == "unknown" ? 0 : out.intern(to);
    }
    return stacksOf(out);
}

std::vector<ReclassRule> rules(const std::map<std::string, std::string>& m) {
    return {m.begin(), m.end()};
}

void expectOracle(const StackGrid& grid, const VoxelGeometry& g,
                  const std::map<std::string, std::string>& mapping,
                  const std::optional<std::string>& defaultTo) {
    const auto result = reclass(grid, rules(mapping), defaultTo);
    EXPECT_TRUE(result.isCanonical());
    EXPECT_NO_THROW(result.validate());
    const auto diff = fieldDifference(result, voxelReclass(grid, g, mapping, defaultTo));
    EXPECT_EQ(diff, "");
}

LayeredSpec small() {
    LayeredSpec s;
    s.nx = 9;
    s.ny = 7;
    s.nz = 30;
    s.nodata = 255;
    return s;
}

} // namespace

TEST(ReclassTest, matchesTheVoxelOracleOnASyntheticModel) {
    const auto vol = makeLayeredVolume(small());
    const auto grid = buildStacks(vol);
    ASSERT_GT(grid.materials().size(), 4u);
    expectOracle(grid, vol.geometry, {{"1", "sand"}, {"2", "sand"}, {"3", "clay"}}, std::nullopt);
    expectOracle(grid, vol.geometry, {{"1", "sand"}, {"4", "1"}}, std::string("rock"));
    expectOracle(grid, vol.geometry, {{"2", "unknown"}}, std::nullopt);
    expectOracle(grid, vol.geometry, {{"unknown", "air"}}, std::string("solid"));
}

TEST(ReclassTest, binarizationGivesSolidAndAirOnly) {
    const auto grid = buildStacks(makeLayeredVolume(small()));
    const auto result = reclass(grid, {{"unknown", "air"}}, "solid");
    ASSERT_EQ(result.materials().size(), 3u);
    EXPECT_EQ(result.materials().at(1).name, "air");
    EXPECT_EQ(result.materials().at(2).name, "solid");
    // Every stack is solid up to the ground, then air up to the top of the model box.
    const float boxTop = float(grid.voxelSource()->nz * grid.voxelSource()->dz);
    for (std::uint64_t c = 0; c < result.cellCount(); ++c) {
        const auto st = result.stack(c);
        const float ground = grid.stack(c).top.back();
        ASSERT_EQ(st.size(), ground < boxTop ? 2u : 1u) << c;
        EXPECT_EQ(st.material[0], 2);
        EXPECT_EQ(st.top[0], ground);
        if (st.size() == 2) {
            EXPECT_EQ(st.material[1], 1);
            EXPECT_EQ(st.top[1], boxTop);
        }
    }
}

TEST(ReclassTest, unknownStaysUnknownUnlessMappedAndUnusedMaterialsLeaveTheTable) {
    MaterialTable t = namedTable({"clay", "sand", "peat"});
    Grid2D g{0, 0, 1, 1, 2, 1, ""};
    const auto grid =
        handGrid(g, 5.0, t, {{{0, 1.0f}, {1, 2.0f}, {2, 3.0f}}, {{2, 1.0f}, {0, 2.0f}, {3, 4.0f}}});
    const auto r = reclass(grid, {{"clay", "peat"}}, "gravel");
    ASSERT_EQ(r.materials().size(), 3u); // unknown, peat, gravel: clay and sand are gone
    EXPECT_EQ(r.materials().at(1).name, "peat");
    EXPECT_EQ(r.materials().at(2).name, "gravel");
    const auto s0 = r.stack(0), s1 = r.stack(1);
    ASSERT_EQ(s0.size(), 3u);
    EXPECT_EQ(s0.material[0], kUnknownMaterial);
    EXPECT_EQ(s0.material[1], 1);
    EXPECT_EQ(s0.material[2], 2);
    ASSERT_EQ(s1.size(), 3u);
    EXPECT_EQ(s1.material[0], 2);
    EXPECT_EQ(s1.material[1], kUnknownMaterial);
    EXPECT_EQ(s1.material[2], 2);
    EXPECT_EQ(r.zBase(), 5.0);
}

TEST(ReclassTest, keepsPropertiesAndZeroesThemWhereTheResultIsUnknown) {
    MaterialTable t = namedTable({"clay", "sand"});
    Grid2D g{0, 0, 1, 1, 1, 1, ""};
    const auto grid =
        handGrid(g, 0.0, t, {{{1, 1.0f, {7.0f}}, {2, 2.0f, {8.0f}}, {1, 3.0f, {9.0f}}}},
                 {{"density", "kg/m3"}});
    const auto r = reclass(grid, {{"sand", "unknown"}}, std::nullopt);
    ASSERT_EQ(r.properties().size(), 1u);
    EXPECT_EQ(r.properties()[0].unit, "kg/m3");
    EXPECT_EQ(r.properties()[0].values, (std::vector<float>{7.0f, 0.0f, 9.0f}));
    // Merged when the mapped materials and properties agree.
    const auto m = reclass(grid, {{"sand", "clay"}}, std::nullopt);
    EXPECT_EQ(m.intervalCount(), 3u); // densities differ, so nothing merges
    const auto flat =
        handGrid(g, 0.0, t, {{{1, 1.0f, {7.0f}}, {2, 2.0f, {7.0f}}}}, {{"density", "kg/m3"}});
    EXPECT_EQ(reclass(flat, {{"sand", "clay"}}, std::nullopt).intervalCount(), 1u);
}

TEST(ReclassTest, badRulesSayWhatIsWrong) {
    const auto grid = buildStacks(makeLayeredVolume(small()));
    try {
        reclass(grid, {{"11", "x"}}, std::nullopt);
        FAIL();
    } catch (const ValueError& e) {
        EXPECT_NE(std::string(e.what()).find("\"11\""), std::string::npos) << e.what();
    }
    EXPECT_THROW(reclass(grid, {{"1", "x"}, {"1", "y"}}, std::nullopt), ValueError);
}

TEST(ReclassTest, exhaustiveOnTwoCellsOfThreeVoxels) {
    SerialScope serial;
    for (std::uint64_t number = 0; number < 729; ++number) {
        const auto vol = enumeratedVolume(2, 1, 3, 2, number);
        const auto grid = buildStacks(vol);
        SCOPED_TRACE(number);
        if (grid.materials().size() < 3)
            continue; // both labels must exist to be named
        expectOracle(grid, vol.geometry, {{"1", "2"}}, std::nullopt);
        expectOracle(grid, vol.geometry, {{"2", "unknown"}}, std::string("x"));
        expectOracle(grid, vol.geometry, {{"unknown", "1"}}, std::nullopt);
    }
}

TEST(ReclassTest, thousandsOfIntervalsAndThinGrids) {
    for (auto [nx, ny] : {std::pair{1u, 1u}, std::pair{1u, 5u}, std::pair{5u, 1u}}) {
        const auto vol = randomRuns(nx, ny, 6000, 3, 2, nx * 7 + ny);
        const auto grid = buildStacks(vol);
        ASSERT_GT(grid.maxStackSize(), 1000u);
        expectOracle(grid, vol.geometry, {{"1", "2"}, {"3", "unknown"}}, std::nullopt);
    }
}

TEST(ReclassTest, anEmptyModelStaysEmpty) {
    Grid2D g{0, 0, 1, 1, 3, 1, ""};
    const auto grid = handGrid(g, 0.0, namedTable({"a"}), {{}, {}, {}});
    const auto r = reclass(grid, {{"a", "b"}}, "c");
    EXPECT_EQ(r.intervalCount(), 0u);
    EXPECT_EQ(r.materials().size(), 1u);
}
