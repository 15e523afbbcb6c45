// Horizontal slice at one height (thesis table 4.2, subset): f_m at every cell centre.

#include "strata/algebra/Subset.hpp"

#include "strata/util/Error.hpp"
#include "strata/util/Text.hpp"

#include <cmath>

namespace strata::algebra {

field::MaterialRaster slice(const StackGrid& grid, double heightM) {
    if (!std::isfinite(heightM))
        throw ValueError("slice: height " + shortestDecimal(heightM) +
                         " m is not finite; give a height in metres above the datum");
    field::MaterialRaster out;
    out.plane = field::RasterPlane::Horizontal;
    out.grid = grid.grid();
    out.materials = grid.materials();
    out.height = heightM;
    const std::uint64_t cells = grid.cellCount();
    out.values.assign(cells, kUnknownMaterial);
    // One subtraction in double, as StackGrid::sample does, so slice and sample agree exactly.
    const double h = heightM - grid.zBase();
    const long long n = static_cast<long long>(cells);
#pragma omp parallel for schedule(static) if (cells > 16384)
    for (long long c = 0; c < n; ++c)
        out.values[std::size_t(c)] = grid.stack(std::uint64_t(c)).materialAt(h);
    return out;
}

} // namespace strata::algebra
