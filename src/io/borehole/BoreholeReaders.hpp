#pragma once
// Private to io/borehole: the format-specific readers behind readBoreholes().

#include "strata/io/borehole/BoreholeRead.hpp"

namespace strata::io::detail {

/// Read an AGS 4 or AGS 3 file.
field::BoreholeSet readAgs(const std::filesystem::path& path, BoreholeFormat format,
                           const BoreholeReadOptions& options);

/// Read one CSV file holding collar and interval columns.
field::BoreholeSet readCombinedCsv(const std::filesystem::path& path,
                                   const BoreholeReadOptions& options);

/// Read a collars CSV and an intervals CSV.
field::BoreholeSet readCsvPair(const std::filesystem::path& collarsPath,
                               const std::filesystem::path& intervalsPath,
                               const BoreholeReadOptions& options);

} // namespace strata::io::detail
