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
#include <exception>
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

// The grid rebuilt with only materials (properties left out), every top through `topOf`
// (kept non-decreasing), in canonical form; flags and voxel source kept.
template <class TopOf> StackGrid restack(const StackGrid& in, const TopOf& topOf) {
    StackBuildSpec spec;
    spec.grid = in.grid();
    spec.zBase = in.zBase();
    spec.materials = in.materials();
    spec.cellFlags = !in.cellFlags().empty();
    const auto flags = in.cellFlags();
    StackGrid out = buildStackGrid(spec, [&](std::uint64_t c, StackSink& sink) {
        auto s = in.stack(c);
        for (std::size_t k = 0; k < s.size(); ++k)
            sink.push(s.material[k], std::max(topOf(s.top[k]), sink.currentTop()));
        if (!flags.empty()) sink.setFlags(flags[c]);
    });
    out.setVoxelSource(in.voxelSource());
    return out;
}

// StackGrid::isCanonical for a grid without properties, on all threads (a serial scan of
// every interval costs a tenth of the build).
bool canonicalMaterials(const StackGrid& g) {
    const auto& offsets = g.offsets();
    const auto material = g.materialIds();
    const auto tops = g.tops();
    bool all = true;
#pragma omp parallel for reduction(&& : all) schedule(static)
    for (std::int64_t c = 0; c < std::int64_t(g.cellCount()); ++c) {
        const auto b = offsets[std::size_t(c)], e = offsets[std::size_t(c) + 1];
        bool ok = e == b || material[e - 1] != kUnknownMaterial;
        float prev = 0.0f;
        for (auto k = b; k < e && ok; ++k) {
            ok = tops[k] > prev && (k == b || material[k] != material[k - 1]);
            prev = tops[k];
        }
        all = all && ok;
    }
    return all;
}

// The grid with only materials, in canonical form: `in` itself if it already is (no copy),
// else rebuilt into `storage`.
const StackGrid& materialsOnly(const StackGrid& in, StackGrid& storage) {
    if (in.properties().empty() && canonicalMaterials(in)) return in;
    storage = restack(in, [](float t) { return t; });
    return storage;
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

// Runs `body(k)` for k in [0, n) on all threads; the first exception is rethrown after all
// threads finished (exceptions must not leave an OpenMP region).
template <class Body> void parallelFor(std::size_t n, Body body) {
    std::exception_ptr error;
#pragma omp parallel for schedule(dynamic, 8)
    for (std::int64_t k = 0; k < std::int64_t(n); ++k) {
        try {
            body(std::size_t(k));
        } catch (...) {
#pragma omp critical(quadstack_build_error)
            if (!error) error = std::current_exception();
        }
    }
    if (error) std::rethrow_exception(error);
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
        subdivide();
        // Bottom-up, one level at a time: the nodes of a level are independent.
        for (std::size_t l = m_levels.size(); l-- > 0;) {
            const auto& level = m_levels[l];
            std::uint64_t leaves = 0, propagated = 0, matches = 0, heuristic = 0;
            std::vector<MergeCounts> counts(level.size());
            parallelFor(level.size(), [&](std::size_t k) { counts[k] = merge(level[k]); });
            for (const auto& c : counts) {
                leaves += c.leaf, propagated += c.propagated, matches += c.matched;
                heuristic += c.heuristic;
            }
            stats.leaves += leaves, stats.propagated += propagated, stats.matches += matches;
            stats.heuristicMatches += heuristic;
        }
        return assemble();
    }

  private:
    struct MergeCounts {
        std::uint64_t leaf = 0, propagated = 0, matched = 0, heuristic = 0;
    };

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

    // Top-down, breadth first: a node is a leaf when its stacks share one attribute
    // sequence; children are allocated together, after their parent.
    void subdivide() {
        m_work.assign(1, {});
        m_work[0].rect = {0, 0, m_grid.grid().nx, m_grid.grid().ny};
        std::vector<std::uint32_t> level = {0};
        while (!level.empty()) {
            std::vector<char> leaf(level.size());
            parallelFor(level.size(), [&](std::size_t k) {
                Work& w = m_work[level[k]];
                leaf[k] = w.rect.childCount() == 0 || uniform(w.rect);
                if (leaf[k]) {
                    auto s = m_grid.stack(cell(w.rect.x0, w.rect.y0)).material;
                    w.seq.assign(s.begin(), s.end());
                }
            });
            std::vector<std::uint32_t> next;
            for (std::size_t k = 0; k < level.size(); ++k) {
                if (leaf[k]) continue;
                const std::uint32_t n = level[k], count = m_work[n].rect.childCount();
                const auto first = std::uint32_t(m_work.size());
                m_work[n].firstChild = first;
                m_work[n].childCount = count;
                for (std::uint32_t c = 0; c < count; ++c) {
                    m_work.push_back({});
                    m_work.back().rect = m_work[n].rect.child(c);
                    next.push_back(first + c);
                }
            }
            m_levels.push_back(std::move(level));
            level = std::move(next);
        }
    }

    MergeCounts merge(std::uint32_t n) {
        MergeCounts counts;
        Work& w = m_work[n];
        w.propagated.assign(w.seq.size(), 0);
        if (w.childCount == 0) {
            counts.leaf = 1;
            return counts;
        }
        const std::uint32_t kc = w.childCount;
        std::array<std::span<const Symbol>, kMaxSiblings> seqs;
        for (std::uint32_t c = 0; c < kc; ++c) seqs[c] = m_work[w.firstChild + c].seq;
        CommonMapping m = matchGstacks(std::span(seqs.data(), kc));
        counts.matched = 1;
        counts.heuristic = m.method == MatchMethod::Progressive;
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
            return counts;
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
            for (std::uint32_t c = 0; c < kc; ++c) m_work[w.firstChild + c].propagated[p[c]] = 1;
            below = at;
        }
        std::array<std::int32_t, kMaxSiblings> end{};
        for (std::uint32_t c = 0; c < kc; ++c) end[c] = childSize(c);
        addGroup(end);
        // kc copies of each matched interval became one, in this node.
        counts.propagated = m.size() * (kc - 1);
        w.propagated.assign(w.seq.size(), 0);
        return counts;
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

    QuadStack assemble() {
        // First the references (parents before children, so a child can share its parent's
        // heightfield), then the heightfields each entry owns, encoded in parallel.
        struct Owned {
            std::uint32_t node;
            std::int32_t entry;
        };
        std::vector<Owned> owned;
        std::vector<Node> nodes;
        std::vector<MaterialId> entryMaterial;
        std::vector<std::uint32_t> entryHeightfield, owner;
        nodes.reserve(m_work.size());
        for (auto& w : m_work) w.sharedHeightfield.assign(w.seq.size(), UINT32_MAX);
        for (std::uint32_t n = 0; n < m_work.size(); ++n) {
            Work& w = m_work[n];
            Node node;
            node.firstChild = w.firstChild;
            node.entryBegin = std::uint32_t(entryMaterial.size());
            if (!w.routing) {
                for (std::size_t e = 0; e < w.seq.size(); ++e) {
                    if (w.propagated[e]) continue;
                    std::uint32_t hf = w.sharedHeightfield[e];
                    if (hf == UINT32_MAX) {
                        hf = std::uint32_t(owned.size());
                        owned.push_back({n, std::int32_t(e)});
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
        HeightfieldPool pool(chooseStep(m_grid, m_options), m_options.blockSize);
        std::vector<std::vector<std::uint32_t>> encoded(owned.size());
        parallelFor(owned.size(), [&](std::size_t h) {
            thread_local std::vector<float> buffer;
            const CellRect& r = m_work[owned[h].node].rect;
            buffer.resize(std::size_t(r.width) * r.height);
            fill(owned[h].node, owned[h].entry, buffer.data(), r.width, r.x0, r.y0);
            encoded[h] = pool.encode(r.width, r.height, buffer);
        });
        for (auto& words : encoded) {
            pool.append(words);
            std::vector<std::uint32_t>().swap(words);
        }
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
    std::vector<std::vector<std::uint32_t>> m_levels;
};

} // namespace

StackGrid quantizeHeights(const StackGrid& in, double q, BuildStats* stats) {
    if (!(q > 0.0) || !std::isfinite(q))
        throw ValueError("height quantum " + shortestDecimal(q) + " m: must be a finite number > 0");
    StackGrid out = restack(in, [q](float t) { return quantizeTop(t, q); });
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
    StackGrid restacked;
    const StackGrid& canonical = materialsOnly(options.quantumM > 0.0 ? source : grid, restacked);
    QuadStack qs = Builder(canonical, options).run(s);
    s.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    return qs;
}

} // namespace strata::quadstack
