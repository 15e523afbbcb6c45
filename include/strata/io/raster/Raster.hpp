#pragma once
/// @file Raster.hpp
/// @brief Georeferenced single-band rasters (DEMs, one band of an orthophoto) read into a
/// float64 grid: GeoTIFF and anything else GDAL opens, ESRI ASCII grids, NetCDF 2-D
/// variables; plus nearest / bilinear sampling at world coordinates.

#include "strata/core/Grid2D.hpp"

#include <cstdint>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

namespace strata::io {

/// A raster on a north-up regular grid. Values follow Grid2D's cell order: row j = 0 is the
/// southernmost row, i fastest (value of cell (i, j) = values[i + nx * j]); nodata is NaN.
struct RasterGrid {
    Grid2D grid;                  ///< cells, origin (south-west corner), cell size and SRS
    std::vector<double> values;   ///< nx * ny values in the raster's unit (metres for DEMs)
    std::string srsWkt;           ///< the full CRS as WKT2 if the source had one, else empty
    std::optional<double> nodata; ///< the source's nodata value (those cells are NaN here)
    std::string unit;             ///< unit of the values if the source says (e.g. "m"), else empty

    /// Value of cell (i, j), NaN for nodata (no bounds check).
    double at(std::uint32_t i, std::uint32_t j) const {
        return values[i + std::size_t(grid.nx) * j];
    }
};

/// How the file is read.
enum class RasterFormat {
    Auto,      ///< by extension: .asc / .grd with an ESRI header -> AsciiGrid, else Gdal
    Gdal,      ///< through GDAL (GeoTIFF, netCDF, ...)
    AsciiGrid, ///< Strata's own ESRI ASCII grid parser (errors carry file:line)
};

/// Options of readRaster().
struct RasterReadOptions {
    RasterFormat format = RasterFormat::Auto; ///< reader to use
    int band = 1;                             ///< 1-based band number
    /// NetCDF (or other multi-dataset) variable to read, e.g. "elevation"; needed when the
    /// file has more than one 2-D variable.
    std::string variable;
    /// SRS identifier to use instead of the file's (e.g. "EPSG:32725").
    std::string srs;
    /// nodata value to use instead of the file's (cells equal to it become NaN).
    std::optional<double> nodata;
};

/// Read one band of a raster. The SRS becomes "AUTH:CODE" (e.g. "EPSG:32725") when the CRS,
/// or the source CRS of a bound CRS, carries an authority code or matches one exactly,
/// else its PROJ string (e.g. "+proj=utm +zone=25 +south +ellps=GRS80 ..."), else empty;
/// EPSG:4326 is reported as "OGC:CRS84" since x is longitude; the WKT is kept in srsWkt.
/// South-up rasters are flipped; rotated or sheared geotransforms are refused
/// (UnsupportedError: warp the file north-up first). Throws IoError for missing /
/// unreadable files, ParseError for malformed content (with file:line for ASCII grids) and
/// for declared sizes the file cannot hold, ValueError for a band out of range.
RasterGrid readRaster(const std::filesystem::path& path, const RasterReadOptions& options = {});

/// Read an ESRI ASCII grid (ncols, nrows, xllcorner|xllcenter, yllcorner|yllcenter,
/// cellsize or dx/dy, optional nodata_value, then rows north to south); an SRS comes from
/// a .prj file beside it, if any.
RasterGrid readAsciiGrid(const std::filesystem::path& path, const RasterReadOptions& options = {});

/// Interpolation of sampleRaster().
enum class RasterSampling {
    Nearest,  ///< value of the cell containing the point
    Bilinear, ///< bilinear between the four nearest cell centres
};

/// The raster's value at (x, y) in its SRS units (core's sampleNearest / sampleBilinear): NaN
/// outside the grid or in a nodata cell.
/// Bilinear weights the centres around the point, clamped to the outermost centres at the
/// edges, and renormalises over the neighbours that have data (so nodata does not spread).
/// Exact at cell centres; O(1).
double sampleRaster(const RasterGrid& raster, double x, double y,
                    RasterSampling sampling = RasterSampling::Bilinear);

} // namespace strata::io
