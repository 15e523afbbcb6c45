#include "strata/core/GridSampling.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace strata {

double sampleNearest(const Grid2D& g, std::span<const double> values, double x, double y) {
    const auto cell = g.cellAt(x, y);
    return cell ? values[g.cellNumber(*cell)] : std::numeric_limits<double>::quiet_NaN();
}

double sampleBilinear(const Grid2D& g, std::span<const double> values, double x, double y) {
    const double here = sampleNearest(g, values, x, y);
    if (std::isnan(here)) return here;
    // Fractional position between cell centres, clamped to the outermost centres.
    const double fx = std::clamp((x - g.x0) / g.dx - 0.5, 0.0, double(g.nx - 1));
    const double fy = std::clamp((y - g.y0) / g.dy - 0.5, 0.0, double(g.ny - 1));
    const auto i0 = std::uint32_t(fx), j0 = std::uint32_t(fy);
    const std::uint32_t i1 = std::min(i0 + 1, g.nx - 1), j1 = std::min(j0 + 1, g.ny - 1);
    const double tx = fx - i0, ty = fy - j0;
    const double w[4] = {(1 - tx) * (1 - ty), tx * (1 - ty), (1 - tx) * ty, tx * ty};
    const double v[4] = {values[g.cellNumber({i0, j0})], values[g.cellNumber({i1, j0})],
                         values[g.cellNumber({i0, j1})], values[g.cellNumber({i1, j1})]};
    double sum = 0.0, weight = 0.0;
    for (int k = 0; k < 4; ++k)
        if (!std::isnan(v[k]) && w[k] > 0.0) sum += w[k] * v[k], weight += w[k];
    return weight > 0.0 ? sum / weight : here;
}

} // namespace strata
