#include "InterpolationData.hpp"

#include <chrono>
#include <cmath>
#include <filesystem>
#include <map>
#include <memory>
#include <random>

namespace strata::bench {

using Clock = std::chrono::steady_clock;

double ScatterCase::truth(double x, double y) {
    return 40.0 + 15.0 * std::sin(x / 900.0) * std::cos(y / 1300.0) + 0.002 * x - 0.001 * y +
           3.0 * std::sin((x + y) / 450.0);
}

const ScatterCase& scatterCase(std::size_t n) {
    static std::map<std::size_t, std::unique_ptr<ScatterCase>> cache;
    auto& slot = cache[n];
    if (slot)
        return *slot;
    slot = std::make_unique<ScatterCase>();
    auto& c = *slot;
    c.grid = Grid2D{430000.0, 9100000.0, 20.0, 20.0, 250, 250, "EPSG:32725"};
    std::mt19937_64 rng(4242);
    std::uniform_real_distribution<double> u(0.0, 5000.0);
    for (std::size_t k = 0; k < n; ++k) {
        double xr = u(rng), yr = u(rng);
        c.x.push_back(c.grid.x0 + xr);
        c.y.push_back(c.grid.y0 + yr);
        c.rel.push_back({c.x.back() - c.grid.x0, c.y.back() - c.grid.y0});
        c.z.push_back(ScatterCase::truth(c.rel.back().x, c.rel.back().y));
    }
    return c;
}

model::InterpolatorOptions benchOptions(model::InterpolatorKind kind) {
    model::InterpolatorOptions o;
    o.kind = kind;
    return o;
}

GridRun gridValues(const ScatterCase& c, model::InterpolatorKind kind) {
    auto t0 = Clock::now();
    model::ScatterInterpolator s(c.rel, c.z, benchOptions(kind));
    const auto& g = c.grid;
    std::vector<double> out(g.cellCount());
    auto n = std::int64_t(g.cellCount());
#pragma omp parallel for schedule(dynamic, 512)
    for (std::int64_t k = 0; k < n; ++k) {
        auto ij = g.cellIndex(std::uint64_t(k));
        out[std::size_t(k)] = s.predict((ij.i + 0.5) * g.dx, (ij.j + 0.5) * g.dy);
    }
    return {std::move(out), std::chrono::duration<double>(Clock::now() - t0).count()};
}

ErrorTime gridError(const ScatterCase& c, const std::vector<double>& values) {
    ErrorTime e;
    double sum2 = 0.0;
    for (std::uint64_t k = 0; k < c.grid.cellCount(); ++k) {
        auto ij = c.grid.cellIndex(k);
        double d =
            values[k] - ScatterCase::truth((ij.i + 0.5) * c.grid.dx, (ij.j + 0.5) * c.grid.dy);
        sum2 += d * d;
        e.maxM = std::max(e.maxM, std::abs(d));
    }
    e.rmseM = std::sqrt(sum2 / double(c.grid.cellCount()));
    return e;
}

ErrorTime leaveOneOut(const ScatterCase& c, model::InterpolatorKind kind) {
    auto t0 = Clock::now();
    model::ScatterInterpolator s(c.rel, c.z, benchOptions(kind));
    std::vector<double> err(c.rel.size());
    auto n = std::int64_t(c.rel.size());
#pragma omp parallel for schedule(dynamic, 16)
    for (std::int64_t k = 0; k < n; ++k) {
        auto i = std::size_t(k);
        err[i] = s.predictExcluding(c.rel[i].x, c.rel[i].y, std::uint32_t(i)) - c.z[i];
    }
    ErrorTime e;
    e.seconds = std::chrono::duration<double>(Clock::now() - t0).count();
    double sum2 = 0.0;
    for (double d : err)
        sum2 += d * d, e.maxM = std::max(e.maxM, std::abs(d));
    e.rmseM = std::sqrt(sum2 / double(err.size()));
    return e;
}

std::string realDataDir() {
    std::string dir = STRATA_REAL_DATA_DIR "/ags4_london_east_india_dock";
    return std::filesystem::exists(dir + "/collars.csv") ? dir : std::string();
}

} // namespace strata::bench
