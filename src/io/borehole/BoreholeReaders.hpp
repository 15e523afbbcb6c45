#pragma once
// Private to io/borehole: the format-specific readers behind readBoreholes().

#include "io/common/XmlIn.hpp"
#include "strata/io/borehole/BoreholeRead.hpp"

namespace strata::io::detail {

/// Throw ValueError for options no reader can use (a negative tolerance, a quote or line break
/// as the CSV delimiter).
void checkReadOptions(const BoreholeReadOptions& options);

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

/// What a borehole CSV holds, by the columns its header names.
enum class CsvTableRole {
    Combined,  ///< collar and interval columns: read alone
    Collars,   ///< collar positions only: the collars of interval tables
    Intervals, ///< interval depths only: needs a collars table
    Unknown,   ///< neither (readCombinedCsv names what is missing)
};

/// The role of a borehole CSV, from its header line (column names and options.columns).
CsvTableRole csvTableRole(const std::filesystem::path& path, const BoreholeReadOptions& options);

/// Read a collars CSV and the intervals CSVs of its holes (one or more).
field::BoreholeSet readCsvPair(const std::filesystem::path& collarsPath,
                               const std::vector<std::filesystem::path>& intervalsPaths,
                               const BoreholeReadOptions& options);

} // namespace strata::io::detail
