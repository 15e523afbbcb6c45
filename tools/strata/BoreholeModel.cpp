#include "BoreholeModel.hpp"

#include <CLI/CLI.hpp>

#include "CrashGuard.hpp"
#include "DemSurface.hpp"
#include "NumberChecks.hpp"
#include "ReadNotes.hpp"

#include "strata/io/borehole/BoreholeRead.hpp"
#include "strata/io/raster/Raster.hpp"
#include "strata/model/CrossValidation.hpp"
#include "strata/model/LayerCake.hpp"
#include "strata/srs/Transform.hpp"
#include "strata/util/AtomicFile.hpp"
#include "strata/util/CsvReader.hpp"
#include "strata/util/Error.hpp"
#include "strata/util/Text.hpp"

#include <nlohmann/json.hpp>

#include <cmath>
#include <filesystem>
#include <map>
#include <fstream>
#include <ostream>

namespace strata::cli {

void declareBoreholeOptions(CLI::App& app, BoreholeArgs& a) {
    const char* group = "Borehole logs (IN: .csv, .ags or BRO .xml files, or directories of them)";
    app.add_option("--intervals", a.intervals, "intervals CSV (id, from, to, lithology) when IN "
                   "is the collars CSV")->check(CLI::ExistingFile)->group(group);
    app.add_option("--strat-column", a.stratColumn, "file of unit codes, top to bottom, one per "
                   "line (default: inferred from the logs)")->check(CLI::ExistingFile)->group(group);
    app.add_option("--cell", a.cellSizeM, "grid cell size in metres")->check(positiveNumber())
        ->group(group);
    app.add_option("--margin", a.marginM, "margin around the boreholes in metres (default one "
                   "cell)")->check(nonNegativeNumber())->group(group);
    app.add_option("--z-base", a.zBaseM, "base of the model, metres above datum (default the "
                   "deepest logged depth)")->group(group);
    app.add_option("--interp", a.interp,
                   "interpolator: nearest, idw, kriging, linear (Delaunay), universal-kriging "
                   "(kriging with a linear trend) or auto (per variable the one with the lowest "
                   "leave-one-out error, and per unit the --horizons kind too); several allowed, "
                   "the first builds the model")
        ->check(CLI::IsMember({"nearest", "idw", "kriging", "linear", "universal-kriging",
                               "auto"}))->group(group);
    app.add_option("--horizons", a.horizons, "what is interpolated below the top surface: "
                   "thickness (each unit's thickness, the default), depth (each unit's base "
                   "below the top, from the holes that reach it) or elevation (each unit's base "
                   "elevation, as gridding each horizon alone would)")
        ->check(CLI::IsMember({"thickness", "depth", "elevation"}))->group(group);
    app.add_option("--idw-power", a.idwPower, "IDW distance exponent (default 2)")
        ->check(positiveNumber())->group(group);
    app.add_option("--neighbours", a.neighbours, "nearest boreholes used by IDW and kriging "
                   "(default 12)")->check(CLI::Range(1u, 100000u))->group(group);
    app.add_option("--drift-neighbours", a.driftNeighbours, "nearest boreholes used by "
                   "universal kriging (default 32)")->check(CLI::Range(1u, 100000u))->group(group);
    app.add_option("--search-radius", a.searchRadiusM, "IDW and kriging use only boreholes "
                   "closer than this, metres (default: no limit; none that close: the nearest)")
        ->check(nonNegativeNumber())->group(group);
    app.add_option("--variogram", a.variogram, "kriging variogram model: auto (the better "
                   "fit), spherical or exponential")
        ->check(CLI::IsMember({"auto", "spherical", "exponential"}))->group(group);
    app.add_flag("--report", a.report, "print the leave-one-out error of every horizon per "
                 "interpolator, with its run time")->group(group);
    app.add_option("--report-json", a.reportJson, "write the same report as JSON")->group(group);
    app.add_flag("--strict-order", a.strictOrder, "logs that contradict the stratigraphic "
                 "column are an error")->group(group);
    app.add_option("--srs", a.srs, "SRS of the collars (default: from the file; AGS: LOCA_GREF, "
                   "else EPSG:27700)")->group(group);
    app.add_option("--grid-srs", a.gridSrs, "reproject the collars to this SRS (e.g. a UTM "
                   "zone, EPSG:32631) before gridding")->group(group);
    app.add_option("--depth-unit", a.depthUnit, "unit of CSV depths")->check(CLI::IsMember({"m", "ft"}))
        ->group(group);
    app.add_option("--elevation-unit", a.elevationUnit, "unit of CSV collar elevations")
        ->check(CLI::IsMember({"m", "ft"}))->group(group);
    app.add_option("--dem", a.dem, "top surface raster (GeoTIFF, ESRI ASCII grid): the ground "
                   "between the holes, and the ground level of holes that give none")
        ->check(CLI::ExistingFile)->group(group);
    app.add_option("--unit-legend", a.legends, "CSV code,name[,r,g,b] naming the units")
        ->check(CLI::ExistingFile)->group(group);
    addColumnsOption(app, a.columns,
                     {"id", "x", "y", "z", "lat", "lon", "srs", "from", "to", "unit", "unitName",
                      "inclination", "dip", "azimuth"},
                     "CSV columns by role when the defaults do not find them, e.g. --columns "
                     "id=nr,z=surface,unit=strat_2003")
        ->group(group);
    app.add_flag("--strict", a.strict, "every repair of the logs (overlaps, duplicates, gaps, "
                 "holes left out, impossible inclinations) is an error")->group(group);
    app.add_option("--depth-tolerance", a.depthToleranceM, "depth differences up to this are "
                   "rounding noise and are snapped, metres (default 0.001)")
        ->check(nonNegativeNumber())->group(group);
}

namespace {
/// The --columns map as the library's column names.
io::BoreholeCsvColumns csvColumns(const ColumnMap& m) {
    io::BoreholeCsvColumns c;
    std::map<std::string, std::string*> field = {
        {"id", &c.id},       {"x", &c.x},         {"y", &c.y},
        {"z", &c.z},         {"lat", &c.lat},     {"lon", &c.lon},
        {"srs", &c.srs},     {"from", &c.from},   {"to", &c.to},
        {"unit", &c.unit},   {"unitname", &c.unitName}, {"inclination", &c.inclination},
        {"dip", &c.dip},     {"azimuth", &c.azimuth}};
    for (const auto& [key, name] : m) *field.at(asciiLower(key)) = name;
    return c;
}

field::BoreholeSet readSet(const std::vector<std::string>& inputs, const BoreholeArgs& a) {
    io::BoreholeReadOptions o;
    o.columns = csvColumns(a.columns);
    o.srs = a.srs;
    o.depthUnit = a.depthUnit == "ft" ? io::LengthUnit::Foot : io::LengthUnit::Metre;
    o.elevationUnit = a.elevationUnit == "ft" ? io::LengthUnit::Foot : io::LengthUnit::Metre;
    o.strict = a.strict;
    o.depthToleranceM = a.depthToleranceM;
    o.keepMissingGroundLevel = a.dem.has_value();
    for (const auto& l : a.legends) o.legendCsvs.emplace_back(l);
    const std::string& input = inputs.front();
    field::BoreholeSet set;
    // Several inputs: the first is named (the readers' own errors name each file).
    ReadCrashGuard guard(input);
    if (a.intervals) {
        set = io::readBoreholes(input, *a.intervals, o);
    } else if (inputs.size() == 1 && !std::filesystem::is_directory(input)) {
        set = io::readBoreholes(input, o);
    } else {
        set = io::readBoreholeFiles({inputs.begin(), inputs.end()}, o);
    }
    if (!a.gridSrs) return set;
    if (set.srs.empty())
        throw ValueError(input + ": the collars have no SRS; give --srs to reproject them");
    return io::reprojectBoreholes(std::move(set), *a.gridSrs);
}

/// The units of a stratigraphic column file, top to bottom: the first field of each record
/// (a one-column CSV; more columns are allowed and ignored), '#' starts a comment record.
std::vector<std::string> readColumnFile(const std::string& path) {
    CsvReader reader{std::filesystem::path(path)};
    std::vector<std::string> units;
    CsvRecord record;
    while (reader.next(record)) {
        const std::string& unit = record.fields.front();
        if (unit.empty() || unit.front() == '#') continue;
        units.push_back(unit);
    }
    if (units.empty()) throw ParseError(path + ": the stratigraphic column lists no unit");
    return units;
}

model::LayerCakeOptions cakeOptions(const BoreholeArgs& a) {
    model::LayerCakeOptions o;
    o.cellSizeM = a.cellSizeM;
    o.marginM = a.marginM;
    o.zBaseM = a.zBaseM;
    if (!a.interp.empty()) o.interpolator.kind = *model::parseInterpolatorKind(a.interp.front());
    o.interpolator.idwPower = a.idwPower;
    o.interpolator.neighbours = a.neighbours;
    o.interpolator.driftNeighbours = a.driftNeighbours;
    o.interpolator.searchRadiusM = a.searchRadiusM;
    o.interpolator.variogram = a.variogram == "spherical"     ? model::VariogramModel::Spherical
                               : a.variogram == "exponential" ? model::VariogramModel::Exponential
                                                              : model::VariogramModel::Auto;
    o.method = a.horizons == "depth"       ? model::HorizonMethod::Depth
               : a.horizons == "elevation" ? model::HorizonMethod::Elevation
                                           : model::HorizonMethod::Thickness;
    o.column.strictOrder = a.strictOrder;
    if (a.stratColumn) o.column.units = readColumnFile(*a.stratColumn);
    return o;
}

/// Ground levels missing in the logs taken from the DEM; holes it does not cover left out.
void fillGroundLevels(field::BoreholeSet& set, const DemSurface& dem, bool strict) {
    std::vector<field::Borehole> kept;
    for (auto& h : set.holes) {
        if (std::isfinite(h.collarZ)) {
            kept.push_back(std::move(h));
            continue;
        }
        const double z = dem.height(h.x, h.y);
        field::ReadNote n{field::ReadNoteKind::MissingGroundLevel, h.id, h.source, ""};
        if (std::isfinite(z))
            n.message = "borehole '" + h.id + "' has no ground level: taken from --dem " +
                        dem.description + ", " + shortestDecimal(z) + " m";
        else
            n.message = "borehole '" + h.id + "' has no ground level and lies outside --dem " +
                        dem.description + ": left out";
        if (strict)
            throw ParseError(n.source + ": " + n.message + " (--strict refuses repairs)");
        set.notes.push_back(n);
        if (std::isfinite(z)) {
            h.collarZ = z;
            kept.push_back(std::move(h));
        }
    }
    set.holes = std::move(kept);
}

void writeReport(const field::BoreholeSet& set, const model::LayerCakeOptions& o,
                 const BoreholeArgs& a, const Streams& s) {
    std::vector<model::InterpolatorKind> kinds;
    for (const auto& name : a.interp.empty() ? std::vector<std::string>{"idw"} : a.interp)
        kinds.push_back(*model::parseInterpolatorKind(name));
    auto records = model::crossValidate(set, o, kinds);
    const auto counts = countReadNotes(set.notes);
    if (a.report) {
        s.out << model::formatCrossValidationTable(records);
        s.out << "read notes:";
        if (counts.empty()) s.out << " none";
        for (const auto& [kind, n] : counts) s.out << " " << kind << " " << n;
        s.out << "\n";
    }
    if (a.reportJson) {
        nlohmann::json j;
        j["cross_validation"] = nlohmann::json::parse(model::formatCrossValidationJson(records));
        j["read_notes"] = counts;
        auto& list = j["notes"] = nlohmann::json::array();
        for (const auto& n : set.notes)
            list.push_back({{"kind", field::readNoteKindName(n.kind)},
                            {"repair", field::isRepair(n.kind)},
                            {"hole", n.hole},
                            {"source", n.source},
                            {"message", n.message}});
        AtomicFile file(*a.reportJson);
        {
            std::ofstream out(file.tempPath());
            out << j.dump(2) << "\n";
            if (!out) throw IoError(*a.reportJson + ": write error");
        }
        file.commit();
    }
}
} // namespace

StackGrid buildBoreholeModel(const std::vector<std::string>& inputs, const BoreholeArgs& a,
                             const Streams& s) {
    auto set = readSet(inputs, a);
    auto options = cakeOptions(a);
    std::optional<DemSurface> dem;
    if (a.dem) {
        dem = readDemSurface(*a.dem, set.srs, s);
        fillGroundLevels(set, *dem, a.strict);
        options.topSurface = dem->height;
    }
    printReadNotes(set.notes, s);
    if (set.holes.empty())
        throw ValueError(inputs.front() + ": no borehole with a position and a log was read" +
                         (set.notes.empty() ? std::string()
                                            : " (" + std::to_string(set.notes.size()) +
                                                  " repair(s) and note(s) above)"));
    const auto grid = model::gridForBoreholes(set, options.cellSizeM,
                                              options.marginM.value_or(options.cellSizeM));
    if (auto advice = model::gridSizeAdvice(grid, set.holes.size()))
        s.err << "strata convert: warning: " << *advice << "\n";
    if (dem) checkDemCoverage(*dem, grid, s);
    if (a.report || a.reportJson) writeReport(set, options, a, s);
    auto result = model::buildLayerCake(set, options);
    for (const auto& w : result.warnings) s.err << "strata convert: warning: " << w.message << "\n";
    return std::move(result.grid);
}

} // namespace strata::cli
