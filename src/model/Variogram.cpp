#include "strata/model/Variogram.hpp"

#include "strata/util/Error.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <numeric>
#include <random>

namespace strata::model {

std::string_view variogramModelName(VariogramModel model) {
    switch (model) {
    case VariogramModel::Auto:
        return "auto";
    case VariogramModel::Spherical:
        return "spherical";
    case VariogramModel::Exponential:
        return "exponential";
    }
    return "?";
}

namespace {
// Shape of the structured part, 0 at h = 0 rising to 1 at (or towards) the range.
double shape(VariogramModel model, double hM, double rangeM) {
    if (model == VariogramModel::Spherical) {
        double r = hM / rangeM;
        return r >= 1.0 ? 1.0 : 1.5 * r - 0.5 * r * r * r;
    }
    return 1.0 - std::exp(-3.0 * hM / rangeM);
}

struct LinearFit {
    double nugget = 0.0, partialSill = 0.0, misfit = 0.0;
};

// Weighted least squares of gamma = c0 + c f with c0, c >= 0: the optimum is the unconstrained
// solution if feasible, else the better of the two one-parameter fits on the boundary.
LinearFit fitLinear(std::span<const VariogramLag> lags, std::span<const double> weight,
                    VariogramModel model, double rangeM) {
    double sw = 0, swf = 0, swff = 0, swg = 0, swfg = 0;
    std::vector<double> f(lags.size());
    for (std::size_t j = 0; j < lags.size(); ++j) {
        f[j] = shape(model, lags[j].meanDistM, rangeM);
        sw += weight[j], swf += weight[j] * f[j], swff += weight[j] * f[j] * f[j];
        swg += weight[j] * lags[j].gamma, swfg += weight[j] * f[j] * lags[j].gamma;
    }
    auto misfit = [&](double c0, double c) {
        double s = 0;
        for (std::size_t j = 0; j < lags.size(); ++j) {
            double r = lags[j].gamma - c0 - c * f[j];
            s += weight[j] * r * r;
        }
        return s;
    };
    std::vector<LinearFit> candidates;
    double det = sw * swff - swf * swf;
    if (det > 1e-12 * sw * swff) {
        double c0 = (swg * swff - swf * swfg) / det;
        double c = (sw * swfg - swf * swg) / det;
        if (c0 >= 0 && c >= 0)
            candidates.push_back({c0, c, 0});
    }
    if (swff > 0)
        candidates.push_back({0.0, std::max(0.0, swfg / swff), 0});
    if (sw > 0)
        candidates.push_back({std::max(0.0, swg / sw), 0.0, 0});
    LinearFit best{0, 0, INFINITY};
    for (auto& c : candidates) {
        c.misfit = misfit(c.nugget, c.partialSill);
        if (c.misfit < best.misfit)
            best = c;
    }
    return best;
}

Variogram fitModel(std::span<const VariogramLag> lags, std::span<const double> weight,
                   VariogramModel model, double maxDistM) {
    double first = lags.front().meanDistM > 0 ? lags.front().meanDistM : maxDistM * 1e-3;
    double lo = std::log(first * 0.05), hi = std::log(std::max(maxDistM, first) * 4.0);
    auto eval = [&](double logRange) { return fitLinear(lags, weight, model, std::exp(logRange)); };
    constexpr int kSteps = 100;
    int bestStep = 0;
    double bestMisfit = INFINITY;
    for (int s = 0; s <= kSteps; ++s) {
        double m = eval(lo + (hi - lo) * s / kSteps).misfit;
        if (m < bestMisfit)
            bestMisfit = m, bestStep = s;
    }
    // Golden-section refinement between the neighbours of the best grid step.
    double a = lo + (hi - lo) * std::max(0, bestStep - 1) / kSteps;
    double b = lo + (hi - lo) * std::min(kSteps, bestStep + 1) / kSteps;
    const double g = (std::sqrt(5.0) - 1.0) / 2.0;
    double x1 = b - g * (b - a), x2 = a + g * (b - a);
    double f1 = eval(x1).misfit, f2 = eval(x2).misfit;
    for (int it = 0; it < 40; ++it) {
        if (f1 < f2) {
            b = x2, x2 = x1, f2 = f1, x1 = b - g * (b - a), f1 = eval(x1).misfit;
        } else {
            a = x1, x1 = x2, f1 = f2, x2 = a + g * (b - a), f2 = eval(x2).misfit;
        }
    }
    double logRange = 0.5 * (a + b);
    auto fit = eval(logRange);
    if (fit.misfit > bestMisfit) { // the grid point was better (flat or multimodal misfit)
        logRange = lo + (hi - lo) * bestStep / kSteps;
        fit = eval(logRange);
    }
    return {model, fit.nugget, fit.partialSill, std::exp(logRange), fit.misfit, false};
}
} // namespace

double Variogram::operator()(double hM) const {
    if (hM <= 0.0)
        return 0.0;
    return nugget + partialSill * shape(model, hM, rangeM);
}

double Variogram::covariance(double hM) const { return sill() - (*this)(hM); }

std::vector<VariogramLag> experimentalVariogram(std::span<const Point2> points,
                                                std::span<const double> values,
                                                const VariogramOptions& options) {
    if (points.size() != values.size())
        throw ValueError("variogram: " + std::to_string(points.size()) + " points but " +
                         std::to_string(values.size()) + " values");
    std::vector<std::uint32_t> pick(points.size());
    std::iota(pick.begin(), pick.end(), 0u);
    if (pick.size() > options.maxPoints) {
        // Seeded Fisher-Yates on raw generator output, so every platform picks the same points.
        std::mt19937_64 rng(20240611);
        for (std::size_t i = pick.size() - 1; i > 0; --i)
            std::swap(pick[i], pick[rng() % (i + 1)]);
        pick.resize(options.maxPoints);
    }
    if (pick.size() < 2 || options.lags == 0)
        return {};
    double minX = INFINITY, maxX = -INFINITY, minY = INFINITY, maxY = -INFINITY;
    for (auto p : pick) {
        minX = std::min(minX, points[p].x), maxX = std::max(maxX, points[p].x);
        minY = std::min(minY, points[p].y), maxY = std::max(maxY, points[p].y);
    }
    double cutoff = 0.5 * std::hypot(maxX - minX, maxY - minY);
    if (!(cutoff > 0.0))
        return {};
    double width = cutoff / options.lags;
    std::vector<double> sumD(options.lags), sumG(options.lags);
    std::vector<std::uint64_t> count(options.lags);
    for (std::size_t a = 0; a < pick.size(); ++a)
        for (std::size_t b = a + 1; b < pick.size(); ++b) {
            const auto &p = points[pick[a]], &q = points[pick[b]];
            double h = std::hypot(p.x - q.x, p.y - q.y);
            if (h >= cutoff)
                continue;
            auto bin = std::min<std::size_t>(options.lags - 1, std::size_t(h / width));
            double d = values[pick[a]] - values[pick[b]];
            sumD[bin] += h, sumG[bin] += 0.5 * d * d, ++count[bin];
        }
    std::vector<VariogramLag> lags;
    for (std::size_t j = 0; j < options.lags; ++j)
        if (count[j] > 0)
            lags.push_back({sumD[j] / double(count[j]), sumG[j] / double(count[j]), count[j]});
    return lags;
}

Variogram fitVariogram(std::span<const VariogramLag> lags, VariogramModel model,
                       double dataVariance, double maxDistM) {
    if (lags.size() < 3 || !(maxDistM > 0.0)) {
        double sill = dataVariance > 0.0 ? dataVariance : 1.0;
        double range = maxDistM > 0.0 ? 0.5 * maxDistM : 1.0;
        return {VariogramModel::Exponential, 0.0, sill, range, 0.0, true};
    }
    std::vector<double> weight(lags.size());
    // N_j / h_j^2 trusts short, well-populated lags most: they matter most for kriging.
    double floorM = 1e-6 * maxDistM;
    for (std::size_t j = 0; j < lags.size(); ++j) {
        double h = std::max(lags[j].meanDistM, floorM);
        weight[j] = double(lags[j].pairs) / (h * h);
    }
    if (model != VariogramModel::Auto)
        return fitModel(lags, weight, model, maxDistM);
    auto s = fitModel(lags, weight, VariogramModel::Spherical, maxDistM);
    auto e = fitModel(lags, weight, VariogramModel::Exponential, maxDistM);
    return s.misfit < e.misfit ? s : e;
}

Variogram fitVariogram(std::span<const Point2> points, std::span<const double> values,
                       const VariogramOptions& options) {
    auto lags = experimentalVariogram(points, values, options);
    double mean = 0.0;
    for (double v : values)
        mean += v;
    double count = double(std::max<std::size_t>(values.size(), 1));
    mean /= count;
    double var = 0.0;
    for (double v : values)
        var += (v - mean) * (v - mean);
    var /= count;
    double minX = INFINITY, maxX = -INFINITY, minY = INFINITY, maxY = -INFINITY;
    for (const auto& p : points) {
        minX = std::min(minX, p.x), maxX = std::max(maxX, p.x);
        minY = std::min(minY, p.y), maxY = std::max(maxY, p.y);
    }
    double maxDist = points.empty() ? 0.0 : std::hypot(maxX - minX, maxY - minY);
    return fitVariogram(lags, options.model, var, maxDist);
}

} // namespace strata::model
