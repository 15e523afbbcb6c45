// QuadStack construction (thesis 5.2.3): top-down subdivision by equal attribute sequence,
// bottom-up propagation of the intervals common to all children, then heightfields assigned
// top-down, each stored once at the highest node that needs it.

#include "strata/quadstack/QuadStack.hpp"

#include "strata/core/StackBuilder.hpp"
#include "strata/quadstack/GstackMatching.hpp"
#include "strata/util/Error.hpp"
#include "strata/util/Text.hpp"

#include <algorithm>
#include <array>
#include <chrono>
#include <cmath>
#include <string>
#include <vector>

namespace strata::quadstack {
namespace {

// A node during construction. Its sequence is complete (nothing removed yet); entries that an
// ancestor takes over are only marked, so indices from the parent stay valid.
struct Work {
    CellRect rect;
    std::uint32_t firstChild = 0;
    std::uint32_t childCount = 0;
    std::vector<Symbol> seq;
    // For an internal node, per entry and child: index in the child's sequence of the
    // interval whose top this entry's top is (-1: the base, height 0).
    std::vector<std::array<std::int32_t, kMaxSiblings>> top;
    std::vector<std::uint8_t> propagated;
    bool routing = false; // no interval common to the children: the node stores nothing
    std::vector<std::uint32_t> sharedHeightfield; // per entry: the parent's, or UINT32_MAX
};

// The grid with only materials (properties left out) in canonical form.
StackGrid materialsOnly(const StackGrid& in) {
    if (in.properties().empty() && in.isCanonical()) return in;
    StackBuildSpec spec;
    spec.grid = in.grid();
    spec.zBase = in.zBase();
    spec.materials = in.materials();
    spec.cellFlags = !in.cellFlags().empty();
    const auto flags = in.cellFlags();
    StackGrid out = buildStackGrid(spec, [&](std::uint64_t c, StackSink& sink) {
        auto s = in.stack(c);
        for (std::size_t k = 0; k < s.size(); ++k) sink.push(s.material[k], s.top[k]);
        if (!flags.empty()) sink.setFlags(flags[c]);
    });
    out.setVoxelSource(in.voxelSource());
    return out;
}

bool onGrid(float t, double step) {
    return float(double(std::llround(double(t) / step)) * step) == t;
}

double chooseStep(const StackGrid& g, const BuildOptions& o) {
    if (o.stepM > 0.0) return o.stepM;
    if (o.quantumM > 0.0) return o.quantumM;
    std::vector<double> candidates;
    if (g.voxelSource()) candidates.push_back(g.voxelSource()->dz);
    for (double c : {1.0, 0.5, 0.25, 0.1, 0.05, 0.01, 0.001}) candidates.push_back(c);
    const auto tops = g.tops();
    for (double c : candidates) {
        if (!(c > 0.0) || !std::isfinite(c)) continue;
        bool all = true;
#pragma omp parallel for reduction(&& : all) schedule(static)
        for (std::int64_t k = 0; k < std::int64_t(tops.size()); ++k)
            all = all && onGrid(tops[std::size_t(k)], c);
        if (all) return c;
    }
    return 0.0;
}

// The nearest multiple of q as a float; below float resolution at this height that float may
// miss the q/2 bound, and the top keeps its value.
float quantizeTop(float t, double q) {
    const float v = float(std::nearbyint(double(t) / q) * q);
    return std::fabs(double(v) - double(t)) <= q / 2 ? v : t;
}

std::uint64_t sequenceHash(std::span<const MaterialId> m) {
    std::uint64_t h = 1469598103934665603ull ^ m.size();
    for (auto v : m) h = (h ^ v) * 1099511628211ull;
    return h;
}

class Builder {
  public:
    Builder(const StackGrid& g, const BuildOptions& o) : m_grid(g), m_options(o) {}

    QuadStack run(BuildStats& stats) {
        const Grid2D& grid = m_grid.grid();
        if (grid.cellCount() == 0) {
            return QuadStack(grid, m_grid.zBase(), m_grid.materials(), {}, {}, {}, {},
                             HeightfieldPool(0.0, m_options.blockSize));
        }
        hashCells();
        m_work.push_back({});
        m_work[0].rect = {0, 0, grid.nx, grid.ny};
        subdivide(0);
        for (std::size_t n = m_work.size(); n-- > 0;) merge(std::uint32_t(n), stats);
        return assemble(stats);
    }

  private:
    void hashCells() {
        const auto n = std::int64_t(m_grid.cellCount());
        m_hash.resize(std::size_t(n));
#pragma omp parallel for schedule(static)
        for (std::int64_t c = 0; c < n; ++c)
            m_hash[std::size_t(c)] = sequenceHash(m_grid.stack(std::uint64_t(c)).material);
    }

    std::uint64_t cell(std::uint32_t i, std::uint32_t j) const {
        return i + std::uint64_t(m_grid.grid().nx) * j;
    }

    bool uniform(const CellRect& r) const {
        const auto first = cell(r.x0, r.y0);
        const auto h0 = m_hash[first];
        for (std::uint32_t j = r.y0; j < r.y0 + r.height; ++j)
            for (std::uint32_t i = r.x0; i < r.x0 + r.width; ++i)
                if (m_hash[cell(i, j)] != h0) return false;
        // Equal hashes: confirm, so that a collision can never merge different stacks.
        const auto a = m_grid.stack(first).material;
        for (std::uint32_t j = r.y0; j < r.y0 + r.height; ++j)
            for (std::uint32_t i = r.x0; i < r.x0 + r.width; ++i) {
                auto b = m_grid.stack(cell(i, j)).material;
                if (!std::equal(a.begin(), a.end(), b.begin(), b.end())) return false;
            }
        return true;
    }

    void subdivide(std::uint32_t n) {
        const CellRect r = m_work[n].rect;
        if (r.childCount() == 0 || uniform(r)) {
            auto s = m_grid.stack(cell(r.x0, r.y0)).material;
            m_work[n].seq.assign(s.begin(), s.end());
            return;
        }
        const auto first = std::uint32_t(m_work.size());
        const std::uint32_t count = r.childCount();
        m_work[n].firstChild = first;
        m_work[n].childCount = count;
        for (std::uint32_t c = 0; c < count; ++c) {
            m_work.push_back({});
            m_work.back().rect = r.child(c);
        }
        for (std::uint32_t c = 0; c < count; ++c) subdivide(first + c);
    }

    void merge(std::uint32_t n, BuildStats& stats) {
        Work& w = m_work[n];
        w.propagated.assign(w.seq.size(), 0);
        if (w.childCount == 0) {
            ++stats.leaves;
            return;
        }
        const std::uint32_t kc = w.childCount;
        std::array<std::span<const Symbol>, kMaxSiblings> seqs;
        for (std::uint32_t c = 0; c < kc; ++c) seqs[c] = m_work[w.firstChild + c].seq;
        CommonMapping m = matchGstacks(std::span(seqs.data(), kc));
        ++stats.matches;
        if (m.method == MatchMethod::Progressive) ++stats.heuristicMatches;
        auto childSize = [&](std::uint32_t c) {
            return std::int32_t(m_work[w.firstChild + c].seq.size());
        };
        if (m.size() == 0) {
            w.routing = true;
            w.seq = {kWildcard};
            std::array<std::int32_t, kMaxSiblings> t{};
            for (std::uint32_t c = 0; c < kc; ++c) t[c] = childSize(c) - 1;
            w.top = {t};
            w.propagated.assign(1, 0);
            return;
        }
        // Groups between matches become *-intervals; a group empty in every child is left out.
        std::array<std::int32_t, kMaxSiblings> below{};
        below.fill(-1);
        auto addGroup = [&](const std::array<std::int32_t, kMaxSiblings>& end) {
            bool any = false;
            std::array<std::int32_t, kMaxSiblings> t{};
            for (std::uint32_t c = 0; c < kc; ++c) {
                t[c] = end[c] - 1;
                any = any || t[c] > below[c];
            }
            if (!any) return;
            w.seq.push_back(kWildcard);
            w.top.push_back(t);
        };
        w.seq.clear();
        for (const auto& p : m.positions) {
            std::array<std::int32_t, kMaxSiblings> at{};
            for (std::uint32_t c = 0; c < kc; ++c) at[c] = std::int32_t(p[c]);
            addGroup(at);
            w.seq.push_back(seqs[0][p[0]]);
            w.top.push_back(at);
            for (std::uint32_t c = 0; c < kc; ++c)
                m_work[w.firstChild + c].propagated[p[c]] = 1;
            below = at;
            stats.propagated += kc;
        }
        std::array<std::int32_t, kMaxSiblings> end{};
        for (std::uint32_t c = 0; c < kc; ++c) end[c] = childSize(c);
        addGroup(end);
        stats.propagated -= m.size(); // one of the kc copies stays, in the parent
        w.propagated.assign(w.seq.size(), 0);
    }

    // Heights of entry k of node n (k = -1: the base) into `out`, a row-major rectangle
    // starting at cell (ox, oy) with `stride` columns.
    void fill(std::uint32_t n, std::int32_t k, float* out, std::uint32_t stride, std::uint32_t ox,
              std::uint32_t oy) const {
        const Work& w = m_work[n];
        const CellRect& r = w.rect;
        if (k < 0) {
            for (std::uint32_t j = 0; j < r.height; ++j)
                std::fill_n(out + std::size_t(r.y0 + j - oy) * stride + (r.x0 - ox), r.width, 0.0f);
            return;
        }
        if (w.childCount == 0) {
            for (std::uint32_t j = r.y0; j < r.y0 + r.height; ++j)
                for (std::uint32_t i = r.x0; i < r.x0 + r.width; ++i)
                    out[std::size_t(j - oy) * stride + (i - ox)] =
                        m_grid.stack(cell(i, j)).top[std::size_t(k)];
            return;
        }
        for (std::uint32_t c = 0; c < w.childCount; ++c)
            fill(w.firstChild + c, w.top[std::size_t(k)][c], out, stride, ox, oy);
    }

    QuadStack assemble(BuildStats& stats) {
        HeightfieldPool pool(chooseStep(m_grid, m_options), m_options.blockSize);
        std::vector<Node> nodes;
        std::vector<MaterialId> entryMaterial;
        std::vector<std::uint32_t> entryHeightfield, owner;
        nodes.reserve(m_work.size());
        std::vector<float> buffer;
        for (auto& w : m_work) w.sharedHeightfield.assign(w.seq.size(), UINT32_MAX);
        for (std::uint32_t n = 0; n < m_work.size(); ++n) {
            Work& w = m_work[n];
            const CellRect& r = w.rect;
            Node node;
            node.firstChild = w.firstChild;
            node.entryBegin = std::uint32_t(entryMaterial.size());
            if (!w.routing) {
                for (std::size_t e = 0; e < w.seq.size(); ++e) {
                    if (w.propagated[e]) continue;
                    std::uint32_t hf = w.sharedHeightfield[e];
                    if (hf == UINT32_MAX) {
                        buffer.resize(std::size_t(r.width) * r.height);
                        fill(n, std::int32_t(e), buffer.data(), r.width, r.x0, r.y0);
                        hf = pool.add(r.width, r.height, buffer);
                        owner.push_back(n);
                    }
                    entryMaterial.push_back(w.seq[e] == kWildcard ? kStar : MaterialId(w.seq[e]));
                    entryHeightfield.push_back(hf);
                    if (w.seq[e] == kWildcard) shareWithChildren(w, e, hf);
                }
            }
            node.entryCount = std::uint32_t(entryMaterial.size()) - node.entryBegin;
            nodes.push_back(node);
        }
        (void)stats;
        QuadStack qs(m_grid.grid(), m_grid.zBase(), m_grid.materials(), std::move(nodes),
                     std::move(entryMaterial), std::move(entryHeightfield), std::move(owner),
                     std::move(pool));
        qs.setCellFlags(std::vector<std::uint8_t>(m_grid.cellFlags().begin(),
                                                  m_grid.cellFlags().end()));
        qs.setVoxelSource(m_grid.voxelSource());
        return qs;
    }

    // A child's top interval of the group a *-interval stands for has the same heights on
    // the child's rectangle: it reads the parent's heightfield instead of storing its own.
    void shareWithChildren(const Work& w, std::size_t e, std::uint32_t hf) {
        for (std::uint32_t c = 0; c < w.childCount; ++c) {
            const std::int32_t t = w.top[e][c];
            const std::int32_t under = e == 0 ? -1 : w.top[e - 1][c];
            if (t > under) {
                Work& child = m_work[w.firstChild + c];
                if (!child.routing) child.sharedHeightfield[std::size_t(t)] = hf;
            }
        }
    }

    const StackGrid& m_grid;
    BuildOptions m_options;
    std::vector<std::uint64_t> m_hash;
    std::vector<Work> m_work;
};

} // namespace

StackGrid quantizeHeights(const StackGrid& in, double q, BuildStats* stats) {
    if (!(q > 0.0) || !std::isfinite(q))
        throw ValueError("height quantum " + shortestDecimal(q) + " m: must be a finite number > 0");
    StackBuildSpec spec;
    spec.grid = in.grid();
    spec.zBase = in.zBase();
    spec.materials = in.materials();
    spec.cellFlags = !in.cellFlags().empty();
    const auto flags = in.cellFlags();
    StackGrid out = buildStackGrid(spec, [&](std::uint64_t c, StackSink& sink) {
        auto s = in.stack(c);
        for (std::size_t k = 0; k < s.size(); ++k)
            sink.push(s.material[k], std::max(quantizeTop(s.top[k], q), sink.currentTop()));
        if (!flags.empty()) sink.setFlags(flags[c]);
    });
    out.setVoxelSource(in.voxelSource());
    if (stats) {
        const auto tops = in.tops();
        double worst = 0.0;
#pragma omp parallel for reduction(max : worst) schedule(static)
        for (std::int64_t k = 0; k < std::int64_t(tops.size()); ++k) {
            const float t = tops[std::size_t(k)];
            worst = std::max(worst, std::fabs(double(quantizeTop(t, q)) - double(t)));
        }
        stats->quantizedRemoved = in.intervalCount() - out.intervalCount();
        stats->maxQuantizationErrorM = worst;
    }
    return out;
}

QuadStack buildQuadStack(const StackGrid& grid, const BuildOptions& options, BuildStats* stats) {
    const auto start = std::chrono::steady_clock::now();
    if (options.blockSize < 1 || options.blockSize > 64)
        throw ValueError("heightfield block size " + std::to_string(options.blockSize) +
                         ": must be 1 to 64 values");
    if (options.quantumM < 0.0 || !std::isfinite(options.quantumM))
        throw ValueError("height quantum " + shortestDecimal(options.quantumM) +
                         " m: must be 0 (lossless) or a finite number > 0");
    if (grid.materials().size() > kStar)
        throw ValueError("material id " + std::to_string(kStar) +
                         " is reserved for *-intervals in a QuadStack: the model has " +
                         std::to_string(grid.materials().size()) + " materials");
    BuildStats local;
    BuildStats& s = stats ? *stats : local;
    s = {};
    StackGrid source = options.quantumM > 0.0 ? quantizeHeights(grid, options.quantumM, &s)
                                              : StackGrid{};
    StackGrid canonical = materialsOnly(options.quantumM > 0.0 ? source : grid);
    QuadStack qs = Builder(canonical, options).run(s);
    s.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    return qs;
}

} // namespace strata::quadstack
