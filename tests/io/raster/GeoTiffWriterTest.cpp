// GeoTIFF writer: read back with readRaster (GDAL) and with the gdalinfo program.

#include "strata/io/raster/GeoTiffWriter.hpp"

#include "strata/io/raster/Raster.hpp"
#include "strata/util/Error.hpp"
#include "support/RunCommand.hpp"
#include "support/TempDir.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>

namespace strata::io {
namespace {

field::ScalarRaster thicknessMap() {
    field::ScalarRaster r;
    r.grid = Grid2D{155000.0, 463000.0, 25.0, 50.0, 7, 4, "EPSG:28992"};
    r.name = "klei thickness";
    r.unit = "m";
    for (std::uint32_t j = 0; j < 4; ++j)
        for (std::uint32_t i = 0; i < 7; ++i)
            r.values.push_back((i + j) % 5 == 0 ? std::numeric_limits<double>::quiet_NaN()
                                                : 0.1 * i + 10.0 * j + 1.0 / 3.0);
    return r;
}

TEST(GeoTiffWriterTest, readsBackWithTheSameGridSrsAndValues) {
    test::TempDir dir("geotiff");
    const auto r = thicknessMap();
    writeGeoTiff(r, dir / "klei.tif");
    auto back = readRaster(dir / "klei.tif");
    EXPECT_EQ(back.grid.nx, 7u);
    EXPECT_EQ(back.grid.ny, 4u);
    EXPECT_DOUBLE_EQ(back.grid.x0, 155000.0);
    EXPECT_DOUBLE_EQ(back.grid.y0, 463000.0);
    EXPECT_DOUBLE_EQ(back.grid.dx, 25.0);
    EXPECT_DOUBLE_EQ(back.grid.dy, 50.0);
    EXPECT_EQ(back.grid.srs, "EPSG:28992");
    EXPECT_EQ(back.unit, "m");
    for (std::uint32_t j = 0; j < 4; ++j)
        for (std::uint32_t i = 0; i < 7; ++i) {
            if (std::isnan(r.at(i, j)))
                EXPECT_TRUE(std::isnan(back.at(i, j))) << i << " " << j;
            else
                EXPECT_EQ(back.at(i, j), r.at(i, j)) << i << " " << j; // Float64: exact
        }
}

TEST(GeoTiffWriterTest, gdalinfoSeesNodataOriginBandNameAndCrs) {
    test::TempDir dir("geotiff");
    writeGeoTiff(thicknessMap(), dir / "klei.tif", {.float32 = true});
    auto info = test::runCommand("gdalinfo " + test::shellQuote((dir / "klei.tif").string()));
    ASSERT_EQ(info.exitCode, 0) << info.err;
    for (const char* want :
         {"Driver: GTiff/GeoTIFF", "Size is 7, 4", "Amersfoort / RD New",
          "Origin = (155000.000000000000000,463200.000000000000000)",
          "Pixel Size = (25.000000000000000,-50.000000000000000)", "Type=Float32",
          "NoData Value=nan", "Description = klei thickness", "Unit Type: m"})
        EXPECT_NE(info.out.find(want), std::string::npos) << want << "\n" << info.out;
    auto back = readRaster(dir / "klei.tif");
    EXPECT_FLOAT_EQ(float(back.at(6, 3)), float(0.6 + 30.0 + 1.0 / 3.0));
}

TEST(GeoTiffWriterTest, sameInputSameBytesAndNoSrsWhenNoneIsGiven) {
    test::TempDir dir("geotiff");
    auto r = thicknessMap();
    writeGeoTiff(r, dir / "a.tif");
    writeGeoTiff(r, dir / "b.tif");
    EXPECT_EQ(test::readFile(dir / "a.tif"), test::readFile(dir / "b.tif"));
    r.grid.srs.clear();
    writeGeoTiff(r, dir / "plain.tif");
    EXPECT_EQ(readRaster(dir / "plain.tif").grid.srs, "");
    // A 1 x 1 raster is a legal GeoTIFF too.
    field::ScalarRaster one{Grid2D{0, 0, 1, 1, 1, 1, "EPSG:32631"}, "t", "m", {2.5}};
    writeGeoTiff(one, dir / "one.tif");
    EXPECT_EQ(readRaster(dir / "one.tif").at(0, 0), 2.5);
}

TEST(GeoTiffWriterTest, badInputLeavesTheOldFileAlone) {
    test::TempDir dir("geotiff");
    test::writeFile(dir / "keep.tif", "old");
    auto r = thicknessMap();
    r.grid.srs = "EPSG:999999999";
    EXPECT_THROW(writeGeoTiff(r, dir / "keep.tif"), ValueError);
    r.grid.srs = "EPSG:28992";
    r.values.pop_back();
    EXPECT_THROW(writeGeoTiff(r, dir / "keep.tif"), ValueError);
    field::ScalarRaster empty;
    EXPECT_THROW(writeGeoTiff(empty, dir / "keep.tif"), ValueError);
    EXPECT_THROW(writeGeoTiff(thicknessMap(), dir / "keep.tif", {.deflateLevel = 12}), ValueError);
    EXPECT_EQ(test::readFile(dir / "keep.tif"), "old");
    EXPECT_THROW(writeGeoTiff(thicknessMap(), dir / "missing" / "x.tif"), IoError);
}

} // namespace
} // namespace strata::io
