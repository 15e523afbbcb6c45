// Borehole CSV tables: collars (id, x, y, z or lat, lon, elevation[, srs]) and intervals
// (id, from, to, unit[, name]), one file with all columns or two files, column names found
// among the spellings of common exports (GeoTOP/DINO geost tables, US well tops, AGS-like
// tables) unless the options name them.

#include "io/borehole/BoreholeCollector.hpp"
#include "io/borehole/BoreholeReaders.hpp"
#include "io/borehole/Desurvey.hpp"
#include "io/borehole/TextTable.hpp"

#include "strata/util/CsvReader.hpp"
#include "strata/util/Error.hpp"
#include "strata/util/SourceLocation.hpp"
#include "strata/util/Text.hpp"

#include <algorithm>
#include <cmath>
#include <initializer_list>
#include <limits>
#include <set>

namespace strata::io::detail {

namespace {

/// One data row of a CSV table.
struct CsvRow {
    std::size_t line = 0;             // first line of the record
    std::vector<std::string> fields;  // one per header column
    std::vector<std::size_t> columns; // byte column of each field (1-based; 0 = missing)
};

/// A CSV file as header and rows, blank rows dropped.
struct CsvTable {
    std::filesystem::path path;
    char delimiter = ',';
    std::size_t headerLine = 0;
    std::vector<std::string> header;
    std::vector<CsvRow> rows;

    std::string where(std::size_t line) const { return detail::where(path, line); }
    /// "<file>:<line>:<column>" of a field (its line for a field the row left out).
    std::string where(const CsvRow& r, std::size_t c) const {
        if (r.columns[c] == 0)
            return where(r.line);
        return SourceLocation{path.string(), std::uint32_t(r.line), std::uint32_t(r.columns[c])}
            .str();
    }
    /// "the file's columns are a, b, c" for messages.
    std::string listColumns() const { return "the file's columns are " + joinCsvNames(header); }
};

CsvTable readTable(const std::filesystem::path& path, char delimiter) {
    CsvTable t;
    t.path = path;
    CsvReaderOptions options;
    options.delimiter = delimiter;
    CsvReader reader(path, options);
    CsvRecord r;
    if (!reader.next(r))
        throw ParseError(path.string() + ": the file is empty; expected a CSV header line");
    t.delimiter = reader.delimiter();
    t.header = std::move(r.fields);
    t.headerLine = r.line;
    while (reader.next(r)) {
        if (r.fields.size() > t.header.size())
            throw ParseError(reader.where(r, t.header.size()) + ": row has " +
                             std::to_string(r.fields.size()) + " fields but the header (line " +
                             std::to_string(t.headerLine) + ") has " +
                             std::to_string(t.header.size()));
        r.fields.resize(t.header.size());
        r.columns.resize(t.header.size(), 0);
        t.rows.push_back({r.line, std::move(r.fields), std::move(r.columns)});
    }
    return t;
}

/// How to name a column: the CLI form and the library option.
std::string optionName(const char* key) {
    return std::string("--columns ") + key + "=NAME (library option columns." + key + ")";
}

/// Finds columns by name in one table; a column found is taken by its role.
class ColumnFinder {
  public:
    explicit ColumnFinder(const CsvTable& t) : m_t(t) {}

    /// Index of the header column with this name (compared by normalName).
    std::optional<std::size_t> find(const std::string& name) const {
        for (std::size_t c = 0; c < m_t.header.size(); ++c)
            if (normalName(m_t.header[c]) == normalName(name))
                return c;
        return std::nullopt;
    }

    /// The column `given` (must exist) or the first of `defaults` present, for option `key`.
    std::optional<std::size_t> column(const std::string& given, const char* key,
                                      std::initializer_list<const char*> defaults) {
        if (!given.empty()) {
            if (auto c = find(given))
                return take(*c);
            throw ParseError(m_t.where(m_t.headerLine) + ": no column '" + given + "' (" +
                             std::string("--columns ") + key + "=" + given +
                             ", library option columns." + key + "); " + m_t.listColumns());
        }
        for (const char* d : defaults)
            if (auto c = find(d); c && !taken(*c))
                return take(*c);
        return std::nullopt;
    }

    /// The column, or a ParseError naming what is missing and the option that names it.
    std::size_t required(std::optional<std::size_t> c, const char* what, const char* key) const {
        if (c)
            return *c;
        throw ParseError(m_t.where(m_t.headerLine) + ": no " + what + " column; name it with " +
                         optionName(key) + "; " + m_t.listColumns());
    }

    bool taken(std::size_t c) const { return m_taken.size() > c && m_taken[c]; }
    std::size_t take(std::size_t c) {
        m_taken.resize(std::max(m_taken.size(), c + 1), false);
        m_taken[c] = true;
        return c;
    }

  private:
    const CsvTable& m_t;
    std::vector<bool> m_taken;
};

/// Where the collar values of a table are.
struct CollarColumns {
    std::size_t x = 0, y = 0, z = 0;
    bool geographic = false; // x, y columns hold longitude, latitude
    std::optional<std::size_t> srs, inclination, dip, azimuth;
};

/// Where the interval values of a table are.
struct IntervalColumns {
    std::size_t from = 0, to = 0, unit = 0;
    std::optional<std::size_t> name;
};

/// The roles of the columns of one table, found once.
struct TableColumns {
    std::size_t id = 0;
    std::optional<CollarColumns> collar;
    std::optional<IntervalColumns> intervals;
    std::string unitChoice; // a note on which of several unit columns was taken, or empty
};

/// How a header name reads as a unit column: 0 stratigraphic, 1 geological, 2 lithological,
/// 3 a bare code; nothing if it is not one. Exports name them strat_2003, formation,
/// geology_code, lith, lithology, ...
std::optional<int> unitRank(const std::string& header) {
    const std::string n = normalName(header);
    for (const char* suffix : {"_name", "_desc", "_description", "_top", "_base", "_bottom", "_bot",
                               "_depth", "_from", "_to", "_colour", "_color"})
        if (n.ends_with(suffix))
            return std::nullopt; // names, depths and colours of units are not their codes
    if (n.starts_with("strat") || n.starts_with("formation") || n == "unit" || n == "unit_code")
        return 0;
    if (n.starts_with("geol"))
        return 1;
    if (n.starts_with("lith") || n == "legend_code")
        return 2;
    if (n == "code")
        return 3;
    return std::nullopt;
}

const char* rankName(int rank) {
    static const char* names[] = {"stratigraphic", "geological", "lithological", "code"};
    return names[rank];
}

/// The unit column: the option, else the best-ranked candidate (first in the header on a
/// tie); with several candidates `note` says which was taken.
std::optional<std::size_t> unitColumn(const CsvTable& t, ColumnFinder& f,
                                      const BoreholeCsvColumns& c, std::string& note) {
    if (!c.unit.empty())
        return f.column(c.unit, "unit", {});
    std::vector<std::pair<int, std::size_t>> candidates;
    for (std::size_t k = 0; k < t.header.size(); ++k)
        if (auto rank = unitRank(t.header[k]); rank && !f.taken(k))
            candidates.push_back({*rank, k});
    if (candidates.empty())
        return std::nullopt;
    std::stable_sort(candidates.begin(), candidates.end(),
                     [](const auto& a, const auto& b) { return a.first < b.first; });
    const auto [rank, best] = candidates.front();
    if (candidates.size() > 1) {
        std::vector<std::string> others;
        for (std::size_t k = 1; k < candidates.size(); ++k)
            others.push_back(t.header[candidates[k].second]);
        note = "unit codes read from column '" + t.header[best] + "' (" + rankName(rank) +
               ", preferred over " + joinCsvNames(others) + "); name another with " +
               optionName("unit");
    }
    return f.take(best);
}

/// The hole id column. `name` is a hole name only where it cannot be a unit name: in a
/// table with a unit column, or in a table of collars only.
std::size_t idColumn(ColumnFinder& f, const BoreholeCsvColumns& c, bool hasUnit, bool hasDepths) {
    auto id = f.column(
        c.id, "id",
        {"id", "hole_id", "holeid", "loca_id", "borehole", "borehole_id", "bh_id", "hole", "nr"});
    if (!id && (hasUnit || !hasDepths))
        id = f.column("", "id", {"name"});
    return f.required(id, "hole id", "id");
}

std::optional<CollarColumns> collarColumns(ColumnFinder& f, const BoreholeCsvColumns& c) {
    auto x = f.column(c.x, "x", {"x", "easting", "east", "easting_m", "loca_nate", "hole_nate"});
    auto y = f.column(c.y, "y", {"y", "northing", "north", "northing_m", "loca_natn", "hole_natn"});
    auto lat = f.column(c.lat, "lat", {"lat", "latitude"});
    auto lon = f.column(c.lon, "lon", {"lon", "long", "longitude", "lng"});
    CollarColumns out;
    if (x && y)
        out.x = *x, out.y = *y;
    else if (lat && lon)
        out.x = *lon, out.y = *lat, out.geographic = true;
    else
        return std::nullopt;
    out.z = f.required(
        f.column(c.z, "z",
                 {"z", "elevation", "elev", "elevation_m", "ground_level", "ground_level_m",
                  "surface", "altitude", "maaiveld", "collar_z", "gl", "rl", "loca_gl", "hole_gl"}),
        "collar elevation (ground level)", "z");
    out.srs = f.column(c.srs, "srs", {"srs", "crs", "epsg"});
    out.inclination = f.column(c.inclination, "inclination", {"inclination", "incl", "inc"});
    out.dip = f.column(c.dip, "dip", {"dip"});
    out.azimuth = f.column(c.azimuth, "azimuth", {"azimuth", "azi", "bearing"});
    return out;
}

/// Find every role of a table's columns once: id, collar (if `collar`), intervals (if
/// `intervals`). Depths first, so a unit default never takes a depth column; the id before
/// the unit name, so `name` is not both.
TableColumns findColumns(const CsvTable& t, const BoreholeCsvColumns& c, bool collar,
                         bool intervals) {
    ColumnFinder f(t);
    TableColumns out;
    std::optional<std::size_t> from, to, unit;
    if (intervals) {
        from = f.column(
            c.from, "from",
            {"from", "top", "top_depth", "top_depth_m", "depth_from", "from_m", "geol_top"});
        to = f.column(c.to, "to",
                      {"to", "bottom", "base", "base_depth", "base_depth_m", "depth_to", "to_m",
                       "geol_base"});
    }
    const bool hasDepths = from || to;
    std::optional<CollarColumns> cc;
    if (collar)
        cc = collarColumns(f, c);
    if (!c.id.empty())
        f.column(c.id, "id", {}); // a named id column is never a unit default
    if (intervals && hasDepths)
        unit = unitColumn(t, f, c, out.unitChoice);
    if (collar && !cc)
        throw ParseError(t.where(t.headerLine) +
                         ": no collar position columns (x/y, easting/northing or lat/lon); "
                         "name them with " +
                         optionName("x") + " and --columns y=NAME" +
                         (intervals ? ", or give a collars file too" : "") + "; " +
                         t.listColumns());
    out.id = idColumn(f, c, unit.has_value(), hasDepths);
    out.collar = cc;
    if (!intervals)
        return out;
    if (!hasDepths)
        throw ParseError(t.where(t.headerLine) +
                         ": no interval depth columns (from/to, top/bottom, top/base, ...); "
                         "name them with " +
                         optionName("from") + " and --columns to=NAME" +
                         (collar ? ", or give an intervals file too" : "") + "; " +
                         t.listColumns());
    IntervalColumns ic;
    ic.from = f.required(from, "interval top depth (from)", "from");
    ic.to = f.required(to, "interval base depth (to)", "to");
    ic.unit = f.required(unit, "unit", "unit"); // defaults: strat*, formation, geol*, lith*
    ic.name = f.column(c.unitName, "unitName",
                       {"legend_name", "unit_name", "lithology_name", "geology_name", "name"});
    out.intervals = ic;
    return out;
}

/// Reads typed values from rows of one table.
class RowReader {
  public:
    explicit RowReader(const CsvTable& t) : m_t(t), m_decimalComma(t.delimiter == ';') {}

    std::string text(const CsvRow& r, std::size_t c) const { return trim(r.fields[c]); }

    /// The text of a numeric field, empty for a missing value: blank, or a word spreadsheets
    /// and data frames write for one (NaN, NA, N/A, #N/A, null, None, any case).
    std::string numberText(const CsvRow& r, std::size_t c) const {
        std::string s = text(r, c);
        std::string lower = s;
        for (auto& ch : lower) ch = char(std::tolower(static_cast<unsigned char>(ch)));
        for (const char* word : {"nan", "na", "n/a", "#n/a", "null", "none"})
            if (lower == word) return "";
        return s;
    }

    double number(const CsvRow& r, std::size_t c, const std::string& holeId) const {
        const std::string& s = r.fields[c];
        if (trim(s).empty())
            throw ParseError(m_t.where(r, c) + ": borehole '" + holeId + "': " + m_t.header[c] +
                             " is empty");
        auto v = parseNumber(s, m_decimalComma);
        if (!v)
            throw ParseError(m_t.where(r, c) + ": borehole '" + holeId + "': " + m_t.header[c] +
                             " = '" + s + "' is not a number");
        return *v;
    }

    /// Whether numbers are read with a decimal comma (the table's separator is ';').
    bool decimalComma() const { return m_decimalComma; }

    std::string id(const CsvRow& r, std::size_t c) const {
        std::string s = trim(r.fields[c]);
        if (s.empty())
            throw ParseError(m_t.where(r, c) + ": empty hole id (column " + m_t.header[c] + ")");
        return s;
    }

  private:
    const CsvTable& m_t;
    bool m_decimalComma;
};

double metres(LengthUnit u) { return u == LengthUnit::Foot ? kMetresPerFoot : 1.0; }

/// Refuse a column whose header names a length unit (" (ft)", " [m NAP]") other than the one
/// the options read it in: feet read as metres would put every depth 3.28 times too shallow.
void checkHeaderUnit(const CsvTable& t, std::size_t column, LengthUnit read, const char* what,
                     const char* option, const char* libraryOption) {
    const std::string unit = headerUnit(t.header[column]);
    const std::string first = unit.substr(0, unit.find(' '));
    const bool feet = first == "ft" || first == "feet" || first == "foot";
    const bool metres = first == "m" || first == "metre" || first == "metres" ||
                        first == "meter" || first == "meters";
    if (feet && read != LengthUnit::Foot)
        throw ParseError(t.where(t.headerLine) + ": column '" + t.header[column] + "' gives " +
                         what + " in feet; read them with " + option + " ft (library option " +
                         libraryOption + ")");
    if (metres && read != LengthUnit::Metre)
        throw ParseError(t.where(t.headerLine) + ": column '" + t.header[column] + "' gives " +
                         what + " in metres, but " + option + " ft was given");
}

/// checkHeaderUnit for the depth and elevation columns a table has.
void checkHeaderUnits(const CsvTable& t, const TableColumns& cols, const BoreholeReadOptions& o) {
    if (cols.intervals) {
        checkHeaderUnit(t, cols.intervals->from, o.depthUnit, "depths", "--depth-unit", "depthUnit");
        checkHeaderUnit(t, cols.intervals->to, o.depthUnit, "depths", "--depth-unit", "depthUnit");
    }
    if (cols.collar)
        checkHeaderUnit(t, cols.collar->z, o.elevationUnit, "collar elevations",
                        "--elevation-unit", "elevationUnit");
}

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

/// A collar row as read: the hole, and whether it has a position and a ground level.
struct CollarRow {
    field::Borehole hole;
    bool position = true;    // false: x and y (or lon and lat) both empty
    bool groundLevel = true; // false: z empty and not kept as NaN
    std::optional<HoleSection> section; // an inclined hole's orientation
    std::string badOrientation;         // why an orientation was taken as vertical
};

/// The orientation of a collar row: `dip` in degrees from horizontal (+-90 vertical);
/// `inclination` 0 = vertical and +-90 = vertical (the from-horizontal convention, as a
/// horizontal hole logs no strata), a negative value in (-90, 0) is below horizontal (the
/// mining convention), a positive one in (0, 90) from vertical. Beyond 90 degrees, or text:
/// a filler value, taken as vertical with a note.
void readOrientation(const CsvTable& t, const CsvRow& r, const CollarColumns& c,
                     const BoreholeReadOptions& o, CollarRow& out) {
    RowReader rd(t);
    const auto& id = out.hole.id;
    auto angle = [&](std::size_t col) -> std::optional<double> {
        const std::string text = rd.text(r, col);
        auto v = parseNumber(text, rd.decimalComma());
        if (!v || std::fabs(*v) > 90.0) {
            out.badOrientation = "borehole '" + id + "': " + t.header[col] + " = '" + text +
                                 "' degrees is not a possible orientation of a logged hole "
                                 "(more than 90, or a filler value): taken as vertical";
            return std::nullopt;
        }
        return *v;
    };
    std::optional<double> below; // degrees below horizontal
    if (c.dip && !rd.text(r, *c.dip).empty()) {
        if (auto v = angle(*c.dip)) {
            if (*v == 0.0)
                out.badOrientation = "borehole '" + id + "': " + t.header[*c.dip] +
                                     " = 0 degrees (horizontal) cannot log strata: taken as "
                                     "vertical";
            else
                below = std::fabs(*v);
        }
    } else if (c.inclination && !rd.text(r, *c.inclination).empty()) {
        if (auto v = angle(*c.inclination))
            below = *v < 0.0 ? -*v : std::fabs(*v) >= 90.0 - o.verticalToleranceDeg ? 90.0
                                                                                  : 90.0 - *v;
    }
    if (!below || std::fabs(*below - 90.0) <= o.verticalToleranceDeg)
        return;
    HoleSection s;
    s.inclinationDeg = *below;
    if (c.azimuth)
        if (auto az = parseNumber(rd.text(r, *c.azimuth), rd.decimalComma()))
            s.azimuthDeg = *az;
    out.section = s;
}

CollarRow readCollar(const CsvTable& t, const CsvRow& r, std::size_t idColumn,
                     const CollarColumns& c, const BoreholeReadOptions& o, SrsResolver& srs) {
    RowReader rd(t);
    CollarRow out;
    field::Borehole& b = out.hole;
    b.id = rd.id(r, idColumn);
    b.source = t.where(r.line);
    if (rd.numberText(r, c.x).empty() || rd.numberText(r, c.y).empty()) {
        out.position = false;
        return out;
    }
    b.x = rd.number(r, c.x, b.id);
    b.y = rd.number(r, c.y, b.id);
    if (!rd.numberText(r, c.z).empty())
        b.collarZ = rd.number(r, c.z, b.id) * metres(o.elevationUnit);
    else if (o.keepMissingGroundLevel)
        b.collarZ = std::numeric_limits<double>::quiet_NaN(); // for the caller to fill
    else
        out.groundLevel = false;
    if (c.geographic && !(b.y >= -90.0 && b.y <= 90.0))
        throw ValueError(b.source + ": borehole '" + b.id + "': latitude " + fmt(b.y) +
                         " degrees not in [-90, 90]");
    if (c.geographic && !(b.x >= -180.0 && b.x <= 360.0))
        throw ValueError(b.source + ": borehole '" + b.id + "': longitude " + fmt(b.x) +
                         " degrees not in [-180, 360]");
    readOrientation(t, r, c, o, out);
    if (c.srs)
        srs.see(rd.text(r, *c.srs), b.source);
    return out;
}

/// Keep the orientation of a collar that is in the set: sections to desurvey, filler values
/// noted once.
void keepOrientation(const CollarRow& c, HoleSections& sections, BoreholeCollector& out) {
    if (!c.badOrientation.empty())
        out.note(field::ReadNoteKind::BadOrientation, c.hole.id, c.hole.source, c.badOrientation);
    if (c.section)
        sections[c.hole.id].push_back(*c.section);
}

/// Holes left out for a missing position or ground level, each noted once.
class LeftOut {
  public:
    /// True if the hole of `row` can be kept; else notes why it is left out (once).
    bool keep(const CollarRow& row, const CsvTable& t, const CollarColumns& c,
              BoreholeCollector& out) {
        const auto& b = row.hole;
        if (m_ids.contains(b.id))
            return false; // the hole's first row decided, later rows follow it
        if (row.position && row.groundLevel)
            return true;
        m_ids.insert(b.id);
        if (!row.position)
            out.note(field::ReadNoteKind::MissingPosition, b.id, b.source,
                     "borehole '" + b.id + "' has no position (" + t.header[c.x] + " or " +
                         t.header[c.y] + " is empty or not a value): left out");
        else
            out.note(field::ReadNoteKind::MissingGroundLevel, b.id, b.source,
                     "borehole '" + b.id + "' has no ground level (" + t.header[c.z] +
                         " is empty or not a value; a DEM given with --dem fills it in): left "
                         "out");
        return false;
    }
    /// True if the hole was left out.
    bool contains(const std::string& id) const { return m_ids.contains(id); }

  private:
    std::set<std::string> m_ids;
};

/// Read the interval of a row, or nothing for a row with empty from, to and unit.
std::optional<field::LogInterval> readInterval(const CsvTable& t, const CsvRow& r,
                                               const IntervalColumns& c, const std::string& id,
                                               const BoreholeReadOptions& o,
                                               BoreholeCollector& out) {
    RowReader rd(t);
    const std::string unit = rd.text(r, c.unit);
    const bool noTop = rd.numberText(r, c.from).empty(), noBase = rd.numberText(r, c.to).empty();
    if (noTop && noBase && unit.empty())
        return std::nullopt;
    if (noTop || noBase) {
        out.note(field::ReadNoteKind::MissingDepth, id, t.where(r.line),
                 "borehole '" + id + "': interval without " +
                     (noTop && noBase ? "depths (" + t.header[c.from] + " and " +
                                            t.header[c.to] + " are"
                      : noTop         ? "a top depth (" + t.header[c.from] + " is"
                                      : "a base depth (" + t.header[c.to] + " is") +
                     " empty or not a value): left out");
        return std::nullopt;
    }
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
    auto close = [](double p, double q) {
        return std::fabs(p - q) <= 1e-9 * (1 + std::fabs(p)) || (std::isnan(p) && std::isnan(q));
    };
    return close(a.x, b.x) && close(a.y, b.y) && close(a.collarZ, b.collarZ);
}

} // namespace

field::BoreholeSet readCombinedCsv(const std::filesystem::path& path,
                                   const BoreholeReadOptions& options) {
    const CsvTable t = readTable(path, options.delimiter);
    const TableColumns cols = findColumns(t, options.columns, true, true);
    checkHeaderUnits(t, cols, options);
    SrsResolver srs(options.srs);
    BoreholeCollector out("", options);
    if (!cols.unitChoice.empty())
        out.note(field::ReadNoteKind::ColumnChoice, "", t.where(t.headerLine), cols.unitChoice);
    LeftOut leftOut;
    HoleSections sections;
    for (const auto& r : t.rows) {
        CollarRow c = readCollar(t, r, cols.id, *cols.collar, options, srs);
        const field::Borehole& b = c.hole;
        if (out.hasCollar(b.id)) {
            // Rows after the first may leave the collar out; given values must agree.
            const auto& first = out.collar(b.id);
            if (c.position && c.groundLevel && !sameCollar(first, b))
                throw ParseError(b.source + ": borehole '" + b.id + "': collar (" + fmt(b.x) +
                                 ", " + fmt(b.y) + ", " + fmt(b.collarZ) +
                                 ") differs from the collar at " + first.source);
        } else if (leftOut.keep(c, t, *cols.collar, out)) {
            keepOrientation(c, sections, out);
            out.addCollar(b);
        } else {
            continue;
        }
        if (auto v = readInterval(t, r, *cols.intervals, b.id, options, out))
            out.addInterval(b.id, std::move(*v));
    }
    out.setSrs(srs.result(cols.collar->geographic));
    auto set = out.finish(readLegends(options.legendCsvs), path.string());
    desurveyHoles(set, std::move(sections));
    return set;
}

CsvTableRole csvTableRole(const std::filesystem::path& path, const BoreholeReadOptions& options) {
    CsvTable t;
    t.path = path;
    {
        CsvReaderOptions o;
        o.delimiter = options.delimiter;
        CsvReader reader(path, o);
        CsvRecord r;
        if (!reader.next(r)) return CsvTableRole::Unknown;
        t.delimiter = reader.delimiter();
        t.header = std::move(r.fields);
        t.headerLine = r.line;
    }
    // findColumns throws naming what is missing; here a missing role is only an answer.
    const auto has = [&](bool collar, bool intervals) {
        try {
            (void)findColumns(t, options.columns, collar, intervals);
            return true;
        } catch (const ParseError&) {
            return false;
        }
    };
    if (has(true, true)) return CsvTableRole::Combined;
    if (has(true, false)) return CsvTableRole::Collars;
    if (has(false, true)) return CsvTableRole::Intervals;
    return CsvTableRole::Unknown;
}

field::BoreholeSet readCsvPair(const std::filesystem::path& collarsPath,
                               const std::vector<std::filesystem::path>& intervalsPaths,
                               const BoreholeReadOptions& options) {
    const CsvTable ct = readTable(collarsPath, options.delimiter);
    const TableColumns cc = findColumns(ct, options.columns, true, false);
    checkHeaderUnits(ct, cc, options);
    SrsResolver srs(options.srs);
    BoreholeCollector out("", options);
    LeftOut leftOut;
    HoleSections sections;
    for (const auto& r : ct.rows)
        if (CollarRow c = readCollar(ct, r, cc.id, *cc.collar, options, srs);
            leftOut.keep(c, ct, *cc.collar, out)) {
            keepOrientation(c, sections, out);
            out.addCollar(std::move(c.hole));
        }
    out.setSrs(srs.result(cc.collar->geographic));

    for (const auto& intervalsPath : intervalsPaths) {
        const CsvTable it = readTable(intervalsPath, options.delimiter);
        const TableColumns ic = findColumns(it, options.columns, false, true);
        checkHeaderUnits(it, ic, options);
        if (!ic.unitChoice.empty())
            out.note(field::ReadNoteKind::ColumnChoice, "", it.where(it.headerLine),
                     ic.unitChoice);
        RowReader rd(it);
        for (const auto& r : it.rows) {
            const std::string id = rd.id(r, ic.id);
            if (leftOut.contains(id))
                continue; // noted with its collar
            if (auto v = readInterval(it, r, *ic.intervals, id, options, out))
                out.addInterval(id, std::move(*v));
        }
    }
    auto set = out.finish(readLegends(options.legendCsvs), collarsPath.string());
    desurveyHoles(set, std::move(sections));
    return set;
}

} // namespace strata::io::detail
