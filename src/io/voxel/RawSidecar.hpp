#pragma once
// Private to io/voxel: the JSON sidecar of a raw volume, parsed and checked key by key.

#include "strata/core/VoxelVolume.hpp"

#include <filesystem>
#include <optional>
#include <string>

namespace strata::io::detail {

/// What a sidecar declares.
struct RawSidecar {
    std::filesystem::path path;              ///< the sidecar itself (for messages)
    VoxelGeometry geometry;                  ///< sizes, origin (lower corner), spacing, SRS
    VoxelType type = VoxelType::UInt8;       ///< dtype
    VoxelOrder order = VoxelOrder::XFastest; ///< order
    bool bigEndian = false;                  ///< byte_order == "big"
    std::optional<std::int64_t> nodata;      ///< nodata
    Legend legend;                           ///< materials
    std::filesystem::path data;              ///< the raw file, resolved against the sidecar folder
};

/// Parse a sidecar; throws IoError if unreadable, ParseError "<sidecar>: key 'k': problem".
RawSidecar readRawSidecar(const std::filesystem::path& path);

/// The sidecar text (pretty JSON, stable key order) of a volume whose raw file is `dataName`.
std::string rawSidecarText(const VoxelVolume& volume, const std::string& dataName);

} // namespace strata::io::detail
