#pragma once
/// @file VoxelVolume.hpp
/// @brief A dense volume of integer material labels on a regular 3D grid.

#include "strata/core/Grid2D.hpp"
#include "strata/core/MaterialTable.hpp"

#include <cstdint>
#include <map>
#include <optional>
#include <span>
#include <string_view>
#include <vector>

namespace strata {

/// Storage type of the labels.
enum class VoxelType : std::uint8_t { Int8, UInt8, Int16, UInt16, Int32 };

/// Bytes of one label of a type.
std::size_t voxelTypeSize(VoxelType type);
/// Name of a type as written in sidecars and reports ("uint8", "int16", ...).
std::string_view voxelTypeName(VoxelType type);
/// Parse a type name (throws ValueError naming the accepted names).
VoxelType parseVoxelType(std::string_view name);
/// Smallest and largest label a type can hold.
std::pair<std::int64_t, std::int64_t> voxelTypeRange(VoxelType type);

/// Linear order of the voxels in memory.
enum class VoxelOrder : std::uint8_t {
    XFastest, ///< index = i + nx (j + ny k): horizontal slabs, bottom slab first
    ZFastest, ///< index = k + nz (i + nx j): columns, bottom voxel first, cells row-major
};

/// Geometry of a voxel grid: the horizontal grid plus a regular vertical axis.
struct VoxelGeometry {
    Grid2D grid;          ///< horizontal grid (cell edges, SRS)
    double zBase = 0.0;   ///< bottom face of voxel layer 0, metres above datum
    double dz = 1.0;      ///< voxel height, metres, > 0
    std::uint32_t nz = 0; ///< number of voxel layers
    /// Number of voxels.
    std::uint64_t voxelCount() const { return grid.cellCount() * nz; }
    /// Throws ValueError if dz <= 0, sizes are zero, or anything is non-finite.
    void validate() const;
};

/// What a label value means: used to make the material table of a model.
using Legend = std::map<std::int64_t, Material>;

/// A dense label volume. Labels equal to `nodata` become the unknown material.
struct VoxelVolume {
    VoxelGeometry geometry;             ///< where the voxels are
    VoxelType type = VoxelType::UInt8;  ///< label storage type
    VoxelOrder order = VoxelOrder::XFastest; ///< memory order of `data`
    std::optional<std::int64_t> nodata; ///< label meaning "no data" (e.g. GeoTOP -127)
    Legend legend;                      ///< names and colours of labels, may be partial
    std::vector<std::uint8_t> data;     ///< voxelCount() * voxelTypeSize(type) bytes

    /// Allocate a zero-filled volume (throws ValueError if the size overflows).
    static VoxelVolume allocate(const VoxelGeometry& geometry, VoxelType type, VoxelOrder order);
    /// Linear index of voxel (i, j, k) in `data` units of one label.
    std::uint64_t index(std::uint32_t i, std::uint32_t j, std::uint32_t k) const;
    /// Label of voxel (i, j, k), widened.
    std::int64_t label(std::uint32_t i, std::uint32_t j, std::uint32_t k) const;
    /// Set the label of voxel (i, j, k) (value must fit the type).
    void setLabel(std::uint32_t i, std::uint32_t j, std::uint32_t k, std::int64_t value);
};

} // namespace strata
