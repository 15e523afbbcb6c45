// AGS 4 / AGS 3 groups to boreholes: LOCA (AGS 4) or HOLE (AGS 3) for collars, GEOL for
// strata, ABBR for the names of legend and geology codes, UNIT rows for m / ft, HORN_INCL
// (AGS 4) and HOLE_INCL (AGS 3) to refuse inclined holes.

#include "io/borehole/AgsGroups.hpp"
#include "io/borehole/BoreholeCollector.hpp"
#include "io/borehole/BoreholeReaders.hpp"

#include "strata/util/Error.hpp"
#include "strata/util/Text.hpp"

#include <map>
#include <set>

namespace strata::io::detail {

namespace {

/// The British National Grid, the SRS of AGS national grid coordinates unless told.
constexpr const char* kAgsDefaultSrs = "EPSG:27700";

/// Names that differ between AGS 4 and AGS 3.
struct AgsDialect {
    const char* locationGroup; ///< LOCA / HOLE
    const char* idHeading;     ///< LOCA_ID / HOLE_ID (also the key of GEOL rows)
    const char* prefix;        ///< LOCA_ / HOLE_
};

constexpr AgsDialect kAgs4{"LOCA", "LOCA_ID", "LOCA_"};
constexpr AgsDialect kAgs3{"HOLE", "HOLE_ID", "HOLE_"};

/// Typed access to the fields of one group, with messages naming file, line and heading.
class GroupReader {
  public:
    GroupReader(const AgsFile& file, const AgsGroup& group) : m_file(file), m_group(group) {}

    const AgsGroup& group() const { return m_group; }

    std::size_t require(const std::string& heading) const {
        if (auto c = m_group.column(heading))
            return *c;
        throw ParseError(where(m_group.headingLine ? m_group.headingLine : m_group.line) +
                         ": group " + m_group.name + " has no heading " + heading);
    }

    std::optional<std::size_t> find(const std::string& heading) const {
        return m_group.column(heading);
    }

    std::string where(std::size_t line) const { return detail::where(m_file.path, line); }

    /// A number field, in metres if `lengthUnit`; empty is an error naming the hole.
    double number(const AgsRow& row, std::size_t c, const std::string& holeId,
                  bool lengthUnit) const {
        const std::string& text = row.fields[c];
        const std::string& heading = m_group.headings[c];
        if (trim(text).empty())
            throw ParseError(where(row.line) + ": borehole '" + holeId + "': " + heading +
                             " is empty");
        auto v = parseNumber(text);
        if (!v)
            throw ParseError(where(row.line) + ": borehole '" + holeId + "': " + heading + " = '" +
                             text + "' is not a number");
        return lengthUnit ? *v * metresPer(c) : *v;
    }

    /// Metres per unit of a length column, from the UNIT / <UNITS> row (empty = metres).
    double metresPer(std::size_t c) const {
        const std::string u = asciiLower(trim(m_group.units[c]));
        if (u.empty() || u == "m" || u == "metre" || u == "metres" || u == "meter")
            return 1.0;
        if (u == "ft" || u == "feet" || u == "foot")
            return kMetresPerFoot;
        throw ParseError(where(m_group.unitLine) + ": unit '" + m_group.units[c] + "' of " +
                         m_group.headings[c] + " is not a length unit Strata reads (m or ft)");
    }

  private:
    const AgsFile& m_file;
    const AgsGroup& m_group;
};

/// ABBR_HDNG -> ABBR_CODE -> ABBR_DESC.
using Abbreviations = std::map<std::string, std::map<std::string, std::string>>;

Abbreviations readAbbreviations(const AgsFile& file) {
    Abbreviations abbr;
    for (const AgsGroup* g : file.find("ABBR")) {
        GroupReader r(file, *g);
        auto hdng = r.find("ABBR_HDNG"), code = r.find("ABBR_CODE"), desc = r.find("ABBR_DESC");
        if (!hdng || !code || !desc)
            continue; // an ABBR group without these names nothing we need
        for (const auto& row : g->rows)
            abbr[asciiLower(trim(row.fields[*hdng]))].try_emplace(trim(row.fields[*code]),
                                                                  row.fields[*desc]);
    }
    return abbr;
}

/// Read GEOL rows into the collector; returns the ids of holes that have strata.
std::set<std::string> readStrata(const AgsFile& file, const AgsDialect& d,
                                 const BoreholeReadOptions& options, const Abbreviations& abbr,
                                 BoreholeCollector& out) {
    std::set<std::string> logged;
    for (const AgsGroup* g : file.find("GEOL")) {
        GroupReader r(file, *g);
        const std::size_t id = r.require(d.idHeading), top = r.require("GEOL_TOP"),
                          base = r.require("GEOL_BASE");
        auto leg = r.find("GEOL_LEG"), geol = r.find("GEOL_GEOL");
        if (!leg && !geol)
            throw ParseError(r.where(g->headingLine) +
                             ": group GEOL has neither GEOL_GEOL nor GEOL_LEG, so its strata "
                             "name no unit");
        for (const auto& row : g->rows) {
            const std::string hole = trim(row.fields[id]);
            if (hole.empty())
                throw ParseError(r.where(row.line) + ": GEOL row with an empty " + d.idHeading);
            field::LogInterval v;
            v.topDepthM = r.number(row, top, hole, true);
            v.baseDepthM = r.number(row, base, hole, true);
            v.source = r.where(row.line);
            const std::string geolCode = geol ? trim(row.fields[*geol]) : "";
            const std::string legCode = leg ? trim(row.fields[*leg]) : "";
            const char* heading = "GEOL_GEOL";
            switch (options.agsUnit) {
            case AgsUnitSource::StratigraphyThenLegend:
                v.unit = geolCode.empty() ? legCode : geolCode;
                heading = geolCode.empty() ? "GEOL_LEG" : "GEOL_GEOL";
                break;
            case AgsUnitSource::Stratigraphy:
                v.unit = geolCode;
                break;
            case AgsUnitSource::Legend:
                v.unit = legCode;
                heading = "GEOL_LEG";
                break;
            }
            if (auto h = abbr.find(asciiLower(heading)); h != abbr.end())
                if (auto n = h->second.find(v.unit); n != h->second.end())
                    out.nameUnit(v.unit, n->second);
            logged.insert(hole);
            out.addInterval(hole, std::move(v));
        }
    }
    return logged;
}

/// Inclinations per hole from AGS 4 HORN rows (HORN_INCL, degrees below horizontal).
void checkHornGroup(const AgsFile& file, const BoreholeReadOptions& options) {
    for (const AgsGroup* g : file.find("HORN")) {
        GroupReader r(file, *g);
        auto id = r.find("LOCA_ID"), incl = r.find("HORN_INCL");
        if (!id || !incl)
            continue;
        for (const auto& row : g->rows)
            if (!trim(row.fields[*incl]).empty())
                checkVertical(r.number(row, *incl, row.fields[*id], false),
                              Orientation::FromHorizontal, "HORN_INCL",
                              options.verticalToleranceDeg, row.fields[*id], r.where(row.line));
    }
}

void readLocations(const AgsFile& file, const AgsDialect& d, const BoreholeReadOptions& options,
                   const std::set<std::string>& logged, BoreholeCollector& out) {
    auto groups = file.find(d.locationGroup);
    if (groups.empty())
        throw ParseError(file.path.string() + ": no " + d.locationGroup +
                         " group, so the file places no borehole");
    const std::string p = d.prefix;
    for (const AgsGroup* g : groups) {
        GroupReader r(file, *g);
        const std::size_t id = r.require(d.idHeading), x = r.require(p + "NATE"),
                          y = r.require(p + "NATN"), z = r.require(p + "GL");
        auto incl = r.find(p + "INCL");
        for (const auto& row : g->rows) {
            const std::string hole = trim(row.fields[id]);
            if (hole.empty())
                throw ParseError(r.where(row.line) + ": " + d.locationGroup +
                                 " row with an empty " + d.idHeading);
            const bool placed = !trim(row.fields[x]).empty() && !trim(row.fields[y]).empty() &&
                                !trim(row.fields[z]).empty();
            // A location without coordinates or ground level that logs no strata (a probe,
            // a monitoring point) contributes nothing to a model: skip it, do not fail.
            if (!placed && !logged.contains(hole))
                continue;
            if (incl && !trim(row.fields[*incl]).empty())
                checkVertical(r.number(row, *incl, hole, false), Orientation::FromHorizontal,
                              (p + "INCL").c_str(), options.verticalToleranceDeg, hole,
                              r.where(row.line));
            field::Borehole b;
            b.id = hole;
            b.x = r.number(row, x, hole, false);
            b.y = r.number(row, y, hole, false);
            b.collarZ = r.number(row, z, hole, true);
            b.source = r.where(row.line);
            out.addCollar(std::move(b));
        }
    }
}

} // namespace

field::BoreholeSet readAgs(const std::filesystem::path& path, BoreholeFormat format,
                           const BoreholeReadOptions& options) {
    const AgsFile file = format == BoreholeFormat::Ags4 ? parseAgs4(path) : parseAgs3(path);
    const AgsDialect& d = format == BoreholeFormat::Ags4 ? kAgs4 : kAgs3;
    auto legends = readLegends(options.legendCsvs);
    BoreholeCollector out(options.srs.empty() ? kAgsDefaultSrs : options.srs);
    const auto abbr = readAbbreviations(file);
    const auto logged = readStrata(file, d, options, abbr, out);
    checkHornGroup(file, options);
    readLocations(file, d, options, logged, out);
    return out.finish(legends, path.string() + " (group " + d.locationGroup + ")");
}

} // namespace strata::io::detail
