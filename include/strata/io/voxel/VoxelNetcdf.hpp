#pragma once
/// @file VoxelNetcdf.hpp
/// @brief Dense voxel models as CF NetCDF (GeoTOP style): reading into a VoxelVolume or
/// straight into stacks, and writing a VoxelVolume back.

#include "strata/core/StackGrid.hpp"
#include "strata/core/VoxelConversion.hpp"
#include "strata/core/VoxelVolume.hpp"
#include "strata/util/Progress.hpp"

#include <filesystem>
#include <optional>
#include <string>

namespace strata::io {

/// What the coordinate variables x, y, z give.
enum class CoordinateMode {
    Centre, ///< cell centres (the CF default)
    Corner, ///< the lower (west, south, bottom) corner of each cell
};

/// Options of the voxel NetCDF reader.
struct VoxelNetcdfReadOptions {
    std::optional<std::string> variable; ///< categorical variable; default: the only integer 3-D one
    CoordinateMode coords = CoordinateMode::Centre;   ///< meaning of the coordinate values
    std::optional<std::filesystem::path> legendCsv;   ///< code,name[,r,g,b] legend if the file has none
    ProgressFn progress;                              ///< progress (stage "reading")
};

/// Read a CF voxel model: dims z, y, x in any order; coordinate variables x, y, z (each may
/// be descending); flag_values/flag_meanings -> legend; _FillValue -> nodata; the SRS from
/// grid_mapping / crs variables or an `epsg` attribute on the coordinate variables. The
/// volume comes back x-fastest or z-fastest, whichever copies less. Throws IoError /
/// ParseError / ValueError naming the file, the variable and the problem.
VoxelVolume readVoxelNetcdf(const std::filesystem::path& path,
                            const VoxelNetcdfReadOptions& options = {});

/// Read a CF voxel model straight into stacks; for z-slowest files slab by slab (peak memory
/// one slab plus the stacks), otherwise through readVoxelNetcdf + buildStacks.
StackGrid readVoxelNetcdfAsStacks(const std::filesystem::path& path,
                                  const VoxelNetcdfReadOptions& options = {},
                                  const StackBuildOptions& build = {});

/// Options of the voxel NetCDF writer.
struct VoxelNetcdfWriteOptions {
    std::string variable = "lithok"; ///< name of the categorical variable
    int deflateLevel = 4;            ///< zlib level 0-9, with shuffle when > 0
    ProgressFn progress;             ///< progress (stage "writing")
};

/// Write a dense CF voxel NetCDF-4 file (dims z, y, x; centre coordinates; flag_values /
/// flag_meanings from the legend; _FillValue = nodata; the SRS), through a temporary file.
void writeVoxelNetcdf(const VoxelVolume& volume, const std::filesystem::path& path,
                      const VoxelNetcdfWriteOptions& options = {});

/// Read a legend CSV: header optional, rows `code,name[,r,g,b]` (code an integer label,
/// colour 0-255). Throws ParseError "<file>:<line>: <problem>".
Legend readLegendCsv(const std::filesystem::path& path);

} // namespace strata::io
