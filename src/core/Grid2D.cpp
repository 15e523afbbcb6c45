#include "strata/core/Grid2D.hpp"

#include "strata/util/Error.hpp"
#include "strata/util/Text.hpp"

#include <cmath>
#include <string>

namespace strata {

std::optional<CellIndex> Grid2D::cellAt(double x, double y) const {
    if (nx == 0 || ny == 0) return std::nullopt;
    double fx = (x - x0) / dx;
    double fy = (y - y0) / dy;
    // The comparisons are false for NaN, so NaN falls outside.
    if (!(fx >= 0.0 && fy >= 0.0 && fx <= double(nx) && fy <= double(ny))) return std::nullopt;
    auto i = static_cast<std::uint32_t>(fx);
    auto j = static_cast<std::uint32_t>(fy);
    // The last column and row are closed: the east and north edges belong to them.
    if (i == nx) --i;
    if (j == ny) --j;
    return CellIndex{i, j};
}

void Grid2D::validate() const {
    auto bad = [](const std::string& what) { throw ValueError("grid: " + what); };
    if (!std::isfinite(x0) || !std::isfinite(y0))
        bad("origin (" + shortestDecimal(x0) + ", " + shortestDecimal(y0) + ") is not finite");
    // shortestDecimal, not std::to_string: a width of -1e-9 is not "-0.000000".
    if (!(dx > 0.0) || !std::isfinite(dx))
        bad("cell width dx = " + shortestDecimal(dx) + " is not > 0");
    if (!(dy > 0.0) || !std::isfinite(dy))
        bad("cell height dy = " + shortestDecimal(dy) + " is not > 0");
    if (nx == 0 || ny == 0)
        bad("size " + std::to_string(nx) + " x " + std::to_string(ny) + " has no cells");
}

} // namespace strata
