#include "strata/core/StackGrid.hpp"
#include "strata/core/StackGridBuilder.hpp"
#include "strata/core/VoxelConversion.hpp"
#include "strata/util/Error.hpp"

#include "support/SyntheticModel.hpp"

#include <gtest/gtest.h>

#include <omp.h>

#include <cmath>
#include <random>
#include <string>
#include <vector>

using namespace strata;

namespace {
MaterialTable materials(int n) {
    MaterialTable t;
    for (int k = 1; k <= n; ++k) t.add({"m" + std::to_string(k), std::to_string(k), std::nullopt});
    return t;
}

std::string messageOf(const std::function<void()>& f) {
    try {
        f();
    } catch (const Error& e) {
        return e.what();
    }
    return "";
}

/// A raw (non-canonical) grid of random stacks with zero-thickness intervals, equal
/// neighbours and unknown tops, a 0/1 property, flags and a voxel source.
StackGrid randomRawGrid(std::uint32_t nx, std::uint32_t ny, std::uint64_t seed, int maxSize,
                        OffsetWidth width = OffsetWidth::Narrow32) {
    std::mt19937_64 rng(seed);
    const std::uint64_t cells = std::uint64_t(nx) * ny;
    OffsetArray off(cells + 1, width);
    std::vector<MaterialId> m;
    std::vector<float> t, density;
    std::vector<std::uint8_t> flags;
    for (std::uint64_t c = 0; c < cells; ++c) {
        off.set(c, m.size());
        float top = 0.0f;
        int n = int(rng() % std::uint64_t(maxSize + 1));
        for (int k = 0; k < n; ++k) {
            top += float(rng() % 3) * 0.5f; // a third of them zero thickness
            m.push_back(MaterialId(rng() % 4));
            t.push_back(top);
            density.push_back(float(rng() % 2));
        }
        flags.push_back(std::uint8_t(rng() % 2));
    }
    off.set(cells, m.size());
    StackGrid g({0, 0, 2, 2, nx, ny, ""}, 5.0, materials(3), off, m, t);
    g.addProperty({"density", "kg/m3", density});
    g.setCellFlags(flags);
    g.setVoxelSource(VoxelSource{0.5, 12, VoxelType::UInt16, 7});
    return g;
}

/// The canonical stack of cell c by the definition, as (material, top, density) triples.
struct Interval {
    MaterialId material;
    float top;
    float density;
    friend bool operator==(const Interval&, const Interval&) = default;
};
std::vector<Interval> canonicalByDefinition(const StackGrid& g, std::uint64_t c) {
    std::vector<Interval> out;
    float prev = 0.0f;
    for (auto k = g.offsets()[c]; k < g.offsets()[c + 1]; ++k) {
        Interval iv{g.materialIds()[k], g.tops()[k], g.properties()[0].values[k]};
        if (iv.top == prev) continue;
        prev = iv.top;
        if (!out.empty() && out.back().material == iv.material && out.back().density == iv.density)
            out.back().top = iv.top;
        else
            out.push_back(iv);
    }
    while (!out.empty() && out.back().material == kUnknownMaterial) out.pop_back();
    return out;
}

std::vector<Interval> stackOf(const StackGrid& g, std::uint64_t c) {
    std::vector<Interval> out;
    for (auto k = g.offsets()[c]; k < g.offsets()[c + 1]; ++k)
        out.push_back({g.materialIds()[k], g.tops()[k], g.properties()[0].values[k]});
    return out;
}
} // namespace

TEST(CanonicalizeTest, matchesTheDefinitionAndKeepsEverythingElse) {
    for (auto [nx, ny] : {std::pair{1u, 1u}, std::pair{1u, 13u}, std::pair{13u, 1u},
                          std::pair{40u, 30u}}) {
        for (std::uint64_t seed = 1; seed <= 3; ++seed) {
            auto raw = randomRawGrid(nx, ny, seed, 10);
            auto c = canonicalize(raw);
            EXPECT_TRUE(c.isCanonical());
            EXPECT_NO_THROW(c.validate());
            for (std::uint64_t cell = 0; cell < raw.cellCount(); ++cell)
                ASSERT_EQ(stackOf(c, cell), canonicalByDefinition(raw, cell)) << "cell " << cell;
            EXPECT_EQ(c.grid(), raw.grid());
            EXPECT_EQ(c.zBase(), raw.zBase());
            EXPECT_EQ(c.materials(), raw.materials());
            EXPECT_EQ(c.properties()[0].name, "density");
            EXPECT_EQ(c.properties()[0].unit, "kg/m3");
            EXPECT_TRUE(std::equal(c.cellFlags().begin(), c.cellFlags().end(),
                                   raw.cellFlags().begin(), raw.cellFlags().end()));
            EXPECT_EQ(c.voxelSource(), raw.voxelSource());
            EXPECT_EQ(canonicalize(c), c); // idempotent
        }
    }
}

TEST(CanonicalizeTest, sameBytesForAnyThreadCount) {
    auto raw = randomRawGrid(300, 200, 9, 8);
    const int before = omp_get_max_threads();
    omp_set_num_threads(1);
    auto one = canonicalize(raw);
    omp_set_num_threads(2);
    auto two = canonicalize(raw);
    omp_set_num_threads(8);
    auto eight = canonicalize(raw);
    omp_set_num_threads(before);
    EXPECT_EQ(one, two);
    EXPECT_EQ(one, eight);
    EXPECT_TRUE(std::equal(one.tops().begin(), one.tops().end(), eight.tops().begin()));
}

TEST(CanonicalizeTest, keepsTheOffsetWidth) {
    auto raw = randomRawGrid(5, 5, 4, 6, OffsetWidth::Wide64);
    EXPECT_EQ(canonicalize(raw).offsets().width(), OffsetWidth::Wide64);
    EXPECT_EQ(canonicalize(randomRawGrid(5, 5, 4, 6)).offsets().width(), OffsetWidth::Narrow32);
}

TEST(CanonicalizeTest, voxelsOfTheCanonicalFormAreTheVoxelsOfTheInput) {
    test::LayeredSpec spec;
    spec.nx = 9, spec.ny = 7, spec.nz = 30;
    spec.nodata = 255;
    auto built = buildStacks(test::makeLayeredVolume(spec));
    // Split every interval in two equal halves plus a zero-thickness copy: same voxels.
    const auto cells = built.cellCount();
    OffsetArray off(cells + 1, OffsetWidth::Narrow32);
    std::vector<MaterialId> m;
    std::vector<float> t;
    for (std::uint64_t c = 0; c < cells; ++c) {
        off.set(c, m.size());
        auto s = built.stack(c);
        float prev = 0.0f;
        for (std::size_t k = 0; k < s.size(); ++k) {
            for (float top : {prev + (s.top[k] - prev) / 2, s.top[k], s.top[k]}) {
                m.push_back(s.material[k]);
                t.push_back(top);
            }
            prev = s.top[k];
        }
        m.push_back(kUnknownMaterial); // an unknown interval at the top
        t.push_back(prev + 3.0f);
    }
    off.set(cells, m.size());
    StackGrid raw(built.grid(), built.zBase(), built.materials(), off, m, t);
    raw.setVoxelSource(built.voxelSource());
    auto c = canonicalize(raw);
    EXPECT_EQ(c, built);
    auto vspec = defaultVoxelSpec(built);
    EXPECT_EQ(toVoxels(c, vspec).data, toVoxels(built, vspec).data);
}

TEST(CanonicalizeTest, allUnknownBecomesEmpty) {
    OffsetArray off(4, OffsetWidth::Narrow32);
    off.set(1, 1), off.set(2, 3), off.set(3, 3);
    StackGrid raw({0, 0, 1, 1, 3, 1, ""}, 0.0, materials(1), off, {0, 0, 0}, {1.0f, 2.0f, 3.0f});
    auto c = canonicalize(raw);
    EXPECT_EQ(c.intervalCount(), 0u);
    EXPECT_NO_THROW(c.validate());
    EXPECT_TRUE(c.cellFlags().empty());
}

TEST(CanonicalizeTest, decreasingTopNamesCellAndInterval) {
    OffsetArray off(3, OffsetWidth::Narrow32);
    off.set(1, 1), off.set(2, 4);
    StackGrid raw({0, 0, 1, 1, 2, 1, ""}, 0.0, materials(2), off, {1, 1, 2, 1},
                  {1.0f, 2.0f, 2.0f, 1.5f});
    EXPECT_EQ(messageOf([&] { canonicalize(raw); }),
              "cell (1, 0), interval 2: top 1.5 m is below the interval under it (2 m); tops must "
              "not decrease");
}

TEST(CanonicalizeTest, nanTopIsRefused) {
    OffsetArray off(2, OffsetWidth::Narrow32);
    off.set(1, 2);
    StackGrid raw({0, 0, 1, 1, 1, 1, ""}, 0.0, materials(2), off, {1, 2}, {1.0f, std::nanf("")});
    auto msg = messageOf([&] { canonicalize(raw); });
    EXPECT_NE(msg.find("cell (0, 0), above the 1 interval(s) built so far: top"), std::string::npos) << msg;
    EXPECT_NE(msg.find("not finite"), std::string::npos) << msg;
}
