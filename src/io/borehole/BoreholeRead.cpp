// Format detection and the readBoreholes() entry points.

#include "strata/io/borehole/BoreholeRead.hpp"

#include "io/borehole/BoreholeReaders.hpp"
#include "io/borehole/TextTable.hpp"

#include "strata/util/CsvReader.hpp"
#include "strata/util/Error.hpp"

#include <cmath>
#include <fstream>

namespace strata::io {

namespace {

/// Bytes looked at to tell the formats apart: AGS files begin with their first group.
constexpr std::size_t kSniffBytes = 64 * 1024;


/// True if the first non-blank character (after a UTF-8 BOM) is '<': an XML document.
bool startsWithMarkup(const std::filesystem::path& path) {
    std::ifstream in(path, std::ios::binary);
    if (!in)
        throw IoError(path.string() + ": cannot open the file");
    std::string head(4096, '\0');
    in.read(head.data(), std::streamsize(head.size()));
    head.resize(std::size_t(in.gcount()));
    if (head.starts_with("\xEF\xBB\xBF"))
        head.erase(0, 3);
    // UTF-16 XML (libxml2 reads it): a byte-order mark, then '<' as a 16-bit unit.
    if (head.starts_with(std::string_view("\xFF\xFE<\0", 4)) ||
        head.starts_with(std::string_view("\xFE\xFF\0<", 4)))
        return true;
    const auto first = head.find_first_not_of(" \t\r\n");
    return first != std::string::npos && head[first] == '<';
}

} // namespace

BoreholeFormat detectBoreholeFormat(const std::filesystem::path& path) {
    std::error_code ec;
    if (!std::filesystem::exists(path, ec))
        throw IoError(path.string() + ": no such file");
    if (std::filesystem::is_directory(path, ec))
        throw IoError(path.string() + ": is a directory, expected a borehole file");
    // Only the first field of the first record decides; a broken quote or a first record
    // longer than the sniff is not an AGS descriptor, so the file is left to the CSV reader
    // to report. Markup first: XML (the BRO's deliveries); no CSV or AGS record starts
    // with '<'.
    if (startsWithMarkup(path))
        return BoreholeFormat::BroXml;
    CsvReaderOptions options;
    options.delimiter = ',';
    options.maxRecordBytes = kSniffBytes;
    try {
        CsvReader reader(path, options);
        CsvRecord first;
        if (!reader.next(first))
            return BoreholeFormat::Csv;
        if (first.fields.front() == "GROUP")
            return BoreholeFormat::Ags4;
        if (first.fields.front().starts_with("**"))
            return BoreholeFormat::Ags3;
    } catch (const ParseError&) {
    }
    return BoreholeFormat::Csv;
}

field::BoreholeSet readBoreholes(const std::filesystem::path& path,
                                 const BoreholeReadOptions& options) {
    detail::checkReadOptions(options);
    const BoreholeFormat format = options.format ? *options.format : detectBoreholeFormat(path);
    if (format == BoreholeFormat::Csv)
        return detail::readCombinedCsv(path, options);
    if (format == BoreholeFormat::BroXml)
        return detail::readBroXml(path, options);
    return detail::readAgs(path, format, options);
}

field::BoreholeSet readBoreholes(const std::filesystem::path& collarsPath,
                                 const std::filesystem::path& intervalsPath,
                                 const BoreholeReadOptions& options) {
    detail::checkReadOptions(options);
    if (options.format && *options.format != BoreholeFormat::Csv)
        throw UnsupportedError("separate collars and intervals files must be CSV; an AGS file "
                               "holds both in one: read it alone");
    return detail::readCsvPair(collarsPath, {intervalsPath}, options);
}

namespace detail {

void checkReadOptions(const BoreholeReadOptions& o) {
    if (!(o.verticalToleranceDeg >= 0.0) || !std::isfinite(o.verticalToleranceDeg))
        throw ValueError(
            "borehole options: verticalToleranceDeg = " + detail::fmt(o.verticalToleranceDeg) +
            " degrees is not a tolerance (>= 0)");
    if (o.delimiter == '"' || o.delimiter == '\n' || o.delimiter == '\r')
        throw ValueError("borehole options: a quote or line break cannot be the CSV delimiter");
}

} // namespace detail

} // namespace strata::io
