#include "strata/model/TopSurface.hpp"

#include "strata/core/GridSampling.hpp"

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
    return [s](double x, double y) { return sampleBilinear(s->grid, s->heightsM, x, y); };
}

} // namespace strata::model
