#pragma once
// Vector layers for `strata render --vector`: points and polylines from CSV (x, y, z and an
// optional id grouping rows into polylines) or GeoJSON (Point, MultiPoint, LineString,
// MultiLineString; 2-D coordinates are put on the model's top surface).

#include "Streams.hpp"

#include "strata/core/StackGrid.hpp"
#include "strata/render/RenderOptions.hpp"

#include <string>

namespace strata::cli {

/// Read one vector layer for `grid`, drawn in `colour`. Rows or coordinates that carry no
/// position (missing or non-finite numbers; 2-D positions outside the model) are skipped
/// with a warning on s.err naming file and line; ParseError for a file with nothing usable.
render::VectorLayer readVectorLayer(const std::string& path, const StackGrid& grid, Rgb colour,
                                    const Streams& s);

} // namespace strata::cli
