#pragma once
/// @file PointField.hpp
/// @brief A sampled geo-field (S&IBGF): values at points, e.g. normals at isosurface points or
/// distances at the representative geo-atoms of intervals (thesis table 4.2).

#include "strata/core/StackGrid.hpp"

#include <cstdint>
#include <string>
#include <vector>

namespace strata::field {

/// Values at points: `components` values per point (1 for a scalar, 3 for a vector).
struct PointField {
    std::string srs;                ///< SRS of x and y, as in Grid2D::srs
    std::string name;               ///< name of the value, e.g. "distance" or "normal"
    std::string unit;               ///< UCUM unit of the value, e.g. "m"; empty if none
    std::uint32_t components = 1;   ///< values per point: 1 (scalar) or 3 (vector x, y, z)
    std::vector<Point3> points;     ///< positions: x, y in SRS units, z metres above datum
    std::vector<double> values;     ///< points.size() * components values, point after point
    /// Number of points.
    std::size_t size() const { return points.size(); }
    friend bool operator==(const PointField&, const PointField&) = default;
};

} // namespace strata::field
