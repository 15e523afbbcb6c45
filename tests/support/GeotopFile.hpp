#pragma once
// Writes a volume the way TNO ships GeoTOP: dims (x, y, z) with z fastest, byte lithok with
// _FillValue -127 above ground, no grid_mapping but epsg = "7415" on every axis, no legend.

#include "strata/core/VoxelVolume.hpp"

#include <filesystem>

namespace strata::test {

/// Options mimicking variations seen in real files.
struct GeotopLayout {
    bool yDescending = false; ///< write y from north to south
    bool compress = true;     ///< NetCDF-4 deflate (else classic 64-bit offset format)
    const char* variable = "lithok"; ///< name of the label variable
};

/// Write `v` (int8 labels, any order) as a GeoTOP-layout NetCDF file.
void writeGeotopFile(const VoxelVolume& v, const std::filesystem::path& path,
                     const GeotopLayout& layout = {});

} // namespace strata::test
