// Several borehole files (BRO delivers one hole per file, projects split AGS files) read
// into one set.

#include "strata/io/borehole/BoreholeRead.hpp"

#include "io/borehole/BoreholeReaders.hpp"
#include "io/borehole/TextTable.hpp"

#include "strata/srs/Srs.hpp"
#include "strata/srs/Transform.hpp"
#include "strata/util/CsvReader.hpp"
#include "strata/util/Error.hpp"
#include "strata/util/Text.hpp"

#include <algorithm>
#include <cmath>
#include <map>

namespace strata::io {

namespace {

bool isBoreholeExtension(const std::filesystem::path& p) {
    const std::string e = asciiLower(p.extension().string());
    return e == ".csv" || e == ".ags" || e == ".txt" || e == ".xml";
}

/// Same SRS: equal identifiers in any written form; text compared when one does not parse.
bool sameSrs(const std::string& a, const std::string& b) {
    if (asciiLower(a) == asciiLower(b))
        return true;
    try {
        return srs::Srs::parse(a) == srs::Srs::parse(b);
    } catch (const Error&) {
        return false;
    }
}

bool sameLog(const field::Borehole& a, const field::Borehole& b) {
    auto close = [](double p, double q) {
        return (std::isnan(p) && std::isnan(q)) || std::fabs(p - q) <= 1e-6;
    };
    if (!close(a.x, b.x) || !close(a.y, b.y) || !close(a.collarZ, b.collarZ) ||
        a.intervals.size() != b.intervals.size())
        return false;
    for (std::size_t k = 0; k < a.intervals.size(); ++k) {
        const auto &p = a.intervals[k], &q = b.intervals[k];
        if (p.unit != q.unit || !close(p.topDepthM, q.topDepthM) ||
            !close(p.baseDepthM, q.baseDepthM))
            return false;
    }
    return true;
}

/// The file part of a "file:line" source, for messages.
std::string fileOf(const std::string& source) {
    auto colon = source.rfind(':');
    return colon == std::string::npos ? source : source.substr(0, colon);
}

/// One read of readBoreholeFiles: a file alone, or a collars CSV and its intervals CSVs.
struct FileRead {
    std::filesystem::path file;                   ///< the file, or the collars table
    std::vector<std::filesystem::path> intervals; ///< the intervals tables; none: a file alone
};

/// The reads of `files`: an export often splits boreholes into a table of collars and one or
/// more tables of intervals, so a CSV of collars only is the collars of every CSV of intervals
/// only among the files, when it is the one such table; with several, which belongs to which
/// cannot be told, and the user names the pair with --intervals.
std::vector<FileRead> pairCollarTables(const std::vector<std::filesystem::path>& files,
                                       const BoreholeReadOptions& options) {
    std::vector<FileRead> reads;
    if (options.format && *options.format != BoreholeFormat::Csv) {
        for (const auto& f : files) reads.push_back({f, {}});
        return reads;
    }
    std::vector<detail::CsvTableRole> roles;
    std::vector<std::filesystem::path> collars;
    bool intervalTables = false;
    for (const auto& f : files) {
        auto role = detail::CsvTableRole::Unknown;
        if (!options.format && detectBoreholeFormat(f) != BoreholeFormat::Csv)
            role = detail::CsvTableRole::Combined; // AGS or BRO XML: read alone
        else
            role = detail::csvTableRole(f, options);
        roles.push_back(role);
        if (role == detail::CsvTableRole::Collars) collars.push_back(f);
        intervalTables = intervalTables || role == detail::CsvTableRole::Intervals;
    }
    if (intervalTables && collars.size() > 1) {
        std::vector<std::string> names;
        for (const auto& c : collars) names.push_back(c.string());
        throw ParseError("borehole files: " + joinCsvNames(names) +
                         " all hold collars only; which are the collars of which intervals "
                         "table cannot be told: read each pair with --intervals");
    }
    // The collars are read once, with every intervals table, where the first of those was.
    for (std::size_t k = 0; k < files.size(); ++k) {
        if (roles[k] == detail::CsvTableRole::Collars && intervalTables) continue;
        if (roles[k] != detail::CsvTableRole::Intervals || collars.empty()) {
            reads.push_back({files[k], {}});
            continue;
        }
        auto pair = std::find_if(reads.begin(), reads.end(),
                                 [&](const FileRead& r) { return r.file == collars.front(); });
        if (pair == reads.end()) pair = reads.insert(reads.end(), {collars.front(), {}});
        pair->intervals.push_back(files[k]);
    }
    return reads;
}

} // namespace

field::BoreholeSet reprojectBoreholes(field::BoreholeSet set, const std::string& srs) {
    srs::Transform t(srs::Srs::parse(set.srs), srs::Srs::parse(srs));
    // Collars are (x, y) = (easting, northing) or (longitude, latitude): the CRS's own axis
    // order is applied by the transform; lat/long CRSs store x = longitude in the readers.
    const auto axes = t.source().axes();
    const bool latFirst = !axes.empty() && axes.front().abbreviation == "Lat";
    const auto outAxes = t.target().axes();
    const bool outLatFirst = !outAxes.empty() && outAxes.front().abbreviation == "Lat";
    const auto convert = [&](double& x, double& y) {
        const srs::Coord3 c = latFirst ? srs::Coord3{y, x, 0.0} : srs::Coord3{x, y, 0.0};
        const auto out = t.apply(c);
        x = outLatFirst ? out.y : out.x;
        y = outLatFirst ? out.x : out.y;
    };
    for (auto& h : set.holes) {
        convert(h.x, h.y);
        for (auto& v : h.intervals)
            if (!std::isnan(v.midX)) convert(v.midX, v.midY);
    }
    set.srs = t.target().shortId();
    return set;
}

std::vector<std::filesystem::path> boreholeFilesIn(const std::filesystem::path& directory) {
    std::error_code ec;
    std::vector<std::filesystem::path> files;
    for (std::filesystem::directory_iterator it(directory, ec), end; !ec && it != end;
         it.increment(ec))
        if (it->is_regular_file(ec) && isBoreholeExtension(it->path()))
            files.push_back(it->path());
    if (ec)
        throw IoError(directory.string() + ": cannot list the directory: " + ec.message());
    if (files.empty())
        throw IoError(directory.string() +
                      ": the directory holds no borehole file (.csv, .ags, .txt, .xml)");
    std::sort(files.begin(), files.end());
    return files;
}

field::BoreholeSet readBoreholeFiles(const std::vector<std::filesystem::path>& paths,
                                     const BoreholeReadOptions& options) {
    std::vector<std::filesystem::path> files;
    for (const auto& p : paths) {
        std::error_code ec;
        if (std::filesystem::is_directory(p, ec)) {
            auto inside = boreholeFilesIn(p);
            files.insert(files.end(), inside.begin(), inside.end());
        } else {
            files.push_back(p);
        }
    }
    if (files.empty())
        throw ValueError("borehole files: none given");
    detail::checkReadOptions(options);
    const auto jobs = pairCollarTables(files, options);
    field::BoreholeSet all;
    std::string srsFile;
    std::map<std::string, std::size_t> index;
    for (const auto& [file, intervals] : jobs) {
        auto set = intervals.empty() ? readBoreholes(file, options)
                                     : detail::readCsvPair(file, intervals, options);
        if (!set.srs.empty()) {
            if (all.srs.empty()) {
                all.srs = set.srs, srsFile = file.string();
            } else if (!sameSrs(all.srs, set.srs)) {
                const std::string from = set.srs;
                try {
                    set = reprojectBoreholes(std::move(set), all.srs);
                } catch (const Error& e) {
                    throw ParseError(file.string() + ": SRS '" + from + "' differs from '" +
                                     all.srs + "' of " + srsFile +
                                     " and cannot be converted to it (" + e.what() +
                                     "); one borehole set has one SRS (give --srs if the files "
                                     "only differ in how they name it)");
                }
                all.notes.push_back({field::ReadNoteKind::Reprojected, "", file.string(),
                                     "the holes of this file, in " + from +
                                         ", were converted to " + all.srs + " of " + srsFile});
            }
        }
        for (auto& hole : set.holes) {
            auto [it, isNew] = index.try_emplace(hole.id, all.holes.size());
            if (isNew) {
                all.holes.push_back(std::move(hole));
                continue;
            }
            const auto& first = all.holes[it->second];
            if (!sameLog(first, hole))
                throw ParseError(hole.source + ": borehole '" + hole.id + "' is also in " +
                                 fileOf(first.source) + " (" + first.source +
                                 ") with another position or log; hole ids must be unique "
                                 "across the files");
            all.notes.push_back({field::ReadNoteKind::Duplicate, hole.id, hole.source,
                                 "borehole '" + hole.id + "' repeats the identical log of " +
                                     first.source + ": dropped"});
            if (options.strict)
                throw ParseError(hole.source + ": " + all.notes.back().message +
                                 " (--strict refuses repairs)");
        }
        for (auto& [code, unit] : set.units)
            all.units.try_emplace(code, std::move(unit));
        all.notes.insert(all.notes.end(), std::make_move_iterator(set.notes.begin()),
                         std::make_move_iterator(set.notes.end()));
    }
    return all;
}

} // namespace strata::io
