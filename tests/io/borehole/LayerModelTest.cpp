// Layer models into stacks: the real nlmod / REGIS file (3 x 2 cells, 136 units of which 116
// have zero thickness) and synthetic files written with the netCDF C API (descending y,
// idomain, NaN, thicknesses, char layer names, one-cell axes, property columns, errors).

#include "io/borehole/BoreholeTestUtil.hpp"

#include "strata/io/borehole/LayerModel.hpp"
#include "strata/util/Error.hpp"
#include "support/TempDir.hpp"

#include <gtest/gtest.h>
#include <netcdf.h>

#include <cmath>
#include <cstring>

namespace strata::io {
namespace {

using test::errorOf;

constexpr double kNan = std::numeric_limits<double>::quiet_NaN();
/// Heights are floats relative to z_base: about 6e-5 m resolution at 580 m.
constexpr double kFloatTolM = 1e-3;

void must(int status) { ASSERT_EQ(status, NC_NOERR) << nc_strerror(status); }

/// The intervals of a stack top down as (material code, top in metres above datum).
std::vector<std::pair<std::string, double>> topDown(const StackGrid& g, CellIndex c) {
    std::vector<std::pair<std::string, double>> out;
    auto s = g.stack(c);
    for (std::size_t k = s.size(); k-- > 0;)
        out.emplace_back(g.materials().at(s.material[k]).code, g.zBase() + s.top[k]);
    return out;
}

std::filesystem::path regisDir() { return test::realData() / "regis_layer_model_noord_holland"; }

/// Read a whole double variable of the real file with the C API (independent of the reader).
std::vector<double> readDoubles(int nc, const char* name, std::size_t count) {
    int v = -1;
    EXPECT_EQ(nc_inq_varid(nc, name, &v), NC_NOERR) << name;
    std::vector<double> out(count);
    EXPECT_EQ(nc_get_var_double(nc, v, out.data()), NC_NOERR) << name;
    return out;
}

TEST(LayerModel, RealNlmodFileStacksAreTheNonZeroUnitsTopDown) {
    const auto path = regisDir() / "small_model.nc";
    if (!std::filesystem::exists(path))
        FAIL() << "the real test data (shared/data/real beside the checkout) is missing: expected "
               << regisDir();
    auto g = readLayerModel(path);
    EXPECT_EQ(g.grid().nx, 3u);
    EXPECT_EQ(g.grid().ny, 2u);
    EXPECT_DOUBLE_EQ(g.grid().x0, 98700.0);
    EXPECT_DOUBLE_EQ(g.grid().y0, 489500.0);
    EXPECT_DOUBLE_EQ(g.grid().dx, 100.0);
    EXPECT_DOUBLE_EQ(g.grid().dy, 100.0);
    EXPECT_EQ(g.grid().srs, "");
    EXPECT_TRUE(g.isCanonical());
    EXPECT_EQ(g.materials().size(), 21u); // unknown + the 20 units with thickness somewhere

    int nc = -1;
    ASSERT_EQ(nc_open(path.c_str(), NC_NOWRITE, &nc), NC_NOERR);
    const std::size_t nl = 136, ny = 2, nx = 3;
    auto top = readDoubles(nc, "top", ny * nx), bot = readDoubles(nc, "bot", nl * ny * nx);
    auto y = readDoubles(nc, "y", ny);
    int lv = -1;
    ASSERT_EQ(nc_inq_varid(nc, "layer", &lv), NC_NOERR);
    std::vector<char*> names(nl);
    ASSERT_EQ(nc_get_var_string(nc, lv, names.data()), NC_NOERR);
    ASSERT_GT(y[0], y[1]); // y descends in the file: file row 0 is the north row
    double deepest = 0;
    for (double b : bot)
        deepest = std::min(deepest, b);
    for (std::uint32_t j = 0; j < ny; ++j)
        for (std::uint32_t i = 0; i < nx; ++i) {
            const std::size_t cell = (ny - 1 - j) * nx + i;
            std::vector<std::pair<std::string, double>> expect;
            double above = top[cell];
            for (std::size_t k = 0; k < nl; ++k) {
                const double b = bot[k * ny * nx + cell];
                if (above - b > 0)
                    expect.emplace_back(names[k], above);
                above = b;
            }
            auto got = topDown(g, {i, j});
            // Below the cell's deepest bottom down to z_base (the deepest of all cells): unknown.
            if (above > g.zBase() + kFloatTolM)
                expect.emplace_back("unknown", above);
            ASSERT_EQ(got.size(), expect.size()) << "cell " << i << "," << j;
            EXPECT_GE(got.size(), 20u);
            for (std::size_t k = 0; k < got.size(); ++k) {
                EXPECT_EQ(got[k].first, expect[k].first) << k;
                EXPECT_NEAR(got[k].second, expect[k].second, kFloatTolM) << k;
            }
        }
    EXPECT_DOUBLE_EQ(g.zBase(), deepest);
    nc_free_string(nl, names.data());
    nc_close(nc);
}

TEST(LayerModel, RealFileNamedThroughTheRegisAndGeotopTables) {
    const auto path = regisDir() / "small_model.nc";
    if (!std::filesystem::exists(path))
        FAIL() << "the real test data (shared/data/real beside the checkout) is missing: expected "
               << regisDir();
    LayerModelReadOptions o;
    o.legendCsvs = {regisDir() / "regis_ii_unit_names.csv", regisDir() / "REF_GTP_STR_UNIT.csv"};
    o.srs = "EPSG:28992";
    o.properties = {"kh"};
    auto g = readLayerModel(path, o);
    EXPECT_EQ(g.grid().srs, "EPSG:28992");
    bool hlc = false;
    for (const auto& m : g.materials().entries())
        if (m.code == "HLc")
            hlc = m.name == "Holocene afzettingen, complexe eenheid";
    EXPECT_TRUE(hlc);
    ASSERT_EQ(g.properties().size(), 1u);
    EXPECT_EQ(g.properties()[0].name, "kh");
    const auto& kh = g.properties()[0].values;
    for (std::size_t k = 0; k < kh.size(); ++k) {
        if (g.materialIds()[k] == kUnknownMaterial)
            EXPECT_TRUE(std::isnan(kh[k]));
        else
            EXPECT_TRUE(kh[k] >= 0.02f && kh[k] <= 51.5f) << kh[k]; // README: 0.02-51.4 m/d
    }
}

/// A synthetic layer model: x (2 cells), y (2 cells, descending), layers A, B, C.
struct Synthetic {
    std::vector<double> top = {10, 10, kNan, 10};  // (y, x), file order, north first
    std::vector<double> surfaces = {8, 9, 0, kNan, // A
                                    8, 5, 0, 6,    // B
                                    2, 1, 0, 0};   // C
    std::vector<int> idomain = {1, 1, 1, 1, 1, 0, 1, 1, 1, 1, 1, 1};
    bool thickness = false;
    bool charNames = false;
    std::vector<double> x = {100, 110}, y = {25, 15};
};

void writeSynthetic(const std::filesystem::path& path, const Synthetic& s) {
    int nc = -1, dl = -1, dy = -1, dx = -1, dn = -1;
    must(nc_create(path.c_str(), NC_CLOBBER | NC_NETCDF4, &nc));
    must(nc_def_dim(nc, "layer", 3, &dl));
    must(nc_def_dim(nc, "y", s.y.size(), &dy));
    must(nc_def_dim(nc, "x", s.x.size(), &dx));
    int vx = -1, vy = -1, vl = -1, vt = -1, vs = -1, vi = -1;
    must(nc_def_var(nc, "x", NC_DOUBLE, 1, &dx, &vx));
    must(nc_def_var(nc, "y", NC_DOUBLE, 1, &dy, &vy));
    if (s.charNames) {
        must(nc_def_dim(nc, "nchar", 4, &dn));
        int d[2] = {dl, dn};
        must(nc_def_var(nc, "layer", NC_CHAR, 2, d, &vl));
    } else {
        must(nc_def_var(nc, "layer", NC_STRING, 1, &dl, &vl));
    }
    int d2[2] = {dy, dx}, d3[3] = {dl, dy, dx};
    must(nc_def_var(nc, "top", NC_DOUBLE, 2, d2, &vt));
    must(nc_def_var(nc, s.thickness ? "thickness" : "bot", NC_DOUBLE, 3, d3, &vs));
    const double fill = -999;
    must(nc_put_att_double(nc, vs, "_FillValue", NC_DOUBLE, 1, &fill));
    must(nc_def_var(nc, "idomain", NC_INT, 3, d3, &vi));
    int vk = -1;
    must(nc_def_var(nc, "kh", NC_FLOAT, 3, d3, &vk));
    must(nc_put_att_text(nc, vk, "units", 3, "m/d"));
    const double delr = 100;
    must(nc_put_att_double(nc, NC_GLOBAL, "delr", NC_DOUBLE, 1, &delr));
    must(nc_put_att_double(nc, NC_GLOBAL, "delc", NC_DOUBLE, 1, &delr));
    must(nc_enddef(nc));
    must(nc_put_var_double(nc, vx, s.x.data()));
    must(nc_put_var_double(nc, vy, s.y.data()));
    if (s.charNames) {
        must(nc_put_var_text(nc, vl, "A\0\0\0B\0\0\0C\0\0\0"));
    } else {
        const char* names[3] = {"A", "B", "C"};
        must(nc_put_var_string(nc, vl, names));
    }
    must(nc_put_var_double(nc, vt, s.top.data()));
    std::vector<double> stored = s.surfaces;
    for (auto& v : stored)
        v = std::isnan(v) ? fill : v; // NaN written as the fill value
    must(nc_put_var_double(nc, vs, stored.data()));
    must(nc_put_var_int(nc, vi, s.idomain.data()));
    std::vector<float> kh(s.surfaces.size());
    for (std::size_t k = 0; k < kh.size(); ++k)
        kh[k] = float(k / (s.x.size() * s.y.size()) + 1);
    must(nc_put_var_float(nc, vk, kh.data()));
    must(nc_close(nc));
}

using Stack = std::vector<std::pair<std::string, double>>;

TEST(LayerModel, DescendingYIdomainNanAndZeroThickness) {
    test::TempDir dir("layer_synth");
    auto path = dir / "m.nc";
    writeSynthetic(path, {});
    auto g = readLayerModel(path);
    EXPECT_DOUBLE_EQ(g.grid().x0, 95.0);
    EXPECT_DOUBLE_EQ(g.grid().y0, 10.0);
    EXPECT_DOUBLE_EQ(g.zBase(), 0.0);
    EXPECT_TRUE(g.isCanonical());
    EXPECT_EQ(topDown(g, {0, 0}), Stack{}); // top NaN: no data
    // NaN bottom of A: unknown down to the next known bottom (B's); an unknown interval on
    // top of a stack is dropped (canonical form: above the last top is unknown anyway).
    EXPECT_EQ(topDown(g, {1, 0}), (Stack{{"C", 6}}));
    // B has zero thickness; below C's bottom (2) down to z_base the stack is unknown.
    EXPECT_EQ(topDown(g, {0, 1}), (Stack{{"A", 10}, {"C", 8}, {"unknown", 2}}));
    // idomain 0 of B: unknown between A and C.
    EXPECT_EQ(topDown(g, {1, 1}), (Stack{{"A", 10}, {"unknown", 9}, {"C", 5}, {"unknown", 1}}));

    LayerModelReadOptions absent;
    absent.nan = LayerNanMeaning::Absent;
    absent.properties = {"kh"};
    auto a = readLayerModel(path, absent);
    EXPECT_EQ(topDown(a, {1, 0}), (Stack{{"B", 10}, {"C", 6}}));
    ASSERT_EQ(a.properties().size(), 1u);
    EXPECT_EQ(a.properties()[0].unit, "m/d");
    auto s = a.stack(CellIndex{1, 0});
    const auto first = a.offsets()[a.grid().cellNumber({1, 0})];
    ASSERT_EQ(s.size(), 2u);
    EXPECT_FLOAT_EQ(a.properties()[0].values[first], 3.0f);     // C
    EXPECT_FLOAT_EQ(a.properties()[0].values[first + 1], 2.0f); // B
}

TEST(LayerModel, ThicknessesCharNamesAndOneCellAxes) {
    test::TempDir dir("layer_thick");
    auto path = dir / "m.nc";
    Synthetic s;
    s.thickness = true;
    s.charNames = true;
    s.x = {50};
    s.y = {60};
    s.top = {0};
    s.surfaces = {2, 0, 3};
    s.idomain = {1, 1, 1};
    writeSynthetic(path, s);
    auto g = readLayerModel(path);
    EXPECT_DOUBLE_EQ(g.grid().x0, 0.0); // one cell: size from the global delr / delc
    EXPECT_DOUBLE_EQ(g.grid().y0, 10.0);
    EXPECT_DOUBLE_EQ(g.grid().dx, 100.0);
    EXPECT_DOUBLE_EQ(g.zBase(), -5.0);
    EXPECT_EQ(topDown(g, {0, 0}), (Stack{{"A", 0}, {"C", -2}}));

    s.surfaces = {2, kNan, 3}; // B's thickness unknown: nothing below A is anchored
    writeSynthetic(path, s);
    g = readLayerModel(path);
    EXPECT_EQ(topDown(g, {0, 0}), (Stack{{"A", 0}}));
    LayerModelReadOptions absent;
    absent.nan = LayerNanMeaning::Absent; // B is absent: C follows A
    EXPECT_EQ(topDown(readLayerModel(path, absent), {0, 0}), (Stack{{"A", 0}, {"C", -2}}));
}

TEST(LayerModel, BadInputNamesFileVariableAndCell) {
    test::TempDir dir("layer_bad");
    auto path = dir / "m.nc";
    Synthetic crossing;
    crossing.surfaces[4] = 9.5; // B's bottom above A's bottom (8) in the north-west cell
    writeSynthetic(path, crossing);
    auto m = errorOf<ValueError>([&] { readLayerModel(path); });
    EXPECT_EQ(m, path.string() + ": unit 'B' in cell (0, 1) at x = 100, y = 25: bottom 9.5 m "
                                 "is above its top 8 m; surfaces must not cross");

    Synthetic uneven;
    uneven.x = {100, 110, 130};
    uneven.top = {10, 10, 10, 10, 10, 10};
    uneven.surfaces.assign(18, 1.0);
    uneven.idomain.assign(18, 1);
    writeSynthetic(path, uneven);
    m = errorOf<ParseError>([&] { readLayerModel(path); });
    EXPECT_NE(m.find("coordinate variable 'x' has irregular spacing at index 1"), std::string::npos)
        << m;

    writeSynthetic(path, {});
    LayerModelReadOptions o;
    o.bottomVariable = "botm";
    m = errorOf<ParseError>([&] { readLayerModel(path, o); });
    EXPECT_EQ(m, path.string() + ": no variable 'botm' (option bottomVariable)");
    o = {};
    o.topVariable = "idomain";
    m = errorOf<ParseError>([&] { readLayerModel(path, o); });
    EXPECT_NE(m.find("variable 'idomain' has 3 dimensions; expected (y, x)"), std::string::npos)
        << m;

    test::writeFile(path, "not netcdf");
    EXPECT_THROW(readLayerModel(path), IoError);
    EXPECT_THROW(readLayerModel(dir / "missing.nc"), IoError);
}

} // namespace
} // namespace strata::io
