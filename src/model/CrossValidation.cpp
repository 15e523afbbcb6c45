#include "strata/model/CrossValidation.hpp"

#include "LayerData.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <span>
#include <vector>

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
    double rmse() const { return count ? std::sqrt(sum2 / double(count)) : NAN; }
};

// The kinds tried for a variable of `points` points: the one asked for, or (auto) those of
// autoCandidates, simplest first so that a strict comparison leaves ties with the kind tried
// first.
std::vector<InterpolatorKind> candidates(InterpolatorKind kind, std::size_t points) {
    if (kind == InterpolatorKind::Auto)
        return autoCandidates(points);
    return {kind};
}

// The formulations tried for a unit's base: options.method, or (auto) all three, the given one
// first so that ties stay with it.
std::vector<HorizonMethod> methodCandidates(const LayerCakeOptions& options) {
    auto m = options.method;
    if (options.interpolator.kind != InterpolatorKind::Auto)
        return {m};
    std::vector<HorizonMethod> out{m};
    for (auto other : {HorizonMethod::Thickness, HorizonMethod::Depth, HorizonMethod::Elevation})
        if (other != m)
            out.push_back(other);
    return out;
}

// The top surface (options.topSurface) at every hole, NaN where it has none or there is none;
// read once, serially: the callback need not be thread-safe.
std::vector<double> surfaceAtHoles(const detail::PreparedData& d, const LayerCakeOptions& options) {
    std::vector<double> surface(d.holes.size(), NAN);
    if (options.topSurface)
        for (std::size_t h = 0; h < d.holes.size(); ++h)
            surface[h] = options.topSurface(d.holes[h].hole->x, d.holes[h].hole->y);
    return surface;
}

// True if `e` beats `best` (none yet = nullptr): a lower RMSE, strictly.
bool beats(const ErrorSum& e, const ErrorSum* best) { return !best || e.rmse() < best->rmse(); }

// LOOCV of every horizon, each variable interpolated with options.interpolator.kind and
// options.method, or (auto) greedily top-down with the kind and method (thickness, depth or
// elevation of the unit's base) that give its horizon the lowest LOOCV RMSE given the choices
// above; the stacking (clamps included) is exactly buildLayerCake's. `surface` is
// surfaceAtHoles(d, options).
detail::KindChoice evaluate(const detail::PreparedData& d, const LayerCakeOptions& options,
                            const std::vector<double>& surface, std::vector<ErrorSum>* errors) {
    auto kind = options.interpolator.kind;
    auto io = options.interpolator;
    auto n = d.holes.size();
    auto K = d.cakeUnits;
    detail::KindChoice out;
    out.kinds.assign(K, candidates(kind, 0).front());
    out.methods.assign(K, options.method);
    out.seconds.assign(K, 0.0);
    std::vector<ErrorSum> err(K);
    auto t0 = Clock::now();
    auto topVar = detail::topData(d);
    auto topKinds = candidates(kind, topVar.points.size());
    InterpolatorKind topChoice{};
    if (options.topSurface) {
        // The surface is what the horizons are compared with, whatever the kind; the collar
        // interpolation only fills its holes, so auto picks it by its own LOOCV.
        if (kind == InterpolatorKind::Auto) {
            topChoice = chooseInterpolator(topVar.points, topVar.values, io);
            topKinds = {topChoice};
        }
    }
    // top0[h]: the surface elevation predicted at hole h, NaN where there is none.
    std::vector<double> top0(n, NAN);
    for (auto c : topKinds) {
        auto top = surface;
        if (std::any_of(top.begin(), top.end(), [](double v) { return !std::isfinite(v); })) {
            // Where the surface has no value the build falls back to the collars; so does this.
            std::vector<double> loo(n, NAN);
            io.kind = c;
            leaveOneOut(topVar, io, loo);
            for (std::size_t h = 0; h < n; ++h)
                if (!std::isfinite(top[h]))
                    top[h] = loo[h];
        }
        ErrorSum e;
        for (std::size_t h = 0; h < n; ++h)
            if (std::isfinite(top[h]))
                e.add(std::max(top[h], d.zBase) - d.holes[h].hole->collarZ);
        if (beats(e, c == topKinds.front() ? nullptr : &err[0])) {
            out.kinds[0] = c, err[0] = e;
            for (std::size_t h = 0; h < n; ++h)
                top0[h] = std::isfinite(top[h]) ? std::max(top[h], d.zBase) : NAN;
        }
    }
    out.seconds[0] = secondsSince(t0);
    // depth[h]: predicted depth of the base of the unit above at hole h, metres below top0.
    std::vector<double> depth(n, 0.0), pred(n), bestPred(n);
    std::vector<bool> alive(n);
    for (std::size_t h = 0; h < n; ++h)
        alive[h] = std::isfinite(top0[h]);
    for (std::size_t k = 0; k + 1 < K; ++k) {
        auto t1 = Clock::now();
        auto v = detail::horizonData(d, k, options.method);
        if (v.isLowerBound && kind == InterpolatorKind::Auto) // no horizon to judge by
            out.kinds[k + 1] = chooseInterpolator(v.points, v.values, io);
        if (v.points.empty() || v.isLowerBound) { // no hole knows this horizon
            out.seconds[k + 1] = secondsSince(t1);
            continue;
        }
        bool first = true;
        for (auto m : methodCandidates(options)) {
            if (m != options.method) // the same holes, other values
                v = detail::horizonData(d, k, m);
            for (auto c : candidates(kind, v.points.size())) {
                std::fill(pred.begin(), pred.end(), NAN);
                io.kind = c;
                leaveOneOut(v, io, pred);
                ErrorSum e;
                for (std::size_t h = 0; h < n; ++h) {
                    const auto& p = d.holes[h];
                    if (!alive[h] || !p.picks.isKnown(k) || !std::isfinite(pred[h]))
                        continue;
                    double z = std::max(d.zBase,
                                        top0[h] - detail::stepDown(m, depth[h], pred[h], top0[h]));
                    e.add(z - (p.hole->collarZ - p.picks.baseDepthM(k)));
                }
                if (beats(e, first ? nullptr : &err[k + 1])) {
                    out.kinds[k + 1] = c, out.methods[k + 1] = m, err[k + 1] = e;
                    bestPred.swap(pred);
                }
                first = false;
            }
        }
        // Holes that do not know unit k know no deeper horizon: their chain ends here.
        for (std::size_t h = 0; h < n; ++h) {
            if (!alive[h] || !d.holes[h].picks.isKnown(k) || !std::isfinite(bestPred[h]))
                alive[h] = false;
            else
                depth[h] = detail::stepDown(out.methods[k + 1], depth[h], bestPred[h], top0[h]);
        }
        out.seconds[k + 1] = secondsSince(t1);
    }
    if (errors)
        *errors = std::move(err);
    return out;
}

// The horizon errors at hole h of a model whose every choice (kind and method per variable) and
// fit was made without it: errors[k] for horizon k, NaN where it is not known or not predicted.
// `surface` is surfaceAtHoles(d, options).
std::vector<double> heldOutErrors(const detail::PreparedData& d, const LayerCakeOptions& options,
                                  const std::vector<double>& surface, std::size_t h) {
    auto K = d.cakeUnits;
    std::vector<double> out(K, NAN);
    auto r = d;
    r.holes.erase(r.holes.begin() + std::ptrdiff_t(h));
    auto rest = surface;
    rest.erase(rest.begin() + std::ptrdiff_t(h));
    auto choice = evaluate(r, options, rest, nullptr);
    const auto& p = d.holes[h];
    auto io = options.interpolator;
    auto predict = [&](const detail::VariableData& v, InterpolatorKind kind) {
        io.kind = kind;
        return ScatterInterpolator(v.points, v.values, io).predict(p.rel.x, p.rel.y);
    };
    double top0 = surface[h];
    if (!std::isfinite(top0)) {
        auto v = detail::topData(r);
        if (v.points.empty())
            return out;
        top0 = predict(v, choice.kinds[0]);
    }
    top0 = std::max(top0, d.zBase);
    out[0] = top0 - p.hole->collarZ;
    double depth = 0.0;
    for (std::size_t k = 0; k + 1 < K && p.picks.isKnown(k); ++k) {
        auto v = detail::horizonData(r, k, choice.methods[k + 1]);
        if (v.points.empty() || v.isLowerBound) // only this hole knows the horizon
            break;
        depth =
            detail::stepDown(choice.methods[k + 1], depth, predict(v, choice.kinds[k + 1]), top0);
        double z = std::max(d.zBase, top0 - depth);
        out[k + 1] = z - (p.hole->collarZ - p.picks.baseDepthM(k));
    }
    return out;
}

// Nested LOOCV of auto: heldOutErrors at every hole, in parallel over the holes.
std::vector<ErrorSum> nestedErrors(const detail::PreparedData& d, const LayerCakeOptions& options,
                                   const std::vector<double>& surface) {
    auto n = d.holes.size();
    std::vector<std::vector<double>> errors(n);
#pragma omp parallel for schedule(dynamic, 1) if (n >= 8)
    for (std::int64_t h = 0; h < std::int64_t(n); ++h)
        errors[std::size_t(h)] = heldOutErrors(d, options, surface, std::size_t(h));
    std::vector<ErrorSum> out(d.cakeUnits);
    for (const auto& e : errors)
        for (std::size_t k = 0; k < e.size(); ++k)
            if (std::isfinite(e[k]))
                out[k].add(e[k]);
    return out;
}

std::vector<CrossValidationRecord> crossValidateKind(const detail::PreparedData& d,
                                                     const LayerCakeOptions& options,
                                                     const std::vector<double>& surface,
                                                     InterpolatorKind kind) {
    auto o = options;
    o.interpolator.kind = kind;
    std::vector<ErrorSum> err;
    auto choice = evaluate(d, o, surface, &err);
    std::vector<ErrorSum> nested;
    if (kind == InterpolatorKind::Auto && d.holes.size() <= kNestedMaxHoles)
        nested = nestedErrors(d, o, surface);
    std::vector<CrossValidationRecord> out;
    for (std::size_t k = 0; k < d.cakeUnits; ++k) {
        if (err[k].count < 2)
            continue;
        out.push_back({std::string(interpolatorName(kind)),
                       k == 0 ? "top" : "base:" + d.column.units[k - 1], err[k].count,
                       err[k].rmse(), err[k].max, choice.seconds[k],
                       std::string(interpolatorName(choice.kinds[k])),
                       k == 0 ? std::string() : std::string(horizonMethodName(choice.methods[k]))});
        if (!nested.empty() && nested[k].count > 0)
            out.back().nestedRmseM = nested[k].rmse(), out.back().nestedMaxM = nested[k].max;
    }
    return out;
}
} // namespace

detail::KindChoice detail::chooseKinds(const PreparedData& data, const LayerCakeOptions& options) {
    return evaluate(data, options, surfaceAtHoles(data, options), nullptr);
}

std::vector<CrossValidationRecord> crossValidate(const field::BoreholeSet& set,
                                                 const LayerCakeOptions& options,
                                                 std::span<const InterpolatorKind> kinds) {
    auto d = detail::prepare(set, options);
    auto surface = surfaceAtHoles(d, options);
    std::vector<CrossValidationRecord> out;
    for (auto kind : kinds) {
        auto r = crossValidateKind(d, options, surface, kind);
        out.insert(out.end(), r.begin(), r.end());
    }
    return out;
}

} // namespace strata::model
