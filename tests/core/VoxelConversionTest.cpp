#include "strata/core/VoxelConversion.hpp"
#include "strata/util/Error.hpp"
#include "support/SyntheticModel.hpp"

#include <gtest/gtest.h>

using namespace strata;
using test::LayeredSpec;

namespace {
// Every voxel centre must sample to the voxel's own label.
void expectSamplesMatchVoxels(const StackGrid& g, const VoxelVolume& v) {
    const auto& geo = v.geometry;
    for (std::uint32_t j = 0; j < geo.grid.ny; ++j)
        for (std::uint32_t i = 0; i < geo.grid.nx; ++i)
            for (std::uint32_t k = 0; k < geo.nz; ++k) {
                Point3 p{geo.grid.centreX(i), geo.grid.centreY(j),
                         geo.zBase + (k + 0.5) * geo.dz};
                auto id = g.sample(p);
                auto label = v.label(i, j, k);
                if (v.nodata && label == *v.nodata) {
                    ASSERT_EQ(id, kUnknownMaterial) << i << "," << j << "," << k;
                } else {
                    ASSERT_NE(id, kUnknownMaterial) << i << "," << j << "," << k;
                    ASSERT_EQ(g.materials().at(id).code, std::to_string(label));
                }
            }
}

VoxelSpec specOf(const VoxelVolume& v) {
    return {v.geometry.dz, v.geometry.nz, v.type, v.order, v.nodata.value_or(0)};
}
} // namespace

class VoxelRoundTripTest
    : public ::testing::TestWithParam<std::tuple<VoxelType, VoxelOrder, bool>> {};

TEST_P(VoxelRoundTripTest, voxelsToStacksToVoxelsIsBitExact) {
    auto [type, order, withNodata] = GetParam();
    LayeredSpec spec;
    spec.nx = 23, spec.ny = 17, spec.nz = 61;
    spec.type = type;
    spec.order = order;
    if (withNodata) spec.nodata = type == VoxelType::UInt8 || type == VoxelType::UInt16 ? 255 : -127;
    if (type == VoxelType::Int32) spec.palette = {-2000000000, 7, 1999999999, 40000, -1};
    auto v = test::makeLayeredVolume(spec);
    auto g = buildStacks(v);
    g.validate();
    EXPECT_TRUE(g.isCanonical());
    expectSamplesMatchVoxels(g, v);
    auto back = toVoxels(g, specOf(v));
    EXPECT_EQ(back.data, v.data);
    EXPECT_EQ(back.geometry.grid, v.geometry.grid);
    // The voxel source recorded in the grid reproduces the volume without being told.
    if (withNodata) {
        auto again = toVoxels(g, [&] {
            auto s = defaultVoxelSpec(g);
            s.order = order;
            EXPECT_EQ(s.nz, v.geometry.nz);
            return s;
        }());
        EXPECT_EQ(again.data, v.data);
    }
}

INSTANTIATE_TEST_SUITE_P(
    AllTypesAndOrders, VoxelRoundTripTest,
    ::testing::Combine(::testing::Values(VoxelType::Int8, VoxelType::UInt8, VoxelType::Int16,
                                         VoxelType::UInt16, VoxelType::Int32),
                       ::testing::Values(VoxelOrder::XFastest, VoxelOrder::ZFastest),
                       ::testing::Bool()));

TEST(VoxelConversionTest, bothOrdersAndTheSlabEncoderGiveTheSameStacks) {
    LayeredSpec spec;
    spec.nx = 31, spec.ny = 9, spec.nz = 50;
    spec.nodata = -127;
    spec.type = VoxelType::Int8;
    auto vx = test::makeLayeredVolume(spec);
    spec.order = VoxelOrder::ZFastest;
    auto vz = test::makeLayeredVolume(spec);
    auto gx = buildStacks(vx), gz = buildStacks(vz);
    EXPECT_EQ(gx, gz);
    SlabStackEncoder enc(vx.geometry, vx.type, vx.nodata);
    const std::size_t slab = vx.geometry.grid.cellCount();
    for (std::uint32_t k = 0; k < vx.geometry.nz; ++k)
        enc.addSlab(std::span(vx.data).subspan(k * slab, slab));
    EXPECT_EQ(enc.finish(vx.legend), gx);
}

TEST(VoxelConversionTest, threadCountDoesNotChangeTheResult) {
    LayeredSpec spec;
    spec.nx = 40, spec.ny = 30, spec.nz = 30;
    auto v = test::makeLayeredVolume(spec);
    StackBuildOptions one, two, many;
    one.threads = 1;
    two.threads = 2;
    many.threads = 7;
    auto g1 = buildStacks(v, one);
    EXPECT_EQ(g1, buildStacks(v, two));
    EXPECT_EQ(g1, buildStacks(v, many));
}

TEST(VoxelConversionTest, legendNamesMaterialsAndIdsFollowLabelOrder) {
    LayeredSpec spec;
    spec.nx = 5, spec.ny = 4, spec.nz = 20;
    spec.palette = {5, 2, 1};
    spec.lenses = 0;
    spec.type = VoxelType::Int8;
    spec.nodata = -127;
    auto v = test::makeLayeredVolume(spec);
    v.legend = test::geotopLithoklasseLegend();
    auto g = buildStacks(v);
    const auto& t = g.materials();
    // Every legend entry gets an id, in label order, even when absent from the volume.
    ASSERT_EQ(t.size(), 1 + v.legend.size());
    EXPECT_EQ(t.at(1).code, "0");
    EXPECT_EQ(t.at(2).code, "1");
    EXPECT_EQ(t.at(2).name, "organisch materiaal (veen)");
    EXPECT_EQ(t.at(3).colour, (Rgb{0, 146, 0}));
    ASSERT_TRUE(g.voxelSource());
    EXPECT_EQ(g.voxelSource()->nodata, -127);
    EXPECT_EQ(g.voxelSource()->type, VoxelType::Int8);
}

TEST(VoxelConversionTest, nodataAboveIsDroppedAndBelowBecomesUnknown) {
    VoxelGeometry geo{{0, 0, 1, 1, 1, 1, ""}, 100.0, 0.5, 6};
    auto v = VoxelVolume::allocate(geo, VoxelType::Int16, VoxelOrder::ZFastest);
    v.nodata = -1;
    std::int64_t column[6] = {-1, -1, 4, 4, -1, -1};
    for (std::uint32_t k = 0; k < 6; ++k) v.setLabel(0, 0, k, column[k]);
    auto g = buildStacks(v);
    auto s = g.stack(0);
    ASSERT_EQ(s.size(), 2u);
    EXPECT_EQ(s.material[0], kUnknownMaterial);
    EXPECT_EQ(s.top[0], 1.0f);
    EXPECT_EQ(g.materials().at(s.material[1]).code, "4");
    EXPECT_EQ(s.top[1], 2.0f);
    EXPECT_EQ(g.sample({0.5, 0.5, 101.2}), s.material[1]);
    EXPECT_EQ(g.sample({0.5, 0.5, 102.2}), kUnknownMaterial);
    EXPECT_EQ(toVoxels(g, {0.5, 6, VoxelType::Int16, VoxelOrder::ZFastest, -1}).data, v.data);
}

TEST(VoxelConversionTest, wrongDataSizeIsAnError) {
    VoxelGeometry geo{{0, 0, 1, 1, 2, 2, ""}, 0.0, 1.0, 3};
    auto v = VoxelVolume::allocate(geo, VoxelType::UInt8, VoxelOrder::XFastest);
    v.data.pop_back();
    EXPECT_THROW(buildStacks(v), ValueError);
    SlabStackEncoder enc(geo, VoxelType::UInt8, std::nullopt);
    std::vector<std::uint8_t> slab(3);
    EXPECT_THROW(enc.addSlab(slab), ValueError);
    EXPECT_THROW(enc.finish({}), ValueError);
}

TEST(VoxelConversionTest, codesThatAreNotIntegersTakeTheNextFreeLabels) {
    VoxelGeometry geo{{0, 0, 1, 1, 1, 1, ""}, 0.0, 1.0, 3};
    auto v = VoxelVolume::allocate(geo, VoxelType::UInt8, VoxelOrder::XFastest);
    v.data = {3, 3, 7};
    auto g = buildStacks(v);
    auto t = g.materials();
    t.set(1, {"clay", "CLAY", std::nullopt}); // the code 3 becomes an AGS code
    g.setMaterials(t);
    // Label 7 stays; CLAY takes 8, the next above the largest integer code, and keeps it.
    const auto out = toVoxels(g, {1.0, 0, VoxelType::UInt8, VoxelOrder::XFastest, 0});
    EXPECT_EQ(out.data, (std::vector<std::uint8_t>{8, 8, 7}));
    EXPECT_EQ(out.legend.at(8).name, "clay");
    EXPECT_EQ(out.legend.at(8).code, "8");
    // No label left in the type: an error naming the material.
    t.set(2, {"sand", "255", std::nullopt});
    g.setMaterials(t);
    EXPECT_THROW(toVoxels(g, {1.0, 0, VoxelType::UInt8, VoxelOrder::XFastest, 0}), ValueError);
    t.set(1, {"clay", "300", std::nullopt});
    g.setMaterials(t);
    EXPECT_THROW(toVoxels(g, {1.0, 0, VoxelType::UInt8, VoxelOrder::XFastest, 0}), ValueError);
}
