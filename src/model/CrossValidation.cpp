#include "strata/model/CrossValidation.hpp"

#include "LayerData.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>

namespace strata::model {

namespace {
using Clock = std::chrono::steady_clock;

double secondsSince(Clock::time_point t0) {
    return std::chrono::duration<double>(Clock::now() - t0).count();
}

// Leave-one-out predictions of a variable at its own holes, written to out[hole].
void leaveOneOut(const detail::VariableData& v, const InterpolatorOptions& io,
                 std::vector<double>& out) {
    ScatterInterpolator s(v.points, v.values, io);
    auto n = std::int64_t(v.points.size());
    // Small sets run serially: waking threads costs more than a few hundred folds.
#pragma omp parallel for schedule(dynamic, 16) if (n >= 256)
    for (std::int64_t i = 0; i < n; ++i) {
        const auto& p = v.points[std::size_t(i)];
        out[v.hole[std::size_t(i)]] = s.predictExcluding(p.x, p.y, std::uint32_t(i));
    }
}

struct ErrorSum {
    std::size_t count = 0;
    double sum2 = 0.0, max = 0.0;
    void add(double err) {
        ++count;
        sum2 += err * err;
        max = std::max(max, std::abs(err));
    }
};

std::vector<CrossValidationRecord> crossValidateKind(const detail::PreparedData& d,
                                                     const LayerCakeOptions& options,
                                                     InterpolatorKind kind) {
    auto io = options.interpolator;
    io.kind = kind;
    auto n = d.holes.size();
    auto K = d.cakeUnits;
    std::vector<double> top(n, NAN);
    std::vector<double> seconds(K, 0.0);
    auto t0 = Clock::now();
    auto topVar = detail::topData(d);
    if (options.topSurface) {
        for (std::size_t h = 0; h < n; ++h)
            top[h] = options.topSurface(d.holes[h].hole->x, d.holes[h].hole->y);
        // Where the surface has no value the build falls back to the collars; so does this.
        if (std::any_of(top.begin(), top.end(), [](double v) { return !std::isfinite(v); })) {
            std::vector<double> loo(n, NAN);
            leaveOneOut(topVar, io, loo);
            for (std::size_t h = 0; h < n; ++h)
                if (!std::isfinite(top[h]))
                    top[h] = loo[h];
        }
    } else {
        leaveOneOut(topVar, io, top);
    }
    seconds[0] = secondsSince(t0);
    // unit[k][h]: LOO prediction of unit k's thickness or depth at hole h (where known).
    std::vector<std::vector<double>> unit(K, std::vector<double>(n, NAN));
    std::vector<bool> usable(K, false);
    for (std::size_t k = 0; k + 1 < K; ++k) {
        auto t1 = Clock::now();
        auto v = detail::horizonData(d, k, options.method);
        if (!v.points.empty() && !v.isLowerBound) {
            leaveOneOut(v, io, unit[k]);
            usable[k] = true;
        }
        seconds[k + 1] = secondsSince(t1);
    }
    std::vector<ErrorSum> err(K);
    for (std::size_t h = 0; h < n; ++h) {
        const auto& p = d.holes[h];
        if (!std::isfinite(top[h]))
            continue;
        double top0 = std::max(top[h], d.zBase);
        err[0].add(top0 - p.hole->collarZ);
        double depth = 0.0;
        for (std::size_t k = 0; k + 1 < K && p.picks.isKnown(k) && usable[k]; ++k) {
            if (!std::isfinite(unit[k][h]))
                break;
            depth = detail::stepDown(options.method, depth, unit[k][h]);
            double e = std::max(d.zBase, top0 - depth);
            err[k + 1].add(e - (p.hole->collarZ - p.picks.baseDepthM(k)));
        }
    }
    std::vector<CrossValidationRecord> out;
    for (std::size_t k = 0; k < K; ++k) {
        if (err[k].count < 2)
            continue;
        out.push_back({std::string(interpolatorName(kind)),
                       k == 0 ? "top" : "base:" + d.column.units[k - 1], err[k].count,
                       std::sqrt(err[k].sum2 / double(err[k].count)), err[k].max, seconds[k]});
    }
    return out;
}
} // namespace

std::vector<CrossValidationRecord> crossValidate(const field::BoreholeSet& set,
                                                 const LayerCakeOptions& options,
                                                 std::span<const InterpolatorKind> kinds) {
    auto d = detail::prepare(set, options);
    std::vector<CrossValidationRecord> out;
    for (auto kind : kinds) {
        auto r = crossValidateKind(d, options, kind);
        out.insert(out.end(), r.begin(), r.end());
    }
    return out;
}

} // namespace strata::model
