#pragma once
/// @file GeoTiffWriter.hpp
/// @brief Scalar maps (horizon top, base, thickness; zone rasters) written as single-band
/// GeoTIFF through GDAL, the form GIS users load in QGIS.

#include "strata/field/GridRaster.hpp"

#include <filesystem>

namespace strata::io {

/// How writeGeoTiff() stores the values.
struct GeoTiffWriteOptions {
    bool float32 = false; ///< store Float32 (half the bytes, ~7 digits) instead of Float64
    int deflateLevel = 6; ///< DEFLATE level 1-9 with the floating-point predictor; 0 = none
};

/// Write `raster` as a north-up GeoTIFF: one band of the values (NaN declared as nodata), the
/// geotransform from its Grid2D (origin = north-west corner, pixel size dx, -dy), the band
/// description = raster.name and unit type = raster.unit, and the CRS of grid.srs as GDAL's
/// SetFromUserInput reads it (EPSG:n, WKT, PROJ; no SRS when empty). The file appears only
/// complete (temporary file + rename) and its bytes depend only on the input. Throws
/// ValueError for an empty grid, a raster whose value count is not nx * ny, an SRS GDAL cannot
/// read, or a deflate level outside 0-9; IoError if the file cannot be written.
void writeGeoTiff(const field::ScalarRaster& raster, const std::filesystem::path& path,
                  const GeoTiffWriteOptions& options = {});

} // namespace strata::io
