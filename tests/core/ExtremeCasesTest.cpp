// The stiff cases of the mission: 1-cell and 1xN grids, one-material and alternating columns,
// huge coordinates with decimetre cells, nz > 65535, and the 64-bit offset switch.

#include "strata/core/VoxelConversion.hpp"
#include "support/SyntheticModel.hpp"

#include <gtest/gtest.h>

using namespace strata;

namespace {
VoxelVolume column(std::uint32_t nz, VoxelType type, auto labelOf) {
    VoxelGeometry geo{{0, 0, 1, 1, 1, 1, ""}, -5.0, 0.1, nz};
    auto v = VoxelVolume::allocate(geo, type, VoxelOrder::ZFastest);
    for (std::uint32_t k = 0; k < nz; ++k) v.setLabel(0, 0, k, labelOf(k));
    return v;
}
VoxelSpec specOf(const VoxelVolume& v) {
    return {v.geometry.dz, v.geometry.nz, v.type, v.order,
            v.nodata.value_or(voxelTypeRange(v.type).first)};
}
} // namespace

TEST(ExtremeCasesTest, oneCellOneMaterialColumnIsOneInterval) {
    auto v = column(1000, VoxelType::UInt8, [](auto) { return 7; });
    auto g = buildStacks(v);
    ASSERT_EQ(g.intervalCount(), 1u);
    EXPECT_FLOAT_EQ(g.stack(0).top[0], 100.0f);
    EXPECT_EQ(toVoxels(g, specOf(v)).data, v.data);
}

TEST(ExtremeCasesTest, alternatingEveryVoxelGivesNzIntervals) {
    auto v = column(4097, VoxelType::UInt16, [](std::uint32_t k) { return 1 + k % 2; });
    auto g = buildStacks(v);
    EXPECT_EQ(g.intervalCount(), 4097u);
    EXPECT_EQ(g.maxStackSize(), 4097u);
    EXPECT_EQ(toVoxels(g, specOf(v)).data, v.data);
    // Long stacks are searched by bisection: spot-check against the voxels.
    for (std::uint32_t k = 0; k < 4097; k += 97)
        EXPECT_EQ(g.materials().at(g.sample({0.5, 0.5, -5.0 + (k + 0.5) * 0.1})).code,
                  std::to_string(1 + k % 2));
}

TEST(ExtremeCasesTest, moreThan65535LayersRoundTrip) {
    auto v = column(70001, VoxelType::Int32, [](std::uint32_t k) { return (k / 3) % 5 - 2; });
    auto g = buildStacks(v);
    EXPECT_EQ(g.intervalCount(), (70001u + 2) / 3);
    auto back = toVoxels(g, specOf(v));
    EXPECT_EQ(back.data, v.data);
}

TEST(ExtremeCasesTest, oneByNAndNByOneGrids) {
    for (auto [nx, ny] : {std::pair{1u, 37u}, std::pair{37u, 1u}}) {
        test::LayeredSpec s;
        s.nx = nx, s.ny = ny, s.nz = 25;
        for (auto order : {VoxelOrder::XFastest, VoxelOrder::ZFastest}) {
            s.order = order;
            auto v = test::makeLayeredVolume(s);
            auto g = buildStacks(v);
            g.validate();
            EXPECT_EQ(toVoxels(g, specOf(v)).data, v.data);
        }
    }
}

TEST(ExtremeCasesTest, hugeOriginWithDecimetreCells) {
    test::LayeredSpec s;
    s.nx = 50, s.ny = 40, s.nz = 30;
    s.x0 = 1e7, s.y0 = 1e7, s.dx = 0.1, s.dy = 0.1, s.zBase = 1e4, s.dz = 0.1;
    auto v = test::makeLayeredVolume(s);
    auto g = buildStacks(v);
    for (std::uint32_t j = 0; j < s.ny; j += 3)
        for (std::uint32_t i = 0; i < s.nx; i += 3)
            for (std::uint32_t k = 0; k < s.nz; ++k) {
                Point3 p{g.grid().centreX(i), g.grid().centreY(j), s.zBase + (k + 0.5) * s.dz};
                ASSERT_EQ(g.materials().at(g.sample(p)).code, std::to_string(v.label(i, j, k)));
            }
}

TEST(ExtremeCasesTest, allNodataColumnsGiveEmptyStacks) {
    VoxelGeometry geo{{0, 0, 1, 1, 2, 1, ""}, 0.0, 1.0, 4};
    auto v = VoxelVolume::allocate(geo, VoxelType::Int8, VoxelOrder::XFastest);
    v.nodata = -127;
    for (std::uint32_t k = 0; k < 4; ++k) {
        v.setLabel(0, 0, k, -127);
        v.setLabel(1, 0, k, 3);
    }
    auto g = buildStacks(v);
    EXPECT_EQ(g.stack(0).size(), 0u);
    EXPECT_EQ(g.stack(1).size(), 1u);
    EXPECT_EQ(g.sample({0.5, 0.5, 1.0}), kUnknownMaterial);
    EXPECT_EQ(toVoxels(g, specOf(v)).data, v.data);
}

TEST(ExtremeCasesTest, offsetTypeSwitchesTo64BitPastTheLimit) {
    test::LayeredSpec s;
    s.nx = 12, s.ny = 11, s.nz = 40;
    auto v = test::makeLayeredVolume(s);
    auto narrow = buildStacks(v);
    EXPECT_EQ(narrow.offsets().width(), OffsetWidth::Narrow32);
    StackBuildOptions o;
    o.narrowOffsetLimit = narrow.intervalCount() - 1;
    auto wide = buildStacks(v, o);
    EXPECT_EQ(wide.offsets().width(), OffsetWidth::Wide64);
    EXPECT_EQ(wide, narrow); // same stacks, whatever the offset width
    EXPECT_EQ(wide.memoryUsage().offsetBytes, 2 * narrow.memoryUsage().offsetBytes);
    EXPECT_EQ(toVoxels(wide, specOf(v)).data, v.data);
}
