// The CRS of a written voxel file as GDAL sees it (gdal-bin, a real reader with PROJ): every
// CRS Strata can describe by CF comes back as its own EPSG code, so QGIS and GDAL place the
// model where it belongs; one it cannot describe is carried as srs_id only.

#include "strata/io/voxel/VoxelNetcdf.hpp"
#include "support/RunCommand.hpp"
#include "support/SyntheticModel.hpp"
#include "support/TempDir.hpp"

#include <gtest/gtest.h>
#include <netcdf.h>

namespace strata::io {
namespace {

std::string attText(const std::filesystem::path& file, const char* var, const char* name) {
    int nc = -1, id = -1;
    std::size_t len = 0;
    std::string out = "<missing>";
    if (nc_open(file.c_str(), NC_NOWRITE, &nc) != NC_NOERR)
        return "<cannot open>";
    if (nc_inq_varid(nc, var, &id) == NC_NOERR && nc_inq_attlen(nc, id, name, &len) == NC_NOERR) {
        out.assign(len, '\0');
        nc_get_att_text(nc, id, name, out.data());
    }
    nc_close(nc);
    return out;
}

// The identifier GDAL gives the file's CRS: the ID of its WKT 2, e.g. "EPSG:28992".
std::string gdalCrsId(const std::filesystem::path& file) {
    auto r = test::runCommand("gdalsrsinfo -o wkt2 " +
                              test::shellQuote("NETCDF:\"" + file.string() + "\":lithok"));
    EXPECT_EQ(r.exitCode, 0) << "gdalsrsinfo (Debian package gdal-bin) must be installed: "
                             << r.err;
    // The CRS's own ID is the last one, at the outermost level: ID["EPSG",28992]]
    auto at = r.out.rfind("ID[\"");
    if (at == std::string::npos)
        return "<no ID> " + r.out;
    auto end = r.out.find(']', at);
    auto id = r.out.substr(at + 4, end - at - 4); // EPSG",28992
    auto comma = id.find("\",");
    auto code = id.substr(comma + 2);
    if (!code.empty() && code.front() == '"')
        code = code.substr(1, code.size() - 2);
    return id.substr(0, comma) + ":" + code;
}

VoxelVolume volumeIn(const std::string& srs, double x0, double y0, double cell) {
    test::LayeredSpec spec;
    spec.nx = 4, spec.ny = 3, spec.nz = 5;
    auto v = test::makeLayeredVolume(spec);
    v.geometry.grid.srs = srs;
    v.geometry.grid.x0 = x0, v.geometry.grid.y0 = y0;
    v.geometry.grid.dx = v.geometry.grid.dy = cell;
    return v;
}

struct Case {
    const char* srs;
    const char* gdal; // the ID of GDAL's WKT 2 of the file's CRS
    double x0, y0, cell;
};

class VoxelGeoreference : public ::testing::TestWithParam<Case> {};

TEST_P(VoxelGeoreference, GdalFindsTheEpsgCode) {
    const auto& c = GetParam();
    test::TempDir dir("voxel_georef");
    auto path = dir / "v.nc";
    writeVoxelNetcdf(volumeIn(c.srs, c.x0, c.y0, c.cell), path);
    EXPECT_EQ(gdalCrsId(path), c.gdal) << c.srs;
    auto id = std::string(c.gdal);
    bool geographic = id == "EPSG:4326" || id == "EPSG:4258" || id == "OGC:CRS84";
    EXPECT_EQ(attText(path, "x", "units"), geographic ? "degrees_east" : "m");
    EXPECT_EQ(attText(path, "y", "standard_name"),
              geographic ? "latitude" : "projection_y_coordinate");
    EXPECT_EQ(attText(path, "crs", "srs_id"), c.srs); // as given, for Strata's own reader
    EXPECT_EQ(readVoxelNetcdf(path).geometry.grid.srs, c.srs);
}

INSTANTIATE_TEST_SUITE_P(
    Crs, VoxelGeoreference,
    ::testing::Values(Case{"EPSG:28992", "EPSG:28992", 120000, 480000, 100},
                      Case{"EPSG:7415", "EPSG:28992", 120000, 480000, 100}, // its horizontal CRS
                      Case{"EPSG:27700", "EPSG:27700", 538500, 180900, 10},
                      Case{"EPSG:32631", "EPSG:32631", 430000, 5800000, 50},
                      Case{"EPSG:32760", "EPSG:32760", 500000, 9100000, 50},
                      Case{"EPSG:25832", "EPSG:25832", 500000, 5500000, 50},
                      Case{"EPSG:4326", "EPSG:4326", 4.0, 52.0, 0.01},
                      Case{"OGC:CRS84", "OGC:CRS84", 4.0, 52.0, 0.01},
                      Case{"EPSG:4258", "EPSG:4258", 4.0, 52.0, 0.01},
                      Case{"EPSG:5041", "EPSG:5041", 2000000, 2000000, 1000},
                      Case{"EPSG:32661", "EPSG:32661", 2000000, 2000000, 1000}, // N, E
                      Case{"EPSG:32761", "EPSG:32761", 2000000, 2000000, 1000},
                      Case{"EPSG:4979", "EPSG:4326", 4.0, 52.0, 0.01}, // horizontal part
                      Case{"EPSG:3035", "EPSG:3035", 4000000, 3200000, 100},
                      Case{"EPSG:31370", "EPSG:31370", 150000, 170000, 50},
                      Case{"EPSG:2154", "EPSG:2154", 650000, 6860000, 50}),
    [](const auto& p) {
        std::string s = p.param.srs;
        for (auto& ch : s)
            if (ch == ':')
                ch = '_';
        return s;
    });

// No CF description (a local frame, an unknown code): metres, srs_id only, no grid mapping.
TEST(VoxelGeoreference, AnSrsWithoutCfDescriptionIsCarriedOnly) {
    test::TempDir dir("voxel_georef_carry");
    for (const char* srs : {"ENU:52.1,4.3,0", "EPSG:2056"}) {
        auto path = dir / "v.nc";
        writeVoxelNetcdf(volumeIn(srs, 0, 0, 10), path);
        EXPECT_EQ(attText(path, "crs", "srs_id"), srs);
        EXPECT_EQ(attText(path, "crs", "grid_mapping_name"), "<missing>") << srs;
        EXPECT_EQ(attText(path, "x", "units"), "m");
    }
}

} // namespace
} // namespace strata::io
