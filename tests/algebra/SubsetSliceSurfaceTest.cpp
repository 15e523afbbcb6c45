#include "strata/algebra/Subset.hpp"

#include "algebra/SubsetTestUtil.hpp"
#include "strata/util/Error.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <set>
#include <vector>

using namespace strata;
using namespace strata::algebra;

namespace {
constexpr double kTolM = 1e-4; // float tops of a -50..-30 m model hold about 4e-6 m
}

TEST(SubsetSliceTest, everyVoxelLayerSliceEqualsTheVoxels) {
    const auto m = test::oracleModel(8, 6, 30, 4);
    const auto& geo = m.volume.geometry;
    for (std::uint32_t k = 0; k < geo.nz + 2; ++k) {
        auto s = slice(m.grid, geo.zBase + (k + 0.5) * geo.dz);
        ASSERT_EQ(s.grid, m.grid.grid());
        EXPECT_EQ(s.plane, field::RasterPlane::Horizontal);
        for (std::uint32_t j = 0; j < geo.grid.ny; ++j)
            for (std::uint32_t i = 0; i < geo.grid.nx; ++i)
                ASSERT_EQ(s.at(i, j), k < geo.nz ? m.idAt(i, j, k) : 0)
                    << i << " " << j << " " << k;
    }
}

TEST(SubsetSliceTest, aSliceExactlyAtAnIntervalTopTakesTheIntervalBelow) {
    auto g = test::handGrid({0, 0, 1, 1, 2, 1, ""}, 10.0, 3, {{{1, 2.0f}, {2, 3.0f}}, {{2, 2.5f}}});
    EXPECT_EQ(slice(g, 12.0).at(0, 0), 1);
    EXPECT_EQ(slice(g, 12.0).at(1, 0), 2);
    EXPECT_EQ(slice(g, 13.0).at(0, 0), 2);
    EXPECT_EQ(slice(g, 13.0).at(1, 0), 0);
    EXPECT_EQ(slice(g, 10.0).at(0, 0), 0); // the base itself is outside every interval
    for (auto v : slice(g, 1e6).values)
        EXPECT_EQ(v, kUnknownMaterial);
    EXPECT_THROW(slice(g, NAN), ValueError);
}

TEST(SubsetSurfaceTest, topBaseAndThicknessEqualTheVoxelColumns) {
    const auto m = test::oracleModel(9, 7, 40, 6);
    const auto& geo = m.volume.geometry;
    const std::vector<std::set<MaterialId>> choices{{1}, {2}, {3, 5}, {4, 7, 9}};
    for (const auto& chosen : choices) {
        std::vector<MaterialId> ids(chosen.begin(), chosen.end());
        for (auto id : ids)
            if (!m.grid.materials().contains(id))
                GTEST_SKIP() << "palette changed";
        auto top = surface(m.grid, ids, SurfaceKind::Top);
        auto base = surface(m.grid, ids, SurfaceKind::Base);
        auto thick = surface(m.grid, ids, SurfaceKind::Thickness);
        EXPECT_EQ(top.unit, "m");
        int present = 0;
        for (std::uint32_t j = 0; j < geo.grid.ny; ++j)
            for (std::uint32_t i = 0; i < geo.grid.nx; ++i) {
                int lo = -1, hi = -1, count = 0;
                for (std::uint32_t k = 0; k < geo.nz; ++k)
                    if (chosen.count(m.idAt(i, j, k))) {
                        if (lo < 0)
                            lo = int(k);
                        hi = int(k);
                        ++count;
                    }
                if (lo < 0) {
                    EXPECT_TRUE(std::isnan(top.at(i, j)) && std::isnan(base.at(i, j)) &&
                                std::isnan(thick.at(i, j)));
                    continue;
                }
                ++present;
                EXPECT_NEAR(top.at(i, j), geo.zBase + (hi + 1) * geo.dz, kTolM);
                EXPECT_NEAR(base.at(i, j), geo.zBase + lo * geo.dz, kTolM);
                EXPECT_NEAR(thick.at(i, j), count * geo.dz, kTolM);
            }
        EXPECT_GT(present, 0);
    }
}

TEST(SubsetSurfaceTest, anAbsentMaterialIsNaNEverywhereAndNamesResolve) {
    auto g =
        test::handGrid({0, 0, 1, 1, 2, 1, ""}, -5.0, 4, {{{1, 2.0f}, {2, 3.0f}, {1, 4.0f}}, {}});
    auto absent = surface(g, std::vector<MaterialId>{3}, SurfaceKind::Thickness);
    for (double v : absent.values)
        EXPECT_TRUE(std::isnan(v));
    auto t = surface(g, std::vector<std::string>{"m1"}, SurfaceKind::Thickness);
    EXPECT_EQ(t.name, "m1 thickness");
    EXPECT_DOUBLE_EQ(t.at(0, 0), 3.0);
    EXPECT_TRUE(std::isnan(t.at(1, 0)));
    EXPECT_DOUBLE_EQ(surface(g, std::vector<std::string>{"1"}, SurfaceKind::Top).at(0, 0), -1.0);
    EXPECT_DOUBLE_EQ(surface(g, std::vector<std::string>{"m1"}, SurfaceKind::Base).at(0, 0), -5.0);
    EXPECT_EQ(surface(g, std::vector<std::string>{"m1", "m2"}, SurfaceKind::Top).name, "m1+m2 top");
    EXPECT_THROW(surface(g, std::vector<std::string>{"m7"}, SurfaceKind::Top), ValueError);
    EXPECT_THROW(surface(g, std::vector<MaterialId>{}, SurfaceKind::Top), ValueError);
    EXPECT_THROW(surface(g, std::vector<MaterialId>{9}, SurfaceKind::Top), ValueError);
}

TEST(SubsetSurfaceTest, hairThinAndZeroThicknessIntervals) {
    // Built through the raw constructor, so the zero-thickness interval (m3 at 0.02) survives.
    MaterialTable t;
    for (int k = 1; k <= 3; ++k)
        t.add({"m" + std::to_string(k), std::to_string(k), std::nullopt});
    OffsetArray offsets(2, OffsetWidth::Narrow32);
    offsets.set(1, 4);
    StackGrid g(Grid2D{0, 0, 1, 1, 1, 1, ""}, 0.0, t, offsets, {1, 2, 3, 1},
                {0.01f, 0.0100001f, 0.0100001f, 0.02f});
    const double thin = double(0.0100001f) - double(0.01f);
    EXPECT_NEAR(surface(g, std::vector<MaterialId>{2}, SurfaceKind::Thickness).at(0, 0), thin,
                1e-12);
    EXPECT_GT(thin, 5e-8);
    EXPECT_DOUBLE_EQ(surface(g, std::vector<MaterialId>{3}, SurfaceKind::Thickness).at(0, 0), 0.0);
    EXPECT_DOUBLE_EQ(surface(g, std::vector<MaterialId>{2}, SurfaceKind::Top).at(0, 0),
                     double(0.0100001f));
}
