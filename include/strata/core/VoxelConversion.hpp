#pragma once
/// @file VoxelConversion.hpp
/// @brief Voxels -> stacks (run-length encoding of every column, thesis 3.3.1) and back.

#include "strata/core/StackGrid.hpp"
#include "strata/core/VoxelVolume.hpp"
#include "strata/util/Progress.hpp"

#include <memory>

namespace strata {

/// Options of the voxel -> stack build.
struct StackBuildOptions {
    /// Largest interval count stored with 32-bit offsets (a parameter for tests only).
    std::uint64_t narrowOffsetLimit = UINT32_MAX;
    /// Threads to use; 0 = all cores.
    unsigned threads = 0;
    /// Progress callback (stage "encoding").
    ProgressFn progress;
};

/// Build the SBR of a volume in one O(n) pass, in parallel over cells, without copying the
/// volume. Materials: id 0 = unknown (nodata), then one id per label that occurs or is in
/// the legend, in increasing label order, with code = the label in decimal. Stacks are
/// canonical: a top run of nodata is dropped, a bottom one becomes an unknown interval.
/// Tops are float(k dz) metres above z_base, exact to a voxel for nz dz < 2^24 voxels.
StackGrid buildStacks(const VoxelVolume& volume, const StackBuildOptions& options = {});

/// Incremental builder fed one horizontal slab (nx * ny labels, x fastest) at a time from the
/// bottom up, so a volume stored z-major can be encoded while it is read: peak memory is one
/// slab plus the result.
class SlabStackEncoder {
  public:
    /// Prepare for `geometry.nz` slabs of `type`.
    SlabStackEncoder(VoxelGeometry geometry, VoxelType type, std::optional<std::int64_t> nodata,
                     StackBuildOptions options = {});
    ~SlabStackEncoder();
    SlabStackEncoder(const SlabStackEncoder&) = delete;
    SlabStackEncoder& operator=(const SlabStackEncoder&) = delete;
    /// Add the next slab (bytes: nx * ny labels of the type); slabs come bottom first.
    void addSlab(std::span<const std::uint8_t> slab);
    /// Number of slabs added.
    std::uint32_t slabsAdded() const;
    /// Finish after nz slabs and build the grid with the materials of `legend`.
    StackGrid finish(const Legend& legend);

  private:
    struct Impl;
    std::unique_ptr<Impl> m_impl;
};

/// What to write when turning stacks back into voxels.
struct VoxelSpec {
    double dz = 1.0;                         ///< voxel height, metres
    std::uint32_t nz = 0;                    ///< layers; 0 = enough to hold the highest top
    VoxelType type = VoxelType::UInt8;       ///< label type
    VoxelOrder order = VoxelOrder::XFastest; ///< memory order
    std::int64_t nodata = 0;                 ///< label written for the unknown material
};

/// The label of each material when writing voxels: its code parsed as an integer; materials
/// whose code is not an integer (new classes of map algebra, AGS codes) take the next free
/// labels above the largest integer code (skipping nodata). Throws ValueError naming the
/// material if a code does not fit the type, equals nodata, or no label is left.
std::vector<std::int64_t> materialLabels(const MaterialTable& materials, VoxelType type,
                                         std::int64_t nodata);

/// Rasterise the stacks: voxel k of a cell takes f_m at its centre z_base + (k + 1/2) dz.
/// buildStacks(toVoxels(buildStacks(v), spec-of-v)) returns v bit-exact.
VoxelVolume toVoxels(const StackGrid& grid, const VoxelSpec& spec);

/// A spec reproducing the volume a grid was built from (its voxelSource()); for a grid that
/// has none, `dzM` must be given, and the type is the smallest one holding every code and the
/// nodata label (the type's minimum if signed codes occur, else its maximum). Throws
/// ValueError if no voxel height is known.
VoxelSpec defaultVoxelSpec(const StackGrid& grid, std::optional<double> dzM = {});

} // namespace strata
