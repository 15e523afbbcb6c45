// AGS 4 / AGS 3 groups to boreholes: LOCA (AGS 4) or HOLE (AGS 3) for collars, GEOL for
// strata, ABBR for the names of legend and geology codes, UNIT rows for m / ft, LOCA_GREF /
// HOLE_GREF for the SRS, HORN (AGS 4) and HOLE_INCL / HOLE_ORNT (AGS 3) to desurvey inclined
// holes. A hole that cannot be placed is left out with a note, never the whole file.

#include "io/borehole/AgsGroups.hpp"
#include "io/borehole/BoreholeCollector.hpp"
#include "io/borehole/BoreholeReaders.hpp"
#include "io/borehole/Desurvey.hpp"

#include "strata/util/Error.hpp"
#include "strata/util/Text.hpp"

#include <algorithm>
#include <cmath>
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

/// Final depth of each hole (LOCA_FDEP / HOLE_FDEP, metres), where given.
std::map<std::string, double> finalDepths(const AgsFile& file, const AgsGroup* locations,
                                          const AgsDialect& d) {
    std::map<std::string, double> depths;
    if (!locations)
        return depths;
    GroupReader r(file, *locations);
    auto id = r.find(d.idHeading), fdep = r.find(std::string(d.prefix) + "FDEP");
    if (!id || !fdep)
        return depths;
    for (const auto& row : locations->rows)
        if (auto v = parseNumber(row.fields[*fdep]))
            depths.emplace(trim(row.fields[*id]), *v * r.metresPer(*fdep));
    return depths;
}

/// Read the (merged) GEOL group into the collector; returns the ids of holes that have strata.
/// A stratum without a base ("not proven") ends at the hole's final depth when LOCA_FDEP /
/// HOLE_FDEP gives one below its top; a stratum without a top, or without either, is left
/// out with a note.
std::set<std::string> readStrata(const AgsFile& file, const AgsGroup& geolGroup,
                                 const AgsDialect& d, const BoreholeReadOptions& options,
                                 const Abbreviations& abbr,
                                 const std::map<std::string, double>& finalDepth,
                                 BoreholeCollector& out) {
    std::set<std::string> logged;
    {
        const AgsGroup* g = &geolGroup;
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
            if (hole.empty()) {
                out.note(field::ReadNoteKind::MissingPosition, "", r.where(row.line),
                         std::string("GEOL row with an empty ") + d.idHeading + ": left out");
                continue;
            }
            field::LogInterval v;
            const bool noTop = trim(row.fields[top]).empty();
            const bool noBase = trim(row.fields[base]).empty();
            if (noTop) {
                out.note(field::ReadNoteKind::MissingDepth, hole, r.where(row.line),
                         "borehole '" + hole + "': GEOL row without GEOL_TOP: left out");
                continue;
            }
            v.topDepthM = r.number(row, top, hole, true);
            if (noBase) {
                auto fdep = finalDepth.find(hole);
                if (fdep == finalDepth.end() || !(fdep->second > v.topDepthM)) {
                    out.note(field::ReadNoteKind::MissingDepth, hole, r.where(row.line),
                             "borehole '" + hole + "': stratum from " + fmt(v.topDepthM) +
                                 " m has no GEOL_BASE and the hole no final depth below it "
                                 "(" + d.prefix + "FDEP): left out");
                    continue;
                }
                v.baseDepthM = fdep->second;
                out.note(field::ReadNoteKind::MissingDepth, hole, r.where(row.line),
                         "borehole '" + hole + "': stratum from " + fmt(v.topDepthM) +
                             " m has no GEOL_BASE: it ends at the hole's final depth " +
                             fmt(v.baseDepthM) + " m (" + d.prefix + "FDEP)");
            } else {
                v.baseDepthM = r.number(row, base, hole, true);
            }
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

/// The blocks of a group merged into one: blocks with the same headings are concatenated;
/// blocks whose headings differ (e.g. a second HOLE block with user-defined columns only) are
/// merged row by row on the key headings, later blocks filling the fields the earlier ones
/// leave empty. Nothing if the file has no such group.
std::optional<AgsGroup> mergedGroup(const AgsFile& file, const char* name,
                                    const std::vector<std::string>& key, BoreholeCollector& out) {
    auto blocks = file.find(name);
    if (blocks.empty())
        return std::nullopt;
    AgsGroup merged = *blocks.front();
    auto sameHeadings = [&](const AgsGroup* g) {
        if (g->headings.size() != merged.headings.size())
            return false;
        for (std::size_t c = 0; c < g->headings.size(); ++c)
            if (asciiLower(g->headings[c]) != asciiLower(merged.headings[c]))
                return false;
        return true;
    };
    std::map<std::string, std::size_t> rowOf; // key -> row of `merged`, built on demand
    auto keyOf = [&](const AgsGroup& g, const AgsRow& row) -> std::optional<std::string> {
        std::string k;
        for (const auto& h : key) {
            auto c = g.column(h);
            if (!c)
                return std::nullopt;
            k += asciiLower(trim(row.fields[*c])) + '\x1f';
        }
        return k;
    };
    bool keyed = false;
    for (std::size_t b = 1; b < blocks.size(); ++b) {
        const AgsGroup& g = *blocks[b];
        if (sameHeadings(&g)) {
            merged.rows.insert(merged.rows.end(), g.rows.begin(), g.rows.end());
            continue;
        }
        if (!keyed) {
            keyed = true;
            for (std::size_t r = 0; r < merged.rows.size(); ++r)
                if (auto k = keyOf(merged, merged.rows[r]))
                    rowOf.try_emplace(*k, r);
        }
        const std::string where = detail::where(file.path, g.line);
        std::vector<std::size_t> target(g.headings.size());
        for (std::size_t c = 0; c < g.headings.size(); ++c) {
            auto m = merged.column(g.headings[c]);
            if (!m) {
                merged.headings.push_back(g.headings[c]);
                merged.units.push_back(c < g.units.size() ? g.units[c] : "");
                for (auto& row : merged.rows)
                    row.fields.emplace_back();
                m = merged.headings.size() - 1;
            }
            target[c] = *m;
        }
        auto k0 = keyOf(g, g.rows.empty() ? AgsRow{g.line, std::vector<std::string>(
                                                                g.headings.size())}
                                          : g.rows.front());
        if (!k0) {
            out.note(field::ReadNoteKind::MergedGroups, "", where,
                     "block of group " + std::string(name) + " without the key heading(s) " +
                         key.front() + ": its " + std::to_string(g.rows.size()) +
                         " row(s) cannot be matched and are ignored");
            continue;
        }
        for (const auto& row : g.rows) {
            const std::string k = *keyOf(g, row);
            auto [it, isNew] = rowOf.try_emplace(k, merged.rows.size());
            if (isNew)
                merged.rows.push_back({row.line, std::vector<std::string>(merged.headings.size())});
            auto& fields = merged.rows[it->second].fields;
            for (std::size_t c = 0; c < g.headings.size(); ++c)
                if (trim(fields[target[c]]).empty())
                    fields[target[c]] = row.fields[c];
        }
        out.note(field::ReadNoteKind::MergedGroups, "", where,
                 "group " + std::string(name) + " is split into blocks with different headings "
                 "(this one begins here): merged row by row on " + key.front());
    }
    return merged;
}

/// What an inclination field says about a hole.
struct Inclination {
    enum class Kind { Vertical, Inclined, Filler } kind = Kind::Vertical;
    double degrees = 90.0; ///< below horizontal, for Inclined
};

/// Read an inclination (degrees below horizontal, 90 = vertical). 0 (a horizontal hole logs
/// no strata: the filler value of trial pits), more than 90 (9090, ...) and text are
/// fillers; within the vertical tolerance of +-90 it is vertical.
Inclination readInclination(const std::string& text, double toleranceDeg) {
    auto v = parseNumber(text);
    if (!v || *v == 0.0 || std::fabs(*v) > 90.0)
        return {Inclination::Kind::Filler, 90.0};
    const double a = std::fabs(*v);
    if (std::fabs(a - 90.0) <= toleranceDeg)
        return {};
    return {Inclination::Kind::Inclined, a};
}

/// The orientation of every hole that has one: AGS 4 HORN rows (one per section) or AGS 3
/// HOLE_INCL / HOLE_ORNT (one straight hole). Filler values are noted and dropped.
using Orientations = HoleSections;

void addSection(Orientations& all, const std::string& hole, const std::string& inclText,
                const std::string& azimuthText, double fromM, const char* heading,
                const std::string& where, const BoreholeReadOptions& options,
                BoreholeCollector& out) {
    if (trim(inclText).empty())
        return;
    const auto incl = readInclination(inclText, options.verticalToleranceDeg);
    if (incl.kind == Inclination::Kind::Filler) {
        out.note(field::ReadNoteKind::BadOrientation, hole, where,
                 "borehole '" + hole + "': " + heading + " = '" + trim(inclText) +
                     "' degrees is not a possible inclination of a logged hole (0 = "
                     "horizontal, more than 90, or a filler value): taken as vertical");
        return;
    }
    HoleSection s;
    s.fromM = fromM;
    s.inclinationDeg = 90.0;
    if (incl.kind == Inclination::Kind::Inclined) {
        s.inclinationDeg = incl.degrees;
        if (auto az = parseNumber(azimuthText))
            s.azimuthDeg = *az;
    }
    // A vertical section matters only between inclined ones, which give it its place.
    all[hole].push_back(s);
}

Orientations readOrientations(const AgsFile& file, const AgsGroup* locations,
                              const AgsDialect& d, const BoreholeReadOptions& options,
                              BoreholeCollector& out) {
    Orientations all;
    for (const AgsGroup* g : file.find("HORN")) {
        GroupReader r(file, *g);
        auto id = r.find("LOCA_ID"), incl = r.find("HORN_INCL"), top = r.find("HORN_TOP"),
             ornt = r.find("HORN_ORNT");
        if (!id || !incl)
            continue;
        for (const auto& row : g->rows) {
            const std::string hole = trim(row.fields[*id]);
            double from = 0.0;
            if (top)
                from = parseNumber(row.fields[*top]).value_or(0.0) * r.metresPer(*top);
            addSection(all, hole, row.fields[*incl], ornt ? row.fields[*ornt] : "", from,
                       "HORN_INCL", r.where(row.line), options, out);
        }
    }
    if (locations) {
        GroupReader r(file, *locations);
        const std::string p = d.prefix;
        auto id = r.find(d.idHeading), incl = r.find(p + "INCL"), ornt = r.find(p + "ORNT");
        if (id && incl)
            for (const auto& row : locations->rows) {
                const std::string hole = trim(row.fields[*id]);
                if (!all.contains(hole))
                    addSection(all, hole, row.fields[*incl], ornt ? row.fields[*ornt] : "", 0.0,
                               (p + "INCL").c_str(), r.where(row.line), options, out);
            }
    }
    return all;
}

/// SRS named by a grid reference field (LOCA_GREF, HOLE_GREF), if Strata knows the name.
std::optional<std::string> srsOfGridReference(const std::string& gref) {
    std::string g = asciiLower(trim(gref));
    for (auto& c : g)
        if (c == '_' || c == '-')
            c = ' ';
    if (g == "osgb" || g == "osgb36" || g == "bng" || g == "ngr" || g == "os" ||
        g == "british national grid" || g == "os national grid" || g == "osgb national grid" ||
        g == "epsg:27700" || g == "27700")
        return "EPSG:27700";
    if (g == "ig" || g == "irish grid" || g == "osi" || g == "tm75" || g == "irish national grid" ||
        g == "epsg:29903" || g == "29903")
        return "EPSG:29903";
    if (g == "itm" || g == "irish transverse mercator" || g == "epsg:2157" || g == "2157")
        return "EPSG:2157";
    if (g.starts_with("epsg:"))
        return "EPSG:" + g.substr(5);
    return std::nullopt;
}

/// The SRS of the file: the option, else the one grid reference its holes name, else the
/// British National Grid, stated as an assumption.
std::string resolveSrs(const AgsFile& file, const AgsGroup* locations, const AgsDialect& d,
                       const BoreholeReadOptions& options, BoreholeCollector& out) {
    if (!options.srs.empty())
        return options.srs;
    std::optional<std::string> found, foundAt, foundText;
    if (locations) {
        GroupReader r(file, *locations);
        if (auto gref = r.find(std::string(d.prefix) + "GREF"))
            for (const auto& row : locations->rows) {
                const std::string text = trim(row.fields[*gref]);
                if (text.empty())
                    continue;
                auto srs = srsOfGridReference(text);
                if (!srs)
                    throw ParseError(r.where(row.line) + ": " + d.prefix + "GREF = '" + text +
                                     "' is not a grid reference Strata knows (OSGB, Irish Grid, "
                                     "ITM, EPSG:code); give the SRS with --srs");
                if (found && *found != *srs)
                    throw ParseError(r.where(row.line) + ": " + d.prefix + "GREF = '" + text +
                                     "' differs from '" + *foundText + "' (" + *foundAt +
                                     "); one borehole set has one SRS: split the file or give "
                                     "--srs");
                if (!found)
                    found = srs, foundAt = r.where(row.line), foundText = text;
            }
    }
    if (found)
        return *found;
    out.note(field::ReadNoteKind::AssumedSrs, "", file.path.string(),
             std::string(d.prefix) + "GREF is empty or absent: coordinates assumed to be " +
                 kAgsDefaultSrs + " (British National Grid); give --srs if they are not");
    return kAgsDefaultSrs;
}

/// Add the collar of every logged hole; a hole without coordinates, or without ground level
/// (unless options.keepMissingGroundLevel), is left out with a note.
void readLocations(const AgsFile& file, const AgsGroup& g, const AgsDialect& d,
                   const BoreholeReadOptions& options, const std::set<std::string>& logged,
                   BoreholeCollector& out) {
    const std::string p = d.prefix;
    GroupReader r(file, g);
    const std::size_t id = r.require(d.idHeading);
    auto x = r.find(p + "NATE"), y = r.find(p + "NATN"), z = r.find(p + "GL");
    for (const auto& row : g.rows) {
        const std::string hole = trim(row.fields[id]);
        if (hole.empty()) {
            if (!std::all_of(row.fields.begin(), row.fields.end(),
                             [](const std::string& f) { return trim(f).empty(); }))
                out.note(field::ReadNoteKind::MissingPosition, "", r.where(row.line),
                         d.locationGroup + std::string(" row with an empty ") + d.idHeading +
                             ": left out");
            continue;
        }
        if (!logged.contains(hole))
            continue; // a location that logs no strata (a probe, a monitoring point) adds nothing
        const std::string where = r.where(row.line);
        auto value = [&](std::optional<std::size_t> c) -> std::optional<double> {
            if (!c)
                return std::nullopt;
            return parseNumber(row.fields[*c]);
        };
        auto text = [&](std::optional<std::size_t> c) {
            return c ? "'" + trim(row.fields[*c]) + "'" : std::string("absent");
        };
        auto bx = value(x), by = value(y), bz = value(z);
        if (!bx || !by) {
            out.dropHole(hole, field::ReadNoteKind::MissingPosition, where,
                         "has no coordinates (" + p + "NATE " + text(x) + ", " + p + "NATN " +
                             text(y) + ")");
            continue;
        }
        field::Borehole b;
        b.id = hole;
        b.x = *bx;
        b.y = *by;
        b.source = where;
        if (bz) {
            b.collarZ = *bz * r.metresPer(*z);
        } else if (options.keepMissingGroundLevel) {
            b.collarZ = NAN;
        } else {
            out.dropHole(hole, field::ReadNoteKind::MissingGroundLevel, where,
                         "has no ground level (" + p + "GL " + text(z) +
                             "; a DEM given with --dem fills it in)");
            continue;
        }
        out.addCollar(std::move(b));
    }
}

/// The groups of the file, for the message of a file with nothing to model.
std::string groupList(const AgsFile& file) {
    std::set<std::string> seen;
    std::string names;
    bool cone = false;
    for (const auto& g : file.groups) {
        const std::string n = asciiLower(g.name);
        if (!seen.insert(n).second)
            continue;
        names += (names.empty() ? "" : ", ") + g.name;
        cone = cone || n == "scpt" || n == "scpg" || n == "scpp";
    }
    if (names.empty())
        return "no group at all";
    return names + (cone ? " (cone tests, which log no strata)" : "");
}

} // namespace

field::BoreholeSet readAgs(const std::filesystem::path& path, BoreholeFormat format,
                           const BoreholeReadOptions& options) {
    const AgsFile file = format == BoreholeFormat::Ags4 ? parseAgs4(path) : parseAgs3(path);
    const AgsDialect& d = format == BoreholeFormat::Ags4 ? kAgs4 : kAgs3;
    auto legends = readLegends(options.legendCsvs);
    BoreholeCollector out("", options);
    const auto geol =
        mergedGroup(file, "GEOL", {d.idHeading, "GEOL_TOP", "GEOL_BASE"}, out);
    if (!geol)
        throw ParseError(path.string() + ": no GEOL group, so there are no strata to model: the "
                         "file has " + groupList(file));
    const auto locations = mergedGroup(file, d.locationGroup, {d.idHeading}, out);
    if (!locations)
        throw ParseError(path.string() + ": no " + d.locationGroup +
                         " group, so the file places no borehole");
    out.setSrs(resolveSrs(file, &*locations, d, options, out));
    const auto abbr = readAbbreviations(file);
    const auto logged =
        readStrata(file, *geol, d, options, abbr, finalDepths(file, &*locations, d), out);
    const auto orientations = readOrientations(file, &*locations, d, options, out);
    readLocations(file, *locations, d, options, logged, out);
    auto set = out.finish(legends, path.string() + " (group " + d.locationGroup + ")");
    desurveyHoles(set, orientations);
    std::size_t withStrata = 0;
    for (const auto& h : set.holes)
        withStrata += h.intervals.empty() ? 0 : 1;
    if (withStrata == 0) {
        // The notes would not be printed after an error: the first repairs say why.
        std::string why;
        std::size_t shown = 0, repairs = 0;
        for (const auto& n : set.notes) {
            if (!field::isRepair(n.kind))
                continue;
            if (++repairs <= 3)
                why += (shown++ ? "; " : ": ") + n.source + ": " + n.message;
        }
        if (repairs > 3)
            why += "; and " + std::to_string(repairs - 3) + " more";
        throw ParseError(path.string() + ": no borehole with a position, a ground level and "
                         "strata is left to model" + (why.empty() ? std::string(" (GEOL has no "
                         "rows of a placed hole)") : why));
    }
    return set;
}

} // namespace strata::io::detail
