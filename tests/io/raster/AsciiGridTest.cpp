// ESRI ASCII grids read by Strata's own parser (errors with file:line), checked against
// GDAL's AAIGrid driver on the same file; .prj sidecars; sampling.

#include "strata/io/raster/Raster.hpp"
#include "strata/util/Error.hpp"
#include "support/TempDir.hpp"

#include <gtest/gtest.h>

#include <cmath>

namespace strata::io {
namespace {

const std::string kGrid = "ncols 3\r\n"
                          "NROWS 2\r\n"
                          "xllcorner 500000.5\r\n"
                          "yllcorner 9000000\r\n"
                          "cellsize 30\r\n"
                          "NODATA_value -9999\r\n"
                          "1.5 2 3\r\n"
                          "4 -9999 6e0\r\n";

std::string errorOf(const std::filesystem::path& p) {
    try {
        readRaster(p);
    } catch (const ParseError& e) {
        return e.what();
    } catch (const std::exception& e) {
        ADD_FAILURE() << "wrong exception type: " << e.what();
        return e.what();
    }
    ADD_FAILURE() << "no error reading " << p;
    return {};
}

TEST(AsciiGrid, ReadsHeaderRowsNorthFirstAndNodata) {
    test::TempDir dir("asc_ok");
    auto path = dir / "dem.asc";
    test::writeFile(path, kGrid);
    auto r = readRaster(path);
    EXPECT_EQ(r.grid.nx, 3u);
    EXPECT_EQ(r.grid.ny, 2u);
    EXPECT_DOUBLE_EQ(r.grid.x0, 500000.5);
    EXPECT_DOUBLE_EQ(r.grid.y0, 9000000);
    EXPECT_DOUBLE_EQ(r.grid.dx, 30);
    EXPECT_EQ(r.grid.srs, "");
    EXPECT_EQ(r.nodata, -9999.0);
    EXPECT_DOUBLE_EQ(r.at(0, 1), 1.5); // first file row = north row = Grid2D row 1
    EXPECT_DOUBLE_EQ(r.at(0, 0), 4);
    EXPECT_TRUE(std::isnan(r.at(1, 0)));
    EXPECT_DOUBLE_EQ(r.at(2, 0), 6);

    // GDAL's AAIGrid driver reads the same file to the same grid.
    RasterReadOptions gdal;
    gdal.format = RasterFormat::Gdal;
    auto g = readRaster(path, gdal);
    EXPECT_EQ(g.grid.nx, r.grid.nx);
    EXPECT_DOUBLE_EQ(g.grid.x0, r.grid.x0);
    EXPECT_DOUBLE_EQ(g.grid.y0, r.grid.y0);
    for (std::size_t k = 0; k < r.values.size(); ++k)
        EXPECT_TRUE(g.values[k] == r.values[k] ||
                    (std::isnan(g.values[k]) && std::isnan(r.values[k])))
            << k;
}

TEST(AsciiGrid, CentreOriginDxDyAndPrjSidecar) {
    test::TempDir dir("asc_prj");
    auto path = dir / "dem.asc";
    test::writeFile(path, "ncols 2\nnrows 1\nxllcenter 5\nyllcenter 10\ndx 10\ndy 20\n7 8\n");
    test::writeFile(dir / "dem.prj",
                    "PROJCS[\"WGS_1984_UTM_Zone_25S\",GEOGCS[\"GCS_WGS_1984\",DATUM["
                    "\"D_WGS_1984\",SPHEROID[\"WGS_1984\",6378137.0,298.257223563]],PRIMEM["
                    "\"Greenwich\",0.0],UNIT[\"Degree\",0.0174532925199433]],PROJECTION["
                    "\"Transverse_Mercator\"],PARAMETER[\"False_Easting\",500000.0],PARAMETER["
                    "\"False_Northing\",10000000.0],PARAMETER[\"Central_Meridian\",-33.0],"
                    "PARAMETER[\"Scale_Factor\",0.9996],PARAMETER[\"Latitude_Of_Origin\",0.0],"
                    "UNIT[\"Meter\",1.0]]");
    auto r = readRaster(path);
    EXPECT_DOUBLE_EQ(r.grid.x0, 0);
    EXPECT_DOUBLE_EQ(r.grid.y0, 0);
    EXPECT_DOUBLE_EQ(r.grid.dy, 20);
    EXPECT_EQ(r.grid.srs, "EPSG:32725");
    EXPECT_FALSE(r.srsWkt.empty());
    test::writeFile(dir / "dem.prj", "not a CRS at all");
    auto m = errorOf(path);
    EXPECT_EQ(m.rfind((dir / "dem.prj").string() + ": not a coordinate reference system", 0), 0u)
        << m;
}

TEST(AsciiGrid, ErrorsNameFileAndLine) {
    test::TempDir dir("asc_bad");
    auto path = dir / "bad.asc";
    const std::string header = "ncols 3\nnrows 2\nxllcorner 0\nyllcorner 0\ncellsize 1\n";
    struct Case {
        std::string text, expect;
    };
    const Case cases[] = {
        {header + "1 2 3\n4 x 6\n", ":7: value 'x' is not a number"},
        {header + "1 2 3\n4 5\n", ":7: the file ends after 5 of 6 values (ncols x nrows)"},
        {header + "1 2 3\n4 5 6\n7\n", ":8: more than ncols x nrows = 6 values ('7')"},
        {"ncols 3\nnrows 2\nxllcorner 0\ncellsize 1\n1 2 3\n4 5 6\n",
         ":4: the header has no yllcorner or yllcenter"},
        {"ncols 3.5\nnrows 2\n", ":1: ncols = 3.5 is not a positive integer"},
        {"ncols 3\nnrows 2\nxllcorner 0\nyllcorner 0\ncellsize -1\n1 2 3 4 5 6\n",
         ":5: cell size -1 x -1 is not positive"},
        {"ncols 100000\nnrows 100000\nxllcorner 0\nyllcorner 0\ncellsize 1\n1 2 3\n",
         ":2: ncols x nrows = 10000000000 values, but the rest of the file can hold at most"},
        {"ncols 3\nncols 3\n", ":2: ncols is given twice"},
        {"hello world\n", ":1: the header has no ncols"},
    };
    for (const auto& c : cases) {
        test::writeFile(path, c.text);
        auto m = errorOf(path);
        EXPECT_EQ(m.rfind(path.string() + c.expect, 0), 0u) << m;
    }
    EXPECT_THROW(readRaster(dir / "missing.asc"), IoError);
    RasterReadOptions o;
    o.band = 2;
    test::writeFile(path, kGrid);
    EXPECT_THROW(readRaster(path, o), ValueError);
}

TEST(RasterSample, NearestBilinearEdgesAndNodata) {
    RasterGrid r;
    r.grid.x0 = 0, r.grid.y0 = 0, r.grid.dx = 10, r.grid.dy = 10, r.grid.nx = 3, r.grid.ny = 2;
    r.values = {0, 10, 20, 30, 40, std::nan("")};  // row 0 (south): 0 10 20; row 1: 30 40 NaN
    EXPECT_DOUBLE_EQ(sampleRaster(r, 5, 5), 0);    // centre: exact
    EXPECT_DOUBLE_EQ(sampleRaster(r, 10, 5), 5);   // between two centres
    EXPECT_DOUBLE_EQ(sampleRaster(r, 10, 10), 20); // the four around (10, 10)
    EXPECT_DOUBLE_EQ(sampleRaster(r, 1, 1), 0);    // edge half-cell: clamped
    EXPECT_DOUBLE_EQ(sampleRaster(r, 12, 5, RasterSampling::Nearest), 10);
    EXPECT_TRUE(std::isnan(sampleRaster(r, 25, 15))); // in the nodata cell
    // Weights 0.36, 0.24, 0.24 on 10, 20, 40; the NaN corner (0.16) is left out.
    EXPECT_NEAR(sampleRaster(r, 19, 9), (0.36 * 10 + 0.24 * 20 + 0.24 * 40) / 0.84, 1e-12);
    EXPECT_TRUE(std::isnan(sampleRaster(r, -1, 5))); // outside
    EXPECT_TRUE(std::isnan(sampleRaster(r, 5, 20.5)));
    EXPECT_TRUE(std::isnan(sampleRaster(r, std::nan(""), 5)));
    EXPECT_DOUBLE_EQ(sampleRaster(r, 30, 0, RasterSampling::Nearest), 20); // closed east edge
    EXPECT_TRUE(std::isnan(sampleRaster(r, 30, 20, RasterSampling::Nearest)));
}

} // namespace
} // namespace strata::io
