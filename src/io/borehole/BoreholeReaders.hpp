#pragma once
// Private to io/borehole: the format-specific readers behind readBoreholes().

#include "io/common/XmlIn.hpp"
#include "strata/io/borehole/BoreholeRead.hpp"

namespace strata::io::detail {

/// Read an AGS 4 or AGS 3 file.
field::BoreholeSet readAgs(const std::filesystem::path& path, BoreholeFormat format,
                           const BoreholeReadOptions& options);

/// Read one CSV file holding collar and interval columns.
field::BoreholeSet readCombinedCsv(const std::filesystem::path& path,
                                   const BoreholeReadOptions& options);

/// Read a BRO XML file (BHR-GT, BHR-G, BHR-P; dispatchDataResponse or registrationRequest).
field::BoreholeSet readBroXml(const std::filesystem::path& path,
                              const BoreholeReadOptions& options);

/// Read BRO XML from a file or from memory (the fuzz target), through the hardened XmlIn.
field::BoreholeSet readBroXmlSource(const xml::XmlSource& source,
                                    const BoreholeReadOptions& options);

/// Read a collars CSV and an intervals CSV.
field::BoreholeSet readCsvPair(const std::filesystem::path& collarsPath,
                               const std::filesystem::path& intervalsPath,
                               const BoreholeReadOptions& options);

} // namespace strata::io::detail
