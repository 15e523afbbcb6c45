#pragma once
// Voxel oracles for the map-algebra tests: a grid sampled at voxel centres into a dense
// volume of material names (what toVoxels does, for any z_base), and a dense name volume
// encoded back into stacks (buildStacks), so an operator's result can be compared with the
// same operation done voxel by voxel.

#include "strata/core/StackBuilder.hpp"
#include "strata/core/StackGrid.hpp"
#include "strata/core/VoxelVolume.hpp"

#include <cstdint>
#include <string>
#include <utility>
#include <vector>

namespace strata::test {

/// Dense voxels holding an index into `names` (0 = "unknown"); voxel (cell, k) is at
/// labels[cell * nz + k].
struct NameVolume {
    Grid2D grid;                               ///< horizontal grid
    double zBase = 0.0;                        ///< bottom of voxel 0, metres above datum
    double dz = 1.0;                           ///< voxel height, metres
    std::uint32_t nz = 0;                      ///< voxel layers
    std::vector<std::string> names{"unknown"}; ///< distinct names, "unknown" first
    std::vector<std::uint32_t> labels;         ///< cellCount * nz indices into names
    /// Index of a name, added if new.
    std::uint32_t intern(const std::string& name);
    /// Name of voxel k of a cell.
    const std::string& at(std::uint64_t cell, std::uint32_t k) const {
        return names[labels[cell * nz + k]];
    }
};

/// f_m of `grid` at every voxel centre zBase + (k + 1/2) dz, as names.
NameVolume sampleNames(const StackGrid& grid, double zBase, double dz, std::uint32_t nz);

/// The stacks of a name volume (buildStacks of it with a legend of the names).
StackGrid stacksOf(const NameVolume& volume);

/// Every stack as (material name, top) pairs: what two grids holding one field share.
std::vector<std::vector<std::pair<std::string, float>>> namedStacks(const StackGrid& grid);

/// Empty if `a` and `b` hold the same field (same grid, z_base and named stacks), else a
/// description of the first difference.
std::string fieldDifference(const StackGrid& a, const StackGrid& b);

/// A volume of `nx` x `ny` x `nz` uint8 voxels whose columns are runs of labels 0..labels
/// (0 is nodata) of random length 1..maxRun; deterministic in `seed`.
VoxelVolume randomRuns(std::uint32_t nx, std::uint32_t ny, std::uint32_t nz, std::uint32_t labels,
                       std::uint32_t maxRun, std::uint64_t seed, double dz = 0.5,
                       double zBase = -10.0);

/// All volumes of nx x ny x nz voxels with labels 0..labels (0 = nodata), one per number
/// 0 .. (labels + 1)^(voxels) - 1: the exhaustive set of small cases.
VoxelVolume enumeratedVolume(std::uint32_t nx, std::uint32_t ny, std::uint32_t nz,
                             std::uint32_t labels, std::uint64_t number);

/// Runs a scope on one OpenMP thread: thousands of tiny cases spend their time waking
/// threads on a loaded machine, not computing.
struct SerialScope {
    SerialScope();
    ~SerialScope();
    SerialScope(const SerialScope&) = delete;
    SerialScope& operator=(const SerialScope&) = delete;
    int previous;
};

/// One interval of a hand-made stack.
struct HandInterval {
    HandInterval(MaterialId m, float t, std::vector<float> v = {})
        : material(m), top(t), values(std::move(v)) {}
    MaterialId material = 0;   ///< material id
    float top = 0.0f;          ///< top, metres above z_base
    std::vector<float> values; ///< property values (may be empty)
};

/// A grid of hand-made stacks, one per cell, built with buildStackGrid.
StackGrid handGrid(const Grid2D& grid, double zBase, const MaterialTable& table,
                   const std::vector<std::vector<HandInterval>>& stacks,
                   const std::vector<PropertySpec>& properties = {});

/// A table with materials named by `names` (codes "1", "2", ...), after unknown.
MaterialTable namedTable(const std::vector<std::string>& names);

} // namespace strata::test
