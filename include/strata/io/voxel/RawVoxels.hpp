#pragma once
/// @file RawVoxels.hpp
/// @brief Raw label volumes described by a JSON sidecar.

#include "strata/core/VoxelVolume.hpp"

#include <filesystem>

namespace strata::io {

/// Read a raw volume. `path` is either the JSON sidecar (`model.json`) or the raw file
/// (`model.raw`, with the sidecar `model.json` beside it). The sidecar holds
/// {"nx","ny","nz","dtype": "uint8|int8|uint16|int16|int32", "order": "x-fastest|z-fastest",
///  "origin": [x0, y0, z0] (lower corner, metres), "spacing": [dx, dy, dz],
///  "srs": "EPSG:...", "nodata": -127, "data": "model.raw" (relative to the sidecar),
///  "byte_order": "little|big", "materials": [{"code": 1, "name": "clay", "color": [r,g,b]}]}.
/// The raw file must hold exactly nx*ny*nz labels (checked before allocating).
/// Throws ParseError "<sidecar>: <key>: <problem>", IoError or ValueError.
VoxelVolume readRawVoxels(const std::filesystem::path& path);

/// Write a volume as `<stem>.raw` + `<stem>.json` (both through temporary files).
void writeRawVoxels(const VoxelVolume& volume, const std::filesystem::path& sidecarPath);

} // namespace strata::io
