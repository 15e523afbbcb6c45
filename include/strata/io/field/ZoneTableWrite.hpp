#pragma once
/// @file ZoneTableWrite.hpp
/// @brief The zone table of a zonal operation as CSV.

#include "strata/field/ZoneTable.hpp"

#include <filesystem>

namespace strata::io {

/// Write RFC 4180 records zone,code,percent,volume_m3,zone_volume_m3 (CRLF, header first, rows
/// in table order; the measured material is the table's, not a column). Fields with commas,
/// quotes or line breaks are quoted. Atomic. Throws IoError if the file cannot be written.
void writeZoneTableCsv(const field::ZoneTable& table, const std::filesystem::path& path);

} // namespace strata::io
