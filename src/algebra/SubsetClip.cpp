// Clipping by a box (thesis table 4.2, subset): a sub-grid of the cells whose centres are in
// the box, intervals cut at its bottom and top, built with the parallel stack builder.

#include "strata/algebra/Subset.hpp"

#include "strata/core/StackBuilder.hpp"
#include "strata/util/Error.hpp"
#include "strata/util/Text.hpp"

#include <algorithm>
#include <cmath>
#include <vector>

namespace strata::algebra {

namespace {

std::string boxText(const ClipBox& b) {
    return "(" + shortestDecimal(b.xmin) + " " + shortestDecimal(b.ymin) + " " +
           shortestDecimal(b.zmin) + ", " + shortestDecimal(b.xmax) + " " +
           shortestDecimal(b.ymax) + " " + shortestDecimal(b.zmax) + ")";
}

/// First and one-past-last index of the cell centres origin + (k + 1/2) size in [lo, hi].
std::pair<std::uint32_t, std::uint32_t> centresIn(double origin, double size, std::uint32_t n,
                                                  double lo, double hi) {
    std::uint32_t first = n, last = 0;
    // A scan instead of floor/ceil arithmetic so a centre exactly on an edge counts the same
    // way as the centre test below; n is one grid axis, so this is cheap.
    for (std::uint32_t k = 0; k < n; ++k) {
        const double c = origin + (double(k) + 0.5) * size;
        if (c >= lo && c <= hi) {
            first = std::min(first, k);
            last = k + 1;
        }
    }
    return {first, std::max(first, last)};
}

} // namespace

StackGrid clip(const StackGrid& grid, const ClipBox& box) {
    const double v[] = {box.xmin, box.ymin, box.zmin, box.xmax, box.ymax, box.zmax};
    if (!std::all_of(std::begin(v), std::end(v), [](double x) { return std::isfinite(x); }) ||
        !(box.xmin <= box.xmax) || !(box.ymin <= box.ymax) || !(box.zmin < box.zmax))
        throw ValueError("clip: box " + boxText(box) +
                         " must be finite with xmin <= xmax, ymin <= ymax and zmin < zmax; "
                         "give it as xmin ymin zmin xmax ymax zmax");
    const Grid2D& g = grid.grid();
    auto [i0, i1] = centresIn(g.x0, g.dx, g.nx, box.xmin, box.xmax);
    auto [j0, j1] = centresIn(g.y0, g.dy, g.ny, box.ymin, box.ymax);
    if (i0 >= i1 || j0 >= j1)
        throw ValueError("clip: no cell centre of the grid lies in the box " + boxText(box) +
                         "; the grid covers x " + shortestDecimal(g.x0) + " to " +
                         shortestDecimal(g.x0 + g.nx * g.dx) + ", y " + shortestDecimal(g.y0) +
                         " to " + shortestDecimal(g.y0 + g.ny * g.dy) +
                         "; give a box that overlaps it");

    StackBuildSpec spec;
    spec.grid = Grid2D{g.x0 + i0 * g.dx, g.y0 + j0 * g.dy, g.dx, g.dy, i1 - i0, j1 - j0, g.srs};
    spec.zBase = std::max(box.zmin, grid.zBase());
    spec.materials = grid.materials();
    for (const auto& p : grid.properties())
        spec.properties.push_back({p.name, p.unit});
    spec.cellFlags = !grid.cellFlags().empty();
    // Old tops are metres above the old base; the shift moves them above the new one.
    const double shift = grid.zBase() - spec.zBase;
    const double topLimit = box.zmax - spec.zBase;
    const std::uint32_t nx = spec.grid.nx;
    const auto& props = grid.properties();
    const auto flags = grid.cellFlags();
    // Plain copies: clang 14 cannot capture structured bindings in a lambda.
    const std::uint32_t firstI = i0, firstJ = j0;
    StackProducer producer = [&](std::uint64_t cell, StackSink& sink) {
        const std::uint64_t src =
            g.cellNumber({firstI + std::uint32_t(cell % nx), firstJ + std::uint32_t(cell / nx)});
        if (!flags.empty())
            sink.setFlags(flags[src]);
        if (!(topLimit > 0.0))
            return; // the box lies wholly below the model's base
        const std::uint64_t first = grid.offsets()[src], end = grid.offsets()[src + 1];
        std::vector<float> values(props.size());
        for (std::uint64_t k = first; k < end; ++k) {
            const double top = std::min(double(grid.tops()[k]) + shift, topLimit);
            if (!(top > 0.0))
                continue; // wholly below the box
            for (std::size_t p = 0; p < props.size(); ++p)
                values[p] = props[p].values[k];
            sink.push(grid.materialIds()[k], float(top), values);
            if (top >= topLimit)
                break;
        }
    };
    return buildStackGrid(spec, producer);
}

} // namespace strata::algebra
