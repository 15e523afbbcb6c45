// Scalar maps as GeoTIFF through GDAL's GTiff driver, written beside the target and renamed.

#include "strata/io/raster/GeoTiffWriter.hpp"

#include "io/raster/GdalSupport.hpp"

#include "strata/util/AtomicFile.hpp"
#include "strata/util/Error.hpp"

#include <cpl_string.h>
#include <gdal_priv.h>

#include <cmath>
#include <limits>
#include <memory>
#include <string>
#include <vector>

namespace strata::io {

namespace {

struct DatasetCloser {
    void operator()(GDALDataset* d) const { GDALClose(GDALDataset::ToHandle(d)); }
};
using Dataset = std::unique_ptr<GDALDataset, DatasetCloser>;

void checkWritable(const field::ScalarRaster& r, const std::filesystem::path& path,
                   const GeoTiffWriteOptions& options) {
    const std::string where = path.string() + ": cannot write GeoTIFF: ";
    if (r.grid.nx == 0 || r.grid.ny == 0)
        throw ValueError(where + "the raster has no cells (" + std::to_string(r.grid.nx) + " x " +
                         std::to_string(r.grid.ny) + ")");
    if (r.values.size() != r.grid.cellCount())
        throw ValueError(where + "the raster holds " + std::to_string(r.values.size()) +
                         " values for " + std::to_string(r.grid.cellCount()) + " cells");
    if (options.deflateLevel < 0 || options.deflateLevel > 9)
        throw ValueError(where + "deflate level " + std::to_string(options.deflateLevel) +
                         " is not in 0-9");
    try {
        r.grid.validate();
    } catch (const ValueError& e) {
        throw ValueError(where + e.what());
    }
}

/// The CRS as WKT for GDAL, or "" for a raster without SRS.
std::string crsWkt(const std::string& srs, const std::filesystem::path& path) {
    if (srs.empty())
        return {};
    OGRSpatialReference ref;
    detail::GdalErrorScope errors;
    // Limitations: no URL and no file name is ever read on behalf of a model's SRS string.
    if (ref.SetFromUserInput(
            srs.c_str(), OGRSpatialReference::SET_FROM_USER_INPUT_LIMITATIONS_get()) != OGRERR_NONE)
        throw ValueError(path.string() + ": cannot write GeoTIFF: GDAL does not know the SRS \"" +
                         srs + "\"" +
                         (errors.lastMessage().empty() ? "" : " (" + errors.lastMessage() + ")") +
                         "; set the model's SRS to an identifier such as EPSG:28992");
    char* wkt = nullptr;
    ref.exportToWkt(&wkt);
    std::string out = wkt ? wkt : "";
    CPLFree(wkt);
    return out;
}

void writeDataset(const field::ScalarRaster& r, const std::filesystem::path& temp,
                  const std::filesystem::path& path, const std::string& wkt,
                  const GeoTiffWriteOptions& options) {
    const Grid2D& g = r.grid;
    detail::GdalErrorScope errors;
    auto fail = [&](const std::string& what) {
        throw IoError(path.string() + ": cannot write GeoTIFF: " + what +
                      (errors.lastMessage().empty() ? "" : " (" + errors.lastMessage() + ")"));
    };
    GDALDriver* driver = GetGDALDriverManager()->GetDriverByName("GTiff");
    if (!driver)
        fail("GDAL has no GTiff driver");
    CPLStringList create;
    if (options.deflateLevel > 0) {
        create.SetNameValue("COMPRESS", "DEFLATE");
        create.SetNameValue("ZLEVEL", std::to_string(options.deflateLevel).c_str());
        create.SetNameValue("PREDICTOR", "3"); // floating-point predictor
    }
    const GDALDataType type = options.float32 ? GDT_Float32 : GDT_Float64;
    Dataset ds(driver->Create(temp.string().c_str(), int(g.nx), int(g.ny), 1, type, create.List()));
    if (!ds)
        fail("GDAL could not create the file");
    // North-up: GDAL's first line is the northernmost row.
    double transform[6] = {g.x0, g.dx, 0.0, g.y0 + double(g.ny) * g.dy, 0.0, -g.dy};
    if (ds->SetGeoTransform(transform) != CE_None)
        fail("cannot set the geotransform");
    if (!wkt.empty() && ds->SetProjection(wkt.c_str()) != CE_None)
        fail("cannot set the CRS");
    GDALRasterBand* band = ds->GetRasterBand(1);
    band->SetNoDataValue(std::numeric_limits<double>::quiet_NaN());
    if (!r.name.empty())
        band->SetDescription(r.name.c_str());
    if (!r.unit.empty())
        band->SetUnitType(r.unit.c_str());
    std::vector<double> line(g.nx);
    for (std::uint32_t row = 0; row < g.ny; ++row) {
        const std::uint32_t j = g.ny - 1 - row;
        for (std::uint32_t i = 0; i < g.nx; ++i)
            line[i] = r.at(i, j);
        if (band->RasterIO(GF_Write, 0, int(row), int(g.nx), 1, line.data(), int(g.nx), 1,
                           GDT_Float64, 0, 0) != CE_None)
            fail("cannot write row " + std::to_string(row));
    }
    // GDAL 3.6 reports flush and close failures only through its error state.
    CPLErrorReset();
    ds.reset();
    if (CPLGetLastErrorType() >= CE_Failure)
        fail("cannot finish the file");
}

} // namespace

void writeGeoTiff(const field::ScalarRaster& raster, const std::filesystem::path& path,
                  const GeoTiffWriteOptions& options) {
    checkWritable(raster, path, options);
    detail::ensureGdalRegistered();
    const std::string wkt = crsWkt(raster.grid.srs, path);
    AtomicFile out(path);
    writeDataset(raster, out.tempPath(), path, wkt, options);
    out.commit();
}

} // namespace strata::io
