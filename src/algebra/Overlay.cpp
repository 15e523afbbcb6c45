#include "strata/algebra/Overlay.hpp"

#include "strata/algebra/Congruence.hpp"

#include "strata/core/StackBuilder.hpp"
#include "strata/util/Error.hpp"
#include "strata/util/Text.hpp"

#include <algorithm>
#include <atomic>
#include <cmath>
#include <string>
#include <vector>

namespace strata::algebra {

namespace {

// One boundary of one input's stack in world metres; interval -1 is the stack's base.
struct Boundary {
    double z;
    std::uint32_t input;
    std::int64_t interval;
};

// Per-thread buffers of one cell's split, reused from cell to cell.
struct Scratch {
    std::vector<Boundary> boundaries;
    std::vector<double> reps;               // snapped boundary heights, increasing
    std::vector<double> base;               // snapped base of each input
    std::vector<std::vector<double>> top;   // snapped tops of each input
    std::vector<std::size_t> cursor;        // interval of each input at the current piece
    std::vector<MaterialId> material;       // each input's material over the piece
    std::vector<std::vector<float>> values; // each input's properties over the piece
    std::vector<std::span<const float>> spans;
    std::vector<std::uint64_t> stamp; // cluster an input last joined, + 1
    std::vector<std::int64_t> next;   // next boundary of each input in the merge
    std::vector<StackView> stacks;    // each input's stack of the cell
    std::vector<float> kept;          // the result's property row (keepProperties)
};

[[noreturn]] void badRuleId(MaterialId m, CellIndex cell, double lo, std::size_t tableSize) {
    throw ValueError("overlay: the rule gave material id " + std::to_string(m) + " in cell (" +
                     std::to_string(cell.i) + ", " + std::to_string(cell.j) + ") at " +
                     shortestDecimal(lo) + " m, but the result table has only ids 0 to " +
                     std::to_string(tableSize - 1) + "; add the material to the result table");
}

// The result's columns under keepProperties: every input's, in input order, named after the
// operand (a.density) where two inputs share a name.
std::vector<PropertySpec> keptColumns(std::span<const StackGrid* const> inputs) {
    std::vector<PropertySpec> columns;
    for (std::size_t i = 0; i < inputs.size(); ++i)
        for (const auto& c : inputs[i]->properties()) {
            bool shared = false;
            for (std::size_t k = 0; k < inputs.size(); ++k)
                if (k != i)
                    for (const auto& other : inputs[k]->properties())
                        shared = shared || other.name == c.name;
            const std::string operand(1, char('a' + std::min<std::size_t>(i, 25)));
            columns.push_back({shared ? operand + "." + c.name : c.name, c.unit});
        }
    return columns;
}

// Results of a materials-only rule per pair of materials, for one overlay call on one thread.
struct PairMemo {
    static constexpr std::uint32_t kNone = UINT32_MAX;
    std::uint64_t call = 0;            // the overlay call the results are for
    std::size_t first = 0;             // materials of the first input
    std::size_t second = 0;            // materials of the second input (the row length)
    std::vector<std::uint32_t> result; // result id per (first, second) pair, or kNone
};

// The two-pointer walk over two inputs' laid-out boundary heights (see sweepPair), calling
// emit(lo, hi, p0, p1) for every piece [lo, hi] after p0 and p1 boundaries.
template <class Emit>
void walkPair(const double* z0s, const double* z1s, double sliver, const Emit& emit) {
    std::size_t p0 = 0, p1 = 0; // boundaries of each input passed
    double lo = -INFINITY;       // the last cluster's height (none yet)
    for (;;) {
        const double z0 = z0s[p0], z1 = z1s[p1];
        double rep;
        if (z1 < z0) {
            // Input 1 opens the cluster; input 0's boundary joins it if it comes before input
            // 1's next in (height, input) order (a tie goes to input 0) and is close enough.
            rep = z1;
            const bool joins = z0 <= z1s[p1 + 1] && z0 - rep <= sliver;
            if (rep > lo && lo != -INFINITY) emit(lo, rep, p0, p1);
            ++p1;
            p0 += joins;
        } else {
            if (z0 == INFINITY) break; // both inputs have passed their last boundary
            // z1 is +inf once input 1 is done, and inf - rep is never within the sliver.
            rep = z0;
            const bool joins = z1 < z0s[p0 + 1] && z1 - rep <= sliver;
            if (rep > lo && lo != -INFINITY) emit(lo, rep, p0, p1);
            ++p0;
            p1 += joins;
        }
        lo = rep;
    }
}

// Two inputs, the common case: the same split, clusters and pieces as the general sweep
// below, by a two-pointer walk over both stacks without gathering and sorting boundaries.
// A cluster opened by one input's boundary takes the other's next boundary when that comes
// next in (height, input) order and lies within `sliver` of the opening one.
//
// Each input's boundaries are laid out first as world heights, base first and +inf after the
// last, with the material over a piece after p boundaries (unknown below the base and above
// the last top), so the walk keeps its two positions in registers and tests no stack's end.
void sweepPair(const StackGrid* const* in, std::uint64_t cell, double zBase, double sliver,
               const OverlayRule& rule, std::size_t tableSize, const Grid2D& grid,
               PairMemo* memo, bool keep, StackSink& sink) {
    thread_local std::vector<double> heights[2];
    thread_local std::vector<MaterialId> over[2];
    thread_local std::vector<float> values[2];
    thread_local std::vector<float> kept; // the result's property row (keepProperties)
    std::uint64_t first[2];
    std::size_t size[2];
    bool hasProperties[2];
    for (int j = 0; j < 2; ++j) {
        const StackView st = in[j]->stack(cell);
        const std::size_t n = st.size();
        const double zb = in[j]->zBase();
        auto& z = heights[j];
        auto& m = over[j];
        // Grown, never shrunk: resizing down and up again costs more than the copy below.
        if (z.size() < n + 2) z.resize(2 * n + 2), m.resize(2 * n + 2);
        z[0] = zb;
        m[0] = kUnknownMaterial;
        for (std::size_t k = 0; k < n; ++k) {
            z[k + 1] = zb + double(st.top[k]);
            m[k + 1] = st.material[k];
        }
        z[n + 1] = INFINITY;
        m[n + 1] = kUnknownMaterial;
        first[j] = in[j]->offsets()[cell];
        size[j] = n;
        hasProperties[j] = !in[j]->properties().empty();
    }
    const double* const z0s = heights[0].data();
    const double* const z1s = heights[1].data();
    const MaterialId* const m0s = over[0].data();
    const MaterialId* const m1s = over[1].data();
    MaterialId material[2];
    std::span<const float> spans[2];
    OverlayPiece piece;
    piece.cell = grid.cellIndex(cell);
    piece.material = material;
    piece.properties = spans;
    // The result's property row over a piece after p0 and p1 boundaries: each input's values
    // there, NaN where it has no interval.
    const auto keptRow = [&](std::size_t p0, std::size_t p1) -> std::span<const float> {
        if (!keep) return {};
        kept.clear();
        const std::size_t passed[2] = {p0, p1};
        for (int j = 0; j < 2; ++j) {
            const bool inside = passed[j] > 0 && passed[j] <= size[j];
            for (const auto& column : in[j]->properties())
                kept.push_back(inside ? column.values[first[j] + passed[j] - 1] : NAN);
        }
        return kept;
    };
    // The piece [lo, hi] after p0 and p1 boundaries of the inputs.
    const auto emit = [&](double lo, double hi, std::size_t p0, std::size_t p1) {
        material[0] = m0s[p0];
        material[1] = m1s[p1];
        if (hasProperties[0] || hasProperties[1]) {
            const std::size_t passed[2] = {p0, p1};
            for (int j = 0; j < 2; ++j) {
                spans[j] = {};
                if (!hasProperties[j] || passed[j] == 0 || passed[j] > size[j]) continue;
                const auto& columns = in[j]->properties();
                values[j].resize(columns.size());
                for (std::size_t p = 0; p < columns.size(); ++p)
                    values[j][p] = columns[p].values[first[j] + passed[j] - 1];
                spans[j] = values[j];
            }
        }
        piece.bottomM = lo;
        piece.topM = hi;
        const MaterialId m = rule(piece);
        if (m >= tableSize) badRuleId(m, piece.cell, lo, tableSize);
        sink.push(m, float(hi - zBase), keptRow(p0, p1));
    };
    // Inlined into the walk, with the table's fields in registers: as a call, saving
    // registers and reloading the fields cost as much as the walk itself.
    const std::size_t memoFirst = memo ? memo->first : 0, memoSecond = memo ? memo->second : 0;
    std::uint32_t* const memoResult = memo ? memo->result.data() : nullptr;
    const auto emitRemembered = [&](double lo, double hi, std::size_t p0, std::size_t p1)
                                    __attribute__((always_inline)) {
        const std::size_t a = m0s[p0], b = m1s[p1];
        if (a >= memoFirst || b >= memoSecond) return emit(lo, hi, p0, p1); // not in a table
        auto& m = memoResult[a * memoSecond + b];
        if (m == PairMemo::kNone) {
            material[0] = m0s[p0];
            material[1] = m1s[p1];
            spans[0] = spans[1] = {};
            piece.bottomM = lo;
            piece.topM = hi;
            const MaterialId r = rule(piece);
            if (r >= tableSize) badRuleId(r, piece.cell, lo, tableSize);
            m = r;
        }
        sink.push(MaterialId(m), float(hi - zBase), keptRow(p0, p1));
    };
    if (memo) return walkPair(z0s, z1s, sliver, emitRemembered);
    walkPair(z0s, z1s, sliver, emit);
}

} // namespace

StackGrid overlay(std::span<const StackGrid* const> inputs, MaterialTable resultTable,
                  const OverlayRule& rule, const OverlayOptions& options) {
    if (inputs.empty())
        throw ValueError("overlay: no input fields were given; give at least one");
    for (std::size_t i = 1; i < inputs.size(); ++i)
        // Named as the rule names the operands: a, b, c, ...
        requireCongruent(inputs[0]->grid(), inputs[i]->grid(), "a",
                         std::string(1, char('a' + std::min<std::size_t>(i, 25))));
    const double sliver = options.sliverM;
    if (!(sliver >= 0.0) || !std::isfinite(sliver))
        throw ValueError("overlay: the sliver tolerance is " + shortestDecimal(sliver) +
                         " m; give a finite tolerance of 0 m or more");
    const std::size_t n = inputs.size();
    double zBase = inputs[0]->zBase();
    for (auto* in : inputs)
        zBase = std::min(zBase, in->zBase());
    const std::size_t tableSize = resultTable.size();

    StackBuildSpec spec;
    spec.grid = inputs[0]->grid();
    spec.zBase = zBase;
    spec.materials = std::move(resultTable);
    spec.threads = options.threads;
    for (auto* in : inputs) spec.intervalHint += in->intervalCount();
    if (options.keepProperties) spec.properties = keptColumns(inputs);
    const Grid2D& grid = spec.grid;

    // A materials-only rule is remembered per pair of materials, in a table per thread for
    // this call (unless the tables are too large to be worth filling).
    static std::atomic<std::uint64_t> calls{0};
    const std::uint64_t call = ++calls;
    const bool remember = n == 2 && options.ruleReadsMaterialsOnly &&
                          inputs[0]->materials().size() * inputs[1]->materials().size() <=
                              (std::size_t(1) << 20);
    return buildStackGrid(spec, [&](std::uint64_t cell, StackSink& sink) {
        if (n == 2 && !options.generalSweep) {
            PairMemo* memo = nullptr;
            if (remember) {
                thread_local PairMemo table;
                if (table.call != call) {
                    table.call = call;
                    table.first = inputs[0]->materials().size();
                    table.second = inputs[1]->materials().size();
                    table.result.assign(table.first * table.second, PairMemo::kNone);
                }
                memo = &table;
            }
            return sweepPair(inputs.data(), cell, zBase, sliver, rule, tableSize, grid, memo,
                             options.keepProperties, sink);
        }
        thread_local Scratch s;
        s.boundaries.clear();
        s.base.assign(n, 0.0);
        s.top.resize(n);
        s.cursor.assign(n, 0);
        s.material.resize(n);
        s.values.resize(n);
        s.spans.resize(n);
        s.stamp.assign(n, 0);
        s.next.assign(n, -1);
        s.stacks.resize(n);
        for (std::size_t i = 0; i < n; ++i) {
            const auto& in = *inputs[i];
            s.stacks[i] = in.stack(cell);
            s.top[i].resize(s.stacks[i].size());
            s.values[i].resize(in.properties().size());
        }
        // Each input's boundaries (base, then tops) are sorted already: an n-way merge orders
        // them by height, then input, then interval, in O(m n) instead of a sort's O(m log m).
        for (;;) {
            std::size_t best = n;
            double bestZ = 0.0;
            for (std::size_t i = 0; i < n; ++i) {
                const auto k = s.next[i];
                if (k >= std::int64_t(s.stacks[i].size())) continue;
                const double z =
                    inputs[i]->zBase() + (k < 0 ? 0.0 : double(s.stacks[i].top[std::size_t(k)]));
                if (best == n || z < bestZ) best = i, bestZ = z;
            }
            if (best == n) break;
            s.boundaries.push_back({bestZ, std::uint32_t(best), s.next[best]++});
        }
        // Cluster boundaries within `sliver` of a cluster's lowest one, never two of one
        // input in a cluster (so no input's interval collapses); snap each to its cluster's
        // lowest. Cluster starts strictly increase, as one input has no two equal boundaries
        // in canonical form (and a repeated one just opens a cluster at the same height).
        s.reps.clear();
        std::uint64_t cluster = 0;
        for (const auto& b : s.boundaries) {
            if (s.reps.empty() || b.z - s.reps.back() > sliver || s.stamp[b.input] == cluster) {
                s.reps.push_back(b.z);
                ++cluster;
            }
            s.stamp[b.input] = cluster;
            (b.interval < 0 ? s.base[b.input] : s.top[b.input][std::size_t(b.interval)]) =
                s.reps.back();
        }
        OverlayPiece piece;
        piece.cell = grid.cellIndex(cell);
        piece.material = s.material;
        piece.properties = s.spans;
        for (std::size_t c = 0; c + 1 < s.reps.size(); ++c) {
            const double lo = s.reps[c], hi = s.reps[c + 1];
            if (!(hi > lo))
                continue;
            for (std::size_t i = 0; i < n; ++i) {
                const auto& in = *inputs[i];
                auto& k = s.cursor[i];
                const auto& top = s.top[i];
                while (k < top.size() && top[k] < hi)
                    ++k;
                if (s.base[i] > lo || k == top.size()) {
                    s.material[i] = kUnknownMaterial;
                    s.spans[i] = {};
                    continue;
                }
                const auto global = in.offsets()[cell] + k;
                s.material[i] = in.materialIds()[global];
                const auto& columns = in.properties();
                for (std::size_t p = 0; p < columns.size(); ++p)
                    s.values[i][p] = columns[p].values[global];
                s.spans[i] = s.values[i];
            }
            piece.bottomM = lo;
            piece.topM = hi;
            const MaterialId m = rule(piece);
            if (m >= tableSize) badRuleId(m, piece.cell, lo, tableSize);
            if (!options.keepProperties) {
                sink.push(m, float(hi - zBase));
                continue;
            }
            s.kept.clear();
            for (std::size_t i = 0; i < n; ++i) {
                const bool inside = !s.spans[i].empty(); // the input has an interval here
                for (std::size_t p = 0; p < inputs[i]->properties().size(); ++p)
                    s.kept.push_back(inside ? s.values[i][p] : NAN);
            }
            sink.push(m, float(hi - zBase), s.kept);
        }
    });
}

} // namespace strata::algebra
