// Rasters through GDAL: the real Olinda DEM and Landsat image, synthetic GeoTIFFs written
// with GDAL's API (north-up, south-up, rotated, ungeoreferenced, nodata), NetCDF variables,
// and bad files.

#include "strata/io/raster/Raster.hpp"
#include "strata/util/Error.hpp"
#include "support/TempDir.hpp"

#include <gdal_priv.h>
#include <netcdf.h>
#include <ogr_spatialref.h>

#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <limits>

namespace strata::io {
namespace {

std::filesystem::path olinda() {
    return std::filesystem::path(STRATA_REAL_DATA_DIR) / "olinda_dem_landsat";
}

#define REQUIRE_OLINDA()                                                                      \
    if (!std::filesystem::exists(olinda() / "olinda_dem_utm25s.tif"))                              \
    FAIL() << "the real test data (shared/data/real beside the checkout) is missing: expected " << olinda()

/// Metres: the Olinda geotransform is stored to about 1e-9 m.
constexpr double kTolM = 1e-6;

TEST(RasterGdal, OlindaDemSizeGeoreferencingAndValues) {
    REQUIRE_OLINDA();
    auto r = readRaster(olinda() / "olinda_dem_utm25s.tif");
    ASSERT_EQ(r.grid.nx, 111u);
    ASSERT_EQ(r.grid.ny, 111u);
    EXPECT_NEAR(r.grid.dx, 89.994067349451157, kTolM);
    EXPECT_NEAR(r.grid.dy, 89.994067349451157, kTolM);
    EXPECT_NEAR(r.grid.x0, 288776.25, 1e-3);
    EXPECT_NEAR(r.grid.y0, 9110771.409, 1e-3); // lower-left corner: rows are south first
    // No EPSG code in the file (UTM 25 S on GRS80 with a null towgs84): the PROJ string.
    EXPECT_EQ(r.grid.srs.rfind("+proj=utm +zone=25 +south +ellps=GRS80", 0), 0u) << r.grid.srs;
    EXPECT_NE(r.srsWkt.find("UTM Zone 25, Southern Hemisphere"), std::string::npos);
    EXPECT_FALSE(r.nodata); // the file declares none
    // gdallocationinfo (pixel, line from the top): (0,0)=38 (110,110)=0 (55,55)=33
    // (10,100)=18 (100,10)=7.
    EXPECT_DOUBLE_EQ(r.at(0, 110), 38.0);
    EXPECT_DOUBLE_EQ(r.at(110, 0), 0.0);
    EXPECT_DOUBLE_EQ(r.at(55, 55), 33.0);
    EXPECT_DOUBLE_EQ(r.at(10, 10), 18.0);
    EXPECT_DOUBLE_EQ(r.at(100, 100), 7.0);
    double lo = 1e9, hi = -1e9;
    for (double v : r.values)
        lo = std::min(lo, v), hi = std::max(hi, v);
    EXPECT_DOUBLE_EQ(lo, -1.0);
    EXPECT_DOUBLE_EQ(hi, 88.0);
    // At a cell centre both samplers give the cell; outside the DEM: NaN.
    const double x = r.grid.centreX(55), y = r.grid.centreY(55);
    EXPECT_DOUBLE_EQ(sampleRaster(r, x, y, RasterSampling::Nearest), 33.0);
    EXPECT_NEAR(sampleRaster(r, x, y), 33.0, 1e-9);
    EXPECT_TRUE(std::isnan(sampleRaster(r, 288000.0, 9115000.0)));
}

TEST(RasterGdal, LandsatBandAndItsEpsgCode) {
    REQUIRE_OLINDA();
    RasterReadOptions o;
    o.band = 3;
    auto r = readRaster(olinda() / "L7_ETMs.tif", o);
    EXPECT_EQ(r.grid.srs, "EPSG:31985");
    EXPECT_EQ(r.grid.nx, 349u);
    EXPECT_EQ(r.grid.ny, 352u);
    EXPECT_DOUBLE_EQ(r.at(100, 351 - 200), 53.0); // gdallocationinfo -b 3 100 200
    o.band = 7;
    EXPECT_THROW(readRaster(olinda() / "L7_ETMs.tif", o), ValueError);
}

/// A 3 x 2 Float32 GeoTIFF with values 1..6 in GDAL order (north row first).
void writeTiff(const std::filesystem::path& path, const double gt[6], bool georeference = true,
               std::optional<double> nodata = std::nullopt, const char* srs = "EPSG:32725") {
    GDALAllRegister();
    auto* driver = GetGDALDriverManager()->GetDriverByName("GTiff");
    ASSERT_NE(driver, nullptr);
    GDALDataset* d = driver->Create(path.c_str(), 3, 2, 1, GDT_Float32, nullptr);
    ASSERT_NE(d, nullptr);
    if (georeference) {
        double copy[6];
        std::copy(gt, gt + 6, copy);
        d->SetGeoTransform(copy);
        OGRSpatialReference s;
        s.SetFromUserInput(srs);
        d->SetSpatialRef(&s);
    }
    float v[6] = {1, 2, 3, 4, 5, 6};
    if (nodata) {
        d->GetRasterBand(1)->SetNoDataValue(*nodata);
        v[4] = float(*nodata);
    }
    ASSERT_EQ(d->GetRasterBand(1)->RasterIO(GF_Write, 0, 0, 3, 2, v, 3, 2, GDT_Float32, 0, 0),
              CE_None);
    GDALClose(d);
}

TEST(RasterGdal, NorthUpAndSouthUpTiffsGiveTheSameGrid) {
    test::TempDir dir("raster_tiff");
    const double north[6] = {1000, 10, 0, 2020, 0, -10};
    writeTiff(dir / "n.tif", north, true, -9999.0);
    auto r = readRaster(dir / "n.tif");
    EXPECT_EQ(r.grid.srs, "EPSG:32725");
    EXPECT_DOUBLE_EQ(r.grid.x0, 1000);
    EXPECT_DOUBLE_EQ(r.grid.y0, 2000);
    EXPECT_EQ(r.nodata, -9999.0);
    // GDAL rows north to south: 1 2 3 / 4 5 6; Grid2D row 0 is the south row.
    EXPECT_DOUBLE_EQ(r.at(0, 0), 4);
    EXPECT_TRUE(std::isnan(r.at(1, 0))); // nodata
    EXPECT_DOUBLE_EQ(r.at(2, 1), 3);
    const double south[6] = {1000, 10, 0, 2000, 0, 10};
    writeTiff(dir / "s.tif", south);
    auto s = readRaster(dir / "s.tif");
    EXPECT_DOUBLE_EQ(s.grid.y0, 2000);
    EXPECT_DOUBLE_EQ(s.at(0, 0), 1); // a south-up file's first row is the south row
    EXPECT_DOUBLE_EQ(s.at(2, 1), 6);
    RasterReadOptions o;
    o.srs = "EPSG:31985";
    o.nodata = 6.0;
    auto t = readRaster(dir / "s.tif", o);
    EXPECT_EQ(t.grid.srs, "EPSG:31985");
    EXPECT_TRUE(std::isnan(t.at(2, 1)));
    writeTiff(dir / "g.tif", north, true, std::nullopt, "EPSG:4326");
    EXPECT_EQ(readRaster(dir / "g.tif").grid.srs, "OGC:CRS84"); // x is longitude
}

/// A 2 x 2 GeoTIFF of `type` in EPSG:28992 whose second value is the nodata value.
template <class T>
void writeNodataTiff(const std::filesystem::path& path, GDALDataType type, T nodata) {
    GDALAllRegister();
    auto* driver = GetGDALDriverManager()->GetDriverByName("GTiff");
    ASSERT_NE(driver, nullptr);
    GDALDataset* d = driver->Create(path.c_str(), 2, 2, 1, type, nullptr);
    ASSERT_NE(d, nullptr);
    double gt[6] = {150000, 0.5, 0, 450001, 0, -0.5};
    d->SetGeoTransform(gt);
    OGRSpatialReference s;
    s.SetFromUserInput("EPSG:28992");
    d->SetSpatialRef(&s);
    d->GetRasterBand(1)->SetNoDataValue(double(nodata));
    T v[4] = {T(1), nodata, T(3), T(4)};
    ASSERT_EQ(d->GetRasterBand(1)->RasterIO(GF_Write, 0, 0, 2, 2, v, 2, 2, type, 0, 0), CE_None);
    GDALClose(d);
}

TEST(RasterGdal, NodataAsFltMaxAndAsInt16MinimumBecomeNan) {
    // AHN tiles mark nodata with FLT_MAX (3.4028235e38) in Float32; Int16 DEMs with -32768.
    test::TempDir dir("raster_nodata");
    writeNodataTiff<float>(dir / "ahn.tif", GDT_Float32, std::numeric_limits<float>::max());
    auto ahn = readRaster(dir / "ahn.tif");
    EXPECT_TRUE(std::isnan(ahn.at(1, 1))); // GDAL's north row is Grid2D's row 1
    EXPECT_DOUBLE_EQ(ahn.at(0, 1), 1.0);
    EXPECT_DOUBLE_EQ(ahn.at(1, 0), 4.0);
    EXPECT_TRUE(std::isnan(sampleRaster(ahn, 150000.75, 450000.75, RasterSampling::Nearest)));
    // Bilinear sampling in a valid cell next to the nodata one renormalises over the valid
    // neighbours: never FLT_MAX in the mix.
    const double mid = sampleRaster(ahn, 150000.45, 450000.45);
    EXPECT_TRUE(std::isfinite(mid));
    EXPECT_GE(mid, 1.0);
    EXPECT_LE(mid, 4.0);
    writeNodataTiff<std::int16_t>(dir / "i16.tif", GDT_Int16, std::int16_t(-32768));
    auto i16 = readRaster(dir / "i16.tif");
    EXPECT_EQ(i16.nodata, -32768.0);
    EXPECT_TRUE(std::isnan(i16.at(1, 1)));
    EXPECT_DOUBLE_EQ(i16.at(0, 0), 3.0);
}

template <class E>
std::string errorOf(const std::filesystem::path& p, const RasterReadOptions& o = {}) {
    try {
        readRaster(p, o);
    } catch (const E& e) {
        std::string m = e.what();
        EXPECT_EQ(m.rfind(p.string(), 0), 0u) << m;
        return m;
    } catch (const std::exception& e) {
        ADD_FAILURE() << "wrong exception type: " << e.what();
        return e.what();
    }
    ADD_FAILURE() << "no error reading " << p;
    return {};
}

TEST(RasterGdal, BadFilesAreClearErrors) {
    test::TempDir dir("raster_bad");
    const double rotated[6] = {1000, 10, 2, 2020, 1, -10};
    writeTiff(dir / "r.tif", rotated);
    EXPECT_NE(errorOf<UnsupportedError>(dir / "r.tif").find("rotated or sheared"),
              std::string::npos);
    writeTiff(dir / "u.tif", rotated, false);
    EXPECT_NE(errorOf<ParseError>(dir / "u.tif").find("has no georeferencing"), std::string::npos);
    test::writeFile(dir / "garbage.tif", "this is not a GeoTIFF\n");
    EXPECT_NE(errorOf<IoError>(dir / "garbage.tif").find("not a raster GDAL can read"),
              std::string::npos);
    EXPECT_NE(errorOf<IoError>(dir / "missing.tif").find("no such file"), std::string::npos);
}

/// A NetCDF file with two 2-D variables over ascending y (south row first).
void writeNetcdf(const std::filesystem::path& path) {
    int nc = -1, dy = -1, dx = -1, vx = -1, vy = -1, ve = -1, vs = -1;
    ASSERT_EQ(nc_create(path.c_str(), NC_CLOBBER | NC_NETCDF4, &nc), NC_NOERR);
    nc_def_dim(nc, "y", 2, &dy);
    nc_def_dim(nc, "x", 3, &dx);
    nc_def_var(nc, "x", NC_DOUBLE, 1, &dx, &vx);
    nc_def_var(nc, "y", NC_DOUBLE, 1, &dy, &vy);
    nc_put_att_text(nc, vx, "standard_name", 23, "projection_x_coordinate");
    nc_put_att_text(nc, vy, "standard_name", 23, "projection_y_coordinate");
    int d[2] = {dy, dx};
    nc_def_var(nc, "elevation", NC_FLOAT, 2, d, &ve);
    nc_def_var(nc, "slope", NC_FLOAT, 2, d, &vs);
    const float fill = -1;
    nc_put_att_float(nc, ve, "_FillValue", NC_FLOAT, 1, &fill);
    nc_put_att_text(nc, ve, "units", 1, "m");
    nc_enddef(nc);
    const double x[3] = {5, 15, 25}, y[2] = {105, 115};
    const float e[6] = {1, 2, 3, 4, -1, 6}, s[6] = {0, 0, 0, 0, 0, 0};
    nc_put_var_double(nc, vx, x);
    nc_put_var_double(nc, vy, y);
    nc_put_var_float(nc, ve, e);
    nc_put_var_float(nc, vs, s);
    ASSERT_EQ(nc_close(nc), NC_NOERR);
}

TEST(RasterGdal, NetcdfVariableSelectedByName) {
    test::TempDir dir("raster_nc");
    auto path = dir / "dem.nc";
    writeNetcdf(path);
    RasterReadOptions o;
    o.variable = "elevation";
    auto r = readRaster(path, o);
    EXPECT_EQ(r.grid.nx, 3u);
    EXPECT_EQ(r.grid.ny, 2u);
    EXPECT_DOUBLE_EQ(r.grid.x0, 0);
    EXPECT_DOUBLE_EQ(r.grid.y0, 100);
    EXPECT_DOUBLE_EQ(r.at(0, 0), 1); // y ascends in the file: its first row is the south row
    EXPECT_DOUBLE_EQ(r.at(2, 1), 6);
    EXPECT_TRUE(std::isnan(r.at(1, 1)));
    EXPECT_EQ(r.unit, "m");
    auto m = errorOf<ParseError>(path);
    EXPECT_NE(m.find("choose one with the variable option"), std::string::npos) << m;
    EXPECT_NE(m.find("elevation"), std::string::npos) << m;
    o.variable = "depth";
    m = errorOf<ParseError>(path, o);
    EXPECT_NE(m.find("no variable 'depth'"), std::string::npos) << m;
}

} // namespace
} // namespace strata::io
