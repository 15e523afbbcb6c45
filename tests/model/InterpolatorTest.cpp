#include "strata/model/ScatterInterpolator.hpp"
#include "strata/model/Variogram.hpp"
#include "strata/util/Error.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <random>

using namespace strata;
using namespace strata::model;

namespace {
constexpr InterpolatorKind kAll[] = {InterpolatorKind::Nearest, InterpolatorKind::Idw,
                                     InterpolatorKind::Kriging};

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
    EXPECT_FALSE(parseInterpolatorKind("linear"));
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
        double rmse[3];
        for (std::size_t k = 0; k < 3; ++k)
            rmse[k] = leaveOneOutRmse(d->points, d->values, opts(kAll[k]));
        auto best = std::size_t(std::min_element(rmse, rmse + 3) - rmse);
        auto chosen = chooseInterpolator(d->points, d->values, opts(InterpolatorKind::Idw));
        EXPECT_EQ(chosen, kAll[best]);
        ScatterInterpolator s(d->points, d->values, opts(InterpolatorKind::Auto));
        EXPECT_EQ(s.options().kind, chosen);
        EXPECT_DOUBLE_EQ(s.predict(d->points[3].x, d->points[3].y), d->values[3]); // exact
    }
    EXPECT_EQ(leaveOneOutRmse(pairs.points, pairs.values, opts(InterpolatorKind::Nearest)), 0.0);
    EXPECT_EQ(chooseInterpolator(pairs.points, pairs.values, {}), InterpolatorKind::Nearest);
    EXPECT_EQ(chooseInterpolator(smoothData.points, smoothData.values, {}),
              InterpolatorKind::Kriging);
    // Constant data and a single point cannot tell the kinds apart: the simplest is kept.
    std::vector<double> flat(pairs.values.size(), 4.0);
    EXPECT_EQ(chooseInterpolator(pairs.points, flat, {}), InterpolatorKind::Nearest);
    EXPECT_EQ(chooseInterpolator({{0, 0}}, {1.0}, {}), InterpolatorKind::Nearest);
    EXPECT_TRUE(std::isnan(leaveOneOutRmse({{0, 0}}, {1.0}, {})));
    EXPECT_THROW(leaveOneOutRmse(pairs.points, pairs.values, opts(InterpolatorKind::Auto)),
                 ValueError);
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
