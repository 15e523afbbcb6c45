// One answer per question: the voxel reader and the layer-model reader fit CF axes with the
// same rules (io/common/CfAxis), so an axis one accepts the other accepts too, with the same
// geometry, and an axis one refuses the other refuses, one-cell axes included.

#include "strata/io/borehole/LayerModel.hpp"
#include "strata/io/voxel/VoxelNetcdf.hpp"
#include "strata/util/Error.hpp"
#include "support/TempDir.hpp"

#include <gtest/gtest.h>
#include <netcdf.h>

#include <cstring>
#include <functional>
#include <optional>

namespace strata::io {
namespace {

void must(int status) { ASSERT_EQ(status, NC_NOERR) << nc_strerror(status); }

/// How the x axis of a test file is written.
struct XAxis {
    const char* what;
    std::vector<double> values;
    nc_type type = NC_DOUBLE;
    std::function<void(int nc, int xVar)> decorate = nullptr; // attributes, bounds, globals
};

/// A file that is both a voxel model (lith(z, y, x)) and a layer model (top(y, x),
/// bot(layer, y, x)) over the same x, y axes.
void writeBoth(const std::filesystem::path& path, const XAxis& x) {
    int nc = -1, dl = -1, dz = -1, dy = -1, dx = -1;
    must(nc_create(path.c_str(), NC_CLOBBER | NC_NETCDF4, &nc));
    const std::size_t nx = x.values.size(), ny = 2, nz = 2;
    must(nc_def_dim(nc, "layer", 1, &dl));
    must(nc_def_dim(nc, "z", nz, &dz));
    must(nc_def_dim(nc, "y", ny, &dy));
    must(nc_def_dim(nc, "x", nx, &dx));
    int vx = -1, vy = -1, vz = -1, vt = -1, vb = -1, vl = -1;
    must(nc_def_var(nc, "x", x.type, 1, &dx, &vx));
    must(nc_def_var(nc, "y", NC_DOUBLE, 1, &dy, &vy));
    must(nc_def_var(nc, "z", NC_DOUBLE, 1, &dz, &vz));
    int d2[2] = {dy, dx}, d3[3] = {dl, dy, dx}, dv[3] = {dz, dy, dx};
    must(nc_def_var(nc, "top", NC_DOUBLE, 2, d2, &vt));
    must(nc_def_var(nc, "bot", NC_DOUBLE, 3, d3, &vb));
    must(nc_def_var(nc, "lith", NC_SHORT, 3, dv, &vl));
    if (x.decorate)
        x.decorate(nc, vx);
    must(nc_enddef(nc));
    must(nc_put_var_double(nc, vx, x.values.data()));
    const double y[2] = {25, 15}, z[2] = {-1.5, -0.5};
    must(nc_put_var_double(nc, vy, y));
    must(nc_put_var_double(nc, vz, z));
    std::vector<double> top(ny * nx, 0.0), bot(ny * nx, -2.0);
    std::vector<short> lith(nz * ny * nx, 1);
    must(nc_put_var_double(nc, vt, top.data()));
    must(nc_put_var_double(nc, vb, bot.data()));
    must(nc_put_var_short(nc, vl, lith.data()));
    must(nc_close(nc));
}

/// x0, dx the reader found, or nothing if it refused the file (ParseError).
template <class Read> std::optional<std::pair<double, double>> xAxisOf(Read&& read) {
    try {
        return read();
    } catch (const ParseError&) {
        return std::nullopt;
    }
}

void text(int nc, int var, const char* name, const char* value) {
    must(nc_put_att_text(nc, var, name, std::strlen(value), value));
}

TEST(CfAxis, VoxelAndLayerModelReadersAcceptTheSameAxes) {
    test::TempDir dir("cf_axis_agree");
    const auto path = dir / "both.nc";
    std::vector<double> rounded; // float centres 0.1 apart at 155 km: rounding of 0.008
    for (int i = 0; i < 5; ++i)
        rounded.push_back(double(float(155000.05 + 0.1 * i)));
    const XAxis cases[] = {
        {"regular", {100, 200, 300}},
        {"descending", {300, 200, 100}},
        {"float rounding at a large origin", rounded, NC_FLOAT},
        {"one cell, resolution",
         {150},
         NC_DOUBLE,
         [](int nc, int v) {
             const double r = 100;
             must(nc_put_att_double(nc, v, "resolution", NC_DOUBLE, 1, &r));
         }},
        {"one cell, resolution as text",
         {150},
         NC_DOUBLE,
         [](int nc, int v) { text(nc, v, "resolution", "100 m"); }},
        {"one cell, bounds",
         {150},
         NC_DOUBLE,
         [](int nc, int v) {
             int dn = -1, dx = 3, d[2], vb = -1;
             must(nc_def_dim(nc, "nv", 2, &dn));
             d[0] = dx, d[1] = dn;
             must(nc_def_var(nc, "x_bnds", NC_DOUBLE, 2, d, &vb));
             text(nc, v, "bounds", "x_bnds");
             must(nc_enddef(nc));
             const double b[2] = {100, 200};
             must(nc_put_var_double(nc, vb, b));
             must(nc_redef(nc));
         }},
        {"one cell, global delr",
         {150},
         NC_DOUBLE,
         [](int nc, int) {
             const double r = 100;
             must(nc_put_att_double(nc, NC_GLOBAL, "delr", NC_DOUBLE, 1, &r));
         }},
        {"one cell, no size", {150}},
        {"irregular", {100, 200, 310}},
        {"not monotonic", {100, 300, 200}},
    };
    for (const auto& c : cases) {
        writeBoth(path, c);
        auto voxel = xAxisOf([&] {
            auto v = readVoxelNetcdf(path);
            return std::pair{v.geometry.grid.x0, v.geometry.grid.dx};
        });
        auto layer = xAxisOf([&] {
            auto g = readLayerModel(path);
            return std::pair{g.grid().x0, g.grid().dx};
        });
        ASSERT_EQ(voxel.has_value(), layer.has_value()) << c.what;
        if (!voxel)
            continue;
        EXPECT_DOUBLE_EQ(voxel->first, layer->first) << c.what;
        EXPECT_DOUBLE_EQ(voxel->second, layer->second) << c.what;
    }
}

TEST(CfAxis, OneCellAndRoundedAxesGiveTheirGeometry) {
    test::TempDir dir("cf_axis_geometry");
    const auto path = dir / "both.nc";
    writeBoth(path, {"one cell", {150}, NC_DOUBLE, [](int nc, int v) {
                         text(nc, v, "resolution", "100 m");
                     }});
    auto g = readLayerModel(path);
    EXPECT_DOUBLE_EQ(g.grid().x0, 100.0);
    EXPECT_DOUBLE_EQ(g.grid().dx, 100.0);
    writeBoth(path, {"irregular", {100, 200, 310}});
    try {
        readVoxelNetcdf(path);
        FAIL() << "no error";
    } catch (const ParseError& e) {
        EXPECT_NE(std::string(e.what()).find("coordinate variable 'x' has irregular spacing at "
                                             "index 1: value 200 but a regular axis has 205"),
                  std::string::npos)
            << e.what();
    }
}

} // namespace
} // namespace strata::io
