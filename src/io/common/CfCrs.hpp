#pragma once
// Private to io: the CF description of a model's SRS in the NetCDF writers (grid mapping
// attributes, crs_wkt, and the standard names and units of x and y), shared by the stack and
// voxel formats so that both are georeferenced the same way.

#include "io/common/NetcdfFile.hpp"

#include <string>

namespace strata::io {

/// Standard names and units of the horizontal coordinate variables for an SRS.
struct CfHorizontalAxes {
    std::string xStandardName = "projection_x_coordinate"; ///< or "longitude"
    std::string yStandardName = "projection_y_coordinate"; ///< or "latitude"
    std::string xUnits = "m";                              ///< or "degrees_east"
    std::string yUnits = "m";                              ///< or "degrees_north"
};

/// The axes of `srs` (any identifier, empty or unparsable included): projected metres unless
/// the srs layer knows it as geographic.
CfHorizontalAxes cfHorizontalAxes(const std::string& srs);

/// Writes grid_mapping_name, the projection and ellipsoid parameters and crs_wkt on the
/// (defined, in define mode) grid mapping variable `var`, when the srs layer knows `srs`;
/// returns false and writes nothing otherwise. Throws IoError naming the file on failure.
bool putCfGridMapping(const NetcdfFile& file, int var, const std::string& srs);

} // namespace strata::io
