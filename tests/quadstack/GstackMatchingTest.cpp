#include "strata/quadstack/GstackMatching.hpp"
#include "strata/util/Error.hpp"

#include "quadstack/BruteForceMatch.hpp"
#include "quadstack/GstackMatchingDetail.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <chrono>
#include <iostream>
#include <random>
#include <set>
#include <vector>

using namespace strata;
using namespace strata::quadstack;

namespace {

using Sequences = std::vector<std::vector<Symbol>>;

std::vector<std::span<const Symbol>> spans(const Sequences& s) {
    return {s.begin(), s.end()};
}

CommonMapping match(const Sequences& s, std::uint64_t budget = std::uint64_t(1) << 26) {
    const auto v = spans(s);
    return matchGstacks(v, budget);
}

CommonMapping forced(const Sequences& s, MatchMethod method) {
    const auto v = spans(s);
    return detail::matchGstacksWith(v, method);
}

/// The one validity check of every test: each match names, in every sequence, a position in
/// bounds holding the same terminal symbol, above the previous match's; unused entries are 0.
::testing::AssertionResult isValidMapping(const Sequences& s, const CommonMapping& m) {
    for (std::size_t j = 0; j < m.size(); ++j) {
        const auto& p = m.positions[j];
        for (std::size_t c = 0; c < kMaxSiblings; ++c) {
            if (c >= s.size()) {
                if (p[c] != 0)
                    return ::testing::AssertionFailure() << "match " << j << ": unused entry "
                                                         << c << " is " << p[c];
                continue;
            }
            if (p[c] >= s[c].size())
                return ::testing::AssertionFailure() << "match " << j << ": position " << p[c]
                                                     << " outside sequence " << c;
            if (s[c][p[c]] == kWildcard)
                return ::testing::AssertionFailure() << "match " << j << ": a wildcard in " << c;
            if (s[c][p[c]] != s[0][p[0]])
                return ::testing::AssertionFailure() << "match " << j << ": symbols differ";
            if (j > 0 && p[c] <= m.positions[j - 1][c])
                return ::testing::AssertionFailure()
                       << "match " << j << ": not above the previous one in sequence " << c;
        }
    }
    return ::testing::AssertionSuccess();
}

std::size_t terminals(const std::vector<Symbol>& s) {
    return std::size_t(std::count_if(s.begin(), s.end(), [](Symbol x) { return x != kWildcard; }));
}

Sequences randomSequences(std::mt19937& rng, std::size_t k, std::size_t minLength,
                          std::size_t maxLength, Symbol alphabet, double wildcardShare) {
    std::uniform_int_distribution<std::size_t> length(minLength, maxLength);
    std::uniform_int_distribution<Symbol> symbol(1, alphabet);
    std::bernoulli_distribution wildcard(wildcardShare);
    Sequences s(k);
    for (auto& seq : s) {
        seq.resize(length(rng));
        for (auto& x : seq) x = wildcard(rng) ? kWildcard : symbol(rng);
    }
    return s;
}

/// Geology-like stacks: materials 1..n bottom to top, a few pinched out in each stack, a local
/// lens here and there and a *-interval left by an earlier merge; `common` gets the count of
/// materials present in every stack, the best mapping's size.
Sequences pinchedStacks(std::mt19937& rng, Symbol n, std::size_t& common) {
    Sequences s(4);
    std::set<Symbol> missingSomewhere;
    std::uniform_int_distribution<Symbol> layer(1, n);
    std::bernoulli_distribution extra(0.05);
    for (std::size_t c = 0; c < 4; ++c) {
        std::set<Symbol> missing;
        while (missing.size() < 3) missing.insert(layer(rng));
        missingSomewhere.insert(missing.begin(), missing.end());
        for (Symbol m = 1; m <= n; ++m) {
            if (!missing.count(m)) s[c].push_back(m);
            if (extra(rng)) s[c].push_back(extra(rng) ? kWildcard : Symbol(1000 + 100 * c + m));
        }
    }
    common = n - missingSomewhere.size();
    return s;
}

double millisecondsSince(std::chrono::steady_clock::time_point t0) {
    return std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0)
        .count();
}

} // namespace

TEST(GstackMatchTest, randomSmallCasesMatchTheBruteForce) {
    std::mt19937 rng(20261217);
    std::uniform_int_distribution<std::size_t> count(1, 4);
    std::uniform_int_distribution<Symbol> alphabet(2, 5);
    for (int trial = 0; trial < 4000; ++trial) {
        // Every other case long over few symbols, so that four sequences share a few matches.
        const bool rich = trial % 2 == 1;
        const Sequences s = randomSequences(rng, count(rng), rich ? 4 : 0, 7,
                                            rich ? 2 + Symbol(trial % 4 == 1) : alphabet(rng),
                                            rich ? 0.05 : 0.15);
        const auto v = spans(s);
        const std::size_t exact = test::bruteForceMatchCount(v);
        SCOPED_TRACE("trial " + std::to_string(trial) + ", k " + std::to_string(s.size()));
        const CommonMapping chosen = match(s);
        EXPECT_EQ(chosen.size(), exact);
        EXPECT_TRUE(isValidMapping(s, chosen));
        const CommonMapping sp = forced(s, MatchMethod::Sparse);
        const CommonMapping de = forced(s, MatchMethod::Dense);
        const CommonMapping pr = forced(s, MatchMethod::Progressive);
        EXPECT_EQ(sp.size(), exact);
        EXPECT_EQ(de.size(), exact);
        EXPECT_TRUE(isValidMapping(s, sp));
        EXPECT_TRUE(isValidMapping(s, de));
        EXPECT_TRUE(isValidMapping(s, pr));
        EXPECT_LE(pr.size(), exact);
        if (s.size() <= 2) {
            EXPECT_EQ(pr.size(), exact); // a single pairwise LCS is exact
        }
        if (::testing::Test::HasFailure()) break;        // one trace, not thousands
    }
}

TEST(GstackMatchTest, budgetPicksTheMethod) {
    std::mt19937 rng(7);
    // Distinct materials: few tuples, a large table.
    std::size_t common = 0;
    const Sequences geo = pinchedStacks(rng, 40, common);
    const CommonMapping sp = match(geo);
    EXPECT_EQ(sp.method, MatchMethod::Sparse);
    EXPECT_EQ(sp.size(), common);
    EXPECT_TRUE(isValidMapping(geo, sp));
    // Two symbols: many tuples, a small table.
    const Sequences binary{{1, 2, 1, 2, 1, 2, 1}, {2, 1, 2, 1, 2, 1, 2}, {1, 1, 2, 2, 1, 1, 2},
                           {2, 2, 1, 1, 2, 2, 1}};
    const CommonMapping de = match(binary, 8 * 8 * 8 * 8);
    EXPECT_EQ(de.method, MatchMethod::Dense);
    EXPECT_EQ(de.size(), test::bruteForceMatchCount(spans(binary)));
    EXPECT_TRUE(isValidMapping(binary, de));
    // Neither fits: the fold, still valid.
    for (const Sequences* s : {&geo, &binary}) {
        const CommonMapping pr = match(*s, 0);
        EXPECT_EQ(pr.method, MatchMethod::Progressive);
        EXPECT_TRUE(isValidMapping(*s, pr));
    }
    EXPECT_EQ(match(geo, 0).size(), common); // one order in all stacks: the fold loses nothing
}

TEST(GstackMatchTest, forcedMethodsAgreeOnMediumInputs) {
    std::mt19937 rng(99);
    for (int trial = 0; trial < 40; ++trial) {
        const std::size_t k = 2 + std::size_t(trial % 3);
        const Sequences s = randomSequences(rng, k, 0, 14, 3 + Symbol(trial % 4), 0.1);
        SCOPED_TRACE("trial " + std::to_string(trial));
        const CommonMapping sp = forced(s, MatchMethod::Sparse);
        const CommonMapping de = forced(s, MatchMethod::Dense);
        const CommonMapping pr = forced(s, MatchMethod::Progressive);
        EXPECT_TRUE(sp.method == MatchMethod::Sparse || sp.method == MatchMethod::Trivial);
        EXPECT_EQ(sp.size(), de.size());
        EXPECT_TRUE(isValidMapping(s, sp));
        EXPECT_TRUE(isValidMapping(s, de));
        EXPECT_TRUE(isValidMapping(s, pr));
        EXPECT_LE(pr.size(), de.size());
        if (k == 2) {
            EXPECT_EQ(pr.size(), de.size());
        }
    }
}

TEST(GstackMatchTest, shortSequencesWithRepeatsGiveTheGeneralSparseMapping) {
    // Stacks that begin and end in one formation (a fold) repeat a material, so they take the
    // allocation-free short path: its mapping must be the general sparse search's, to the
    // position, for a QuadStack built either way to be the same.
    std::mt19937 rng(1217);
    std::size_t compared = 0, common = 0;
    for (int trial = 0; trial < 3000; ++trial) {
        const std::size_t k = 2 + std::size_t(trial % 3);
        Sequences s = trial % 2 ? randomSequences(rng, k, 0, 12, 4 + Symbol(trial % 5), 0.1)
                                : pinchedStacks(rng, 6 + Symbol(trial % 7), common);
        s.resize(k);
        for (auto& q : s)
            if (!q.empty()) q.push_back(q.front()); // the fold's top
        SCOPED_TRACE("trial " + std::to_string(trial));
        const CommonMapping chosen = match(s);
        if (chosen.method != MatchMethod::Sparse) continue;
        const CommonMapping general = forced(s, MatchMethod::Sparse);
        EXPECT_EQ(chosen.positions, general.positions);
        ++compared;
        if (::testing::Test::HasFailure()) break;
    }
    EXPECT_GT(compared, 2000u);
}

TEST(GstackMatchTest, identicalSequencesMatchEveryTerminal) {
    const std::vector<Symbol> one{3, 1, kWildcard, 4, 1, 5, kWildcard, kWildcard, 9, 2, 6};
    for (std::size_t k = 1; k <= 4; ++k) {
        const Sequences s(k, one);
        for (MatchMethod m : {MatchMethod::Sparse, MatchMethod::Dense, MatchMethod::Progressive}) {
            const CommonMapping r = forced(s, m);
            EXPECT_EQ(r.size(), terminals(one));
            EXPECT_TRUE(isValidMapping(s, r));
        }
        const CommonMapping r = match(s);
        EXPECT_EQ(r.size(), terminals(one));
        for (const auto& p : r.positions)
            for (std::size_t c = 0; c < k; ++c) EXPECT_EQ(p[c], p[0]);
    }
}

TEST(GstackMatchTest, singleSequenceIsTrivial) {
    const Sequences s{{kWildcard, 7, 7, kWildcard, 2}};
    const CommonMapping r = match(s);
    EXPECT_EQ(r.method, MatchMethod::Trivial);
    ASSERT_EQ(r.size(), 3u);
    EXPECT_EQ(r.positions[0][0], 1u);
    EXPECT_EQ(r.positions[1][0], 2u);
    EXPECT_EQ(r.positions[2][0], 4u);
    EXPECT_TRUE(isValidMapping(s, r));
}

TEST(GstackMatchTest, nothingToMatch) {
    const std::vector<Sequences> cases{
        {{1, 2, 3}, {4, 5, 6}},                                      // disjoint alphabets
        {{1, 2}, {2, 3}, {3, 1}},                                    // no symbol in all three
        {{kWildcard, kWildcard}, {kWildcard}, {kWildcard, kWildcard}}, // wildcards never match
        {{1, 2, 3}, {}, {1, 2, 3}, {1, 2, 3}},                       // one empty sequence
        {{}},                                                        // a single empty one
        {{kWildcard, 1}, {1, kWildcard}, {kWildcard, 2}},            // only wildcards in common
    };
    for (const Sequences& s : cases) {
        for (std::uint64_t budget : {std::uint64_t(0), std::uint64_t(1) << 26}) {
            const CommonMapping r = match(s, budget);
            EXPECT_EQ(r.size(), 0u);
            EXPECT_EQ(r.method, MatchMethod::Trivial);
        }
    }
    // Wildcards between matches are skipped, not matched with each other.
    const Sequences s{{kWildcard, 1, kWildcard}, {kWildcard, kWildcard, 1}};
    const CommonMapping r = match(s);
    ASSERT_EQ(r.size(), 1u);
    EXPECT_EQ(r.positions[0][0], 1u);
    EXPECT_EQ(r.positions[0][1], 2u);
}

TEST(GstackMatchTest, geologyLikeStacksWithPinchOuts) {
    std::mt19937 rng(5023);
    for (Symbol n = 30; n <= 70; n += 10) {
        std::size_t common = 0;
        const Sequences s = pinchedStacks(rng, n, common);
        const auto t0 = std::chrono::steady_clock::now();
        const CommonMapping r = match(s);
        const double ms = millisecondsSince(t0);
        EXPECT_EQ(r.size(), common) << n << " materials";
        EXPECT_TRUE(isValidMapping(s, r));
        std::cout << "[ info ] 4 stacks of " << n << " materials, pinch-outs: " << r.size()
                  << " matched, method " << int(r.method) << ", " << ms << " ms\n";
    }
}

TEST(GstackMatchTest, randomAlphabetOfTenInformation) {
    std::mt19937 rng(1010);
    std::uniform_int_distribution<Symbol> symbol(1, 10);
    for (std::size_t n = 30; n <= 70; n += 10) {
        Sequences s(4, std::vector<Symbol>(n));
        for (auto& q : s)
            for (auto& x : q) x = symbol(rng);
        const auto t0 = std::chrono::steady_clock::now();
        const CommonMapping r = match(s);
        const double ms = millisecondsSince(t0);
        EXPECT_TRUE(isValidMapping(s, r));
        EXPECT_NE(r.method, MatchMethod::Progressive); // exact within the default budget
        std::cout << "[ info ] 4 random sequences of " << n << " over 10 symbols: " << r.size()
                  << " matched, method " << int(r.method) << ", " << ms << " ms\n";
    }
}

TEST(GstackMatchTest, thousandsOfAlternatingIntervalsReturnPromptly) {
    std::mt19937 rng(3000);
    Sequences s(4, std::vector<Symbol>(3000));
    std::uniform_int_distribution<std::size_t> at(0, 2999);
    std::uniform_int_distribution<Symbol> symbol(1, 3);
    for (auto& q : s) {
        for (std::size_t i = 0; i < q.size(); ++i) q[i] = 1 + Symbol(i % 2);
        for (int p = 0; p < 10; ++p) q[at(rng)] = symbol(rng);
        q[at(rng)] = kWildcard;
    }
    const auto t0 = std::chrono::steady_clock::now();
    const CommonMapping r = match(s);
    const double ms = millisecondsSince(t0);
    EXPECT_EQ(r.method, MatchMethod::Progressive);
    EXPECT_TRUE(isValidMapping(s, r));
    EXPECT_GE(r.size(), 2900u); // a few perturbations cost a few matches each
    std::cout << "[ info ] 4 sequences of 3000 alternating intervals: " << r.size()
              << " matched, method " << int(r.method) << ", " << ms << " ms\n";
}

TEST(GstackMatchTest, zeroOrFiveSequencesAreRefused) {
    EXPECT_THROW(match({}), ValueError);
    EXPECT_THROW(match(Sequences(5, {1, 2})), ValueError);
    EXPECT_THROW(forced(Sequences(2, {1, 2}), MatchMethod::Trivial), ValueError);
}
