#include "strata/model/TopSurface.hpp"

#include "strata/util/Error.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <memory>
#include <string>

namespace strata::model {

SurfaceFunction surfaceFromGrid(SurfaceGrid surface) {
    surface.grid.validate();
    if (surface.heightsM.size() != surface.grid.cellCount())
        throw ValueError("surface grid: " + std::to_string(surface.heightsM.size()) +
                         " heights for " + std::to_string(surface.grid.cellCount()) + " cells");
    auto s = std::make_shared<const SurfaceGrid>(std::move(surface));
    return [s](double x, double y) {
        const auto& g = s->grid;
        if (!g.cellAt(x, y))
            return std::numeric_limits<double>::quiet_NaN();
        // Continuous cell coordinates of the centres around (x, y), clamped at the edges.
        double fx = std::clamp((x - g.x0) / g.dx - 0.5, 0.0, double(g.nx - 1));
        double fy = std::clamp((y - g.y0) / g.dy - 0.5, 0.0, double(g.ny - 1));
        auto i0 = std::uint32_t(fx), j0 = std::uint32_t(fy);
        auto i1 = std::min(i0 + 1, g.nx - 1), j1 = std::min(j0 + 1, g.ny - 1);
        double tx = fx - i0, ty = fy - j0;
        auto h = [&](std::uint32_t i, std::uint32_t j) {
            return s->heightsM[g.cellNumber({i, j})];
        };
        double v[4] = {h(i0, j0), h(i1, j0), h(i0, j1), h(i1, j1)};
        double w[4] = {(1 - tx) * (1 - ty), tx * (1 - ty), (1 - tx) * ty, tx * ty};
        double sum = 0.0, sw = 0.0, bestW = -1.0,
               nearest = std::numeric_limits<double>::quiet_NaN();
        bool complete = true;
        for (int k = 0; k < 4; ++k) {
            if (!std::isfinite(v[k])) {
                complete = false;
                continue;
            }
            sum += w[k] * v[k], sw += w[k];
            if (w[k] > bestW)
                bestW = w[k], nearest = v[k];
        }
        return complete ? sum / sw : nearest;
    };
}

} // namespace strata::model
