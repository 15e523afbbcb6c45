#pragma once
/// @file PointFieldWrite.hpp
/// @brief Writers of point fields (values at points) as CSV and as NetCDF-4 / CF discrete
/// sampling geometry (featureType point).

#include "strata/field/PointField.hpp"

#include <filesystem>

namespace strata::io {

/// Write one RFC 4180 record per point (CRLF, header first, points in order): x,y,z,value for a
/// scalar field, x,y,z,nx,ny,nz for a vector field; NaN is an empty field. Atomic. Throws
/// ValueError unless components is 1 or 3 and values.size() == points.size() * components;
/// IoError if the file cannot be written.
void writePointFieldCsv(const field::PointField& field, const std::filesystem::path& path);

/// Write a NetCDF-4 / CF-1.8 point feature collection: dimension obs, coordinates x, y, z(obs)
/// (z in metres, positive up), the grid mapping of the SRS, and the value as one double variable
/// named after the field (or "value"), or three (<name>_x, <name>_y, <name>_z) for a vector,
/// each with coordinates = "x y z", units and _FillValue NaN. Deterministic bytes; atomic.
/// Throws as writePointFieldCsv().
void writePointFieldNetcdf(const field::PointField& field, const std::filesystem::path& path);

} // namespace strata::io
