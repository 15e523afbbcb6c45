// One band of any raster GDAL opens (GeoTIFF, netCDF variables through subdatasets, ...)
// into a north-up float64 grid with nodata as NaN.

#include "io/common/InputLimits.hpp"
#include "io/raster/GdalSupport.hpp"
#include "io/raster/RasterDetail.hpp"

#include "strata/util/Error.hpp"

#include <cpl_string.h>
#include <gdal_priv.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <memory>

namespace strata::io::detail {

namespace {

struct DatasetCloser {
    void operator()(GDALDataset* d) const { GDALClose(GDALDataset::ToHandle(d)); }
};
using Dataset = std::unique_ptr<GDALDataset, DatasetCloser>;

std::string fmtNumber(double v) {
    char buf[32];
    std::snprintf(buf, sizeof buf, "%.10g", v);
    return buf;
}

Dataset open(const std::string& name, const std::filesystem::path& path) {
    GdalErrorScope errors;
    auto* d = GDALDataset::FromHandle(
        GDALOpenEx(name.c_str(), GDAL_OF_RASTER | GDAL_OF_READONLY, nullptr, nullptr, nullptr));
    if (!d) {
        const std::string why = errors.lastMessage();
        throw IoError(path.string() + ": not a raster GDAL can read" +
                      (why.empty() ? std::string() : " (" + why + ")"));
    }
    return Dataset(d);
}

/// Name -> GDAL name of the subdatasets (e.g. netCDF variables) of a container.
std::vector<std::pair<std::string, std::string>> subdatasets(GDALDataset& d) {
    std::vector<std::pair<std::string, std::string>> out;
    char** md = d.GetMetadata("SUBDATASETS");
    for (int k = 1;; ++k) {
        const char* name =
            CSLFetchNameValue(md, ("SUBDATASET_" + std::to_string(k) + "_NAME").c_str());
        if (!name)
            break;
        std::string full = name;
        // The variable is what follows the last ':' ("NETCDF:"file.nc":elevation").
        out.emplace_back(full.substr(full.rfind(':') + 1), full);
    }
    return out;
}

/// Open the dataset holding the band to read: the file itself, or the subdataset the
/// variable option names.
Dataset openBandDataset(const std::filesystem::path& path, const RasterReadOptions& o) {
    Dataset d = open(path.string(), path);
    auto subs = subdatasets(*d);
    if (o.variable.empty()) {
        if (d->GetRasterCount() > 0 || subs.empty())
            return d;
        std::string names;
        for (const auto& s : subs)
            names += (names.empty() ? "" : ", ") + s.first;
        throw ParseError(path.string() + ": holds several rasters (" + names +
                         "); choose one with the variable option");
    }
    for (const auto& s : subs)
        if (s.first == o.variable)
            return open(s.second, path);
    const char* driver = d->GetDriver() ? d->GetDriver()->GetDescription() : "";
    if (std::string(driver) == "netCDF" && subs.empty()) {
        // A netCDF file with a single 2-D variable opens as that raster, without subdatasets.
        auto* band = d->GetRasterCount() > 0 ? d->GetRasterBand(1) : nullptr;
        const char* var = band ? band->GetMetadataItem("NETCDF_VARNAME") : nullptr;
        if (var && o.variable == var)
            return d;
    }
    std::string names;
    for (const auto& s : subs)
        names += (names.empty() ? "" : ", ") + s.first;
    throw ParseError(path.string() + ": no variable '" + o.variable + "'" +
                     (names.empty() ? std::string() : "; the file has " + names));
}

/// Grid from a north-up (or south-up) geotransform; refuses rotation and shear.
Grid2D gridOf(GDALDataset& d, const std::filesystem::path& path, bool& southUp, bool& eastLeft) {
    double gt[6] = {0, 1, 0, 0, 0, 1};
    if (d.GetGeoTransform(gt) != CE_None)
        throw ParseError(path.string() + ": the raster has no georeferencing (geotransform); "
                                         "georeference it first, e.g. gdal_translate -a_ullr");
    if (gt[2] != 0.0 || gt[4] != 0.0)
        throw UnsupportedError(path.string() +
                               ": the geotransform is rotated or sheared "
                               "(row rotation " +
                               fmtNumber(gt[2]) + ", column rotation " + fmtNumber(gt[4]) +
                               "); only north-up rasters are read: warp it "
                               "first, e.g. gdalwarp in.tif north_up.tif");
    if (gt[1] == 0.0 || gt[5] == 0.0 || !std::isfinite(gt[0] + gt[1] + gt[3] + gt[5]))
        throw ParseError(path.string() + ": the geotransform has a zero or non-finite pixel "
                                         "size or origin");
    Grid2D g;
    g.nx = std::uint32_t(d.GetRasterXSize());
    g.ny = std::uint32_t(d.GetRasterYSize());
    g.dx = std::fabs(gt[1]);
    g.dy = std::fabs(gt[5]);
    eastLeft = gt[1] < 0;
    southUp = gt[5] > 0;
    g.x0 = eastLeft ? gt[0] + gt[1] * g.nx : gt[0];
    g.y0 = southUp ? gt[3] : gt[3] + gt[5] * g.ny;
    return g;
}

/// Bytes GDAL's files for this dataset occupy (a VRT names its sources too).
std::uint64_t datasetBytes(GDALDataset& d, const std::filesystem::path& path) {
    std::uint64_t total = 0;
    char** files = d.GetFileList();
    for (char** f = files; f && *f; ++f) {
        std::error_code ec;
        auto size = std::filesystem::file_size(*f, ec);
        if (!ec)
            total += size;
    }
    CSLDestroy(files);
    if (total == 0) {
        std::error_code ec;
        total = std::filesystem::file_size(path, ec);
    }
    return total;
}

} // namespace

RasterGrid readGdalRaster(const std::filesystem::path& path, const RasterReadOptions& options) {
    ensureGdalRegistered();
    GdalErrorScope quiet; // the library never prints: GDAL's warnings are dropped
    std::error_code ec;
    if (!std::filesystem::exists(path, ec))
        throw IoError(path.string() + ": no such file");
    Dataset d = openBandDataset(path, options);
    if (options.band < 1 || options.band > d->GetRasterCount())
        throw ValueError(path.string() + ": band " + std::to_string(options.band) + " not in [1, " +
                         std::to_string(d->GetRasterCount()) + "]");
    GDALRasterBand* band = d->GetRasterBand(options.band);
    bool southUp = false, eastLeft = false;
    RasterGrid r;
    r.grid = gridOf(*d, path, southUp, eastLeft);
    const GDALDataType type = band->GetRasterDataType();
    const std::uint64_t cells = checkedProduct({r.grid.nx, r.grid.ny}, path.string().c_str());
    const std::uint64_t stored = checkedProduct(
        {cells, std::uint64_t(std::max(GDALGetDataTypeSizeBytes(type), 1))}, "raster size");
    // A tiled, deflated GeoTIFF may be small; one larger than zlib could ever expand is a
    // forged header, not a raster.
    if (const auto bytes = datasetBytes(*d, path); stored / kMaxDeflateRatio > bytes)
        throw ParseError(path.string() + ": declares " + std::to_string(r.grid.nx) + " x " +
                         std::to_string(r.grid.ny) + " cells (" + std::to_string(stored) +
                         " bytes), more than its " + std::to_string(bytes) +
                         " bytes of files can hold; refusing to allocate it");
    r.values.resize(cells);
    {
        GdalErrorScope errors;
        // Read north row first (GDAL's order), then flip into Grid2D's south-first rows.
        if (band->RasterIO(GF_Read, 0, 0, int(r.grid.nx), int(r.grid.ny), r.values.data(),
                           int(r.grid.nx), int(r.grid.ny), GDT_Float64, 0, 0) != CE_None)
            throw IoError(path.string() + ": cannot read band " + std::to_string(options.band) +
                          ": " + errors.lastMessage());
    }
    const std::size_t nx = r.grid.nx, ny = r.grid.ny;
    if (!southUp)
        for (std::size_t j = 0; j < ny / 2; ++j)
            std::swap_ranges(r.values.begin() + std::ptrdiff_t(j * nx),
                             r.values.begin() + std::ptrdiff_t((j + 1) * nx),
                             r.values.begin() + std::ptrdiff_t((ny - 1 - j) * nx));
    if (eastLeft)
        for (std::size_t j = 0; j < ny; ++j)
            std::reverse(r.values.begin() + std::ptrdiff_t(j * nx),
                         r.values.begin() + std::ptrdiff_t((j + 1) * nx));
    int hasNodata = 0;
    double nodata = band->GetNoDataValue(&hasNodata);
    if (options.nodata)
        r.nodata = options.nodata;
    else if (hasNodata)
        r.nodata = nodata;
    int hasScale = 0, hasOffset = 0;
    const double scale = band->GetScale(&hasScale), offset = band->GetOffset(&hasOffset);
    for (auto& v : r.values) {
        // Float32 data holds float32 nodata values: compare at the stored precision.
        const bool isNodata =
            r.nodata && (type == GDT_Float32 ? float(v) == float(*r.nodata) : v == *r.nodata);
        if (isNodata)
            v = std::nan("");
        else
            v = v * (hasScale ? scale : 1.0) + (hasOffset ? offset : 0.0);
    }
    if (const char* unit = band->GetUnitType())
        r.unit = unit;
    if (const OGRSpatialReference* srs = d->GetSpatialRef()) {
        r.grid.srs = srsIdentifier(*srs);
        r.srsWkt = srsWkt(*srs);
    }
    if (!options.srs.empty())
        r.grid.srs = options.srs;
    return r;
}

} // namespace strata::io::detail
