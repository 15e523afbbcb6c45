#include "strata/model/StratColumn.hpp"
#include "strata/util/Error.hpp"

#include "model/ModelTestUtil.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <random>

using namespace strata;
using namespace strata::model;
using strata::model::test::hole;

namespace {
field::BoreholeSet setOf(std::vector<field::Borehole> holes) {
    field::BoreholeSet s;
    s.holes = std::move(holes);
    return s;
}

std::uint64_t bruteForceMinimum(const PrecedenceCounts& pc) {
    auto units = pc.units;
    std::sort(units.begin(), units.end());
    std::uint64_t best = UINT64_MAX;
    do
        best = std::min(best, orderCost(pc, units));
    while (std::next_permutation(units.begin(), units.end()));
    return best;
}

// Random logs over `n` units that mostly follow the order 0 < 1 < ... with some swaps.
field::BoreholeSet noisyLogs(std::size_t n, std::size_t holes, std::uint64_t seed) {
    std::mt19937_64 rng(seed);
    std::vector<field::Borehole> hs;
    for (std::size_t h = 0; h < holes; ++h) {
        std::vector<std::string> seq;
        for (std::size_t u = 0; u < n; ++u)
            if (rng() % 3)
                seq.push_back("U" + std::string(1, char('a' + u)));
        if (seq.size() > 1 && rng() % 4 == 0) {
            auto i = rng() % (seq.size() - 1);
            std::swap(seq[i], seq[i + 1]);
        }
        std::vector<test::Iv> ivs;
        for (std::size_t k = 0; k < seq.size(); ++k)
            ivs.push_back({double(k), double(k) + 1.0, seq[k]});
        hs.push_back(hole("H" + std::to_string(h), double(h), 0, 10, ivs));
    }
    return setOf(std::move(hs));
}
} // namespace

TEST(StratColumnTest, consistentLogsGiveTheirOrderWithoutWarnings) {
    auto set = setOf({hole("A", 0, 0, 10, {{0, 2, "MG"}, {2, 5, "LC"}, {5, 9, "TS"}}),
                      hole("B", 9, 0, 10, {{0, 1, "MG"}, {1, 6, "TS"}}),
                      hole("C", 5, 5, 10, {{0, 3, "LC"}, {3, 4, "TS"}, {4, 8, "CH"}})});
    std::vector<ModelWarning> w;
    auto col = inferColumn(set, {}, w);
    EXPECT_EQ(col.units, (std::vector<std::string>{"MG", "LC", "TS", "CH"}));
    EXPECT_EQ(col.contradictions, 0u);
    EXPECT_TRUE(col.isExact);
    EXPECT_TRUE(w.empty());
}

TEST(StratColumnTest, contradictionsWarnOncePerBoreholeNamingItAndTheUnits) {
    // Two holes say X above Y, one says Y above X: the majority wins, the third is warned about.
    auto set = setOf({hole("H1", 0, 0, 10, {{0, 2, "X"}, {2, 4, "Y"}, {4, 6, "Z"}}),
                      hole("H2", 1, 0, 10, {{0, 2, "X"}, {2, 4, "Y"}}),
                      hole("H3", 2, 0, 10, {{0, 1, "Y"}, {1, 2, "X"}, {2, 3, "Z"}})});
    std::vector<ModelWarning> w;
    auto col = inferColumn(set, {}, w);
    EXPECT_EQ(col.units, (std::vector<std::string>{"X", "Y", "Z"}));
    EXPECT_EQ(col.contradictions, 1u);
    ASSERT_EQ(w.size(), 1u);
    EXPECT_EQ(w[0].kind, WarningKind::OrderContradiction);
    EXPECT_EQ(w[0].boreholes, std::vector<std::string>{"H3"});
    EXPECT_EQ(w[0].units, (std::vector<std::string>{"X", "Y"}));
    EXPECT_NE(w[0].message.find("H3 (test:H3)"), std::string::npos) << w[0].message;
    EXPECT_NE(w[0].message.find("Y above X"), std::string::npos) << w[0].message;
}

TEST(StratColumnTest, strictOrderMakesContradictionsAnError) {
    auto set = setOf({hole("H1", 0, 0, 10, {{0, 2, "X"}, {2, 4, "Y"}}),
                      hole("H2", 1, 0, 10, {{0, 2, "Y"}, {2, 4, "X"}})});
    ColumnOptions o;
    o.strictOrder = true;
    std::vector<ModelWarning> w;
    try {
        inferColumn(set, o, w);
        FAIL() << "expected a ValueError";
    } catch (const ValueError& e) {
        std::string m = e.what();
        EXPECT_NE(m.find("strict"), std::string::npos) << m;
        EXPECT_TRUE(m.find("H1") != std::string::npos || m.find("H2") != std::string::npos) << m;
    }
    auto ok = setOf({hole("H1", 0, 0, 10, {{0, 2, "X"}, {2, 4, "Y"}})});
    EXPECT_NO_THROW(inferColumn(ok, o, w));
}

TEST(StratColumnTest, repeatedRunsCountOnceAndRepeatedLayersAreContradictions) {
    // X X Y (a split interval) is no contradiction; X Y X is, whatever the order.
    auto split = setOf({hole("S", 0, 0, 10, {{0, 1, "X"}, {1, 2, "X"}, {2, 3, "Y"}})});
    std::vector<ModelWarning> w;
    EXPECT_EQ(inferColumn(split, {}, w).contradictions, 0u);
    EXPECT_TRUE(w.empty());
    auto pc = precedenceCounts(split);
    EXPECT_EQ(pc.counts[0][1], 1u);
    auto repeat = setOf({hole("R", 0, 0, 10, {{0, 5, "X"}, {5, 6, "Y"}, {6, 7, "X"}})});
    auto col = inferColumn(repeat, {}, w);
    EXPECT_EQ(col.contradictions, 1u);
    EXPECT_EQ(w.size(), 1u);
}

TEST(StratColumnTest, exactOrderIsOptimalOnRandomInstances) {
    for (std::uint64_t seed = 1; seed <= 12; ++seed) {
        auto set = noisyLogs(6, 25, seed);
        std::vector<ModelWarning> w;
        auto col = inferColumn(set, {}, w);
        EXPECT_EQ(col.contradictions, bruteForceMinimum(precedenceCounts(set))) << seed;
    }
}

TEST(StratColumnTest, heuristicIsCloseToTheOptimumBeyondTheExactLimit) {
    std::uint64_t exact = 0, heuristic = 0;
    for (std::uint64_t seed = 1; seed <= 10; ++seed) {
        auto set = noisyLogs(10, 40, seed);
        std::vector<ModelWarning> w;
        exact += inferColumn(set, {}, w).contradictions;
        ColumnOptions o;
        o.exactUnitLimit = 4;
        auto col = inferColumn(set, o, w);
        EXPECT_FALSE(col.isExact);
        heuristic += col.contradictions;
    }
    EXPECT_GE(heuristic, exact);
    EXPECT_LE(double(heuristic), 1.1 * double(exact) + 1.0);
}

TEST(StratColumnTest, unrelatedUnitsFollowTheirElevation) {
    // P and Q never meet in a hole: the higher one goes on top.
    auto set = setOf({hole("H1", 0, 0, 50, {{0, 2, "Q"}}), hole("H2", 1, 0, 80, {{0, 2, "P"}})});
    std::vector<ModelWarning> w;
    EXPECT_EQ(inferColumn(set, {}, w).units, (std::vector<std::string>{"P", "Q"}));
}

TEST(StratColumnTest, givenColumnIsKeptAndChecked) {
    auto set = setOf({hole("H1", 0, 0, 10, {{0, 2, "X"}, {2, 4, "Y"}, {4, 5, "W"}})});
    ColumnOptions o;
    o.units = std::vector<std::string>{"Y", "X"};
    std::vector<ModelWarning> w;
    auto col = inferColumn(set, o, w);
    EXPECT_EQ(col.units, (std::vector<std::string>{"Y", "X"}));
    EXPECT_EQ(col.contradictions, 1u);
    ASSERT_EQ(w.size(), 2u);
    EXPECT_EQ(w[0].kind, WarningKind::UnitNotInColumn);
    EXPECT_EQ(w[0].units, std::vector<std::string>{"W"});
    EXPECT_EQ(w[1].kind, WarningKind::OrderContradiction);
    o.units = std::vector<std::string>{"X", "X"};
    EXPECT_THROW(inferColumn(set, o, w), ValueError);
    o.units = std::vector<std::string>{"X", ""};
    EXPECT_THROW(inferColumn(set, o, w), ValueError);
}
