#pragma once
/// @file MaterialRasterWrite.hpp
/// @brief Writers of categorical rasters (horizontal slices, vertical sections) as CSV and as
/// NetCDF-4 / CF. PNG images are in io/image/MaterialPng.hpp.

#include "strata/field/GridRaster.hpp"

#include <filesystem>

namespace strata::io {

/// Write one RFC 4180 record per cell (CRLF line ends, header first, rows bottom to top, x
/// fastest). A slice has the columns x,y,z,material_code,material_name (cell centres, z = the
/// slice height); a section distance,x,y,z,material_code,material_name (distance along the
/// path of the column centre, its map point, and the row-centre height, metres above datum).
/// Unknown cells carry the table's unknown entry. Numbers are shortest round-trip decimals.
/// Atomic (temporary file + rename). Throws ValueError for a value count that is not nx * ny or
/// an id not in the table, IoError if the file cannot be written.
void writeMaterialRasterCsv(const field::MaterialRaster& raster, const std::filesystem::path& path);

/// Write a NetCDF-4 / CF-1.8 file: variable `material` (ushort) with flag_values and
/// flag_meanings (the material names as CF words, as in the stack files) and the
/// material_name / material_code tables. A slice has dimensions (y, x) with CF x, y coordinates,
/// the grid mapping of the SRS and a scalar `height` (m); a section has dimensions (z, distance),
/// the auxiliary coordinates column_x(distance), column_y(distance) of each column's map point
/// and the path vertices path_x, path_y(vertex). Deterministic bytes; atomic. Throws as
/// writeMaterialRasterCsv().
void writeMaterialRasterNetcdf(const field::MaterialRaster& raster,
                               const std::filesystem::path& path);

} // namespace strata::io
