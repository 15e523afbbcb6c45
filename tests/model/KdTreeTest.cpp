#include "strata/model/KdTree.hpp"
#include "strata/util/Error.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <random>

using namespace strata;
using namespace strata::model;

namespace {
std::vector<Point2> randomPoints(std::size_t n, std::uint64_t seed, double size = 1000.0) {
    std::mt19937_64 rng(seed);
    std::uniform_real_distribution<double> u(0.0, size);
    std::vector<Point2> p(n);
    for (auto& q : p)
        q = {u(rng), u(rng)};
    return p;
}

std::vector<Neighbour> bruteForce(const std::vector<Point2>& pts, double x, double y,
                                  const NeighbourQuery& q) {
    std::vector<Neighbour> all;
    for (std::uint32_t i = 0; i < pts.size(); ++i) {
        if (i == q.exclude)
            continue;
        double d2 = (pts[i].x - x) * (pts[i].x - x) + (pts[i].y - y) * (pts[i].y - y);
        if (d2 < q.maxDistM * q.maxDistM)
            all.push_back({i, d2});
    }
    std::sort(all.begin(), all.end(), [](auto& a, auto& b) {
        return a.dist2 < b.dist2 || (a.dist2 == b.dist2 && a.index < b.index);
    });
    if (all.size() > q.k)
        all.resize(q.k);
    return all;
}
} // namespace

TEST(KdTreeTest, kNearestEqualsBruteForce) {
    auto pts = randomPoints(3000, 7);
    KdTree tree(pts);
    std::mt19937_64 rng(8);
    std::uniform_real_distribution<double> u(-100.0, 1100.0);
    for (int t = 0; t < 300; ++t) {
        double x = u(rng), y = u(rng);
        NeighbourQuery q;
        q.k = std::uint32_t(1 + t % 20);
        if (t % 3 == 0)
            q.maxDistM = 40.0;
        if (t % 5 == 0)
            q.exclude = std::uint32_t(t);
        auto got = tree.nearest(x, y, q).neighbours;
        auto want = bruteForce(pts, x, y, q);
        ASSERT_EQ(got.size(), want.size()) << t;
        for (std::size_t k = 0; k < got.size(); ++k) {
            EXPECT_EQ(got[k].index, want[k].index) << t << " " << k;
            EXPECT_DOUBLE_EQ(got[k].dist2, want[k].dist2);
        }
    }
}

TEST(KdTreeTest, excludeSkipsTheHeldOutPointEvenWhenQueriedAtIt) {
    auto pts = randomPoints(500, 9);
    KdTree tree(pts);
    for (std::uint32_t i = 0; i < 500; i += 37) {
        NeighbourQuery q;
        q.k = 3;
        q.exclude = i;
        auto r = tree.nearest(pts[i].x, pts[i].y, q).neighbours;
        ASSERT_EQ(r.size(), 3u);
        for (const auto& n : r)
            EXPECT_NE(n.index, i);
        EXPECT_GT(r.front().dist2, 0.0);
    }
}

TEST(KdTreeTest, duplicateAndCollinearPointsTieByIndex) {
    std::vector<Point2> pts;
    for (int k = 0; k < 50; ++k)
        pts.push_back({double(k % 10), 0.0}); // five copies of each
    KdTree tree(pts);
    NeighbourQuery q;
    q.k = 5;
    auto r = tree.nearest(3.0, 0.0, q).neighbours;
    ASSERT_EQ(r.size(), 5u);
    for (std::size_t k = 0; k < 5; ++k) {
        EXPECT_EQ(r[k].index, 3u + 10u * k);
        EXPECT_EQ(r[k].dist2, 0.0);
    }
}

// The tree must not degrade to a scan: thousands of boreholes, bounded work per query.
TEST(KdTreeTest, fiveThousandPointsNeedFewDistanceEvaluationsPerQuery) {
    auto pts = randomPoints(5000, 11, 5000.0);
    KdTree tree(pts);
    std::mt19937_64 rng(12);
    std::uniform_real_distribution<double> u(0.0, 5000.0);
    std::uint64_t visited = 0;
    constexpr int kQueries = 2000;
    NeighbourQuery q;
    q.k = 12;
    for (int t = 0; t < kQueries; ++t)
        visited += tree.nearest(u(rng), u(rng), q).pointsVisited;
    EXPECT_LT(double(visited) / kQueries, 150.0); // a scan would be 5000
}

TEST(KdTreeTest, emptyTreeAndNonFiniteQueriesFindNothing) {
    KdTree empty({});
    EXPECT_TRUE(empty.nearest(0, 0, {}).neighbours.empty());
    KdTree one({{1.0, 2.0}});
    EXPECT_TRUE(one.nearest(std::nan(""), 0, {}).neighbours.empty());
    EXPECT_EQ(one.nearest(1e9, -1e9, {}).neighbours.size(), 1u);
    EXPECT_THROW(KdTree({{std::nan(""), 0.0}}), ValueError);
}
