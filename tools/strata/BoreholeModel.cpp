#include "BoreholeModel.hpp"

#include "NumberChecks.hpp"

#include "strata/io/borehole/BoreholeRead.hpp"
#include "strata/io/raster/Raster.hpp"
#include "strata/model/CrossValidation.hpp"
#include "strata/model/LayerCake.hpp"
#include "strata/srs/Transform.hpp"
#include "strata/util/AtomicFile.hpp"
#include "strata/util/Error.hpp"

#include <fstream>
#include <ostream>

namespace strata::cli {

void declareBoreholeOptions(CLI::App& app, BoreholeArgs& a) {
    const char* group = "Borehole logs (IN is a .csv, .ags or BRO .xml file)";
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
    app.add_option("--srs", a.srs, "SRS of the collars (default: from the file, EPSG:27700 for "
                   "AGS)")->group(group);
    app.add_option("--grid-srs", a.gridSrs, "reproject the collars to this SRS (e.g. a UTM "
                   "zone, EPSG:32631) before gridding")->group(group);
    app.add_option("--depth-unit", a.depthUnit, "unit of CSV depths")->check(CLI::IsMember({"m", "ft"}))
        ->group(group);
    app.add_option("--dem", a.dem, "top surface raster (GeoTIFF, ESRI ASCII grid) instead of "
                   "the collar elevations")->check(CLI::ExistingFile)->group(group);
    app.add_option("--unit-legend", a.legends, "CSV code,name[,r,g,b] naming the units")
        ->check(CLI::ExistingFile)->group(group);
}

namespace {
field::BoreholeSet readSet(const std::string& input, const BoreholeArgs& a) {
    io::BoreholeReadOptions o;
    o.srs = a.srs;
    o.depthUnit = a.depthUnit == "ft" ? io::LengthUnit::Foot : io::LengthUnit::Metre;
    for (const auto& l : a.legends) o.legendCsvs.emplace_back(l);
    auto set = a.intervals ? io::readBoreholes(input, *a.intervals, o) : io::readBoreholes(input, o);
    if (!a.gridSrs) return set;
    if (set.srs.empty())
        throw ValueError(input + ": the collars have no SRS; give --srs to reproject them");
    srs::Transform t(srs::Srs::parse(set.srs), srs::Srs::parse(*a.gridSrs));
    // Collars are (x, y) = (easting, northing) or (longitude, latitude): the CRS's own axis
    // order is applied by the transform; lat/long CRSs store x = longitude in the reader.
    const auto axes = t.source().axes();
    const bool latFirst = !axes.empty() && axes.front().abbreviation == "Lat";
    for (auto& h : set.holes) {
        srs::Coord3 c = latFirst ? srs::Coord3{h.y, h.x, 0.0} : srs::Coord3{h.x, h.y, 0.0};
        auto out = t.apply(c);
        h.x = out.x;
        h.y = out.y;
    }
    set.srs = t.target().shortId();
    return set;
}

std::vector<std::string> readColumnFile(const std::string& path) {
    std::ifstream in(path);
    if (!in) throw IoError(path + ": cannot read the stratigraphic column");
    std::vector<std::string> units;
    std::string line;
    while (std::getline(in, line)) {
        if (!line.empty() && line.back() == '\r') line.pop_back();
        auto b = line.find_first_not_of(" \t"), e = line.find_last_not_of(" \t");
        if (b == std::string::npos || line[b] == '#') continue;
        units.push_back(line.substr(b, e - b + 1));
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
    if (a.dem) {
        auto raster = io::readRaster(*a.dem);
        o.topSurface = model::surfaceFromGrid({raster.grid, raster.values});
    }
    return o;
}

void writeReport(const field::BoreholeSet& set, const model::LayerCakeOptions& o,
                 const BoreholeArgs& a, const Streams& s) {
    std::vector<model::InterpolatorKind> kinds;
    for (const auto& name : a.interp.empty() ? std::vector<std::string>{"idw"} : a.interp)
        kinds.push_back(*model::parseInterpolatorKind(name));
    auto records = model::crossValidate(set, o, kinds);
    if (a.report) s.out << model::formatCrossValidationTable(records);
    if (a.reportJson) {
        AtomicFile file(*a.reportJson);
        {
            std::ofstream out(file.tempPath());
            out << model::formatCrossValidationJson(records);
            if (!out) throw IoError(*a.reportJson + ": write error");
        }
        file.commit();
    }
}
} // namespace

StackGrid buildBoreholeModel(const std::string& input, const BoreholeArgs& a, const Streams& s) {
    auto set = readSet(input, a);
    auto options = cakeOptions(a);
    if (a.report || a.reportJson) writeReport(set, options, a, s);
    auto result = model::buildLayerCake(set, options);
    for (const auto& w : result.warnings) s.err << "strata convert: warning: " << w.message << "\n";
    return std::move(result.grid);
}

} // namespace strata::cli
