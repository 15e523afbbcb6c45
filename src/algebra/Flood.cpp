// Flooding / drainage simulation (thesis 4.5.2, figure 4.4) on the ground surface of stacks.

#include "strata/algebra/Flood.hpp"

#include "strata/algebra/MaterialRef.hpp"
#include "strata/core/StackBuilder.hpp"
#include "strata/util/Error.hpp"

#include <omp.h>

#include <algorithm>
#include <cctype>
#include <chrono>
#include <cmath>
#include <limits>
#include <sstream>

namespace strata::algebra {

namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

/// Where each stack's ground is and what water already lies on it.
struct Surface {
    std::vector<double> ground; // top of the highest ground interval, m above base; NaN = none
    std::vector<std::int64_t> groundTop; // index of that interval, -1 = none
    std::vector<std::int64_t> waterEnd;  // one past the last old water interval on the ground
    std::vector<double> oldWater;        // depth of that water, m
};

bool isAirName(const std::string& name) {
    if (name.size() != 3)
        return false;
    return std::tolower(static_cast<unsigned char>(name[0])) == 'a' &&
           std::tolower(static_cast<unsigned char>(name[1])) == 'i' &&
           std::tolower(static_cast<unsigned char>(name[2])) == 'r';
}

std::vector<char> groundMask(const MaterialTable& table, const FloodOptions& o, MaterialId water) {
    std::vector<char> mask(table.size(), 0);
    if (o.ground.empty()) {
        for (std::size_t m = 1; m < table.size(); ++m)
            mask[m] = m != water && !isAirName(table.at(MaterialId(m)).name);
    } else {
        for (const auto& ref : o.ground) {
            const MaterialId m = resolveMaterial(table, ref);
            if (m == kUnknownMaterial || m == water)
                throw ValueError("The flood ground material \"" + ref +
                                 "\" is the unknown or the water material; name a solid one.");
            mask[m] = 1;
        }
    }
    return mask;
}

Surface findSurface(const StackGrid& grid, const std::vector<char>& isGround, MaterialId water,
                    unsigned threads) {
    const auto cells = std::int64_t(grid.cellCount());
    Surface s{std::vector<double>(std::size_t(cells), kNaN),
              std::vector<std::int64_t>(std::size_t(cells), -1),
              std::vector<std::int64_t>(std::size_t(cells), -1),
              std::vector<double>(std::size_t(cells), 0.0)};
#pragma omp parallel for schedule(static) num_threads(threads) if (cells > 4096)
    for (std::int64_t c = 0; c < cells; ++c) {
        const StackView v = grid.stack(std::uint64_t(c));
        std::int64_t k = std::int64_t(v.size()) - 1;
        while (k >= 0 && !isGround[v.material[std::size_t(k)]])
            --k;
        if (k < 0)
            continue;
        const auto i = std::size_t(c);
        s.groundTop[i] = k;
        s.ground[i] = double(v.top[std::size_t(k)]);
        std::size_t e = std::size_t(k) + 1;
        while (e < v.size() && v.material[e] == water)
            ++e;
        s.waterEnd[i] = std::int64_t(e);
        if (e > std::size_t(k) + 1)
            s.oldWater[i] = double(v.top[e - 1]) - s.ground[i];
    }
    return s;
}

void checkDepth(double d, const char* what) {
    if (!(std::isfinite(d) && d >= 0.0)) {
        std::ostringstream msg;
        msg << "The flood " << what << " is " << d << " m; give a finite depth of 0 m or more.";
        throw ValueError(msg.str());
    }
}

/// Build the flooded stacks: below the ground as it was, water up to ground + depth, the old
/// water's place above that unknown, everything above as it was.
StackGrid buildFlooded(const StackGrid& grid, const MaterialTable& materials, MaterialId water,
                       const Surface& s, const std::vector<double>& depth, unsigned threads) {
    StackBuildSpec spec = specLike(grid);
    spec.materials = materials;
    spec.threads = threads;
    const auto& props = grid.properties();
    const std::vector<float> none(props.size(), std::numeric_limits<float>::quiet_NaN());
    return buildStackGrid(spec, [&](std::uint64_t c, StackSink& sink) {
        if (spec.cellFlags)
            sink.setFlags(grid.cellFlags()[c]);
        const StackView v = grid.stack(c);
        const std::uint64_t base = grid.offsets()[c];
        std::vector<float> vals(props.size());
        auto push = [&](std::size_t q, MaterialId m, float top) {
            for (std::size_t p = 0; p < props.size(); ++p)
                vals[p] = props[p].values[base + q];
            sink.push(m, top, vals);
        };
        const auto kg = s.groundTop[c];
        if (kg < 0) {
            for (std::size_t q = 0; q < v.size(); ++q)
                push(q, v.material[q], v.top[q]);
            return;
        }
        for (std::size_t q = 0; q <= std::size_t(kg); ++q)
            push(q, v.material[q], v.top[q]);
        const float waterTop = float(s.ground[c] + depth[c]);
        sink.push(water, std::max(waterTop, v.top[std::size_t(kg)]), none);
        for (std::size_t q = std::size_t(kg) + 1; q < v.size(); ++q) {
            if (v.top[q] <= sink.currentTop())
                continue;
            if (std::int64_t(q) < s.waterEnd[c])
                sink.push(kUnknownMaterial, v.top[q], none);
            else
                push(q, v.material[q], v.top[q]);
        }
    });
}

} // namespace

FloodResult flood(const StackGrid& grid, const FloodOptions& options) {
    using Clock = std::chrono::steady_clock;
    const auto t0 = Clock::now();
    checkDepth(options.rainM, "rain");
    if (!(std::isfinite(options.toleranceM) && options.toleranceM >= 0.0)) {
        std::ostringstream msg;
        msg << "The flood tolerance is " << options.toleranceM
            << " m; give a finite tolerance of 0 m or more (e.g. 0.0001).";
        throw ValueError(msg.str());
    }
    const std::uint64_t cells = grid.cellCount();
    if (!options.depthM.empty() && options.depthM.size() != cells) {
        std::ostringstream msg;
        msg << "The flood initial depths hold " << options.depthM.size()
            << " values but the grid has " << cells << " cells; give one depth per cell or none.";
        throw ValueError(msg.str());
    }
    for (double d : options.depthM)
        checkDepth(d, "initial depth");
    const unsigned threads =
        options.threads ? options.threads : unsigned(std::max(1, omp_get_max_threads()));

    MaterialTable materials = grid.materials();
    const MaterialId water = findOrAddMaterial(materials, options.water);
    if (water == kUnknownMaterial)
        throw ValueError(
            "The flood water material cannot be \"unknown\"; name it, e.g. \"water\".");
    const std::vector<char> isGround = groundMask(materials, options, water);
    const Surface surf = findSurface(grid, isGround, water, threads);

    const Grid2D& g = grid.grid();
    const double area = g.dx * g.dy;
    std::vector<double> w(cells, 0.0), next(cells, 0.0), scale(cells, 0.0), out(cells, 0.0);
    for (std::uint64_t c = 0; c < cells; ++c)
        if (!std::isnan(surf.ground[c]))
            w[c] = surf.oldWater[c] + options.rainM +
                   (options.depthM.empty() ? 0.0 : options.depthM[c]);

    FloodResult r;
    for (std::uint64_t c = 0; c < cells; ++c)
        r.volumeBeforeM3 += w[c] * area;

    const int nn = options.neighbours == FloodNeighbours::Eight ? 8 : 4;
    static constexpr int kDi[8] = {-1, 1, 0, 0, -1, 1, -1, 1};
    static constexpr int kDj[8] = {0, 0, -1, 1, -1, -1, 1, 1};
    const double inv = 1.0 / double(nn + 1);
    const bool open = options.boundary == FloodBoundary::Open;
    const std::int64_t nx = g.nx, ny = g.ny;
    const auto& ground = surf.ground;
    std::int64_t offset[8];
    for (int d = 0; d < 8; ++d)
        offset[d] = kDi[d] + nx * kDj[d];
    // Head of every cell, NaN for a cell without ground: a NaN neighbour is the boundary.
    std::vector<double> head(cells);
    // Is neighbour d of (i, j) inside the grid?
    auto inside = [&](std::int64_t i, std::int64_t j, int d) {
        const std::int64_t a = i + kDi[d], b = j + kDj[d];
        return a >= 0 && b >= 0 && a < nx && b < ny;
    };
    const std::uint32_t every = std::max<std::uint32_t>(1, options.reportEvery);
    // Two short passes per iteration: below this many cells, waking threads costs more.
    const bool par = cells > 16384;

    for (std::uint32_t it = 1; it <= options.maxIterations; ++it) {
#pragma omp parallel for schedule(static) num_threads(threads) if (par)
        for (std::int64_t c = 0; c < std::int64_t(cells); ++c)
            head[std::size_t(c)] = ground[std::size_t(c)] + w[std::size_t(c)];
            // Pass 1: the share of its planned outflow each cell can afford.
#pragma omp parallel for schedule(static) num_threads(threads) if (par)
        for (std::int64_t j = 0; j < ny; ++j)
            for (std::int64_t i = 0; i < nx; ++i) {
                const auto u = std::size_t(i + nx * j);
                const double h = head[u];
                if (std::isnan(h) || !(w[u] > 0.0)) {
                    scale[u] = 0.0;
                    continue;
                }
                double planned = 0.0;
                for (int d = 0; d < nn; ++d) {
                    const double hn =
                        inside(i, j, d) ? head[std::size_t(std::int64_t(u) + offset[d])] : kNaN;
                    if (std::isnan(hn)) {
                        if (open)
                            planned += w[u] * inv;
                    } else if (h > hn) {
                        planned += (h - hn) * inv;
                    }
                }
                scale[u] = planned > w[u] ? w[u] / planned : 1.0;
            }
        // Pass 2: each cell gathers its own outflow and inflow (same expressions both sides of
        // a pair, so what leaves one cell is exactly what reaches the other).
        double residual = 0.0;
#pragma omp parallel for schedule(static) num_threads(threads) if (par) reduction(max : residual)
        for (std::int64_t j = 0; j < ny; ++j)
            for (std::int64_t i = 0; i < nx; ++i) {
                const auto u = std::size_t(i + nx * j);
                const double h = head[u];
                if (std::isnan(h)) {
                    next[u] = 0.0;
                    continue;
                }
                double delta = 0.0;
                for (int d = 0; d < nn; ++d) {
                    const auto v = std::size_t(std::int64_t(u) + offset[d]);
                    const double hn = inside(i, j, d) ? head[v] : kNaN;
                    if (std::isnan(hn)) {
                        if (open) {
                            const double f = scale[u] * (w[u] * inv);
                            delta -= f;
                            out[u] += f;
                            residual = std::max(residual, f);
                        }
                    } else if (h > hn) {
                        const double f = scale[u] * ((h - hn) * inv);
                        delta -= f;
                        residual = std::max(residual, f);
                    } else if (hn > h) {
                        delta += scale[v] * ((hn - h) * inv);
                    }
                }
                // A cell that sends all it holds ends at exactly zero, not a rounding residue.
                next[u] =
                    scale[u] < 1.0 && delta < 0.0 ? std::max(0.0, w[u] + delta) : w[u] + delta;
            }
        w.swap(next);
        r.iterations = it;
        r.converged = residual < options.toleranceM;
        if (it % every == 0 || r.converged || it == options.maxIterations)
            r.history.push_back(
                {it, residual, std::chrono::duration<double>(Clock::now() - t0).count()});
        if (r.converged)
            break;
    }

    for (std::uint64_t c = 0; c < cells; ++c) {
        r.volumeAfterM3 += w[c] * area;
        r.outflowM3 += out[c] * area;
    }
    r.depth.grid = g;
    r.depth.name = "water depth";
    r.depth.unit = "m";
    r.depth.values.resize(cells);
    for (std::uint64_t c = 0; c < cells; ++c)
        r.depth.values[c] = std::isnan(ground[c]) ? kNaN : w[c];
    r.grid = buildFlooded(grid, materials, water, surf, w, threads);
    return r;
}

} // namespace strata::algebra
