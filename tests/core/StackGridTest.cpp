#include "strata/core/StackGrid.hpp"
#include "strata/core/StackGridBuilder.hpp"
#include "strata/util/Error.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <vector>

using namespace strata;

namespace {
MaterialTable threeMaterials() {
    MaterialTable t;
    t.add({"sand", "5", std::nullopt});
    t.add({"clay", "2", std::nullopt});
    t.add({"peat", "1", std::nullopt});
    return t;
}

// 2 x 1 grid at z_base = -10 m: cell 0 = sand to 4 m, clay to 6 m; cell 1 = unknown to 1 m,
// peat to 2 m.
StackGrid twoStacks() {
    StackGridBuilder b({0, 0, 10, 10, 2, 1, "EPSG:28992"}, -10.0, threeMaterials());
    std::vector<MaterialId> m0{1, 2};
    std::vector<float> t0{4.0f, 6.0f};
    b.appendStack(m0, t0);
    std::vector<MaterialId> m1{0, 3};
    std::vector<float> t1{1.0f, 2.0f};
    b.appendStack(m1, t1);
    return b.finish();
}

std::string messageOf(const std::function<void()>& f) {
    try {
        f();
    } catch (const Error& e) {
        return e.what();
    }
    return "";
}
} // namespace

TEST(StackGridTest, sampleFollowsHalfOpenIntervalsAboveZBase) {
    auto g = twoStacks();
    EXPECT_EQ(g.sample({5, 5, -10.0}), kUnknownMaterial); // at z_base: outside
    EXPECT_EQ(g.sample({5, 5, -9.999}), 1);
    EXPECT_EQ(g.sample({5, 5, -6.0}), 1);                 // top belongs to the interval below
    EXPECT_EQ(g.sample({5, 5, -5.999}), 2);
    EXPECT_EQ(g.sample({5, 5, -4.0}), 2);
    EXPECT_EQ(g.sample({5, 5, -3.999}), kUnknownMaterial); // above the last top
    EXPECT_EQ(g.sample({15, 5, -9.5}), kUnknownMaterial);
    EXPECT_EQ(g.sample({15, 5, -8.5}), 3);
    EXPECT_EQ(g.sample({25, 5, -9.5}), kUnknownMaterial); // outside the grid
    EXPECT_EQ(g.sample({std::nan(""), 5, -9.5}), kUnknownMaterial);
    EXPECT_EQ(g.sample({5, 5, std::nan("")}), kUnknownMaterial);
}

TEST(StackGridTest, batchSampleEqualsPointSample) {
    auto g = twoStacks();
    std::mt19937_64 rng(3);
    std::uniform_real_distribution<double> x(-2, 22), z(-11, -2);
    std::vector<Point3> pts(1000);
    for (auto& p : pts) p = {x(rng), x(rng) / 2, z(rng)};
    std::vector<MaterialId> out(pts.size(), 999);
    g.sample(pts, out);
    for (std::size_t k = 0; k < pts.size(); ++k) ASSERT_EQ(out[k], g.sample(pts[k])) << k;
    // Short batches exercise the pipeline's fill and drain.
    std::vector<MaterialId> one(1);
    g.sample(std::span(pts).first(1), one);
    EXPECT_EQ(one[0], g.sample(pts[0]));
}

TEST(StackGridTest, stackViewsAndCounts) {
    auto g = twoStacks();
    EXPECT_EQ(g.intervalCount(), 4u);
    EXPECT_EQ(g.maxStackSize(), 2u);
    EXPECT_FLOAT_EQ(g.maxTop(), 6.0f);
    auto s = g.stackAt(15, 1);
    ASSERT_TRUE(s);
    EXPECT_EQ(s->size(), 2u);
    EXPECT_EQ(s->material[1], 3);
    EXPECT_FALSE(g.stackAt(-1, 1));
    EXPECT_EQ(g.stack(CellIndex{1, 0}).top[0], 1.0f);
}

TEST(StackGridTest, memoryUsageCountsEveryArray) {
    auto g = twoStacks();
    auto m = g.memoryUsage();
    EXPECT_EQ(m.offsetBytes, 3u * 4u);
    EXPECT_EQ(m.materialBytes, 4u * 2u);
    EXPECT_EQ(m.topBytes, 4u * 4u);
    EXPECT_EQ(m.totalBytes(), 12u + 8u + 16u);
    EXPECT_DOUBLE_EQ(m.bitsPerVoxel(36), 8.0);
}

TEST(StackGridTest, validationNamesCellIntervalAndProblem) {
    StackGridBuilder b({0, 0, 1, 1, 2, 2, ""}, 0.0, threeMaterials());
    std::vector<MaterialId> ok{1};
    std::vector<float> okTop{1.0f};
    b.appendStack(ok, okTop);
    b.appendStack(ok, okTop);
    std::vector<MaterialId> m{1, 2, 3};
    std::vector<float> t{1.0f, 3.0f, 2.0f};
    b.appendStack(m, t);
    b.appendStack(ok, okTop);
    auto msg = messageOf([&] { b.finish(); });
    EXPECT_NE(msg.find("cell (0, 1)"), std::string::npos) << msg;
    EXPECT_NE(msg.find("interval 2"), std::string::npos) << msg;
    EXPECT_NE(msg.find("strictly increase"), std::string::npos) << msg;
}

TEST(StackGridTest, validationRejectsNanTopsAndUnknownIds) {
    {
        StackGridBuilder b({0, 0, 1, 1, 1, 1, ""}, 0.0, threeMaterials());
        std::vector<MaterialId> m{1};
        std::vector<float> t{std::nanf("")};
        b.appendStack(m, t);
        EXPECT_NE(messageOf([&] { b.finish(); }).find("not finite"), std::string::npos);
    }
    {
        StackGridBuilder b({0, 0, 1, 1, 1, 1, ""}, 0.0, threeMaterials());
        std::vector<MaterialId> m{9};
        std::vector<float> t{1.0f};
        b.appendStack(m, t);
        EXPECT_NE(messageOf([&] { b.finish(); }).find("material id 9"), std::string::npos);
    }
    {
        StackGridBuilder b({0, 0, 1, 1, 1, 1, ""}, 0.0, threeMaterials());
        std::vector<MaterialId> m{1};
        std::vector<float> t{0.0f}; // zero thickness at the base is not a valid interval
        b.appendStack(m, t);
        EXPECT_THROW(b.finish(), ValueError);
    }
}

TEST(StackGridTest, builderRefusesWrongStackCounts) {
    StackGridBuilder b({0, 0, 1, 1, 2, 1, ""}, 0.0, threeMaterials());
    std::vector<MaterialId> m{1};
    std::vector<float> t{1.0f};
    b.appendStack(m, t);
    EXPECT_THROW(b.finish(), ValueError);
    std::vector<float> two{1.0f, 2.0f};
    EXPECT_THROW(b.appendStack(m, two), ValueError);
}

TEST(StackGridTest, canonicalizeDropsZeroThicknessMergesEqualAndTrailingUnknown) {
    // Built by hand, without validation, as a reader of sloppy input would produce it.
    OffsetArray off(2, OffsetWidth::Narrow32);
    off.set(1, 7);
    std::vector<MaterialId> m{0, 1, 1, 2, 2, 3, 0};
    std::vector<float> t{1.0f, 2.0f, 2.0f, 3.0f, 4.0f, 4.0f, 9.0f};
    StackGrid raw({0, 0, 1, 1, 1, 1, ""}, 0.0, threeMaterials(), off, m, t);
    EXPECT_FALSE(raw.isCanonical());
    auto c = canonicalize(raw);
    EXPECT_TRUE(c.isCanonical());
    c.validate();
    auto s = c.stack(0);
    ASSERT_EQ(s.size(), 3u);
    EXPECT_EQ(s.material[0], 0); // a leading unknown interval positions the rest: kept
    EXPECT_EQ(s.material[1], 1);
    EXPECT_EQ(s.material[2], 2);
    EXPECT_EQ(s.top[2], 4.0f);
    // Sampling is unchanged by canonicalisation wherever the raw stack was well defined.
    for (double z = 0.05; z < 10; z += 0.1) EXPECT_EQ(c.sample({0.5, 0.5, z}), raw.sample({0.5, 0.5, z})) << z;
}

TEST(StackGridTest, canonicalizeKeepsAdjacentEqualMaterialsWithDifferentProperties) {
    StackGridBuilder b({0, 0, 1, 1, 1, 1, ""}, 0.0, threeMaterials());
    std::vector<MaterialId> m{1, 1};
    std::vector<float> t{1.0f, 2.0f};
    b.appendStack(m, t);
    auto g = b.finish();
    g.addProperty({"density", "kg/m3", {1800.0f, 1900.0f}});
    EXPECT_TRUE(g.isCanonical());
    EXPECT_EQ(canonicalize(g).intervalCount(), 2u);
}

TEST(StackGridTest, canonicalizeRejectsDecreasingTops) {
    OffsetArray off(2, OffsetWidth::Narrow32);
    off.set(1, 2);
    StackGrid raw({0, 0, 1, 1, 1, 1, ""}, 0.0, threeMaterials(), off, {1, 2}, {2.0f, 1.0f});
    EXPECT_THROW(canonicalize(raw), ValueError);
}

TEST(OffsetArrayTest, widthSwitchesPastTheNarrowLimit) {
    EXPECT_EQ(offsetWidthFor(0), OffsetWidth::Narrow32);
    EXPECT_EQ(offsetWidthFor(UINT32_MAX), OffsetWidth::Narrow32);
    EXPECT_EQ(offsetWidthFor(std::uint64_t(UINT32_MAX) + 1), OffsetWidth::Wide64);
    EXPECT_EQ(offsetWidthFor(11, 10), OffsetWidth::Wide64);
    OffsetArray w(3, OffsetWidth::Wide64);
    w.set(2, std::uint64_t(1) << 40);
    EXPECT_EQ(w[2], std::uint64_t(1) << 40);
    EXPECT_EQ(w.bytes(), 24u);
}

TEST(OffsetArrayTest, builderUsesWideOffsetsPastTheLimit) {
    StackGridBuilder b({0, 0, 1, 1, 2, 1, ""}, 0.0, threeMaterials());
    std::vector<MaterialId> m{1, 2, 3};
    std::vector<float> t{1.0f, 2.0f, 3.0f};
    b.appendStack(m, t);
    b.appendStack(m, t);
    auto g = b.finish(/*narrowLimit=*/5);
    EXPECT_EQ(g.offsets().width(), OffsetWidth::Wide64);
    EXPECT_EQ(g.memoryUsage().offsetBytes, 3u * 8u);
    EXPECT_EQ(g.sample({1.5, 0.5, 2.5}), 3);
    std::vector<Point3> pts{{1.5, 0.5, 2.5}, {0.5, 0.5, 0.5}};
    std::vector<MaterialId> out(2);
    g.sample(pts, out);
    EXPECT_EQ(out[0], 3);
    EXPECT_EQ(out[1], 1);
}
