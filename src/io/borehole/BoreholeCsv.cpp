// Borehole CSV tables: collars (id, x, y, z or lat, lon, elevation[, srs]) and intervals
// (id, from, to, unit[, name]), one file with all columns or two files, column names found
// among common spellings unless the options name them.

#include "io/borehole/BoreholeCollector.hpp"
#include "io/borehole/BoreholeReaders.hpp"
#include "io/borehole/TextTable.hpp"

#include "strata/util/Error.hpp"
#include "strata/util/Text.hpp"

#include <cmath>
#include <initializer_list>

namespace strata::io::detail {

namespace {

/// One data row of a CSV table.
struct CsvRow {
    std::size_t line = 0;
    std::vector<std::string> fields;
};

/// A CSV file as header and rows, blank lines dropped.
struct CsvTable {
    std::filesystem::path path;
    char delimiter = ',';
    std::size_t headerLine = 0;
    std::vector<std::string> header;
    std::vector<CsvRow> rows;

    std::string where(std::size_t line) const { return detail::where(path, line); }
};

CsvTable readTable(const std::filesystem::path& path, char delimiter) {
    CsvTable t;
    t.path = path;
    for (auto& line : readTextLines(path)) {
        if (trim(line.text).empty())
            continue;
        if (t.headerLine == 0) {
            t.delimiter = delimiter ? delimiter : detectDelimiter(line.text);
            t.header = splitFields(line.text, t.delimiter, t.where(line.number));
            t.headerLine = line.number;
            continue;
        }
        auto f = splitFields(line.text, t.delimiter, t.where(line.number));
        if (f.size() > t.header.size())
            throw ParseError(t.where(line.number) + ": row has " + std::to_string(f.size()) +
                             " fields but the header (line " + std::to_string(t.headerLine) +
                             ") has " + std::to_string(t.header.size()));
        f.resize(t.header.size());
        t.rows.push_back({line.number, std::move(f)});
    }
    if (t.headerLine == 0)
        throw ParseError(path.string() + ": the file is empty; expected a CSV header line");
    return t;
}

/// The column `given` (must exist) or the first of `defaults` present.
std::optional<std::size_t> column(const CsvTable& t, const std::string& given, const char* option,
                                  std::initializer_list<const char*> defaults) {
    auto find = [&](const std::string& name) -> std::optional<std::size_t> {
        for (std::size_t c = 0; c < t.header.size(); ++c)
            if (normalName(t.header[c]) == normalName(name))
                return c;
        return std::nullopt;
    };
    if (!given.empty()) {
        if (auto c = find(given))
            return c;
        std::string names;
        for (const auto& h : t.header)
            names += (names.empty() ? "" : ", ") + h;
        throw ParseError(t.where(t.headerLine) + ": no column '" + given + "' (option " + option +
                         "); the header has " + names);
    }
    for (const char* d : defaults)
        if (auto c = find(d))
            return c;
    return std::nullopt;
}

std::size_t required(const CsvTable& t, std::optional<std::size_t> c, const char* what,
                     const char* option) {
    if (c)
        return *c;
    throw ParseError(t.where(t.headerLine) + ": no " + what + " column; name it with " + option);
}

/// Where the collar values of a table are.
struct CollarColumns {
    std::size_t id = 0;
    std::size_t x = 0, y = 0, z = 0;
    bool geographic = false; // x, y columns hold longitude, latitude
    std::optional<std::size_t> srs, inclination, dip;
};

std::optional<std::size_t> idColumn(const CsvTable& t, const BoreholeCsvColumns& c) {
    return column(
        t, c.id, "columns.id",
        {"id", "hole_id", "holeid", "loca_id", "borehole", "borehole_id", "bh_id", "hole"});
}

std::optional<CollarColumns> findCollarColumns(const CsvTable& t, const BoreholeCsvColumns& c) {
    auto x = column(t, c.x, "columns.x",
                    {"x", "easting", "east", "easting_m", "loca_nate", "hole_nate"});
    auto y = column(t, c.y, "columns.y",
                    {"y", "northing", "north", "northing_m", "loca_natn", "hole_natn"});
    auto lat = column(t, c.lat, "columns.lat", {"lat", "latitude"});
    auto lon = column(t, c.lon, "columns.lon", {"lon", "long", "longitude", "lng"});
    CollarColumns out;
    if (x && y) {
        out.x = *x, out.y = *y;
    } else if (lat && lon) {
        out.x = *lon, out.y = *lat, out.geographic = true;
    } else {
        return std::nullopt;
    }
    out.id = required(t, idColumn(t, c), "hole id", "columns.id");
    out.z = required(t,
                     column(t, c.z, "columns.z",
                            {"z", "elevation", "elev", "elevation_m", "ground_level",
                             "ground_level_m", "collar_z", "gl", "rl", "loca_gl", "hole_gl"}),
                     "collar elevation", "columns.z");
    out.srs = column(t, c.srs, "columns.srs", {"srs", "crs", "epsg"});
    out.inclination =
        column(t, c.inclination, "columns.inclination", {"inclination", "incl", "inc"});
    out.dip = column(t, c.dip, "columns.dip", {"dip"});
    column(t, c.azimuth, "columns.azimuth", {"azimuth", "azi", "bearing"}); // checked, unused
    return out;
}

/// Where the interval values of a table are.
struct IntervalColumns {
    std::size_t id = 0, from = 0, to = 0;
    std::optional<std::size_t> unit, name;
};

std::optional<IntervalColumns> findIntervalColumns(const CsvTable& t, const BoreholeCsvColumns& c) {
    auto from =
        column(t, c.from, "columns.from",
               {"from", "top", "top_depth", "top_depth_m", "depth_from", "from_m", "geol_top"});
    auto to = column(
        t, c.to, "columns.to",
        {"to", "base", "bottom", "base_depth", "base_depth_m", "depth_to", "to_m", "geol_base"});
    if (!from && !to)
        return std::nullopt;
    IntervalColumns out;
    out.id = required(t, idColumn(t, c), "hole id", "columns.id");
    out.from = required(t, from, "interval top depth (from)", "columns.from");
    out.to = required(t, to, "interval base depth (to)", "columns.to");
    out.unit = column(
        t, c.unit, "columns.unit",
        {"lithology", "unit", "legend_code", "geology", "lith", "geol_leg", "formation", "code"});
    if (!out.unit)
        throw ParseError(t.where(t.headerLine) +
                         ": no unit column (lithology, unit, legend_code, ...); name it "
                         "with columns.unit");
    out.name = column(t, c.unitName, "columns.unitName",
                      {"legend_name", "unit_name", "lithology_name", "geology_name", "name"});
    if (c.unitName.empty() && (out.name == out.id || out.name == out.unit))
        out.name.reset(); // a default never takes a column that already has a role
    return out;
}

/// Reads typed values from rows of one table.
class RowReader {
  public:
    RowReader(const CsvTable& t) : m_t(t), m_decimalComma(t.delimiter == ';') {}

    std::string text(const CsvRow& r, std::size_t c) const { return trim(r.fields[c]); }

    double number(const CsvRow& r, std::size_t c, const std::string& holeId) const {
        const std::string& s = r.fields[c];
        if (trim(s).empty())
            throw ParseError(m_t.where(r.line) + ": borehole '" + holeId + "': " + m_t.header[c] +
                             " is empty");
        auto v = parseNumber(s, m_decimalComma);
        if (!v)
            throw ParseError(m_t.where(r.line) + ": borehole '" + holeId + "': " + m_t.header[c] +
                             " = '" + s + "' is not a number");
        return *v;
    }

    std::string id(const CsvRow& r, std::size_t c) const {
        std::string s = trim(r.fields[c]);
        if (s.empty())
            throw ParseError(m_t.where(r.line) + ": empty hole id (column " + m_t.header[c] + ")");
        return s;
    }

  private:
    const CsvTable& m_t;
    bool m_decimalComma;
};

double metres(LengthUnit u) { return u == LengthUnit::Foot ? kMetresPerFoot : 1.0; }

/// The one SRS of a set: the option, else the rows' srs column, else a default.
class SrsResolver {
  public:
    explicit SrsResolver(std::string option) : m_srs(std::move(option)), m_fixed(!m_srs.empty()) {}

    void see(const std::string& rowSrs, const std::string& where) {
        if (rowSrs.empty())
            return;
        if (m_srs.empty()) {
            m_srs = rowSrs, m_where = where;
            return;
        }
        if (asciiLower(rowSrs) != asciiLower(m_srs))
            throw ParseError(where + ": srs '" + rowSrs + "' differs from '" + m_srs + "' (" +
                             (m_fixed ? std::string("the srs option") : m_where) +
                             "); one borehole set has one SRS");
    }

    std::string result(bool geographic) const {
        return !m_srs.empty() ? m_srs : geographic ? "OGC:CRS84" : "";
    }

  private:
    std::string m_srs, m_where;
    bool m_fixed = false;
};

field::Borehole readCollar(const CsvTable& t, const CsvRow& r, const CollarColumns& c,
                           const BoreholeReadOptions& o, SrsResolver& srs) {
    RowReader rd(t);
    field::Borehole b;
    b.id = rd.id(r, c.id);
    b.x = rd.number(r, c.x, b.id);
    b.y = rd.number(r, c.y, b.id);
    b.collarZ = rd.number(r, c.z, b.id) * metres(o.elevationUnit);
    b.source = t.where(r.line);
    if (c.geographic && !(b.y >= -90.0 && b.y <= 90.0))
        throw ValueError(b.source + ": borehole '" + b.id + "': latitude " + fmt(b.y) +
                         " degrees not in [-90, 90]");
    if (c.geographic && !(b.x >= -180.0 && b.x <= 360.0))
        throw ValueError(b.source + ": borehole '" + b.id + "': longitude " + fmt(b.x) +
                         " degrees not in [-180, 360]");
    if (c.inclination && !rd.text(r, *c.inclination).empty())
        checkVertical(rd.number(r, *c.inclination, b.id), Orientation::Inclination,
                      t.header[*c.inclination].c_str(), o.verticalToleranceDeg, b.id, b.source);
    if (c.dip && !rd.text(r, *c.dip).empty())
        checkVertical(rd.number(r, *c.dip, b.id), Orientation::FromHorizontal,
                      t.header[*c.dip].c_str(), o.verticalToleranceDeg, b.id, b.source);
    if (c.srs)
        srs.see(rd.text(r, *c.srs), b.source);
    return b;
}

/// Read the interval of a row, or nothing for a row with empty from, to and unit.
std::optional<field::LogInterval> readInterval(const CsvTable& t, const CsvRow& r,
                                               const IntervalColumns& c, const std::string& id,
                                               const BoreholeReadOptions& o,
                                               BoreholeCollector& out) {
    RowReader rd(t);
    const std::string unit = rd.text(r, *c.unit);
    if (rd.text(r, c.from).empty() && rd.text(r, c.to).empty() && unit.empty())
        return std::nullopt;
    field::LogInterval v;
    v.topDepthM = rd.number(r, c.from, id) * metres(o.depthUnit);
    v.baseDepthM = rd.number(r, c.to, id) * metres(o.depthUnit);
    v.unit = unit;
    v.source = t.where(r.line);
    if (c.name)
        out.nameUnit(unit, rd.text(r, *c.name));
    return v;
}

bool sameCollar(const field::Borehole& a, const field::Borehole& b) {
    auto close = [](double p, double q) { return std::fabs(p - q) <= 1e-9 * (1 + std::fabs(p)); };
    return close(a.x, b.x) && close(a.y, b.y) && close(a.collarZ, b.collarZ);
}

} // namespace

field::BoreholeSet readCombinedCsv(const std::filesystem::path& path,
                                   const BoreholeReadOptions& options) {
    const CsvTable t = readTable(path, options.delimiter);
    auto collarCols = findCollarColumns(t, options.columns);
    if (!collarCols)
        throw ParseError(t.where(t.headerLine) +
                         ": no collar position columns (x/y, easting/northing or lat/lon); "
                         "name them with columns.x / columns.y, or give a collars file too");
    auto intervalCols = findIntervalColumns(t, options.columns);
    if (!intervalCols)
        throw ParseError(t.where(t.headerLine) +
                         ": no interval depth columns (from/to, top/base, ...); name them "
                         "with columns.from / columns.to, or give an intervals file too");
    SrsResolver srs(options.srs);
    BoreholeCollector out("", options);
    for (const auto& r : t.rows) {
        field::Borehole b = readCollar(t, r, *collarCols, options, srs);
        if (!out.hasCollar(b.id)) {
            out.addCollar(b);
        } else if (const auto& first = out.collar(b.id); !sameCollar(first, b)) {
            throw ParseError(b.source + ": borehole '" + b.id + "': collar (" + fmt(b.x) + ", " +
                             fmt(b.y) + ", " + fmt(b.collarZ) + ") differs from the collar at " +
                             first.source);
        }
        if (auto v = readInterval(t, r, *intervalCols, b.id, options, out))
            out.addInterval(b.id, std::move(*v));
    }
    out.setSrs(srs.result(collarCols->geographic));
    return out.finish(readLegends(options.legendCsvs), path.string());
}

field::BoreholeSet readCsvPair(const std::filesystem::path& collarsPath,
                               const std::filesystem::path& intervalsPath,
                               const BoreholeReadOptions& options) {
    const CsvTable ct = readTable(collarsPath, options.delimiter);
    auto collarCols = findCollarColumns(ct, options.columns);
    if (!collarCols)
        throw ParseError(ct.where(ct.headerLine) +
                         ": no collar position columns (x/y, easting/northing or lat/lon); "
                         "name them with columns.x / columns.y");
    SrsResolver srs(options.srs);
    BoreholeCollector out("", options);
    for (const auto& r : ct.rows)
        out.addCollar(readCollar(ct, r, *collarCols, options, srs));
    out.setSrs(srs.result(collarCols->geographic));

    const CsvTable it = readTable(intervalsPath, options.delimiter);
    auto intervalCols = findIntervalColumns(it, options.columns);
    if (!intervalCols)
        throw ParseError(it.where(it.headerLine) +
                         ": no interval depth columns (from/to, top/base, ...); name them "
                         "with columns.from / columns.to");
    RowReader rd(it);
    for (const auto& r : it.rows) {
        const std::string id = rd.id(r, intervalCols->id);
        if (auto v = readInterval(it, r, *intervalCols, id, options, out))
            out.addInterval(id, std::move(*v));
    }
    return out.finish(readLegends(options.legendCsvs), collarsPath.string());
}

} // namespace strata::io::detail
