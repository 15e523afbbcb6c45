#include "strata/model/ScatterInterpolator.hpp"
#include "strata/model/Variogram.hpp"
#include "strata/util/Error.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <random>

using namespace strata;
using namespace strata::model;

namespace {
constexpr InterpolatorKind kAll[] = {InterpolatorKind::Nearest, InterpolatorKind::Idw,
                                     InterpolatorKind::Kriging, InterpolatorKind::UniversalKriging};

double smooth(double x, double y) { return 5.0 + 0.01 * x + 2.0 * std::sin(y / 150.0); }

struct Data {
    std::vector<Point2> points;
    std::vector<double> values;
};

Data sample(std::size_t n, std::uint64_t seed, double size = 1000.0) {
    std::mt19937_64 rng(seed);
    std::uniform_real_distribution<double> u(0.0, size);
    Data d;
    for (std::size_t k = 0; k < n; ++k) {
        double x = u(rng), y = u(rng);
        d.points.push_back({x, y});
        d.values.push_back(smooth(x, y));
    }
    return d;
}

InterpolatorOptions opts(InterpolatorKind kind) {
    InterpolatorOptions o;
    o.kind = kind;
    return o;
}
} // namespace

TEST(InterpolatorTest, everyMethodIsExactAtDataPoints) {
    auto d = sample(200, 1);
    for (auto kind : kAll) {
        ScatterInterpolator s(d.points, d.values, opts(kind));
        for (std::size_t k = 0; k < d.points.size(); k += 7)
            EXPECT_DOUBLE_EQ(s.predict(d.points[k].x, d.points[k].y), d.values[k])
                << interpolatorName(kind);
    }
}

TEST(InterpolatorTest, krigingBeatsIdwAndNearestOnASmoothSurface) {
    auto d = sample(300, 2);
    std::mt19937_64 rng(3);
    std::uniform_real_distribution<double> u(50.0, 950.0);
    std::vector<Point2> probes(500);
    for (auto& p : probes)
        p = {u(rng), u(rng)};
    double rmse[3] = {};
    for (int m = 0; m < 3; ++m) {
        ScatterInterpolator s(d.points, d.values, opts(kAll[m]));
        for (const auto& p : probes) {
            double e = s.predict(p.x, p.y) - smooth(p.x, p.y);
            rmse[m] += e * e;
        }
        rmse[m] = std::sqrt(rmse[m] / double(probes.size()));
    }
    EXPECT_LT(rmse[2], rmse[1]);
    EXPECT_LT(rmse[1], rmse[0]);
    EXPECT_LT(rmse[2], 0.05); // metres, on a surface spanning about 14 m
}

TEST(InterpolatorTest, collinearPointsNeverGiveNaN) {
    Data d;
    for (int k = 0; k < 40; ++k) {
        d.points.push_back({10.0 * k, 3.0 * k});
        d.values.push_back(std::sin(k * 0.3) * 4.0);
    }
    for (auto kind : kAll) {
        ScatterInterpolator s(d.points, d.values, opts(kind));
        for (double x = -200; x <= 600; x += 17)
            for (double y = -200; y <= 400; y += 23) {
                double v = s.predict(x, y);
                ASSERT_TRUE(std::isfinite(v)) << interpolatorName(kind) << " " << x << " " << y;
                ASSERT_LE(std::abs(v), 40.0);
            }
    }
}

// Duplicated points with no nugget make the kriging matrix exactly singular: the ridge (or the
// IDW fallback) must take over.
TEST(InterpolatorTest, duplicatePointsWithZeroNuggetAreRegularised) {
    Data d;
    for (int k = 0; k < 30; ++k) {
        d.points.push_back({double(k % 6) * 50.0, double(k / 6) * 50.0});
        d.points.push_back(d.points.back());
        d.values.push_back(k * 0.5);
        d.values.push_back(k * 0.5 + 0.25);
    }
    ScatterInterpolator s(d.points, d.values, opts(InterpolatorKind::Kriging));
    for (double x = -20; x < 300; x += 13)
        for (double y = -20; y < 250; y += 11)
            ASSERT_TRUE(std::isfinite(s.predict(x, y)));
}

TEST(InterpolatorTest, constantDataAndSinglePoint) {
    for (auto kind : kAll) {
        ScatterInterpolator c({{0, 0}, {10, 0}, {0, 10}}, {4.0, 4.0, 4.0}, opts(kind));
        EXPECT_EQ(c.predict(123.0, -7.0), 4.0);
        ScatterInterpolator one({{5, 5}}, {2.5}, opts(kind));
        EXPECT_EQ(one.predict(-1e6, 1e6), 2.5);
        EXPECT_TRUE(std::isnan(one.predictExcluding(5, 5, 0))); // nothing left to predict from
    }
}

TEST(InterpolatorTest, leaveOneOutDoesNotSeeTheHeldOutValue) {
    Data d{{{0, 0}, {100, 0}, {0, 100}, {100, 100}, {50, 50}}, {0, 0, 0, 0, 10}};
    for (auto kind : kAll) {
        ScatterInterpolator s(d.points, d.values, opts(kind));
        EXPECT_EQ(s.predict(50, 50), 10.0);
        EXPECT_LT(std::abs(s.predictExcluding(50, 50, 4)), 1e-9) << interpolatorName(kind);
    }
}

TEST(InterpolatorTest, searchRadiusFallsBackToNearestWhereNothingIsClose) {
    auto o = opts(InterpolatorKind::Idw);
    o.searchRadiusM = 5.0;
    ScatterInterpolator s({{0, 0}, {100, 0}}, {1.0, 3.0}, o);
    EXPECT_EQ(s.predict(30, 0), 1.0);
    EXPECT_EQ(s.predict(80, 0), 3.0);
    o.searchRadiusM = 0.0; // unlimited: both points weigh in
    ScatterInterpolator t({{0, 0}, {100, 0}}, {1.0, 3.0}, o);
    EXPECT_NEAR(t.predict(50, 0), 2.0, 1e-12);
}

TEST(InterpolatorTest, rejectsBadInput) {
    EXPECT_THROW(ScatterInterpolator({}, {}, {}), ValueError);
    EXPECT_THROW(ScatterInterpolator({{0, 0}}, {NAN}, {}), ValueError);
    EXPECT_THROW(ScatterInterpolator({{0, 0}}, {1.0, 2.0}, {}), ValueError);
    InterpolatorOptions o;
    o.idwPower = 0.0;
    EXPECT_THROW(ScatterInterpolator({{0, 0}}, {1.0}, o), ValueError);
}

TEST(InterpolatorTest, namesRoundTrip) {
    for (auto kind : kAll)
        EXPECT_EQ(parseInterpolatorKind(interpolatorName(kind)), kind);
    EXPECT_EQ(parseInterpolatorKind("auto"), InterpolatorKind::Auto);
    EXPECT_EQ(interpolatorName(InterpolatorKind::Auto), "auto");
    EXPECT_EQ(parseInterpolatorKind("linear"), InterpolatorKind::Linear);
    EXPECT_EQ(interpolatorName(InterpolatorKind::Linear), "linear");
    EXPECT_FALSE(parseInterpolatorKind("Linear"));
    EXPECT_FALSE(parseInterpolatorKind("Auto"));
}

// Points in pairs 1 m apart sharing a value, independent from pair to pair (like a borehole
// re-drilled beside itself): the nearest point is the twin and predicts exactly, IDW and
// kriging blend in unrelated values. On a smooth surface kriging wins (see above).
TEST(InterpolatorTest, autoPicksTheKindWithTheLowestLeaveOneOutError) {
    auto smoothData = sample(300, 2);
    Data pairs;
    std::mt19937_64 rng(4);
    std::uniform_real_distribution<double> u(0.0, 1000.0);
    for (std::size_t k = 0; k < 150; ++k) {
        double x = u(rng), y = u(rng), z = u(rng) / 100.0;
        pairs.points.push_back({x, y}), pairs.points.push_back({x + 1.0, y});
        pairs.values.push_back(z), pairs.values.push_back(z);
    }
    for (const auto* d : {&pairs, &smoothData}) {
        auto kinds = autoCandidates(d->points.size());
        std::vector<double> rmse;
        for (auto kind : kinds)
            rmse.push_back(leaveOneOutRmse(d->points, d->values, opts(kind)));
        auto best = std::size_t(std::min_element(rmse.begin(), rmse.end()) - rmse.begin());
        auto chosen = chooseInterpolator(d->points, d->values, opts(InterpolatorKind::Idw));
        EXPECT_EQ(chosen, kinds[best]);
        ScatterInterpolator s(d->points, d->values, opts(InterpolatorKind::Auto));
        EXPECT_EQ(s.options().kind, chosen);
        EXPECT_DOUBLE_EQ(s.predict(d->points[3].x, d->points[3].y), d->values[3]); // exact
    }
    EXPECT_EQ(leaveOneOutRmse(pairs.points, pairs.values, opts(InterpolatorKind::Nearest)), 0.0);
    EXPECT_EQ(chooseInterpolator(pairs.points, pairs.values, {}), InterpolatorKind::Nearest);
    // The smooth surface rises 0.01 m per metre eastwards: kriging with that drift wins.
    EXPECT_EQ(chooseInterpolator(smoothData.points, smoothData.values, {}),
              InterpolatorKind::UniversalKriging);
    // Constant data and a single point cannot tell the kinds apart: the simplest is kept.
    std::vector<double> flat(pairs.values.size(), 4.0);
    EXPECT_EQ(chooseInterpolator(pairs.points, flat, {}), InterpolatorKind::Nearest);
    EXPECT_EQ(chooseInterpolator({{0, 0}}, {1.0}, {}), InterpolatorKind::Nearest);
    EXPECT_TRUE(std::isnan(leaveOneOutRmse({{0, 0}}, {1.0}, {})));
    EXPECT_THROW(leaveOneOutRmse(pairs.points, pairs.values, opts(InterpolatorKind::Auto)),
                 ValueError);
}

// Any triangulation reproduces a plane: linear is exact on one inside the hull, at any offset
// of the origin (the points here sit near a UTM northing of 1e7 m).
TEST(LinearInterpolatorTest, exactOnAPlaneAndAtDataPoints) {
    auto d = sample(300, 5);
    auto plane = [](double x, double y) { return 12.0 + 0.02 * x - 0.035 * y; };
    for (auto offset : {0.0, 1e7}) {
        Data p = d;
        for (std::size_t k = 0; k < p.points.size(); ++k) {
            p.points[k].y += offset;
            p.values[k] = plane(p.points[k].x, p.points[k].y - offset);
        }
        ScatterInterpolator s(p.points, p.values, opts(InterpolatorKind::Linear));
        EXPECT_EQ(s.options().kind, InterpolatorKind::Linear);
        for (std::size_t k = 0; k < p.points.size(); ++k)
            ASSERT_EQ(s.predict(p.points[k].x, p.points[k].y), p.values[k]);
        std::mt19937_64 rng(6);
        std::uniform_real_distribution<double> u(150.0, 850.0);
        for (int k = 0; k < 2000; ++k) {
            double x = u(rng), y = u(rng);
            ASSERT_NEAR(s.predict(x, y + offset), plane(x, y), 1e-9) << x << " " << y;
        }
        // Exact at the data on a non-planar surface too.
        ScatterInterpolator t(d.points, d.values, opts(InterpolatorKind::Linear));
        for (std::size_t k = 0; k < d.points.size(); ++k)
            ASSERT_EQ(t.predict(d.points[k].x, d.points[k].y), d.values[k]);
    }
}

TEST(LinearInterpolatorTest, barycentricInsideNearestOutsideTheHull) {
    ScatterInterpolator s({{0, 0}, {100, 0}, {0, 100}}, {0.0, 10.0, 20.0},
                          opts(InterpolatorKind::Linear));
    EXPECT_NEAR(s.predict(25, 25), 0.25 * 10.0 + 0.25 * 20.0, 1e-12);
    EXPECT_NEAR(s.predict(50, 0), 5.0, 1e-12); // on an edge
    EXPECT_EQ(s.predict(200, -5), 10.0);       // outside: the nearest point
    EXPECT_EQ(s.predict(-30, -30), 0.0);
    EXPECT_EQ(s.predict(-1, 150), 20.0);
    EXPECT_EQ(s.predict(70, 90), 20.0); // beyond the hypotenuse, nearer (0, 100) than (100, 0)
}

TEST(LinearInterpolatorTest, collinearDuplicateAndTooFewPointsNeverGiveNaN) {
    Data line;
    for (int k = 0; k < 40; ++k) {
        line.points.push_back({10.0 * k, 3.0 * k});
        line.values.push_back(std::sin(k * 0.3) * 4.0);
    }
    ScatterInterpolator l(line.points, line.values, opts(InterpolatorKind::Linear));
    ScatterInterpolator nn(line.points, line.values, opts(InterpolatorKind::Nearest));
    for (double x = -200; x <= 600; x += 17)
        for (double y = -200; y <= 400; y += 23)
            ASSERT_EQ(l.predict(x, y), nn.predict(x, y)) << x << " " << y; // nearest fallback
    // Every position twice, with different values: the lowest index wins there, like nearest.
    Data dup;
    for (int k = 0; k < 30; ++k) {
        dup.points.push_back({double(k % 6) * 50.0, double(k / 6) * 50.0 + (k % 2) * 7.0});
        dup.points.push_back(dup.points.back());
        dup.values.push_back(k * 0.5);
        dup.values.push_back(k * 0.5 + 0.25);
    }
    ScatterInterpolator s(dup.points, dup.values, opts(InterpolatorKind::Linear));
    for (double x = -20; x < 300; x += 13)
        for (double y = -20; y < 250; y += 11)
            ASSERT_TRUE(std::isfinite(s.predict(x, y)));
    for (std::size_t k = 0; k < dup.points.size(); ++k) {
        const auto& p = dup.points[k];
        EXPECT_EQ(s.predict(p.x, p.y), dup.values[k & ~std::size_t(1)]);
        // Holding one out leaves its twin, which then decides there.
        EXPECT_EQ(s.predictExcluding(p.x, p.y, std::uint32_t(k)), dup.values[k ^ 1]);
    }
    ScatterInterpolator two({{0, 0}, {10, 0}}, {1.0, 3.0}, opts(InterpolatorKind::Linear));
    EXPECT_EQ(two.predict(2, 5), 1.0);
    EXPECT_EQ(two.predictExcluding(2, 5, 0), 3.0);
    ScatterInterpolator same({{5, 5}, {5, 5}, {5, 5}}, {1.0, 2.0, 3.0},
                             opts(InterpolatorKind::Linear));
    EXPECT_EQ(same.predict(0, 0), 1.0);
    EXPECT_EQ(same.predictExcluding(0, 0, 0), 2.0);
}

// Leave-one-out answers as if the triangulation had been rebuilt without the held-out point.
TEST(LinearInterpolatorTest, leaveOneOutEqualsRebuildingWithoutThePoint) {
    auto d = sample(120, 7);
    ScatterInterpolator s(d.points, d.values, opts(InterpolatorKind::Linear));
    double sum2 = 0.0;
    for (std::size_t i = 0; i < d.points.size(); ++i) {
        auto p = d.points;
        auto v = d.values;
        p.erase(p.begin() + std::ptrdiff_t(i)), v.erase(v.begin() + std::ptrdiff_t(i));
        ScatterInterpolator without(p, v, opts(InterpolatorKind::Linear));
        const auto& q = d.points[i];
        double loo = s.predictExcluding(q.x, q.y, std::uint32_t(i));
        ASSERT_TRUE(std::isfinite(loo));
        EXPECT_NEAR(loo, without.predict(q.x, q.y), 1e-9) << i;
        EXPECT_NE(loo, d.values[i]);
        sum2 += (loo - d.values[i]) * (loo - d.values[i]);
        // Elsewhere too: a probe near the held-out point and one far from it.
        for (auto [x, y] : {std::pair{q.x + 3.0, q.y - 2.0}, std::pair{500.0, 500.0}})
            EXPECT_NEAR(s.predictExcluding(x, y, std::uint32_t(i)), without.predict(x, y), 1e-9);
    }
    EXPECT_NEAR(leaveOneOutRmse(d.points, d.values, opts(InterpolatorKind::Linear)),
                std::sqrt(sum2 / double(d.points.size())), 1e-12);
    Data c{{{0, 0}, {100, 0}, {0, 100}, {100, 100}, {50, 50}}, {0, 0, 0, 0, 10}};
    ScatterInterpolator t(c.points, c.values, opts(InterpolatorKind::Linear));
    EXPECT_EQ(t.predict(50, 50), 10.0);
    EXPECT_LT(std::abs(t.predictExcluding(50, 50, 4)), 1e-9);
}

// A plane sampled inside a square frame of points (held-out hull points lie on its straight
// edges, each corner has a twin 0.5 m inside): linear's leave-one-out error is that of the
// corners only, well below kriging's. Universal kriging reproduces the plane everywhere (its
// drift is the plane), corners included, so auto takes it (tried last).
TEST(LinearInterpolatorTest, autoTriesLinearOnlyForAtMost2000Points) {
    auto framedPlane = [](std::size_t n, std::uint64_t seed) {
        auto d = sample(n, seed);
        for (int k = 0; k < 20; ++k)
            for (auto p : {Point2{50.0 * k, 0}, Point2{1000 - 50.0 * k, 1000},
                           Point2{0, 1000 - 50.0 * k}, Point2{1000, 50.0 * k}})
                d.points.push_back(p);
        for (auto p :
             {Point2{0.5, 0.5}, Point2{999.5, 0.5}, Point2{0.5, 999.5}, Point2{999.5, 999.5}})
            d.points.push_back(p);
        d.values.resize(d.points.size());
        for (std::size_t k = 0; k < d.points.size(); ++k)
            d.values[k] = 12.0 + 0.02 * d.points[k].x - 0.035 * d.points[k].y;
        return d;
    };
    auto d = framedPlane(300, 8);
    constexpr InterpolatorKind classic[] = {InterpolatorKind::Nearest, InterpolatorKind::Idw,
                                            InterpolatorKind::Kriging};
    double linear = leaveOneOutRmse(d.points, d.values, opts(InterpolatorKind::Linear));
    for (auto kind : classic)
        EXPECT_LT(linear, leaveOneOutRmse(d.points, d.values, opts(kind)));
    EXPECT_LT(leaveOneOutRmse(d.points, d.values, opts(InterpolatorKind::UniversalKriging)), 1e-9);
    EXPECT_EQ(chooseInterpolator(d.points, d.values, {}), InterpolatorKind::UniversalKriging);
    ScatterInterpolator a(d.points, d.values, opts(InterpolatorKind::Auto));
    EXPECT_EQ(a.options().kind, InterpolatorKind::UniversalKriging);
    // Ties (constant data) stay with nearest.
    std::vector<double> flat(d.values.size(), 4.0);
    EXPECT_EQ(chooseInterpolator(d.points, flat, {}), InterpolatorKind::Nearest);
    // Beyond kLinearAutoMaxPoints linear is not tried: its O(n^2) triangulation.
    auto has = [](std::size_t n, InterpolatorKind kind) {
        auto c = autoCandidates(n);
        return std::find(c.begin(), c.end(), kind) != c.end();
    };
    EXPECT_TRUE(has(kLinearAutoMaxPoints, InterpolatorKind::Linear));
    EXPECT_FALSE(has(kLinearAutoMaxPoints + 1, InterpolatorKind::Linear));
    EXPECT_TRUE(has(kLinearAutoMaxPoints + 1, InterpolatorKind::UniversalKriging));
    EXPECT_EQ(autoCandidates(10).back(), InterpolatorKind::UniversalKriging);
}

// Universal kriging's weights reproduce any plane: a sloping plane comes back inside the data
// (where ordinary kriging pulls towards the mean), at northings near 1e7 m too, since the drift
// is in coordinates relative to the query, scaled to the neighbourhood. Outside the points'
// bounding box the trend is held at the box: 1.2 km out the value is the plane's on the box
// edge, not 60 m of extrapolated slope.
TEST(UniversalKrigingTest, reproducesAPlaneAndHoldsItOutsideTheData) {
    for (double offset : {0.0, 1e7}) {
        auto d = sample(150, 31);
        auto plane = [&](double x, double y) { return 3.0 + 0.05 * x - 0.02 * (y - offset); };
        Point2 lo{INFINITY, INFINITY}, hi{-INFINITY, -INFINITY};
        for (std::size_t k = 0; k < d.points.size(); ++k) {
            d.points[k].y += offset;
            // A little structure on top, so the residual variogram has a sill to fit.
            d.values[k] = plane(d.points[k].x, d.points[k].y) +
                          0.01 * std::sin(d.points[k].x / 37.0) * std::cos(d.points[k].y / 23.0);
            lo = {std::min(lo.x, d.points[k].x), std::min(lo.y, d.points[k].y)};
            hi = {std::max(hi.x, d.points[k].x), std::max(hi.y, d.points[k].y)};
        }
        ScatterInterpolator uk(d.points, d.values, opts(InterpolatorKind::UniversalKriging));
        ScatterInterpolator ok(d.points, d.values, opts(InterpolatorKind::Kriging));
        ASSERT_TRUE(uk.variogram());
        EXPECT_LT(uk.variogram()->sill(), 1e-3); // of the residuals, not of the 70 m of slope
        for (auto q : {Point2{500, 500 + offset}, Point2{300, 800 + offset}}) {
            EXPECT_NEAR(uk.predict(q.x, q.y), plane(q.x, q.y), 0.02) << q.x;
            EXPECT_GT(std::abs(ok.predict(q.x, q.y) - plane(q.x, q.y)),
                      std::abs(uk.predict(q.x, q.y) - plane(q.x, q.y)));
        }
        for (auto q : {Point2{2200, 500 + offset}, Point2{-1200, -900 + offset}}) {
            double held = plane(std::clamp(q.x, lo.x, hi.x), std::clamp(q.y, lo.y, hi.y));
            EXPECT_NEAR(uk.predict(q.x, q.y), held, 0.05) << q.x;
            EXPECT_GT(std::abs(uk.predict(q.x, q.y) - plane(q.x, q.y)), 10.0) << q.x;
        }
    }
    // An exact plane: residuals all 0, yet the plane comes back to rounding inside the data.
    Data e = sample(60, 32);
    for (std::size_t k = 0; k < e.points.size(); ++k)
        e.values[k] = 1.0 - 0.3 * e.points[k].x + 0.7 * e.points[k].y;
    ScatterInterpolator flat(e.points, e.values, opts(InterpolatorKind::UniversalKriging));
    EXPECT_NEAR(flat.predict(500, 400), 1.0 - 150.0 + 280.0, 1e-6);
    EXPECT_LT(leaveOneOutRmse(e.points, e.values, opts(InterpolatorKind::UniversalKriging)), 1e-8);
}

// Where the neighbours cannot fix a plane (fewer than 3, or on one line: boreholes along a
// road) the drift is dropped and universal kriging is ordinary kriging; never NaN.
TEST(UniversalKrigingTest, collinearOrTooFewPointsFallBackToOrdinaryKriging) {
    Data line;
    for (int k = 0; k < 30; ++k) {
        line.points.push_back({10.0 * k, 5.0 * k + 1e7});
        line.values.push_back(std::sin(k / 3.0) + 0.1 * k);
    }
    ScatterInterpolator uk(line.points, line.values, opts(InterpolatorKind::UniversalKriging));
    auto same = opts(InterpolatorKind::Kriging);
    same.neighbours = same.driftNeighbours; // the same neighbourhood
    ScatterInterpolator ok(line.points, line.values, same);
    for (auto q : {Point2{55, 27.5 + 1e7}, Point2{100, 200 + 1e7}, Point2{-50, 1e7}}) {
        double v = uk.predict(q.x, q.y);
        EXPECT_TRUE(std::isfinite(v));
        EXPECT_DOUBLE_EQ(v, ok.predict(q.x, q.y));
    }
    for (std::size_t n : {1u, 2u}) {
        Data few;
        for (std::size_t k = 0; k < n; ++k)
            few.points.push_back({100.0 * double(k), 0}), few.values.push_back(double(k));
        ScatterInterpolator s(few.points, few.values, opts(InterpolatorKind::UniversalKriging));
        EXPECT_TRUE(std::isfinite(s.predict(50, 50)));
        EXPECT_EQ(s.predict(0, 0), 0.0);
    }
}

TEST(VariogramTest, fitRecoversATheoreticalModel) {
    for (auto model : {VariogramModel::Spherical, VariogramModel::Exponential}) {
        Variogram truth{model, 0.3, 2.0, 400.0, 0.0, false};
        std::vector<VariogramLag> lags;
        for (int j = 1; j <= 15; ++j)
            lags.push_back({j * 40.0, truth(j * 40.0), 100});
        auto fit = fitVariogram(lags, VariogramModel::Auto, 2.3, 1200.0);
        EXPECT_EQ(fit.model, model);
        EXPECT_NEAR(fit.nugget, 0.3, 0.01);
        EXPECT_NEAR(fit.partialSill, 2.0, 0.02);
        EXPECT_NEAR(fit.rangeM, 400.0, 4.0);
    }
}

TEST(VariogramTest, nuggetAndSillAreNeverNegative) {
    // A decreasing experimental variogram would want a negative partial sill.
    std::vector<VariogramLag> lags;
    for (int j = 1; j <= 10; ++j)
        lags.push_back({j * 10.0, 5.0 - 0.3 * j, 50});
    auto fit = fitVariogram(lags, VariogramModel::Spherical, 4.0, 200.0);
    EXPECT_GE(fit.nugget, 0.0);
    EXPECT_GE(fit.partialSill, 0.0);
    EXPECT_GT(fit.rangeM, 0.0);
}

TEST(VariogramTest, tooFewPointsGiveTheDefaultModel) {
    std::vector<Point2> p{{0, 0}, {10, 0}};
    std::vector<double> v{1.0, 3.0};
    auto fit = fitVariogram(p, v, {});
    EXPECT_TRUE(fit.isDefault);
    EXPECT_NEAR(fit.sill(), 1.0, 1e-12); // the variance of {1, 3}
    EXPECT_EQ(fit(0.0), 0.0);
}

TEST(VariogramTest, experimentalVariogramOfALinearTrendGrowsWithLag) {
    std::vector<Point2> p;
    std::vector<double> v;
    for (int i = 0; i < 30; ++i)
        for (int j = 0; j < 30; ++j)
            p.push_back({i * 10.0, j * 10.0}), v.push_back(0.1 * i);
    auto lags = experimentalVariogram(p, v, {});
    ASSERT_GE(lags.size(), 10u);
    for (std::size_t k = 1; k < lags.size(); ++k)
        EXPECT_GT(lags[k].gamma, lags[k - 1].gamma);
}
