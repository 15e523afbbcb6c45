#include "strata/algebra/PropertyOps.hpp"

#include "algebra/AlgebraOracle.hpp"
#include "strata/core/VoxelConversion.hpp"
#include "strata/util/Error.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <functional>
#include <limits>

using namespace strata;
using namespace strata::algebra;
using namespace strata::test;

namespace {

// A random-run model with a "density" column (values repeat, so transforms can merge) and
// a second column "porosity"; every `nanEvery`-th density is NaN when nanEvery > 0.
StackGrid withProperties(const VoxelVolume& vol, std::uint64_t nanEvery = 0) {
    auto grid = buildStacks(vol);
    PropertyColumn density{"density", "kg/m3", {}}, porosity{"porosity", "", {}};
    for (std::uint64_t k = 0; k < grid.intervalCount(); ++k) {
        density.values.push_back(nanEvery && k % nanEvery == 3
                                     ? std::numeric_limits<float>::quiet_NaN()
                                     : float((k * 7919) % 9) * 0.5f - 2.0f);
        porosity.values.push_back(float(k % 2));
    }
    grid.addProperty(std::move(density));
    grid.addProperty(std::move(porosity));
    return grid;
}

float valueAt(const StackGrid& grid, const std::string& name, std::uint64_t cell, double h) {
    const auto k = grid.stack(cell).intervalAt(h);
    if (k == grid.stack(cell).size())
        return std::numeric_limits<float>::quiet_NaN();
    for (const auto& c : grid.properties())
        if (c.name == name)
            return c.values[grid.offsets()[cell] + k];
    ADD_FAILURE() << "no column " << name;
    return 0.0f;
}

// Voxel by voxel: the result holds f(value) where the input is known, the input elsewhere.
void expectTransformed(const StackGrid& in, const StackGrid& out, const VoxelGeometry& g,
                       const std::function<float(float)>& f) {
    EXPECT_TRUE(out.isCanonical());
    EXPECT_NO_THROW(out.validate());
    for (std::uint64_t c = 0; c < in.cellCount(); ++c)
        for (std::uint32_t k = 0; k < g.nz; ++k) {
            const double h = (k + 0.5) * g.dz;
            const auto m = in.stack(c).materialAt(h);
            ASSERT_EQ(out.stack(c).materialAt(h), m) << c << " " << k;
            if (in.stack(c).intervalAt(h) == in.stack(c).size())
                continue;
            const float v = valueAt(in, "density", c, h);
            ASSERT_EQ(valueAt(out, "density", c, h), m == kUnknownMaterial ? v : f(v))
                << c << " " << k;
            ASSERT_EQ(valueAt(out, "porosity", c, h), valueAt(in, "porosity", c, h));
        }
}

} // namespace

TEST(PropertyOpsTest, scaleAndOffsetMatchTheVoxelOracle) {
    for (auto [nx, ny, nz] :
         {std::tuple{6u, 5u, 40u}, std::tuple{1u, 1u, 3000u}, std::tuple{1u, 7u, 20u}}) {
        const auto vol = randomRuns(nx, ny, nz, 3, 4, nx + 10 * ny);
        const auto grid = withProperties(vol);
        expectTransformed(grid, scaleProperty(grid, "density", 2.5), vol.geometry,
                          [](float v) { return float(double(v) * 2.5); });
        expectTransformed(grid, offsetProperty(grid, "density", -1.25), vol.geometry,
                          [](float v) { return float(double(v) - 1.25); });
    }
}

TEST(PropertyOpsTest, aZeroFactorMergesNeighboursThatBecomeEqual) {
    MaterialTable t = namedTable({"clay"});
    Grid2D g{0, 0, 1, 1, 1, 1, ""};
    const auto grid = handGrid(
        g, 0.0, t, {{{1, 1.0f, {3.0f}}, {1, 2.0f, {4.0f}}, {0, 3.0f, {5.0f}}, {1, 4.0f, {6.0f}}}},
        {{"density", "kg/m3"}});
    ASSERT_EQ(grid.intervalCount(), 4u);
    const auto r = scaleProperty(grid, "density", 0.0);
    EXPECT_EQ(r.intervalCount(), 3u);
    EXPECT_TRUE(r.isCanonical());
    EXPECT_EQ(r.properties()[0].values, (std::vector<float>{0.0f, 5.0f, 0.0f}));
}

TEST(PropertyOpsTest, scaleCanRenameTheUnit) {
    const auto grid = withProperties(randomRuns(3, 2, 10, 2, 3, 5));
    const auto r = scaleProperty(grid, "density", 0.001, std::string("g/cm3"));
    EXPECT_EQ(r.properties()[0].unit, "g/cm3");
    EXPECT_EQ(r.properties()[1].unit, "");
    EXPECT_EQ(scaleProperty(grid, "density", 1.0).properties()[0].unit, "kg/m3");
}

TEST(PropertyOpsTest, classifyMatchesTheVoxelOracle) {
    const std::vector<double> thresholds{-1.0, 0.5, 1.0};
    const std::vector<std::string> names{"low", "mid", "2", "top"}; // "2" is a material
    for (auto [nx, ny, nz] :
         {std::tuple{6u, 5u, 40u}, std::tuple{1u, 1u, 3000u}, std::tuple{9u, 1u, 12u}}) {
        const auto vol = randomRuns(nx, ny, nz, 3, 4, 3 * nx + ny);
        auto grid = withProperties(vol, 5);
        // The oracle compares named stacks, so the other column must go first.
        std::vector<std::vector<HandInterval>> stacks(grid.cellCount());
        for (std::uint64_t c = 0; c < grid.cellCount(); ++c)
            for (auto k = grid.offsets()[c]; k < grid.offsets()[c + 1]; ++k)
                stacks[c].emplace_back(grid.materialIds()[k], grid.tops()[k],
                                       std::vector<float>{grid.properties()[0].values[k]});
        const auto only =
            handGrid(grid.grid(), grid.zBase(), grid.materials(), stacks, {{"density", "kg/m3"}});
        const auto r = classifyProperty(only, "density", thresholds, names);
        EXPECT_TRUE(r.properties().empty());
        EXPECT_TRUE(r.isCanonical());
        auto oracle = sampleNames(only, vol.geometry.zBase, vol.geometry.dz, nz);
        NameVolume out = oracle;
        out.names = {"unknown"};
        for (std::uint64_t c = 0; c < only.cellCount(); ++c)
            for (std::uint32_t k = 0; k < nz; ++k) {
                const double h = (k + 0.5) * vol.geometry.dz;
                auto& label = out.labels[c * nz + k];
                const float v = valueAt(only, "density", c, h);
                if (oracle.labels[c * nz + k] == 0 || std::isnan(v)) {
                    label = 0;
                    continue;
                }
                std::size_t cls = 0;
                while (cls < thresholds.size() && thresholds[cls] <= v)
                    ++cls;
                label = out.intern(names[cls]);
            }
        EXPECT_EQ(fieldDifference(r, stacksOf(out)), "");
        // With two columns, the other one is kept.
        const auto kept = classifyProperty(grid, "density", thresholds, names);
        ASSERT_EQ(kept.properties().size(), 1u);
        EXPECT_EQ(kept.properties()[0].name, "porosity");
    }
}

TEST(PropertyOpsTest, badArgumentsSayWhatIsWrong) {
    const auto grid = withProperties(randomRuns(2, 2, 10, 2, 3, 9));
    try {
        scaleProperty(grid, "densty", 2.0);
        FAIL();
    } catch (const ValueError& e) {
        EXPECT_NE(std::string(e.what()).find("did you mean \"density\""), std::string::npos)
            << e.what();
    }
    EXPECT_THROW(scaleProperty(grid, "density", std::nan("")), ValueError);
    EXPECT_THROW(offsetProperty(grid, "density", INFINITY), ValueError);
    EXPECT_THROW(classifyProperty(grid, "density", {1.0, 1.0}, {"a", "b", "c"}), ValueError);
    EXPECT_THROW(classifyProperty(grid, "density", {1.0, 2.0}, {"a", "b"}), ValueError);
    const auto bare = buildStacks(randomRuns(2, 2, 10, 2, 3, 9));
    try {
        offsetProperty(bare, "density", 1.0);
        FAIL();
    } catch (const ValueError& e) {
        EXPECT_NE(std::string(e.what()).find("no property columns"), std::string::npos) << e.what();
    }
}
