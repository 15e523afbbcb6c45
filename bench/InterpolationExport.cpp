// `bench_interpolation --export DIR`: the inputs of bench/gdal_grid_compare.sh and our own
// results on them, so gdal_grid and Strata are compared on the same points and grid.
//   DIR/synthetic/  points.csv (+ .csvt, .vrt), grid.txt, truth.txt, ours_<method>.txt,
//                   ours.json (grid error against the truth and LOOCV, with run times)
//   DIR/site/, DIR/real/  one points file per horizon (elevations at the boreholes where the
//                   horizon is known), grid.txt, horizons.txt, ours_thickness.json,
//                   ours_depth.json, ours_elevation.json (our LOOCV records per horizon
//                   method, every kind and auto), ours_crossing.txt (cells of our kriging and
//                   auto models where horizons cross: 0 expected)

#include "InterpolationData.hpp"

#include "model/FlatCsvBoreholes.hpp"
#include "model/SyntheticBoreholes.hpp"
#include "strata/model/CrossValidation.hpp"
#include "strata/model/HolePicks.hpp"

#include <algorithm>
#include <charconv>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <stdexcept>

namespace strata::bench {

namespace {
namespace fs = std::filesystem;
using model::InterpolatorKind;

std::string num(double v) {
    char buf[32];
    auto r = std::to_chars(buf, buf + sizeof buf, v);
    return std::string(buf, r.ptr);
}

void writeText(const fs::path& path, const std::string& text) {
    std::ofstream out(path, std::ios::binary);
    out << text;
    if (!out)
        throw std::runtime_error("cannot write " + path.string());
}

// Points as CSV with a .csvt (so -where can compare ids as integers) and an OGR VRT over it.
void writePoints(const fs::path& dir, const std::string& name, const std::vector<double>& x,
                 const std::vector<double>& y, const std::vector<double>& z) {
    std::string csv = "id,x,y,z\n";
    for (std::size_t k = 0; k < x.size(); ++k)
        csv += std::to_string(k) + "," + num(x[k]) + "," + num(y[k]) + "," + num(z[k]) + "\n";
    writeText(dir / (name + ".csv"), csv);
    writeText(dir / (name + ".csvt"), "Integer,Real,Real,Real\n");
    writeText(dir / (name + ".vrt"),
              "<OGRVRTDataSource>\n  <OGRVRTLayer name=\"" + name +
                  "\">\n"
                  "    <SrcDataSource relativeToVRT=\"1\">" +
                  name +
                  ".csv</SrcDataSource>\n"
                  "    <GeometryType>wkbPoint</GeometryType>\n"
                  "    <GeometryField encoding=\"PointFromColumns\" x=\"x\" y=\"y\" z=\"z\"/>\n"
                  "  </OGRVRTLayer>\n</OGRVRTDataSource>\n");
}

void writeGrid(const fs::path& dir, const Grid2D& g) {
    writeText(dir / "grid.txt", num(g.x0) + " " + num(g.y0) + " " + num(g.dx) + " " + num(g.dy) +
                                    " " + std::to_string(g.nx) + " " + std::to_string(g.ny) + "\n");
}

std::string cellValues(const Grid2D& g, const std::vector<double>& v) {
    std::string s;
    for (std::uint64_t k = 0; k < g.cellCount(); ++k) {
        auto ij = g.cellIndex(k);
        s += std::to_string(ij.i) + " " + std::to_string(ij.j) + " " + num(v[k]) + "\n";
    }
    return s;
}

void exportSynthetic(const fs::path& dir) {
    fs::create_directories(dir);
    const auto& c = scatterCase();
    writePoints(dir, "points", c.x, c.y, c.z);
    writeGrid(dir, c.grid);
    std::vector<double> truth(c.grid.cellCount());
    for (std::uint64_t k = 0; k < truth.size(); ++k) {
        auto ij = c.grid.cellIndex(k);
        truth[k] = ScatterCase::truth((ij.i + 0.5) * c.grid.dx, (ij.j + 0.5) * c.grid.dy);
    }
    writeText(dir / "truth.txt", cellValues(c.grid, truth));
    std::string json = "{";
    for (auto kind :
         {InterpolatorKind::Nearest, InterpolatorKind::Idw, InterpolatorKind::Kriging,
          InterpolatorKind::Linear, InterpolatorKind::UniversalKriging, InterpolatorKind::Auto}) {
        auto name = std::string(model::interpolatorName(kind));
        auto run = gridValues(c, kind);
        auto ge = gridError(c, run.values);
        auto lo = leaveOneOut(c, kind);
        writeText(dir / ("ours_" + name + ".txt"), cellValues(c.grid, run.values));
        json += std::string(json.size() > 1 ? ",\n " : "\n ") + "\"" + name +
                "\": {\"grid_rmse_m\": " + num(ge.rmseM) + ", \"grid_max_m\": " + num(ge.maxM) +
                ", \"grid_seconds\": " + num(run.seconds) + ", \"loocv_rmse_m\": " + num(lo.rmseM) +
                ", \"loocv_max_m\": " + num(lo.maxM) + ", \"loocv_seconds\": " + num(lo.seconds) +
                ", \"folds\": " + std::to_string(c.z.size()) + "}";
    }
    writeText(dir / "ours.json", json + "\n}\n");
}

// Cells (outside borehole cells) whose materials do not follow the column downwards.
std::size_t crossingCells(const StackGrid& g) {
    std::size_t bad = 0;
    for (std::uint64_t c = 0; c < g.cellCount(); ++c) {
        if (g.cellFlags()[c] & kCellFlagBorehole)
            continue;
        auto s = g.stack(c);
        for (std::size_t k = 1; k < s.size(); ++k)
            if (s.material[k] >= s.material[k - 1]) {
                ++bad;
                break;
            }
    }
    return bad;
}

// Per-horizon elevation points of the boreholes the model keeps, our LOOCV and our crossings.
void exportLayerCake(const fs::path& dir, const field::BoreholeSet& set, double cellM) {
    fs::create_directories(dir);
    model::LayerCakeOptions o;
    o.cellSizeM = cellM;
    o.interpolator.kind = InterpolatorKind::Kriging;
    auto r = model::buildLayerCake(set, o);
    writeGrid(dir, r.grid.grid());
    InterpolatorKind kinds[] = {InterpolatorKind::Nearest,          InterpolatorKind::Idw,
                                InterpolatorKind::Kriging,          InterpolatorKind::Linear,
                                InterpolatorKind::UniversalKriging, InterpolatorKind::Auto};
    std::string crossing;
    for (auto method : {model::HorizonMethod::Thickness, model::HorizonMethod::Depth,
                        model::HorizonMethod::Elevation}) {
        auto m = o;
        m.method = method;
        auto name = std::string(model::horizonMethodName(method));
        writeText(dir / ("ours_" + name + ".json"),
                  model::formatCrossValidationJson(model::crossValidate(set, m, kinds)));
        for (auto kind : {InterpolatorKind::Kriging, InterpolatorKind::Auto}) {
            m.interpolator.kind = kind;
            crossing += std::to_string(crossingCells(model::buildLayerCake(set, m).grid)) + " (" +
                        std::string(model::interpolatorName(kind)) + ", " + name + "), ";
        }
    }
    writeText(dir / "ours_crossing.txt",
              crossing + "of " + std::to_string(r.grid.cellCount()) + "\n");
    std::vector<const field::Borehole*> kept;
    for (const auto& h : set.holes)
        if (std::find(r.boreholesUsed.begin(), r.boreholesUsed.end(), h.id) !=
            r.boreholesUsed.end())
            kept.push_back(&h);
    const auto& units = r.column.units;
    std::string list;
    // Horizon 0 is the ground, horizon k + 1 the base of unit k; the lowest unit has no base.
    for (std::size_t k = 0; k < units.size(); ++k) {
        std::vector<double> x, y, z;
        for (auto* h : kept) {
            auto p = model::pickHole(*h, units);
            if (k > 0 && !p.isKnown(k - 1))
                continue;
            x.push_back(h->x), y.push_back(h->y);
            z.push_back(k == 0 ? h->collarZ : h->collarZ - p.baseDepthM(k - 1));
        }
        if (x.size() < 2)
            continue;
        auto name = "h" + std::to_string(k);
        writePoints(dir, name, x, y, z);
        list += name + " " + (k == 0 ? std::string("top") : "base:" + units[k - 1]) + " " +
                std::to_string(x.size()) + "\n";
    }
    writeText(dir / "horizons.txt", list);
}
} // namespace

int runExport(const std::string& out) {
    try {
        fs::path dir(out);
        exportSynthetic(dir / "synthetic");
        exportLayerCake(dir / "site",
                        model::test::withShallowHoles(model::test::syntheticSet(200, 32)), 20.0);
        if (auto real = realDataDir(); !real.empty())
            exportLayerCake(dir / "real", model::test::readFlatCsvBoreholes(real), 10.0);
        std::cout << "exported to " << dir.string() << "\n";
        return 0;
    } catch (const std::exception& e) {
        std::cerr << "bench_interpolation --export: error: " << e.what() << "\n";
        return 1;
    }
}

} // namespace strata::bench
