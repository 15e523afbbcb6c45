#include "strata/algebra/Overlay.hpp"

#include "strata/algebra/Congruence.hpp"

#include "strata/core/StackBuilder.hpp"
#include "strata/util/Error.hpp"
#include "strata/util/Text.hpp"

#include <algorithm>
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
};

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
    const Grid2D& grid = spec.grid;

    return buildStackGrid(spec, [&](std::uint64_t cell, StackSink& sink) {
        thread_local Scratch s;
        s.boundaries.clear();
        s.base.assign(n, 0.0);
        s.top.resize(n);
        s.cursor.assign(n, 0);
        s.material.resize(n);
        s.values.resize(n);
        s.spans.resize(n);
        s.stamp.assign(n, 0);
        for (std::size_t i = 0; i < n; ++i) {
            const auto& in = *inputs[i];
            const auto st = in.stack(cell);
            s.boundaries.push_back({in.zBase(), std::uint32_t(i), -1});
            for (std::size_t k = 0; k < st.size(); ++k)
                s.boundaries.push_back(
                    {in.zBase() + double(st.top[k]), std::uint32_t(i), std::int64_t(k)});
            s.top[i].resize(st.size());
            s.values[i].resize(in.properties().size());
        }
        std::sort(s.boundaries.begin(), s.boundaries.end(),
                  [](const Boundary& a, const Boundary& b) {
                      if (a.z != b.z)
                          return a.z < b.z;
                      if (a.input != b.input)
                          return a.input < b.input;
                      return a.interval < b.interval;
                  });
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
            if (m >= tableSize)
                throw ValueError(
                    "overlay: the rule gave material id " + std::to_string(m) + " in cell (" +
                    std::to_string(piece.cell.i) + ", " + std::to_string(piece.cell.j) + ") at " +
                    shortestDecimal(lo) + " m, but the result table has only ids 0 to " +
                    std::to_string(tableSize - 1) + "; add the material to the result table");
            sink.push(m, float(hi - zBase));
        }
    });
}

} // namespace strata::algebra
