#pragma once
// strata convert --dem: the DEM as the top surface of a borehole model, in the boreholes' SRS,
// with its coverage of the model's cells checked.

#include "Streams.hpp"

#include "strata/core/Grid2D.hpp"
#include "strata/model/TopSurface.hpp"

#include <string>

namespace strata::cli {

/// A DEM made ready for a borehole set.
struct DemSurface {
    model::SurfaceFunction height; ///< ground height at (x, y) in the set's SRS, NaN outside
    std::string description;       ///< "FILE (SRS)" for messages
};

/// Read `path` and give its heights at points of `setSrs`: directly when the SRSs are the
/// same identifier, through the srs layer when both are convertible, else ValueError naming
/// both. A DEM or set without an SRS is taken to be in the other's, with a warning on `s`.
DemSurface readDemSurface(const std::string& path, const std::string& setSrs, const Streams& s);

/// Print the share of `grid`'s cell centres the DEM has a height for; a warning below 100 %,
/// ValueError when it covers no cell.
void checkDemCoverage(const DemSurface& dem, const Grid2D& grid, const Streams& s);

} // namespace strata::cli
