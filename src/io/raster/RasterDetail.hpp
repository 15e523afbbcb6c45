#pragma once
// Private to io/raster: the reader behind RasterFormat::Gdal, and georeferencing helpers
// shared with the ASCII grid reader.

#include "strata/io/raster/Raster.hpp"

#include <filesystem>
#include <string>

namespace strata::io::detail {

/// Read one band through GDAL (see readRaster()).
RasterGrid readGdalRaster(const std::filesystem::path& path, const RasterReadOptions& options);

/// The SRS identifier and WKT of a .prj file (ESRI or OGC WKT, PROJ string, "EPSG:n");
/// ParseError naming the file if GDAL cannot read it.
struct SrsText {
    std::string id;  ///< identifier as srsIdentifier() makes it
    std::string wkt; ///< WKT2
};
SrsText readPrjFile(const std::filesystem::path& prj);

} // namespace strata::io::detail
