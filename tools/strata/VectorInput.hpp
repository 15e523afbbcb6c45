#pragma once
// Vector layers for `strata render --vector`: points and polylines from CSV (x, y, z and an
// optional id grouping rows into polylines) or GeoJSON (Point, MultiPoint, LineString,
// MultiLineString; 2-D coordinates are put on the model's top surface).

#include "Streams.hpp"

#include "strata/core/StackGrid.hpp"
#include "strata/render/RenderOptions.hpp"

#include <functional>
#include <optional>
#include <string>

namespace strata::cli {

/// The height of a model's top surface at map (x, y), metres above the datum, or nothing
/// where the model has no stack or an empty one.
using TopSurfaceFn = std::function<std::optional<double>(double x, double y)>;

/// The top surface of a grid of stacks.
TopSurfaceFn topSurfaceOf(const StackGrid& grid);

/// Read one vector layer for a model whose top surface is `top`, drawn in `colour`. Rows or coordinates that carry no
/// position (missing or non-finite numbers; 2-D positions outside the model) are skipped
/// with a warning on s.err naming file and line; ParseError for a file with nothing usable.
render::VectorLayer readVectorLayer(const std::string& path, const TopSurfaceFn& top,
                                    Rgb colour, const Streams& s);

} // namespace strata::cli
