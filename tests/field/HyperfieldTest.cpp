#include "strata/field/Hyperfield.hpp"
#include "strata/core/VoxelConversion.hpp"
#include "strata/core/StackGridBuilder.hpp"
#include "strata/util/Error.hpp"

#include <gtest/gtest.h>

using namespace strata;

TEST(HyperfieldTest, intervalRepresentativeIsTheUpperVoxelCentroid) {
    VoxelGeometry geo{{0, 0, 2, 2, 1, 1, ""}, -10.0, 0.5, 8};
    auto v = VoxelVolume::allocate(geo, VoxelType::UInt8, VoxelOrder::ZFastest);
    for (std::uint32_t k = 0; k < 8; ++k) v.setLabel(0, 0, k, k < 3 ? 1 : 2);
    auto g = buildStacks(v);
    field::StackHyperfield h(g);
    EXPECT_EQ(h.kind(), field::FieldKind::TessellationBased);
    auto a0 = h.representative({0, 0}, 0);
    // Interval 0 packs voxels 0-2; its representative is voxel 2's centroid (thesis 4.4).
    auto c2 = field::voxelCentroid(geo, 0, 0, 2);
    EXPECT_DOUBLE_EQ(a0.p.z, c2.z);
    EXPECT_DOUBLE_EQ(a0.p.x, 1.0);
    EXPECT_EQ(g.materials().at(a0.value).code, "1");
    // h = p_z + r_z / 2.
    EXPECT_DOUBLE_EQ(h.lower({0, 0}).topZ(0), a0.p.z + 0.25);
    auto a1 = h.representative({0, 0}, 1);
    EXPECT_DOUBLE_EQ(a1.p.z, field::voxelCentroid(geo, 0, 0, 7).z);
    EXPECT_THROW(h.representative({0, 0}, 2), ValueError);
}

TEST(HyperfieldTest, modelsNotFromVoxelsUseTheIntervalMidHeight) {
    MaterialTable t;
    t.add({"clay", "c", std::nullopt});
    StackGridBuilder b({0, 0, 1, 1, 1, 1, ""}, 5.0, t);
    std::vector<MaterialId> m{1};
    std::vector<float> top{3.0f};
    b.appendStack(m, top);
    auto g = b.finish();
    field::StackHyperfield h(g);
    EXPECT_DOUBLE_EQ(h.representative({0, 0}, 0).p.z, 6.5);
    EXPECT_EQ(h.atom({0.5, 0.5, 6.0}).value, 1);
    EXPECT_EQ(h.atom({0.5, 0.5, 9.0}).value, kUnknownMaterial);
    EXPECT_EQ(h.lower({0, 0}).bottomZ(0), 5.0);
}
