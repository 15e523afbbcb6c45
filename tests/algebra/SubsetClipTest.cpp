#include "strata/algebra/Subset.hpp"

#include "algebra/SubsetTestUtil.hpp"
#include "strata/util/Error.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <vector>

using namespace strata;
using namespace strata::algebra;

namespace {

/// Compare clip(m.grid, box) with the voxel oracle (voxels of cells whose centres are in the
/// box, with centres in (zmin, zmax], else unknown) at every voxel centre, by material code.
void expectClipMatchesVoxels(const test::OracleModel& m, const ClipBox& box) {
    const auto& geo = m.volume.geometry;
    const StackGrid c = clip(m.grid, box);
    EXPECT_TRUE(c.isCanonical());
    EXPECT_NO_THROW(c.validate());
    EXPECT_DOUBLE_EQ(c.zBase(), std::max(box.zmin, geo.zBase));
    std::uint64_t inside = 0;
    for (std::uint32_t j = 0; j < geo.grid.ny; ++j)
        for (std::uint32_t i = 0; i < geo.grid.nx; ++i) {
            const double x = geo.grid.centreX(i), y = geo.grid.centreY(j);
            const bool in = x >= box.xmin && x <= box.xmax && y >= box.ymin && y <= box.ymax;
            inside += in;
            EXPECT_EQ(c.grid().cellAt(x, y).has_value(), in) << i << " " << j;
            if (!in)
                continue;
            for (std::uint32_t k = 0; k < geo.nz + 2; ++k) {
                const double z = geo.zBase + (k + 0.5) * geo.dz;
                const bool zin = z > box.zmin && z <= box.zmax && k < geo.nz;
                const MaterialId want = zin ? m.idAt(i, j, k) : kUnknownMaterial;
                const MaterialId got = c.sample({x, y, z});
                ASSERT_EQ(c.materials().at(got).code, m.grid.materials().at(want).code)
                    << "cell " << i << " " << j << " layer " << k;
            }
        }
    EXPECT_EQ(inside, c.cellCount());
}

} // namespace

TEST(SubsetClipTest, boxesCutLikeTheVoxelOracle) {
    const auto m = test::oracleModel(10, 8, 40, 7);
    const auto& geo = m.volume.geometry;
    const double x0 = geo.grid.x0, y0 = geo.grid.y0, zb = geo.zBase, dz = geo.dz;
    // Edges on cell centres and voxel faces, inside, straddling and beyond the model.
    const std::vector<ClipBox> boxes{
        {x0 + 150, y0 + 250, zb + 7 * dz, x0 + 650, y0 + 750, zb + 25 * dz},
        {x0 - 1e4, y0 - 1e4, zb - 100, x0 + 1e4, y0 + 1e4, zb + 1000},
        {x0 + 50, y0 + 50, zb + 3.3 * dz, x0 + 50, y0 + 50, zb + 3.7 * dz},
        {x0 + 420, y0 - 5, zb + 0.25, x0 + 999, y0 + 120, zb + 12.75},
    };
    for (const auto& box : boxes)
        expectClipMatchesVoxels(m, box);
}

TEST(SubsetClipTest, propertiesAndFlagsFollowTheCells) {
    auto g = test::handGrid({0, 0, 1, 1, 3, 1, ""}, 0.0, 3,
                            {{{1, 1.0f}, {2, 2.0f}, {1, 3.0f}}, {{2, 4.0f}}, {{1, 0.5f}}});
    std::vector<float> density{10, 20, 30, 40, 50};
    g.addProperty({"density", "kg/m3", density});
    g.setCellFlags({0, kCellFlagBorehole, 0});
    auto c = clip(g, {0.5, 0, 1.5, 3.0, 1, 2.5});
    ASSERT_EQ(c.grid().nx, 3u);
    EXPECT_DOUBLE_EQ(c.grid().x0, 0.0);
    EXPECT_DOUBLE_EQ(c.zBase(), 1.5);
    ASSERT_EQ(c.properties().size(), 1u);
    EXPECT_EQ(c.properties()[0].unit, "kg/m3");
    ASSERT_EQ(c.cellFlags().size(), 3u);
    EXPECT_EQ(c.cellFlags()[1], kCellFlagBorehole);
    auto s0 = c.stack(0);
    ASSERT_EQ(s0.size(), 2u);
    EXPECT_EQ(s0.material[0], 2);
    EXPECT_FLOAT_EQ(s0.top[0], 0.5f);
    EXPECT_EQ(s0.material[1], 1);
    EXPECT_FLOAT_EQ(s0.top[1], 1.0f);
    EXPECT_EQ(c.properties()[0].values, (std::vector<float>{20, 30, 40}));
    EXPECT_EQ(c.stack(2).size(), 0u); // the third cell's stack lies wholly below the box
}

TEST(SubsetClipTest, emptyAndAllUnknownResults) {
    const auto m = test::oracleModel(4, 3, 20, 1);
    const auto& geo = m.volume.geometry;
    const double x0 = geo.grid.x0, y0 = geo.grid.y0;
    // Above the model: cells, but every stack empty.
    auto above = clip(m.grid, {x0, y0, geo.zBase + 100, x0 + 400, y0 + 300, geo.zBase + 200});
    EXPECT_EQ(above.cellCount(), 12u);
    EXPECT_EQ(above.intervalCount(), 0u);
    // Below the base: the same.
    auto below = clip(m.grid, {x0, y0, geo.zBase - 20, x0 + 400, y0 + 300, geo.zBase - 10});
    EXPECT_EQ(below.intervalCount(), 0u);
    // Outside the grid, between two centres, inverted or non-finite: refused.
    EXPECT_THROW(clip(m.grid, {x0 + 1e5, y0, -100, x0 + 2e5, y0 + 10, 100}), ValueError);
    EXPECT_THROW(clip(m.grid, {x0 + 60, y0, -100, x0 + 140, y0 + 300, 100}), ValueError);
    EXPECT_THROW(clip(m.grid, {x0, y0, 10, x0 + 400, y0 + 300, 10}), ValueError);
    EXPECT_THROW(clip(m.grid, {x0, y0, NAN, x0 + 400, y0 + 300, 10}), ValueError);
    try {
        clip(m.grid, {x0 + 1e5, y0, -100, x0 + 2e5, y0 + 10, 100});
    } catch (const ValueError& e) {
        EXPECT_NE(
            std::string(e.what()).find("the grid covers x 100000 to 100400, y 450000 to 450300"),
            std::string::npos)
            << e.what();
    }
}

TEST(SubsetClipTest, oneCellGridsAndHairThinCuts) {
    auto g =
        test::handGrid({0, 0, 1, 1, 1, 1, ""}, 0.0, 3, {{{1, 0.01f}, {2, 0.0100001f}, {1, 1.0f}}});
    auto c = clip(g, {0, 0, 0.01, 1, 1, 0.5});
    auto s = c.stack(0);
    ASSERT_EQ(s.size(), 2u);
    EXPECT_EQ(s.material[0], 2);
    EXPECT_NEAR(s.top[0], 1e-7, 2e-8);
    EXPECT_EQ(s.material[1], 1);
    EXPECT_NEAR(s.top[1], 0.49, 1e-6);
}
