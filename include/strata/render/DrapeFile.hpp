#pragma once
/// @file DrapeFile.hpp
/// @brief Reading an image to drape on a model: a georeferenced raster through GDAL (the
/// reader of DEM inputs; bands chosen, e.g. 3,2,1 for a Landsat RGB) or a PNG/JPEG through
/// OpenImageIO with its extent given.

#include "strata/render/RenderOptions.hpp"

#include <array>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

namespace strata::render {

/// How readDrapeFile() reads.
struct DrapeReadOptions {
    std::vector<int> bands;                   ///< 1-based bands for red, green, blue (GDAL);
                                              ///< empty: 1,2,3, or 1 for a single band
    std::optional<std::array<double, 4>> extent; ///< xmin, ymin, xmax, ymax in map units: read
                                              ///< the file as a plain image (OpenImageIO)
};

/// A read drape and the SRS its file declares (empty for plain images).
struct DrapeFile {
    DrapeImage image; ///< pixels on their grid
    std::string srs;  ///< as io::readRaster reports it, e.g. "EPSG:31985"
};

/// Read `path`. Raster bands other than 8-bit are stretched linearly from their smallest to
/// their largest valid value; nodata pixels (in any chosen band) get alpha 0. Throws IoError /
/// ParseError naming the file, ValueError for a band out of range or an empty extent.
DrapeFile readDrapeFile(const std::filesystem::path& path, const DrapeReadOptions& options);

} // namespace strata::render
