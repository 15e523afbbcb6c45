#include "strata/quadstack/HeightfieldCodec.hpp"
#include "strata/util/Error.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <bit>
#include <cmath>
#include <limits>
#include <random>
#include <set>
#include <string>
#include <tuple>
#include <utility>
#include <vector>

using namespace strata;
using namespace strata::quadstack;

namespace {

/// A smooth surface in metres around `mean`, optionally snapped to the grid `snap` (0: none).
std::vector<float> smooth(std::uint32_t w, std::uint32_t h, std::uint64_t seed, double mean,
                          double snap = 0.0) {
    std::mt19937_64 rng(seed);
    std::uniform_real_distribution<double> u(0.0, 1.0);
    const double a = u(rng) * 6.0, b = u(rng) * 6.0, amp = 1.0 + u(rng) * 20.0;
    std::vector<float> v(std::size_t(w) * h);
    for (std::uint32_t y = 0; y < h; ++y)
        for (std::uint32_t x = 0; x < w; ++x) {
            double z =
                mean + amp * std::sin(a * x / 37.0 + 0.3) * std::cos(b * y / 29.0) + 0.01 * u(rng);
            if (snap > 0.0)
                z = std::round(z / snap) * snap;
            v[std::size_t(y) * w + x] = float(z);
        }
    return v;
}

/// Decodes heightfield `id` both ways and expects every value bitwise equal to `want`.
void expectExact(const HeightfieldPool& pool, std::uint32_t id, const std::vector<float>& want) {
    const std::uint32_t w = pool.width(id), h = pool.height(id);
    ASSERT_EQ(std::size_t(w) * h, want.size());
    std::vector<float> got(want.size());
    pool.decode(id, got);
    for (std::uint32_t y = 0; y < h; ++y)
        for (std::uint32_t x = 0; x < w; ++x) {
            const auto i = std::size_t(y) * w + x;
            ASSERT_EQ(std::bit_cast<std::uint32_t>(got[i]), std::bit_cast<std::uint32_t>(want[i]))
                << "decode at (" << x << ", " << y << ") of " << w << " x " << h << ": " << got[i]
                << " vs " << want[i];
            ASSERT_EQ(std::bit_cast<std::uint32_t>(pool.at(id, x, y)),
                      std::bit_cast<std::uint32_t>(want[i]))
                << "at(" << x << ", " << y << ") of " << w << " x " << h;
        }
}

/// The descriptor words of heightfield `id` (2 per block, in stored order).
std::span<const std::uint32_t> descriptors(const HeightfieldPool& pool, std::uint32_t id) {
    const std::uint32_t b = pool.blockSize();
    const std::uint64_t n =
        std::uint64_t((pool.width(id) + b - 1) / b) * ((pool.height(id) + b - 1) / b);
    return pool.words().subspan(pool.index()[id] + 5, 2 * n);
}

/// Reference Morton order: valid (x, y) of an nx x ny grid sorted by interleaved bits (x low).
std::vector<std::uint32_t> referenceOrder(std::uint32_t nx, std::uint32_t ny) {
    const auto code = [](std::uint32_t x, std::uint32_t y) {
        std::uint64_t c = 0;
        for (int k = 0; k < 16; ++k)
            c |= std::uint64_t((x >> k) & 1u) << (2 * k) | std::uint64_t((y >> k) & 1u)
                                                               << (2 * k + 1);
        return c;
    };
    std::vector<std::uint32_t> cells(std::size_t(nx) * ny);
    for (std::uint32_t i = 0; i < cells.size(); ++i)
        cells[i] = i;
    std::sort(cells.begin(), cells.end(), [&](std::uint32_t p, std::uint32_t q) {
        return code(p % nx, p / nx) < code(q % nx, q / nx);
    });
    return cells;
}

} // namespace

TEST(HeightfieldCodec, BlockEdgesRoundTrip) {
    for (std::uint32_t b : {1u, 2u, 5u, 8u, 13u, 64u}) {
        HeightfieldPool grid(0.25, b), bits(0.0, b);
        std::vector<std::uint32_t> sides{1, b + 1, b, 2 * b + 3};
        if (b > 1)
            sides.push_back(b - 1);
        for (auto w : sides)
            for (auto h : sides) {
                const auto seed = std::uint64_t(w) * 1000 + h;
                auto g = smooth(w, h, seed, 300.0, 0.25), f = smooth(w, h, seed, 300.0);
                const auto ig = grid.add(w, h, g), jf = bits.add(w, h, f);
                EXPECT_EQ(grid.mode(ig), HeightMode::Grid);
                EXPECT_EQ(bits.mode(jf), HeightMode::FloatBits);
                expectExact(grid, ig, g);
                expectExact(bits, jf, f);
            }
    }
    for (auto [w, h] :
         std::vector<std::pair<std::uint32_t, std::uint32_t>>{{1, 300}, {300, 1}, {37, 5}, {5, 37}})
        for (std::uint32_t b : {3u, 8u}) {
            HeightfieldPool pool(0.5, b);
            auto v = smooth(w, h, w + h, -50.0, 0.5);
            expectExact(pool, pool.add(w, h, v), v);
            auto f = smooth(w, h, w * h, -50.0);
            expectExact(pool, pool.add(w, h, f), f);
        }
}

TEST(HeightfieldCodec, ConstantHeightfieldHasNoData) {
    for (double step : {0.0, 0.5}) {
        HeightfieldPool pool(step, 7);
        const std::vector<float> v(40 * 23, 12.5f);
        const auto id = pool.add(40, 23, v);
        expectExact(pool, id, v);
        const auto by = pool.bytes();
        EXPECT_EQ(by.dataBytes, 0u);
        EXPECT_EQ(by.descriptorBytes, 6u * 4u * 8u);
        EXPECT_EQ(by.headerBytes, 5u * 4u + 8u);
        EXPECT_EQ(by.total(), pool.words().size() * 4 + pool.index().size() * 8);
    }
}

TEST(HeightfieldCodec, ThirtyTwoBitDeltasAndWideRange) {
    // -1e4 and 1e4 in one block: their ordered bit patterns differ in bit 31.
    HeightfieldPool pool(0.001, 8);
    std::vector<float> v(64);
    std::mt19937 rng(7);
    std::uniform_real_distribution<double> e(-3.0, 4.0);
    for (auto& x : v)
        x = float(std::pow(10.0, e(rng)));
    v[0] = 1e-3f, v[1] = 1e4f, v[2] = -1e4f, v[3] = std::numeric_limits<float>::denorm_min();
    const auto id = pool.add(8, 8, v);
    EXPECT_EQ(pool.mode(id), HeightMode::FloatBits);
    EXPECT_EQ(descriptors(pool, id)[1] >> 26, 32u);
    EXPECT_EQ(pool.bytes().dataBytes, 64u * 4u);
    expectExact(pool, id, v);

    // 1e-3 .. 1e4 m over a larger heightfield with partial blocks.
    std::vector<float> wide(53 * 31);
    for (auto& x : wide)
        x = float(std::pow(10.0, e(rng)));
    expectExact(pool, pool.add(53, 31, wide), wide);
}

TEST(HeightfieldCodec, GridModeForVoxelHeights) {
    for (double step : {0.5, 0.25}) {
        HeightfieldPool pool(step, 8);
        const std::uint32_t w = 100, h = 60;
        std::vector<float> v(w * h);
        for (std::uint32_t y = 0; y < h; ++y)
            for (std::uint32_t x = 0; x < w; ++x) {
                const long k =
                    std::lround(40.0 * std::sin(x / 20.0) + 30.0 * std::cos(y / 15.0)) + 2000;
                v[y * w + x] = float(double(k) * step);
            }
        const auto id = pool.add(w, h, v);
        EXPECT_EQ(pool.mode(id), HeightMode::Grid);
        expectExact(pool, id, v);
        // Smooth heights: a few bits per value instead of 32.
        EXPECT_LT(double(pool.bytes().dataBytes), 0.25 * 4.0 * double(v.size())) << "step " << step;
    }
}

TEST(HeightfieldCodec, OffGridValueMakesTheHeightfieldFloatBits) {
    HeightfieldPool pool(0.5, 4);
    auto v = smooth(19, 11, 3, 100.0, 0.5);
    const auto onGrid = pool.add(19, 11, v);
    v[7 * 19 + 13] += 0.125f;
    const auto offGrid = pool.add(19, 11, v);
    EXPECT_EQ(pool.mode(onGrid), HeightMode::Grid);
    EXPECT_EQ(pool.mode(offGrid), HeightMode::FloatBits);
    expectExact(pool, offGrid, v);

    // Step 0: no grid at all, even for integers.
    HeightfieldPool none(0.0, 4);
    std::vector<float> ints(30);
    for (std::size_t i = 0; i < ints.size(); ++i)
        ints[i] = float(i);
    const auto id = none.add(6, 5, ints);
    EXPECT_EQ(none.mode(id), HeightMode::FloatBits);
    expectExact(none, id, ints);
}

TEST(HeightfieldCodec, NegativeZeroStaysNegative) {
    HeightfieldPool pool(0.5, 4);
    const std::vector<float> mixed{0.0f, -0.0f, 0.5f, -0.5f, -0.0f, 1.0f};
    const auto a = pool.add(3, 2, mixed);
    EXPECT_EQ(pool.mode(a), HeightMode::FloatBits);
    expectExact(pool, a, mixed);
    const std::vector<float> negZeros(9, -0.0f);
    expectExact(pool, pool.add(3, 3, negZeros), negZeros);
    const std::vector<float> zeros(9, 0.0f);
    const auto z = pool.add(3, 3, zeros);
    EXPECT_EQ(pool.mode(z), HeightMode::Grid);
    expectExact(pool, z, zeros);
}

TEST(HeightfieldCodec, RandomSmoothSurfacesAtEqualsDecode) {
    for (std::uint64_t seed = 0; seed < 6; ++seed) {
        std::mt19937 rng{static_cast<unsigned>(seed)};
        const auto b = std::uint32_t(1 + rng() % 16), w = std::uint32_t(1 + rng() % 150),
                   h = std::uint32_t(1 + rng() % 90);
        HeightfieldPool pool(seed % 2 ? 0.1 : 0.5, b);
        auto v = smooth(w, h, seed, seed % 3 ? 500.0 : -20.0, seed % 2 ? 0.0 : 0.5);
        const auto id = pool.add(w, h, v);
        EXPECT_EQ(pool.mode(id), seed % 2 ? HeightMode::FloatBits : HeightMode::Grid);
        expectExact(pool, id, v);
    }
}

TEST(HeightfieldCodec, BlocksAreInCompactMortonOrder) {
    // A 13 x 7 block grid, each block holding its row-major block number: the base of the
    // descriptor at rank r must be the number of the r-th block in reference Morton order.
    const auto ref = referenceOrder(13, 7);
    for (auto [b, w, h] : std::vector<std::tuple<std::uint32_t, std::uint32_t, std::uint32_t>>{
             {1, 13, 7}, {3, 39, 21}, {3, 37, 19}}) {
        HeightfieldPool pool(1.0, b);
        std::vector<float> v(std::size_t(w) * h);
        for (std::uint32_t y = 0; y < h; ++y)
            for (std::uint32_t x = 0; x < w; ++x)
                v[y * w + x] = float(x / b + 13 * (y / b));
        const auto id = pool.add(w, h, v);
        ASSERT_EQ(pool.mode(id), HeightMode::Grid);
        const auto desc = descriptors(pool, id);
        ASSERT_EQ(desc.size(), 2u * 91u);
        std::vector<bool> seen(91);
        for (std::uint32_t r = 0; r < 91; ++r) {
            EXPECT_EQ(desc[2 * r], ref[r]) << "rank " << r << ", block size " << b;
            EXPECT_EQ(desc[2 * r + 1] >> 26, 0u);
            ASSERT_LT(desc[2 * r], 91u);
            EXPECT_FALSE(seen[desc[2 * r]]);
            seen[desc[2 * r]] = true;
        }
        EXPECT_EQ(pool.bytes().dataBytes, 0u);
        expectExact(pool, id, v);
    }
    // Values inside a 5 x 3 block: 1-bit deltas whose pattern gives their Morton order.
    HeightfieldPool pool(1.0, 8);
    const std::vector<float> one{1, 0, 0, 0, 0, //
                                 0, 0, 0, 0, 1, //
                                 0, 0, 1, 0, 0};
    const auto id = pool.add(5, 3, one);
    // Order of the 5 x 3 region: (0,0) (1,0) (0,1) (1,1) (2,0) (3,0) (2,1) (3,1) (0,2) (1,2)
    // (2,2) (3,2) (4,0) (4,1) (4,2): ones at ranks 0, 10 and 13.
    EXPECT_EQ(descriptors(pool, id)[1] >> 26, 1u);
    EXPECT_EQ(pool.words()[pool.index()[id] + 7], (1u << 0) | (1u << 10) | (1u << 13));
    expectExact(pool, id, one);
}

TEST(HeightfieldCodec, RowMajorDescriptorsForTheGpu) {
    // Blocks holding their row-major number, in two heightfields of one pool (partial blocks
    // at the edges): in the reordered words descriptor k is block k's; headers and packed
    // data are the pool's.
    HeightfieldPool pool(1.0, 3);
    std::vector<std::uint32_t> ids;
    for (auto [w, h] : std::vector<std::pair<std::uint32_t, std::uint32_t>>{{37, 19}, {8, 23}}) {
        std::vector<float> v(std::size_t(w) * h);
        const std::uint32_t nbx = (w + 2) / 3;
        for (std::uint32_t y = 0; y < h; ++y)
            for (std::uint32_t x = 0; x < w; ++x)
                v[y * w + x] = float(x / 3 + nbx * (y / 3)) + float((x + y) % 2); // 1-bit deltas
        ids.push_back(pool.add(w, h, v));
    }
    const auto words = pool.rowMajorDescriptorWords();
    ASSERT_EQ(words.size(), pool.words().size());
    for (const auto id : ids) {
        const std::uint64_t at = pool.index()[id];
        const std::uint32_t blocks = ((pool.width(id) + 2) / 3) * ((pool.height(id) + 2) / 3);
        for (std::uint32_t k = 0; k < 5; ++k) EXPECT_EQ(words[at + k], pool.words()[at + k]);
        std::multiset<std::uint32_t> moved, kept;
        for (std::uint32_t k = 0; k < blocks; ++k) {
            EXPECT_EQ(words[at + 5 + 2 * k], k) << "heightfield " << id << ", block " << k;
            moved.insert(words[at + 5 + 2 * k + 1]);
            kept.insert(pool.words()[at + 5 + 2 * k + 1]);
        }
        EXPECT_EQ(moved, kept);
        const std::uint64_t end = id + 1 < pool.size() ? pool.index()[id + 1] : words.size();
        for (std::uint64_t k = at + 5 + 2 * blocks; k < end; ++k)
            EXPECT_EQ(words[k], pool.words()[k]) << "packed data word " << k;
    }
}

TEST(HeightfieldCodec, SeveralHeightfieldsInOnePool) {
    HeightfieldPool pool(0.5, 6);
    const auto a = smooth(20, 9, 1, 10.0, 0.5), b = smooth(7, 31, 2, 900.0),
               c = smooth(1, 1, 3, -4.0);
    EXPECT_EQ(pool.add(20, 9, a), 0u);
    EXPECT_EQ(pool.add(7, 31, b), 1u);
    EXPECT_EQ(pool.add(1, 1, c), 2u);
    ASSERT_EQ(pool.size(), 3u);
    EXPECT_EQ(pool.width(1), 7u);
    EXPECT_EQ(pool.height(1), 31u);
    EXPECT_EQ(pool.mode(0), HeightMode::Grid);
    EXPECT_EQ(pool.mode(1), HeightMode::FloatBits);
    EXPECT_EQ(pool.index()[0], 0u);
    EXPECT_LT(pool.index()[1], pool.index()[2]);
    expectExact(pool, 0, a);
    expectExact(pool, 1, b);
    expectExact(pool, 2, c);
    std::vector<float> wrong(10);
    EXPECT_THROW(pool.decode(0, wrong), ValueError);
}

TEST(HeightfieldCodec, IntegersRebuildThePool) {
    HeightfieldPool pool(0.5, 6);
    pool.add(20, 9, smooth(20, 9, 1, 10.0, 0.5)); // Grid
    pool.add(7, 31, smooth(7, 31, 2, 900.0));     // FloatBits
    pool.add(1, 1, smooth(1, 1, 3, -4.0));
    HeightfieldPool copy(pool.step(), pool.blockSize());
    for (std::uint32_t h = 0; h < pool.size(); ++h) {
        std::vector<std::int64_t> n(std::size_t(pool.width(h)) * pool.height(h));
        pool.integers(h, n);
        EXPECT_EQ(copy.addIntegers(pool.width(h), pool.height(h), pool.mode(h), n), h);
    }
    EXPECT_EQ(copy, pool);
    // Integers encode() would not make of their heights are refused, the pool unchanged.
    const std::int64_t onGrid[] = {4, 6};
    // The float bits of 2 and 3 m, which lie on the pool's grid: encode() stores them Grid.
    const std::int64_t gridFloats[] = {std::bit_cast<std::uint32_t>(2.0f) | 0x80000000u,
                                       std::bit_cast<std::uint32_t>(3.0f) | 0x80000000u};
    EXPECT_THROW(copy.addIntegers(2, 1, HeightMode::FloatBits, gridFloats), ValueError);
    const std::int64_t tooWide[] = {std::int64_t(1) << 40};
    EXPECT_THROW(copy.addIntegers(1, 1, HeightMode::FloatBits, tooWide), ValueError);
    const std::int64_t huge[] = {std::int64_t(1) << 62};
    EXPECT_THROW(copy.addIntegers(1, 1, HeightMode::Grid, huge), ValueError);
    EXPECT_THROW(copy.addIntegers(2, 2, HeightMode::Grid, onGrid), ValueError);
    EXPECT_THROW(HeightfieldPool(0.0, 8).addIntegers(2, 1, HeightMode::Grid, onGrid), ValueError);
    EXPECT_EQ(copy, pool);
}

TEST(HeightfieldCodec, RejectsBadInput) {
    EXPECT_THROW(HeightfieldPool(0.5, 0), ValueError);
    EXPECT_THROW(HeightfieldPool(0.5, 65), ValueError);
    EXPECT_THROW(HeightfieldPool(-0.5, 8), ValueError);
    EXPECT_THROW(HeightfieldPool(std::nan(""), 8), ValueError);
    EXPECT_THROW(HeightfieldPool(HUGE_VAL, 8), ValueError);
    EXPECT_NO_THROW(HeightfieldPool(0.5, 64));
    HeightfieldPool pool(0.5, 8);
    std::vector<float> v(12, 1.0f);
    EXPECT_THROW(pool.add(3, 5, v), ValueError);
    EXPECT_THROW(pool.add(0, 12, v), ValueError);
    EXPECT_THROW(pool.add(12, 0, std::span<const float>{}), ValueError);
    for (float bad :
         {std::numeric_limits<float>::quiet_NaN(), std::numeric_limits<float>::infinity(),
          -std::numeric_limits<float>::infinity()}) {
        v[5] = bad;
        EXPECT_THROW(pool.add(4, 3, v), ValueError);
    }
    EXPECT_EQ(pool.size(), 0u);
    EXPECT_TRUE(pool.words().empty());
}

namespace {
HeightfieldPool samplePool() {
    HeightfieldPool pool(0.5, 5);
    pool.add(4, 4, std::vector<float>(16, 3.0f));
    pool.add(23, 12, smooth(23, 12, 11, 40.0, 0.5));
    pool.add(9, 17, smooth(9, 17, 12, 40.0)); // last with data: truncations cut packed deltas
    return pool;
}

std::string rejection(const HeightfieldPool& p, std::vector<std::uint64_t> index,
                      std::vector<std::uint32_t> words) {
    try {
        HeightfieldPool::fromStorage(p.step(), p.blockSize(), std::move(index), std::move(words));
    } catch (const ValueError& e) {
        return e.what();
    }
    return "";
}
} // namespace

TEST(HeightfieldCodec, FromStorageRoundTrip) {
    const auto pool = samplePool();
    const auto back = HeightfieldPool::fromStorage(pool.step(), pool.blockSize(),
                                                   {pool.index().begin(), pool.index().end()},
                                                   {pool.words().begin(), pool.words().end()});
    EXPECT_EQ(back, pool);
    for (std::uint32_t id = 0; id < pool.size(); ++id) {
        std::vector<float> v(std::size_t(pool.width(id)) * pool.height(id));
        pool.decode(id, v);
        expectExact(back, id, v);
    }
    EXPECT_EQ(HeightfieldPool::fromStorage(0.0, 8, {}, {}).size(), 0u);
}

TEST(HeightfieldCodec, FromStorageRejectsCorruption) {
    const auto pool = samplePool();
    const std::vector<std::uint64_t> index(pool.index().begin(), pool.index().end());
    const std::vector<std::uint32_t> words(pool.words().begin(), pool.words().end());
    const auto first = pool.index()[0], second = pool.index()[1];

    // Every truncation loses a word some block needs (or the last header).
    for (std::size_t n = 0; n < words.size(); ++n)
        EXPECT_NE(rejection(pool, index, {words.begin(), words.begin() + std::ptrdiff_t(n)}), "")
            << n << " words";

    auto edit = [&](std::uint64_t word, std::uint32_t value) {
        auto w = words;
        w[word] = value;
        return rejection(pool, index, w);
    };
    EXPECT_NE(edit(second + 6, 40u << 26).find("heightfield 1: block 0 has bit width 40"),
              std::string::npos);
    EXPECT_NE(edit(second + 6, (8u << 26) | 0x3FFFFFFu).find("heightfield 1: "), std::string::npos);
    EXPECT_NE(edit(first + 0, 0), "");     // width 0
    EXPECT_NE(edit(second + 1, 1000), ""); // more blocks than the span holds
    EXPECT_NE(edit(first + 2, 7), "");     // unknown mode
    EXPECT_NE(edit(first + 2, 0x100), ""); // junk above the mode byte
    EXPECT_NE(rejection(HeightfieldPool(0.0, 5), index, words), ""); // Grid mode without a step

    EXPECT_NE(rejection(pool, {words.size()}, words), "");
    EXPECT_NE(rejection(pool, {0, words.size() + 3}, words), "");
    EXPECT_NE(rejection(pool, {second, first}, words), "");
    EXPECT_NE(rejection(pool, {0, 2}, words), ""); // header 0 would overlap header 1

    // Random damage: either refused or every at() stays inside the words (the sanitizers check).
    std::mt19937 rng(5);
    for (int trial = 0; trial < 300; ++trial) {
        auto w = words;
        w[rng() % w.size()] ^= 1u << (rng() % 32);
        try {
            const auto p = HeightfieldPool::fromStorage(pool.step(), pool.blockSize(), index, w);
            for (std::uint32_t id = 0; id < p.size(); ++id) {
                std::vector<float> out(std::size_t(p.width(id)) * p.height(id));
                p.decode(id, out);
                for (std::uint32_t y = 0; y < p.height(id); ++y)
                    for (std::uint32_t x = 0; x < p.width(id); ++x)
                        ASSERT_EQ(
                            std::bit_cast<std::uint32_t>(p.at(id, x, y)),
                            std::bit_cast<std::uint32_t>(out[std::size_t(y) * p.width(id) + x]));
            }
        } catch (const ValueError&) {
        }
    }
}
