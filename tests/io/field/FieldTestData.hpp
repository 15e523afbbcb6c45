#pragma once
// Small field values shared by the io/field tests.

#include "strata/field/GridRaster.hpp"
#include "strata/field/PointField.hpp"

#include <cmath>
#include <limits>

namespace strata::test {

/// A 3 x 2 slice at -12.5 m with an unknown cell and a material whose name needs CSV quoting.
inline field::MaterialRaster sliceRaster() {
    field::MaterialRaster r;
    r.grid = Grid2D{155000, 463000, 100, 50, 3, 2, "EPSG:28992"};
    r.materials.add({"klei", "3", std::nullopt});
    r.materials.add({"zand, \"fijn\"", "5", std::nullopt});
    r.values = {1, 2, 0, 2, 2, 1};
    r.height = -12.5;
    return r;
}

/// A 4-column, 3-row section along an L-shaped path of length 40.
inline field::MaterialRaster sectionRaster() {
    field::MaterialRaster r;
    r.plane = field::RasterPlane::Vertical;
    r.grid = Grid2D{0, -10, 10, 0.5, 4, 3, "EPSG:28992"};
    r.materials.add({"klei", "3", std::nullopt});
    r.materials.add({"veen", "1", std::nullopt});
    r.path = {{1000, 2000}, {1020, 2000}, {1020, 2020}};
    r.values = {1, 1, 2, 2, 2, 1, 1, 0, 0, 0, 0, 0};
    return r;
}

/// A thickness map with a NaN cell.
inline field::ScalarRaster thicknessRaster() {
    return {Grid2D{155000, 463000, 25, 25, 2, 2, "EPSG:28992"},
            "klei thickness",
            "m",
            {1.5, std::numeric_limits<double>::quiet_NaN(), 0.1, 3.25}};
}

} // namespace strata::test
