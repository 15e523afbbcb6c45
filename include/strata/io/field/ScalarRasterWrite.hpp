#pragma once
/// @file ScalarRasterWrite.hpp
/// @brief Writers of scalar maps (horizon top, base, thickness) as CSV and NetCDF-4 / CF.
/// GeoTIFF is in io/raster/GeoTiffWriter.hpp.

#include "strata/field/GridRaster.hpp"

#include <filesystem>

namespace strata::io {

/// Write one RFC 4180 record x,y,value per cell centre (header first, rows south to north, x
/// fastest, CRLF); NaN is an empty field. Atomic. Throws ValueError for a value count that is
/// not nx * ny, IoError if the file cannot be written.
void writeScalarRasterCsv(const field::ScalarRaster& raster, const std::filesystem::path& path);

/// Write a NetCDF-4 / CF-1.8 file with dimensions (y, x), CF x, y coordinates, the grid mapping
/// of the SRS, and one double variable named after the raster (letters, digits and '_'; "value"
/// when the name is empty) with long_name = the name, units, and _FillValue NaN. Deterministic
/// bytes; atomic. Throws as writeScalarRasterCsv().
void writeScalarRasterNetcdf(const field::ScalarRaster& raster, const std::filesystem::path& path);

} // namespace strata::io
