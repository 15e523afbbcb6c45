// Format detection and the readBoreholes() entry points.

#include "strata/io/borehole/BoreholeRead.hpp"

#include "io/borehole/BoreholeReaders.hpp"
#include "io/borehole/TextTable.hpp"

#include "strata/util/Error.hpp"

#include <cmath>
#include <fstream>

namespace strata::io {

namespace {

/// Bytes looked at to tell the formats apart: AGS files begin with their first group.
constexpr std::size_t kSniffBytes = 64 * 1024;

void checkOptions(const BoreholeReadOptions& o) {
    if (!(o.verticalToleranceDeg >= 0.0) || !std::isfinite(o.verticalToleranceDeg))
        throw ValueError(
            "borehole options: verticalToleranceDeg = " + detail::fmt(o.verticalToleranceDeg) +
            " degrees is not a tolerance (>= 0)");
    if (o.delimiter == '"' || o.delimiter == '\n' || o.delimiter == '\r')
        throw ValueError("borehole options: a quote or line break cannot be the CSV delimiter");
}

} // namespace

BoreholeFormat detectBoreholeFormat(const std::filesystem::path& path) {
    std::error_code ec;
    if (!std::filesystem::exists(path, ec))
        throw IoError(path.string() + ": no such file");
    if (std::filesystem::is_directory(path, ec))
        throw IoError(path.string() + ": is a directory, expected a borehole file");
    std::ifstream in(path, std::ios::binary);
    if (!in)
        throw IoError(path.string() + ": cannot open the file");
    std::string head(kSniffBytes, '\0');
    in.read(head.data(), std::streamsize(head.size()));
    head.resize(std::size_t(in.gcount()));
    if (head.starts_with("\xEF\xBB\xBF"))
        head.erase(0, 3);
    // Markup first: XML (the BRO's deliveries); no CSV or AGS line starts with '<'.
    if (auto first = head.find_first_not_of(" \t\r\n");
        first != std::string::npos && head[first] == '<')
        return BoreholeFormat::BroXml;
    std::size_t pos = 0;
    while (pos < head.size()) {
        std::size_t end = head.find('\n', pos);
        std::string line = head.substr(pos, end == std::string::npos ? end : end - pos);
        pos = end == std::string::npos ? head.size() : end + 1;
        if (!line.empty() && line.back() == '\r')
            line.pop_back();
        if (detail::trim(line).empty())
            continue;
        // Only the first field of the first non-blank line decides; a broken quote there is
        // not an AGS descriptor, so the file is left to the CSV reader to report.
        std::string first = detail::trim(line.substr(0, line.find(',')));
        if (first.size() >= 2 && first.front() == '"' && first.back() == '"')
            first = first.substr(1, first.size() - 2);
        if (first == "GROUP")
            return BoreholeFormat::Ags4;
        if (first.starts_with("**"))
            return BoreholeFormat::Ags3;
        return BoreholeFormat::Csv;
    }
    return BoreholeFormat::Csv;
}

field::BoreholeSet readBoreholes(const std::filesystem::path& path,
                                 const BoreholeReadOptions& options) {
    checkOptions(options);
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
    checkOptions(options);
    if (options.format && *options.format != BoreholeFormat::Csv)
        throw UnsupportedError("separate collars and intervals files must be CSV; an AGS file "
                               "holds both in one: read it alone");
    return detail::readCsvPair(collarsPath, intervalsPath, options);
}

} // namespace strata::io
