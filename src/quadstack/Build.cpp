// QuadStack construction (thesis 5.2.3): top-down subdivision by equal attribute sequence,
// bottom-up propagation of the intervals common to all children, then heightfields assigned
// top-down, each stored once at the highest node that needs it.
//
// Few synchronisation points, as each waits for every thread: one pass over the grid
// (canonical check, hashes, vertical step), the tree as subtrees built by independent tasks,
// the references, every heightfield filled in one descent, then encoded one per step.

#include "strata/quadstack/QuadStack.hpp"

#include "quadstack/Rounding.hpp"

#include "strata/core/StackBuilder.hpp"
#include "strata/quadstack/GstackMatching.hpp"
#include "strata/util/Error.hpp"
#include "strata/util/Text.hpp"

#include <algorithm>
#include <array>
#include <chrono>
#include <cmath>
#include <exception>
#include <memory>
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

// True if a stack is canonical, properties aside (as StackGrid::isCanonical).
bool canonicalStack(std::span<const MaterialId> material, std::span<const float> tops) {
    if (!material.empty() && material.back() == kUnknownMaterial) return false;
    float prev = 0.0f;
    for (std::size_t k = 0; k < material.size(); ++k) {
        if (!(tops[k] > prev) || (k > 0 && material[k] == material[k - 1])) return false;
        prev = tops[k];
    }
    return true;
}

bool onGrid(float t, double step) {
    return float(double(roundHalfAway(double(t) / step)) * step) == t;
}

// Below this many values (tops, heights) a loop runs on one thread: waking the others costs
// more, and far more on a loaded machine, where a woken thread may wait for a core.
constexpr std::size_t kParallelValues = 32768;

// The vertical steps to try, in order of preference, when the options give none: the source
// voxel height, then round steps.
std::vector<double> stepCandidates(const StackGrid& g) {
    std::vector<double> candidates, valid;
    if (g.voxelSource()) candidates.push_back(g.voxelSource()->dz);
    for (double c : {1.0, 0.5, 0.25, 0.1, 0.05, 0.01, 0.001}) candidates.push_back(c);
    for (double c : candidates)
        if (c > 0.0 && std::isfinite(c)) valid.push_back(c);
    return valid;
}

// True if every top of `g` is on the grid of `step`.
bool allOnGrid(const StackGrid& g, double step) {
    const auto tops = g.tops();
    bool all = true;
#pragma omp parallel for reduction(&& : all) schedule(static) if (tops.size() >= kParallelValues)
    for (std::int64_t k = 0; k < std::int64_t(tops.size()); ++k)
        all = all && onGrid(tops[std::size_t(k)], step);
    return all;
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
template <class Body> void parallelFor(std::size_t n, Body body, int chunk = 8,
                                       bool parallel = true) {
    std::exception_ptr error;
#pragma omp parallel for schedule(dynamic, chunk) if (parallel && n > 1)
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
    Builder(const StackGrid& g, const BuildOptions& o) : m_in(&g), m_options(o) {}

    QuadStack run(BuildStats& stats) {
        const Grid2D& grid = m_in->grid();
        if (grid.cellCount() == 0) {
            return QuadStack(grid, m_in->zBase(), m_in->materials(), {}, {}, {}, {},
                             HeightfieldPool(0.0, m_options.blockSize));
        }
        // Materials only, in canonical form: the grid itself if it already is (no copy).
        if (!prepare()) {
            m_restacked = restack(*m_in, [](float t) { return t; });
            m_in = &m_restacked;
            prepare();
        }
        const MergeCounts c = buildTree();
        stats.leaves += c.leaf, stats.propagated += c.propagated, stats.matches += c.matched;
        stats.heuristicMatches += c.heuristic;
        return assemble();
    }

  private:
    struct MergeCounts {
        std::uint64_t leaf = 0, propagated = 0, matched = 0, heuristic = 0;
        void add(const MergeCounts& o) {
            leaf += o.leaf, propagated += o.propagated, matched += o.matched;
            heuristic += o.heuristic;
        }
    };

    // One pass over the grid, on all threads: whether it is canonical without properties
    // (false: it must be restacked, and nothing else is done), the hash of every stack's
    // sequence, and the vertical step (the first candidate checked in the same pass).
    bool prepare() {
        const StackGrid& g = *m_in;
        if (!g.properties().empty()) return false;
        const auto candidates = stepCandidates(g);
        const bool given = m_options.stepM > 0.0 || m_options.quantumM > 0.0;
        const double first = given || candidates.empty() ? 0.0 : candidates[0];
        const auto n = std::int64_t(g.cellCount());
        m_hash.resize(std::size_t(n));
        bool canonical = true, onFirst = first > 0.0;
#pragma omp parallel for reduction(&& : canonical, onFirst) schedule(static) \
    if (g.intervalCount() >= kParallelValues)
        for (std::int64_t c = 0; c < n; ++c) {
            const StackView s = g.stack(std::uint64_t(c));
            canonical = canonical && canonicalStack(s.material, s.top);
            m_hash[std::size_t(c)] = sequenceHash(s.material);
            for (std::size_t k = 0; k < s.size() && onFirst; ++k) onFirst = onGrid(s.top[k], first);
        }
        if (!canonical) return false;
        m_step = m_options.stepM > 0.0 ? m_options.stepM : m_options.quantumM;
        if (!given && onFirst) m_step = first;
        for (std::size_t k = 1; !given && !onFirst && k < candidates.size(); ++k)
            if (allOnGrid(g, candidates[k])) {
                m_step = candidates[k];
                break;
            }
        return true;
    }

    std::uint64_t cell(std::uint32_t i, std::uint32_t j) const {
        return i + std::uint64_t(m_in->grid().nx) * j;
    }

    bool uniform(const CellRect& r) const {
        const auto first = cell(r.x0, r.y0);
        const auto h0 = m_hash[first];
        for (std::uint32_t j = r.y0; j < r.y0 + r.height; ++j)
            for (std::uint32_t i = r.x0; i < r.x0 + r.width; ++i)
                if (m_hash[cell(i, j)] != h0) return false;
        // Equal hashes: confirm, so that a collision can never merge different stacks.
        const auto a = m_in->stack(first).material;
        for (std::uint32_t j = r.y0; j < r.y0 + r.height; ++j)
            for (std::uint32_t i = r.x0; i < r.x0 + r.width; ++i) {
                auto b = m_in->stack(cell(i, j)).material;
                if (!std::equal(a.begin(), a.end(), b.begin(), b.end())) return false;
            }
        return true;
    }

    static std::uint64_t area(const CellRect& r) { return std::uint64_t(r.width) * r.height; }

    // Subtrees of at most this many cells are built, subdivided then merged, as one task:
    // one parallel region for the whole tree instead of two per level, each of whose
    // barriers waits for a thread the other processes of a loaded machine may hold.
    static constexpr std::uint64_t kTreeTaskCells = 4096;

    // The tree: the nodes above the tasks serially, the subtrees in parallel, then the merges
    // above them. Nodes are stored in the order they were made (assemble() numbers them
    // breadth first, as the file and every reader expect).
    MergeCounts buildTree() {
        m_work.assign(1, {});
        m_work[0].rect = {0, 0, m_in->grid().nx, m_in->grid().ny};
        std::vector<std::uint32_t> pending;
        const auto top = subdivide(m_work, kTreeTaskCells, &pending);
        std::vector<char> isPending(m_work.size(), 0);
        for (auto n : pending) isPending[n] = 1;
        std::vector<Subtree> sub(pending.size());
        parallelFor(pending.size(), [&](std::size_t k) {
            sub[k] = buildSubtree(m_work[pending[k]].rect);
        }, 1, m_in->intervalCount() >= kParallelValues);
        MergeCounts total;
        std::size_t count = m_work.size();
        for (const Subtree& t : sub) count += t.nodes.size() - 1;
        m_work.reserve(count); // one move per node, not one per doubling
        for (std::size_t k = 0; k < pending.size(); ++k) {
            graft(pending[k], std::move(sub[k].nodes));
            total.add(sub[k].counts);
        }
        for (std::size_t l = top.size(); l-- > 0;)
            for (auto n : top[l])
                if (!isPending[n]) total.add(merge(m_work, n));
        return total;
    }

    // A subtree built apart: its nodes, root first, children after their parent.
    struct Subtree {
        std::vector<Work> nodes;
        MergeCounts counts;
    };

    Subtree buildSubtree(const CellRect& r) const {
        Subtree out;
        out.nodes.assign(1, {});
        out.nodes[0].rect = r;
        const auto levels = subdivide(out.nodes, 0, nullptr);
        // Bottom-up, one level at a time: children are merged before their parent.
        for (std::size_t l = levels.size(); l-- > 0;)
            for (auto n : levels[l]) out.counts.add(merge(out.nodes, n));
        return out;
    }

    // Put a subtree built apart in place of node `at` (its root), its other nodes at the end.
    void graft(std::uint32_t at, std::vector<Work> nodes) {
        // Local node i > 0 goes to base + i.
        const auto base = std::uint32_t(m_work.size() - 1);
        for (Work& w : nodes)
            if (w.childCount) w.firstChild += base;
        m_work[at] = std::move(nodes[0]);
        for (std::size_t i = 1; i < nodes.size(); ++i) m_work.push_back(std::move(nodes[i]));
    }

    // Top-down, breadth first from nodes[0]: a node is a leaf when its stacks share one
    // attribute sequence; children are allocated together, after their parent. With
    // `pending`, a node of at most `stopAt` cells is left whole and listed there. Returns the
    // nodes of each level.
    std::vector<std::vector<std::uint32_t>> subdivide(std::vector<Work>& nodes,
                                                      std::uint64_t stopAt,
                                                      std::vector<std::uint32_t>* pending) const {
        std::vector<std::vector<std::uint32_t>> levels;
        std::vector<std::uint32_t> level = {0};
        while (!level.empty()) {
            std::vector<std::uint32_t> next;
            for (const std::uint32_t n : level) {
                const CellRect r = nodes[n].rect;
                if (pending && area(r) <= stopAt) {
                    pending->push_back(n);
                    continue;
                }
                if (r.childCount() == 0 || uniform(r)) {
                    auto s = m_in->stack(cell(r.x0, r.y0)).material;
                    nodes[n].seq.assign(s.begin(), s.end());
                    continue;
                }
                const std::uint32_t count = r.childCount();
                const auto first = std::uint32_t(nodes.size());
                nodes[n].firstChild = first;
                nodes[n].childCount = count;
                for (std::uint32_t c = 0; c < count; ++c) {
                    nodes.push_back({});
                    nodes.back().rect = r.child(c);
                    next.push_back(first + c);
                }
            }
            levels.push_back(std::move(level));
            level = std::move(next);
        }
        return levels;
    }

    static MergeCounts merge(std::vector<Work>& nodes, std::uint32_t n) {
        MergeCounts counts;
        Work& w = nodes[n];
        if (w.childCount == 0) {
            w.propagated.assign(w.seq.size(), 0);
            counts.leaf = 1;
            return counts;
        }
        const std::uint32_t kc = w.childCount;
        std::array<std::span<const Symbol>, kMaxSiblings> seqs;
        for (std::uint32_t c = 0; c < kc; ++c) seqs[c] = nodes[w.firstChild + c].seq;
        CommonMapping m = matchGstacks(std::span(seqs.data(), kc));
        counts.matched = 1;
        counts.heuristic = m.method == MatchMethod::Progressive;
        auto childSize = [&](std::uint32_t c) {
            return std::int32_t(nodes[w.firstChild + c].seq.size());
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
        // At most a group before each match and one above: sized once, not grown.
        w.seq.clear();
        w.seq.reserve(2 * m.size() + 1);
        w.top.reserve(2 * m.size() + 1);
        for (const auto& p : m.positions) {
            std::array<std::int32_t, kMaxSiblings> at{};
            for (std::uint32_t c = 0; c < kc; ++c) at[c] = std::int32_t(p[c]);
            addGroup(at);
            w.seq.push_back(seqs[0][p[0]]);
            w.top.push_back(at);
            for (std::uint32_t c = 0; c < kc; ++c) nodes[w.firstChild + c].propagated[p[c]] = 1;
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

    // Node of each owned heightfield and its entry there.
    struct Owned {
        std::uint32_t node;
        std::int32_t entry;
    };

    // A heightfield being filled on the way down: where its owner's rectangle (origin ox, oy,
    // `stride` columns) is stored, and the entry of the current node whose top it is (-1: the
    // base, height 0).
    struct Active {
        float* out;
        std::uint32_t stride, ox, oy;
        std::int32_t idx;
    };

    // A subtree to fill and the heightfields active at its root (at `begin` in the task list).
    struct FillTask {
        std::uint32_t node;
        std::size_t begin, count;
    };

    // Subtrees of at most this many cells are one task; the few nodes above are split serially.
    static constexpr std::uint64_t kTaskCells = 16384;

    // The list of child c of node m, appended to `out`: the entries [begin, begin + count) of
    // the parent's list `from` mapped to the child's (the base stays the base), then the
    // heightfields the child owns. `from` may be `out` (read by index: appending moves it).
    void childList(std::uint32_t m, std::uint32_t c, const std::vector<Active>& from,
                   std::size_t begin, std::size_t count, std::vector<Active>& out) const {
        const Work& w = m_work[m];
        const std::size_t at = out.size();
        out.resize(at + count);
        for (std::size_t k = 0; k < count; ++k) {
            const Active& a = from[begin + k];
            out[at + k] = {a.out, a.stride, a.ox, a.oy,
                           a.idx >= 0 ? w.top[std::size_t(a.idx)][c] : -1};
        }
        const std::uint32_t child = w.firstChild + c;
        const CellRect& r = m_work[child].rect;
        for (std::uint32_t h = m_ownedRange[child][0]; h < m_ownedRange[child][1]; ++h)
            out.push_back({m_heights.get() + m_heightBegin[h], r.width, r.x0, r.y0,
                           m_owned[h].entry});
    }

    // Fill node m's rectangle of the heightfields listed from `begin` to the end of `list` (a
    // per-thread stack: the children's lists go on top). One visit per node and one read of each leaf
    // stack for all the heightfields that need it, whichever ancestor owns them.
    void fill(std::uint32_t m, std::size_t begin, std::vector<Active>& list,
              std::vector<float*>& rows) const {
        const Work& w = m_work[m];
        const CellRect& r = w.rect;
        // The base: zeros, and nothing below.
        std::size_t end = begin;
        for (std::size_t a = begin; a < list.size(); ++a) {
            if (list[a].idx >= 0) {
                list[end++] = list[a];
                continue;
            }
            for (std::uint32_t j = r.y0; j < r.y0 + r.height; ++j)
                std::fill_n(at(list[a], r.x0, j), r.width, 0.0f);
        }
        list.resize(end);
        if (w.childCount == 0) {
            fillLeaf(r, std::span(list).subspan(begin), rows);
            return;
        }
        for (std::uint32_t c = 0; c < w.childCount; ++c) {
            childList(m, c, list, begin, end - begin, list);
            fill(w.firstChild + c, end, list, rows);
            list.resize(end);
        }
    }

    // Where heightfield `a` stores cell (i, j).
    static float* at(const Active& a, std::uint32_t i, std::uint32_t j) {
        return a.out + (std::size_t(j - a.oy) * a.stride + (i - a.ox));
    }

    // A leaf: every cell's stack read once, its tops written to each heightfield.
    void fillLeaf(const CellRect& r, std::span<const Active> list, std::vector<float*>& rows) const {
        const auto& offsets = m_in->offsets();
        const float* tops = m_in->tops().data();
        rows.resize(list.size());
        for (std::uint32_t j = r.y0; j < r.y0 + r.height; ++j) {
            for (std::size_t a = 0; a < list.size(); ++a) rows[a] = at(list[a], r.x0, j);
            const std::uint64_t first = cell(r.x0, j);
            for (std::uint32_t i = 0; i < r.width; ++i) {
                const float* stack = tops + offsets[first + i];
                for (std::size_t a = 0; a < list.size(); ++a) rows[a][i] = stack[list[a].idx];
            }
        }
    }

    // Tasks for the subtree of m whose list is `list`: m itself if small, else its children.
    void splitFill(std::uint32_t m, std::vector<Active> list, std::vector<FillTask>& tasks,
                   std::vector<Active>& taskLists) const {
        const Work& w = m_work[m];
        if (w.childCount == 0 || std::uint64_t(w.rect.width) * w.rect.height <= kTaskCells) {
            tasks.push_back({m, taskLists.size(), list.size()});
            taskLists.insert(taskLists.end(), list.begin(), list.end());
            return;
        }
        for (std::uint32_t c = 0; c < w.childCount; ++c) {
            std::vector<Active> child;
            childList(m, c, list, 0, list.size(), child);
            splitFill(w.firstChild + c, std::move(child), tasks, taskLists);
        }
    }

    // The heights of every owned heightfield into m_heights, one after the other
    // (m_heightBegin: where each starts), filled on all threads.
    void fillAll() {
        const std::size_t n = m_owned.size();
        m_heightBegin.assign(n + 1, 0);
        for (std::size_t h = 0; h < n; ++h)
            m_heightBegin[h + 1] = m_heightBegin[h] + area(m_work[m_owned[h].node].rect);
        // Not value-initialised: every height is written once, by the task of its cell.
        m_heights.reset(new float[m_heightBegin.back()]);
        std::vector<Active> root;
        const CellRect& r = m_work[0].rect;
        for (std::uint32_t h = m_ownedRange[0][0]; h < m_ownedRange[0][1]; ++h)
            root.push_back({m_heights.get() + m_heightBegin[h], r.width, r.x0, r.y0,
                            m_owned[h].entry});
        std::vector<FillTask> tasks;
        std::vector<Active> taskLists;
        splitFill(0, std::move(root), tasks, taskLists);
        parallelFor(tasks.size(), [&](std::size_t t) {
            thread_local std::vector<Active> list;
            thread_local std::vector<float*> rows;
            const auto first = taskLists.begin() + std::ptrdiff_t(tasks[t].begin);
            list.assign(first, first + std::ptrdiff_t(tasks[t].count));
            fill(tasks[t].node, 0, list, rows);
        }, 1, m_heightBegin.back() >= kParallelValues);
    }

    // The output references of every node, on all threads: per node, which entries it
    // stores and which of them read the parent's heightfield (known from the parent alone),
    // then the numbering breadth first (a prefix sum), then the entries written in place.
    // The same entries and heightfield numbers as one pass in breadth-first order.
    struct References {
        std::vector<Node> nodes;
        std::vector<MaterialId> entryMaterial;
        std::vector<std::uint32_t> entryHeightfield, owner;
    };

    References references() {
        const std::size_t count = m_work.size();
        const bool parallel = count >= 4096;
        std::vector<std::uint32_t> parent(count, 0), slot(count, 0);
        m_sharedBegin.assign(count + 1, 0);
        for (std::uint32_t n = 0; n < count; ++n) {
            const Work& w = m_work[n];
            m_sharedBegin[n + 1] = m_sharedBegin[n] + w.seq.size();
            for (std::uint32_t c = 0; c < w.childCount; ++c)
                parent[w.firstChild + c] = n, slot[w.firstChild + c] = c;
        }
        // m_shared: per entry, the entry of the parent whose heightfield it reads, or none.
        m_shared.assign(m_sharedBegin.back(), UINT32_MAX);
        std::vector<std::uint32_t> stored(count, 0), owns(count, 0);
        parallelFor(count, [&](std::size_t n) {
            const Work& w = m_work[n];
            if (w.routing) return;
            if (n > 0) markShared(std::uint32_t(n), parent[n], slot[n]);
            for (std::size_t e = 0; e < w.seq.size(); ++e) {
                if (w.propagated[e]) continue;
                ++stored[n];
                owns[n] += m_shared[m_sharedBegin[n] + e] == UINT32_MAX;
            }
        }, 256, parallel);
        std::vector<std::uint32_t> id;
        const auto order = breadthFirst(id);
        std::vector<std::uint32_t> entryBegin(count), hfBegin(count);
        std::uint32_t entries = 0, heightfields = 0;
        for (const std::uint32_t n : order) {
            entryBegin[n] = entries, hfBegin[n] = heightfields;
            entries += stored[n], heightfields += owns[n];
        }
        References out;
        out.nodes.resize(count);
        out.entryMaterial.resize(entries);
        out.entryHeightfield.resize(entries);
        out.owner.resize(heightfields);
        m_owned.resize(heightfields);
        m_ownedRange.resize(count);
        parallelFor(count, [&](std::size_t n) {
            const Work& w = m_work[n];
            out.nodes[id[n]] = {w.childCount ? id[w.firstChild] : 0, entryBegin[n], stored[n]};
            m_ownedRange[n] = {hfBegin[n], hfBegin[n] + owns[n]};
            if (w.routing) return;
            std::uint32_t k = entryBegin[n], h = hfBegin[n];
            for (std::size_t e = 0; e < w.seq.size(); ++e) {
                if (w.propagated[e]) continue;
                const std::uint32_t from = m_shared[m_sharedBegin[n] + e];
                std::uint32_t hf = h;
                if (from == UINT32_MAX) {
                    m_owned[h] = {std::uint32_t(n), std::int32_t(e)};
                    out.owner[h++] = id[n];
                } else {
                    hf = heightfieldOf(parent[n], from, parent, hfBegin);
                }
                out.entryMaterial[k] = w.seq[e] == kWildcard ? kStar : MaterialId(w.seq[e]);
                out.entryHeightfield[k++] = hf;
            }
        }, 256, parallel);
        return out;
    }

    // Mark the entries of node n (child `c` of p) that read p's heightfield: the top interval
    // of the group each stored *-interval of p stands for, if the group is not empty here.
    void markShared(std::uint32_t n, std::uint32_t p, std::uint32_t c) {
        const Work& w = m_work[p];
        if (w.routing) return;
        for (std::size_t e = 0; e < w.seq.size(); ++e) {
            if (w.seq[e] != kWildcard || w.propagated[e]) continue;
            const std::int32_t t = w.top[e][c];
            const std::int32_t under = e == 0 ? -1 : w.top[e - 1][c];
            if (t > under) m_shared[m_sharedBegin[n] + std::size_t(t)] = std::uint32_t(e);
        }
    }

    // The heightfield of stored entry e of node n: its own, or the one it reads from above.
    std::uint32_t heightfieldOf(std::uint32_t n, std::uint32_t e,
                                const std::vector<std::uint32_t>& parent,
                                const std::vector<std::uint32_t>& hfBegin) const {
        const std::uint32_t from = m_shared[m_sharedBegin[n] + e];
        if (from != UINT32_MAX) return heightfieldOf(parent[n], from, parent, hfBegin);
        const Work& w = m_work[n];
        std::uint32_t h = hfBegin[n];
        for (std::uint32_t k = 0; k < e; ++k)
            h += !w.propagated[k] && m_shared[m_sharedBegin[n] + k] == UINT32_MAX;
        return h;
    }

    QuadStack assemble() {
        // First the references, then the heightfields each entry owns, encoded in parallel.
        std::vector<Owned>& owned = m_owned;
        References refs = references();
        auto& [nodes, entryMaterial, entryHeightfield, owner] = refs;
        HeightfieldPool pool(m_step, m_options.blockSize);
        fillAll();
        std::vector<std::vector<std::uint32_t>> encoded(owned.size());
        // One heightfield at a time (the first ones, the root's, are the largest), then the
        // per-node vectors freed in blocks: encoding reads only the nodes' rectangles.
        constexpr std::size_t kFreeBlock = 256;
        const std::size_t blocks = (m_work.size() + kFreeBlock - 1) / kFreeBlock;
        parallelFor(owned.size() + blocks, [&](std::size_t k) {
            if (k >= owned.size()) return release((k - owned.size()) * kFreeBlock, kFreeBlock);
            const CellRect& r = m_work[owned[k].node].rect;
            encoded[k] = pool.encode(r.width, r.height,
                                     std::span(m_heights.get() + m_heightBegin[k],
                                               m_heightBegin[k + 1] - m_heightBegin[k]));
        }, 1, m_heightBegin.back() >= kParallelValues);
        m_heights.reset();
        pool = gather(std::move(encoded));
        QuadStack qs(m_in->grid(), m_in->zBase(), m_in->materials(), std::move(nodes),
                     std::move(entryMaterial), std::move(entryHeightfield), std::move(owner),
                     std::move(pool));
        qs.setCellFlags(std::vector<std::uint8_t>(m_in->cellFlags().begin(),
                                                  m_in->cellFlags().end()));
        qs.setVoxelSource(m_in->voxelSource());
        return qs;
    }

    // The pool of the encoded heightfields, in order: one allocation and a parallel copy
    // (appending one by one reallocates and copies the pool as it doubles); fromStorage checks
    // the headers and descriptors, not the data, so it costs far less than the copy.
    HeightfieldPool gather(std::vector<std::vector<std::uint32_t>> encoded) const {
        std::vector<std::uint64_t> index(encoded.size() + 1, 0);
        for (std::size_t h = 0; h < encoded.size(); ++h)
            index[h + 1] = index[h] + encoded[h].size();
        std::vector<std::uint32_t> words(index.back());
        parallelFor(encoded.size(), [&](std::size_t h) {
            std::copy(encoded[h].begin(), encoded[h].end(),
                      words.begin() + std::ptrdiff_t(index[h]));
            std::vector<std::uint32_t>().swap(encoded[h]);
        }, 64, words.size() >= kParallelValues);
        index.pop_back();
        return HeightfieldPool::fromStorage(m_step, m_options.blockSize, std::move(index),
                                            std::move(words));
    }

    // Free the vectors of nodes [first, first + count) (of tens of thousands of small blocks),
    // keeping their rectangles.
    void release(std::size_t first, std::size_t count) {
        for (std::size_t n = first; n < std::min(first + count, m_work.size()); ++n) {
            Work& w = m_work[n];
            std::vector<Symbol>().swap(w.seq);
            std::vector<std::array<std::int32_t, kMaxSiblings>>().swap(w.top);
            std::vector<std::uint8_t>().swap(w.propagated);
        }
    }

    // The stored nodes in breadth-first order (children consecutive, after their parent, as
    // the original level-by-level numbering); `id` gets each stored node's number in it.
    std::vector<std::uint32_t> breadthFirst(std::vector<std::uint32_t>& id) const {
        std::vector<std::uint32_t> order;
        order.reserve(m_work.size());
        order.push_back(0);
        for (std::size_t q = 0; q < order.size(); ++q) {
            const Work& w = m_work[order[q]];
            for (std::uint32_t c = 0; c < w.childCount; ++c) order.push_back(w.firstChild + c);
        }
        id.assign(m_work.size(), 0);
        for (std::size_t q = 0; q < order.size(); ++q) id[order[q]] = std::uint32_t(q);
        return order;
    }

    const StackGrid* m_in;  // the grid built from: the caller's, or m_restacked
    StackGrid m_restacked;  // the caller's grid, materials only and canonical, if it was not
    BuildOptions m_options;
    double m_step = 0.0;    // the heightfield pool's vertical step
    std::vector<std::uint64_t> m_hash;
    std::vector<Work> m_work;
    std::vector<Owned> m_owned;              // heightfield -> its owner node and entry
    std::vector<std::uint32_t> m_shared;     // entry -> the parent's entry whose heightfield
                                              // it reads (UINT32_MAX: its own)
    std::vector<std::uint64_t> m_sharedBegin; // node -> its first entry in m_shared
    // Stored node -> its owned heightfields [first, end) (those of one node are consecutive).
    std::vector<std::array<std::uint32_t, 2>> m_ownedRange;
    std::vector<std::uint64_t> m_heightBegin; // heightfield -> its first height in m_heights
    std::unique_ptr<float[]> m_heights;       // every owned heightfield, filled, to encode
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
    QuadStack qs = Builder(options.quantumM > 0.0 ? source : grid, options).run(s);
    s.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    return qs;
}

} // namespace strata::quadstack
