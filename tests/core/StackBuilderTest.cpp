#include "strata/core/StackBuilder.hpp"
#include "strata/core/StackGrid.hpp"
#include "strata/core/StackGridBuilder.hpp"
#include "strata/util/Error.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <random>
#include <stdexcept>
#include <string>
#include <vector>

using namespace strata;

namespace {
MaterialTable materials(int n) {
    MaterialTable t;
    for (int k = 1; k <= n; ++k) t.add({"m" + std::to_string(k), std::to_string(k), std::nullopt});
    return t;
}

StackBuildSpec specOf(std::uint32_t nx, std::uint32_t ny, int nmat = 3) {
    StackBuildSpec s;
    s.grid = {0, 0, 10, 10, nx, ny, "EPSG:28992"};
    s.zBase = -20.0;
    s.materials = materials(nmat);
    return s;
}

std::string messageOf(const std::function<void()>& f) {
    try {
        f();
    } catch (const std::exception& e) {
        return e.what();
    }
    return "";
}

/// One raw interval as a producer pushes it.
struct Raw {
    MaterialId material;
    float top;
    float density;
};

/// The canonical form by the definition (thesis 4.5, DESIGN.md), written the plain way: drop
/// zero-thickness intervals, merge equal neighbours, drop unknown ones at the top.
std::vector<Raw> canonicalByDefinition(const std::vector<Raw>& in) {
    std::vector<Raw> out;
    float prev = 0.0f;
    for (const auto& r : in) {
        if (r.top == prev) continue;
        prev = r.top;
        if (!out.empty() && out.back().material == r.material && out.back().density == r.density)
            out.back().top = r.top;
        else
            out.push_back(r);
    }
    while (!out.empty() && out.back().material == kUnknownMaterial) out.pop_back();
    return out;
}

/// Random raw stacks with zero-thickness intervals, repeats and unknown runs at the top.
std::vector<std::vector<Raw>> randomStacks(std::uint64_t cells, std::uint64_t seed, int maxSize) {
    std::mt19937_64 rng(seed);
    std::vector<std::vector<Raw>> stacks(cells);
    for (auto& s : stacks) {
        int n = int(rng() % std::uint64_t(maxSize + 1));
        float top = 0.0f;
        for (int k = 0; k < n; ++k) {
            auto step = rng() % 4; // 0: zero thickness
            top += step == 0 ? 0.0f : float(step) * 0.25f;
            s.push_back({MaterialId(rng() % 4), top, float(rng() % 2)});
        }
    }
    return stacks;
}

StackGrid buildFrom(StackBuildSpec spec, const std::vector<std::vector<Raw>>& stacks) {
    return buildStackGrid(spec, [&](std::uint64_t c, StackSink& sink) {
        for (const auto& r : stacks[c]) {
            float p[] = {r.density};
            sink.push(r.material, r.top, p);
        }
        sink.setFlags(std::uint8_t(c % 3 == 0 ? kCellFlagBorehole : 0));
    });
}

void expectStacksAre(const StackGrid& g, const std::vector<std::vector<Raw>>& stacks) {
    ASSERT_EQ(g.cellCount(), stacks.size());
    ASSERT_EQ(g.properties().size(), 1u);
    const auto& density = g.properties()[0].values;
    for (std::uint64_t c = 0; c < g.cellCount(); ++c) {
        auto want = canonicalByDefinition(stacks[c]);
        auto s = g.stack(c);
        ASSERT_EQ(s.size(), want.size()) << "cell " << c;
        for (std::size_t k = 0; k < want.size(); ++k) {
            EXPECT_EQ(s.material[k], want[k].material) << "cell " << c << " interval " << k;
            EXPECT_EQ(s.top[k], want[k].top) << "cell " << c << " interval " << k;
            EXPECT_EQ(density[g.offsets()[c] + k], want[k].density);
        }
    }
}
} // namespace

TEST(StackBuilderTest, canonicalOnPush) {
    auto spec = specOf(4, 1);
    spec.properties = {{"density", "kg/m3"}};
    auto g = buildStackGrid(spec, [](std::uint64_t c, StackSink& sink) {
        float a[] = {1.0f}, b[] = {2.0f};
        switch (c) {
        case 0: // zero thickness dropped, equal neighbours merged
            sink.push(1, 1.0f, a);
            sink.push(2, 1.0f, a);
            sink.push(1, 2.0f, a);
            sink.push(1, 3.0f, a);
            break;
        case 1: // different properties are not merged
            sink.push(1, 1.0f, a);
            sink.push(1, 2.0f, b);
            break;
        case 2: // unknown at the top dropped, unknown below kept
            sink.push(0, 1.0f, a);
            sink.push(3, 2.0f, a);
            sink.push(0, 3.0f, a);
            sink.push(0, 4.0f, b);
            break;
        case 3: // only unknown: an empty stack
            sink.push(0, 5.0f, a);
            break;
        }
    });
    EXPECT_TRUE(g.isCanonical());
    EXPECT_NO_THROW(g.validate());
    ASSERT_EQ(g.stack(0).size(), 1u);
    EXPECT_EQ(g.stack(0).material[0], 1);
    EXPECT_EQ(g.stack(0).top[0], 3.0f);
    ASSERT_EQ(g.stack(1).size(), 2u);
    EXPECT_EQ(g.properties()[0].values[g.offsets()[1] + 1], 2.0f);
    ASSERT_EQ(g.stack(2).size(), 2u);
    EXPECT_EQ(g.stack(2).material[0], kUnknownMaterial);
    EXPECT_EQ(g.stack(2).material[1], 3);
    EXPECT_EQ(g.stack(3).size(), 0u);
    EXPECT_EQ(g.properties()[0].name, "density");
    EXPECT_EQ(g.properties()[0].unit, "kg/m3");
    EXPECT_EQ(g.zBase(), -20.0);
    EXPECT_TRUE(g.cellFlags().empty());
}

TEST(StackBuilderTest, sinkReportsWhatItHolds) {
    StackSink sink(0);
    sink.beginStack(0);
    sink.push(1, 1.0f);
    sink.push(1, 2.0f);
    EXPECT_EQ(sink.currentSize(), 1u);
    EXPECT_EQ(sink.currentTop(), 2.0f);
    sink.push(2, 3.0f);
    sink.push(0, 4.0f);
    EXPECT_EQ(sink.currentSize(), 3u);
    sink.endStack();
    EXPECT_EQ(sink.intervalCount(), 2u);
    EXPECT_EQ(sink.stackCount(), 1u);
    sink.beginStack(1);
    EXPECT_EQ(sink.currentSize(), 0u);
    EXPECT_EQ(sink.currentTop(), 0.0f);
    sink.push(2, 0.5f); // a new stack never merges with the one before
    EXPECT_EQ(sink.currentSize(), 1u);
}

TEST(StackBuilderTest, randomStacksMatchTheDefinition) {
    for (std::uint64_t seed = 1; seed <= 5; ++seed) {
        auto spec = specOf(7, 5);
        spec.properties = {{"density", ""}};
        spec.cellFlags = true;
        auto stacks = randomStacks(spec.grid.cellCount(), seed, 12);
        auto g = buildFrom(spec, stacks);
        expectStacksAre(g, stacks);
        EXPECT_TRUE(g.isCanonical());
        EXPECT_NO_THROW(g.validate());
        ASSERT_EQ(g.cellFlags().size(), g.cellCount());
        for (std::uint64_t c = 0; c < g.cellCount(); ++c)
            EXPECT_EQ(g.cellFlags()[c], c % 3 == 0 ? kCellFlagBorehole : 0);
    }
}

TEST(StackBuilderTest, sameGridForAnyThreadCountAndChunkSize) {
    auto spec = specOf(61, 37);
    spec.properties = {{"density", ""}};
    spec.cellFlags = true;
    auto stacks = randomStacks(spec.grid.cellCount(), 42, 20);
    spec.threads = 1;
    spec.cellsPerChunk = spec.grid.cellCount(); // one chunk: the serial reference
    const auto reference = buildFrom(spec, stacks);
    expectStacksAre(reference, stacks);
    for (unsigned threads : {1u, 2u, 8u})
        for (std::uint64_t per : {0u, 1u, 7u, 64u, 1000u, 100000u}) {
            spec.threads = threads;
            spec.cellsPerChunk = per;
            EXPECT_EQ(buildFrom(spec, stacks), reference) << threads << " threads, " << per;
        }
}

TEST(StackBuilderTest, chunksAreWhatTheSpecSays) {
    auto spec = specOf(50, 3);
    spec.cellsPerChunk = 16;
    spec.threads = 2;
    std::vector<std::uint64_t> last(10, UINT64_MAX);
    std::vector<int> order(10, 1);
    auto g = buildStackGrid(spec, [&](std::uint64_t c, StackSink& sink) {
        auto p = c / 16; // per-chunk state, as the contract allows
        if (last[p] != UINT64_MAX && c != last[p] + 1) order[p] = 0;
        if (last[p] == UINT64_MAX && c != p * 16) order[p] = 0;
        last[p] = c;
        sink.push(1, float(c + 1));
    });
    for (std::size_t p = 0; p < 10; ++p) {
        EXPECT_EQ(order[p], 1) << "chunk " << p;
        EXPECT_EQ(last[p], std::min<std::uint64_t>(149, p * 16 + 15)) << "chunk " << p;
    }
    EXPECT_EQ(g.stack(149).top[0], 150.0f);
}

TEST(StackBuilderTest, nanTopNamesTheCell) {
    auto spec = specOf(4, 3);
    auto msg = messageOf([&] {
        buildStackGrid(spec, [](std::uint64_t c, StackSink& sink) {
            sink.push(1, 1.0f);
            if (c == 6) sink.push(2, std::nanf(""));
        });
    });
    EXPECT_NE(msg.find("cell (2, 1), above the 1 interval(s) built so far"), std::string::npos) << msg;
    EXPECT_NE(msg.find("not finite"), std::string::npos) << msg;
}

TEST(StackBuilderTest, infiniteTopIsRefused) {
    auto spec = specOf(2, 2);
    auto msg = messageOf([&] {
        buildStackGrid(spec, [](std::uint64_t c, StackSink& sink) {
            if (c == 3) sink.push(1, std::numeric_limits<float>::infinity());
        });
    });
    EXPECT_NE(msg.find("cell (1, 1), above the 0 interval(s) built so far"), std::string::npos) << msg;
    EXPECT_NE(msg.find("not finite"), std::string::npos) << msg;
}

TEST(StackBuilderTest, decreasingTopNamesTheCellAndThePosition) {
    auto spec = specOf(3, 3);
    auto msg = messageOf([&] {
        buildStackGrid(spec, [](std::uint64_t c, StackSink& sink) {
            sink.push(1, 2.0f);
            sink.push(1, 3.0f); // merged: the built stack has one interval
            if (c == 5) sink.push(2, 2.5f);
        });
    });
    EXPECT_NE(msg.find("cell (2, 1), above the 1 interval(s) built so far: top 2.5 m is below the "
                       "top under it (3 m)"),
              std::string::npos)
        << msg;
}

TEST(StackBuilderTest, unknownMaterialIdNamesTheCell) {
    auto spec = specOf(5, 4, 3);
    spec.threads = 2;
    spec.cellsPerChunk = 3;
    auto msg = messageOf([&] {
        buildStackGrid(spec, [](std::uint64_t c, StackSink& sink) {
            sink.push(1, 1.0f);
            sink.push(c == 13 ? 4 : 2, 2.0f);
        });
    });
    EXPECT_NE(msg.find("cell (3, 2), interval 1"), std::string::npos) << msg;
    EXPECT_NE(msg.find("material id 4"), std::string::npos) << msg;
}

TEST(StackBuilderTest, producerExceptionIsRethrownLowestCellFirst) {
    auto spec = specOf(100, 100);
    spec.threads = 2;
    spec.cellsPerChunk = 50;
    for (int run = 0; run < 3; ++run) {
        auto msg = messageOf([&] {
            buildStackGrid(spec, [](std::uint64_t c, StackSink& sink) {
                sink.push(1, 1.0f);
                if (c == 7777 || c == 9001) throw std::runtime_error("cell " + std::to_string(c));
            });
        });
        EXPECT_EQ(msg, "cell 7777");
    }
}

TEST(StackBuilderTest, wideOffsetsByLimit) {
    auto spec = specOf(6, 2);
    spec.properties = {{"density", ""}};
    auto stacks = randomStacks(spec.grid.cellCount(), 3, 9);
    auto narrow = buildFrom(spec, stacks);
    EXPECT_EQ(narrow.offsets().width(), OffsetWidth::Narrow32);
    spec.narrowOffsetLimit = narrow.intervalCount() - 1;
    auto wide = buildFrom(spec, stacks);
    EXPECT_EQ(wide.offsets().width(), OffsetWidth::Wide64);
    expectStacksAre(wide, stacks);
    EXPECT_EQ(wide, narrow); // offsets compare by value across widths
    spec.narrowOffsetLimit = narrow.intervalCount();
    EXPECT_EQ(buildFrom(spec, stacks).offsets().width(), OffsetWidth::Narrow32);
}

TEST(StackBuilderTest, oneByOneAndOneByNGrids) {
    for (auto [nx, ny] : {std::pair{1u, 1u}, std::pair{1u, 9u}, std::pair{9u, 1u}}) {
        auto spec = specOf(nx, ny);
        spec.properties = {{"density", ""}};
        spec.cellFlags = true;
        auto stacks = randomStacks(spec.grid.cellCount(), nx * 10 + ny, 6);
        for (unsigned t : {1u, 2u}) {
            spec.threads = t;
            auto g = buildFrom(spec, stacks);
            expectStacksAre(g, stacks);
            EXPECT_EQ(g.grid().nx, nx);
            EXPECT_EQ(g.grid().ny, ny);
            EXPECT_NO_THROW(g.validate());
        }
    }
}

TEST(StackBuilderTest, emptyStacksEverywhere) {
    auto spec = specOf(20, 30);
    spec.cellFlags = true;
    spec.properties = {{"density", ""}};
    auto g = buildStackGrid(spec, [](std::uint64_t, StackSink& sink) {
        sink.push(0, 1.0f); // unknown only: nothing is left
        sink.push(0, 1.0f);
    });
    EXPECT_EQ(g.intervalCount(), 0u);
    EXPECT_EQ(g.offsets().size(), g.cellCount() + 1);
    EXPECT_EQ(g.offsets()[g.cellCount()], 0u);
    EXPECT_EQ(g.properties()[0].values.size(), 0u);
    EXPECT_EQ(g.cellFlags().size(), g.cellCount());
    EXPECT_TRUE(g.isCanonical());
    EXPECT_NO_THROW(g.validate());
    auto none = buildStackGrid(spec, [](std::uint64_t, StackSink&) {});
    EXPECT_EQ(none, g);
}

TEST(StackBuilderTest, fiveThousandIntervalsAndHairThinOnes) {
    auto spec = specOf(3, 2);
    spec.threads = 2;
    spec.cellsPerChunk = 1;
    auto g = buildStackGrid(spec, [](std::uint64_t c, StackSink& sink) {
        if (c == 4) {
            for (int k = 1; k <= 5000; ++k) sink.push(MaterialId(1 + k % 3), float(k) * 0.01f);
            return;
        }
        // hair-thin intervals: 1e-7 m above 1 m is one float step, still a distinct top
        float t = 1.0f;
        sink.push(1, t);
        for (int k = 0; k < 10; ++k) {
            t = std::nextafter(t, 2.0f);
            sink.push(MaterialId(2 + k % 2), t);
        }
    });
    EXPECT_EQ(g.stack(4).size(), 5000u);
    EXPECT_EQ(g.maxStackSize(), 5000u);
    EXPECT_EQ(g.stack(0).size(), 11u);
    EXPECT_EQ(g.stack(0).top[1], std::nextafter(1.0f, 2.0f));
    EXPECT_TRUE(g.isCanonical());
    EXPECT_NO_THROW(g.validate());
}

TEST(StackGridBuilderTest, keepsStacksVerbatim) {
    // Readers keep files as written: no merging or dropping here, unlike buildStackGrid.
    StackGridBuilder b({0, 0, 10, 10, 3, 1, ""}, 0.0, materials(2));
    std::vector<MaterialId> m0{1, 1, 0};
    std::vector<float> t0{1.0f, 2.0f, 3.0f};
    b.appendStack(m0, t0);
    b.appendStack({}, {});
    std::vector<MaterialId> m2{2};
    std::vector<float> t2{4.0f};
    b.appendStack(m2, t2);
    auto g = b.finish(2);
    EXPECT_EQ(g.offsets().width(), OffsetWidth::Wide64);
    EXPECT_EQ(g.intervalCount(), 4u);
    EXPECT_EQ(g.offsets()[1], 3u);
    EXPECT_EQ(g.offsets()[2], 3u);
    EXPECT_EQ(g.offsets()[3], 4u);
    EXPECT_FALSE(g.isCanonical());
}
