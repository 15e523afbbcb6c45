#pragma once
/// @file StackGrid.hpp
/// @brief The Stack-Based Representation (SBR): a 2D grid of vertical stacks of intervals
/// <material, top>, in the structure-of-arrays layout of DESIGN.md (thesis 3.3, 4.4).

#include "strata/core/Grid2D.hpp"
#include "strata/core/MaterialTable.hpp"
#include "strata/core/OffsetArray.hpp"
#include "strata/core/VoxelVolume.hpp"

#include <cstdint>
#include <optional>
#include <span>
#include <string>
#include <vector>

namespace strata {

/// A point in world coordinates: x, y in SRS units, z in metres of the vertical datum.
struct Point3 {
    double x = 0.0; ///< x, SRS units
    double y = 0.0; ///< y, SRS units
    double z = 0.0; ///< height, metres above the vertical datum
    friend bool operator==(const Point3&, const Point3&) = default;
};

/// Whether two property values are the same value: equal, or both NaN (no value).
inline bool samePropertyValue(float a, float b) { return a == b || (a != a && b != b); }

/// A per-interval property column (e.g. density), one float per interval; NaN is no value.
struct PropertyColumn {
    std::string name;          ///< identifier, e.g. "density"
    std::string unit;          ///< UCUM unit, e.g. "kg/m3"; empty if dimensionless
    std::vector<float> values; ///< one value per interval, in interval order
    /// Same name, unit and values (samePropertyValue: NaN equals NaN).
    friend bool operator==(const PropertyColumn& a, const PropertyColumn& b) {
        if (a.name != b.name || a.unit != b.unit || a.values.size() != b.values.size())
            return false;
        for (std::size_t k = 0; k < a.values.size(); ++k)
            if (!samePropertyValue(a.values[k], b.values[k])) return false;
        return true;
    }
};

/// How a model was voxelised at its source, so it can be written back as the same voxels.
struct VoxelSource {
    double dz = 1.0;                    ///< voxel height, metres
    std::uint32_t nz = 0;               ///< number of voxel layers of the source
    VoxelType type = VoxelType::UInt8;  ///< label type of the source
    std::optional<std::int64_t> nodata; ///< label of no-data voxels in the source
    friend bool operator==(const VoxelSource&, const VoxelSource&) = default;
};

/// Per-cell flag bits.
enum CellFlag : std::uint8_t {
    kCellFlagBorehole = 1, ///< the stack is a borehole log, not an interpolated one
};

/// One stack as a view: intervals k = 0..size()-1, interval k spans (top[k-1], top[k]] metres
/// above z_base, the first spans (0, top[0]].
struct StackView {
    std::span<const MaterialId> material; ///< material of each interval
    std::span<const float> top;           ///< top of each interval, metres above z_base
    /// Number of intervals.
    std::size_t size() const { return material.size(); }
    /// Material at a height in metres above z_base: unknown at or below 0 or above the last top.
    MaterialId materialAt(double heightAboveBaseM) const;
    /// Index of the interval containing a height above z_base, or size() if none.
    std::size_t intervalAt(double heightAboveBaseM) const;
};

/// Bytes used by each array of a StackGrid, and bits per voxel against a dense volume.
struct MemoryUsage {
    std::uint64_t offsetBytes = 0;   ///< offsets array
    std::uint64_t materialBytes = 0; ///< material array
    std::uint64_t topBytes = 0;      ///< top array
    std::uint64_t propertyBytes = 0; ///< all property columns
    std::uint64_t flagBytes = 0;     ///< per-cell flags
    /// Sum of all arrays, bytes.
    std::uint64_t totalBytes() const {
        return offsetBytes + materialBytes + topBytes + propertyBytes + flagBytes;
    }
    /// Bits per voxel of a dense volume of `voxelCount` voxels holding the same model.
    double bitsPerVoxel(std::uint64_t voxelCount) const {
        return voxelCount ? 8.0 * double(totalBytes()) / double(voxelCount) : 0.0;
    }
};

/// The SBR. Immutable once built (use StackGridBuilder or the voxel builders to make one).
/// Stacks are stored row-major (cell = i + nx j); each stack's tops strictly increase.
class StackGrid {
  public:
    StackGrid() = default;
    /// Assemble from arrays (validate() is not called: builders guarantee or check it).
    StackGrid(Grid2D grid, double zBaseM, MaterialTable materials, OffsetArray offsets,
              std::vector<MaterialId> material, std::vector<float> top);

    /// The horizontal grid.
    const Grid2D& grid() const { return m_grid; }
    /// Height of the base of every stack, metres above the vertical datum.
    double zBase() const { return m_zBase; }
    /// The materials.
    const MaterialTable& materials() const { return m_materials; }
    /// Replace the material table (must still contain every id used).
    void setMaterials(MaterialTable materials);
    /// Number of cells (stacks).
    std::uint64_t cellCount() const { return m_grid.cellCount(); }
    /// Number of intervals over all stacks.
    std::uint64_t intervalCount() const { return m_material.size(); }
    /// The stack offsets (cellCount() + 1 entries).
    const OffsetArray& offsets() const { return m_offsets; }
    /// Material of every interval, stack after stack.
    std::span<const MaterialId> materialIds() const { return m_material; }
    /// Top of every interval, metres above z_base.
    std::span<const float> tops() const { return m_top; }

    /// The stack of a linear cell number (no bounds check beyond an assertion in debug).
    StackView stack(std::uint64_t cell) const {
        auto b = m_offsets[cell], e = m_offsets[cell + 1];
        return {{m_material.data() + b, e - b}, {m_top.data() + b, e - b}};
    }
    /// The stack of cell (i, j).
    StackView stack(CellIndex c) const { return stack(m_grid.cellNumber(c)); }
    /// The stack under (x, y), or nothing outside the grid.
    std::optional<StackView> stackAt(double x, double y) const;
    /// f_m(x, y, z) of thesis 4.4: the material at a world point, unknown outside the model.
    MaterialId sample(const Point3& p) const;
    /// f_m for many points; `out` must have the size of `points`. Faster than repeated sample()
    /// on random points because it overlaps the memory latency of several lookups.
    void sample(std::span<const Point3> points, std::span<MaterialId> out) const;
    /// Highest top over all stacks, metres above z_base (0 for an empty model).
    float maxTop() const;
    /// Largest number of intervals in one stack.
    std::uint64_t maxStackSize() const;

    /// Per-interval property columns.
    const std::vector<PropertyColumn>& properties() const { return m_properties; }
    /// Add a property column (throws ValueError if its size is not intervalCount()).
    void addProperty(PropertyColumn column);
    /// Per-cell flags (empty if the model has none, else cellCount() entries of CellFlag bits).
    std::span<const std::uint8_t> cellFlags() const { return m_cellFlags; }
    /// Set the per-cell flags (throws ValueError unless empty or cellCount() entries).
    void setCellFlags(std::vector<std::uint8_t> flags);
    /// The voxel grid the model came from, if it came from voxels.
    const std::optional<VoxelSource>& voxelSource() const { return m_voxelSource; }
    /// Record the source voxel grid (used to write the same voxels back).
    void setVoxelSource(std::optional<VoxelSource> source) { m_voxelSource = std::move(source); }

    /// Bytes of every array.
    MemoryUsage memoryUsage() const;
    /// Check every invariant; throws ValueError naming the cell (i, j), the interval and the
    /// problem (unsorted or non-finite top, unknown material id, offsets out of order, ...).
    void validate() const;
    /// True if no interval has zero thickness and no two adjacent intervals of a stack have
    /// the same material and properties (samePropertyValue), and no stack ends with an unknown
    /// interval.
    bool isCanonical() const;
    /// True if the stack of `cell` is canonical in the sense of isCanonical().
    bool isCanonicalStack(std::uint64_t cell) const;

    friend bool operator==(const StackGrid&, const StackGrid&) = default;

  private:
    Grid2D m_grid;
    double m_zBase = 0.0;
    MaterialTable m_materials;
    OffsetArray m_offsets{1, OffsetWidth::Narrow32};
    std::vector<MaterialId> m_material;
    std::vector<float> m_top;
    std::vector<PropertyColumn> m_properties;
    std::vector<std::uint8_t> m_cellFlags;
    std::optional<VoxelSource> m_voxelSource;
};

/// Return the canonical form of a grid: zero-thickness intervals removed, adjacent intervals
/// with equal material and properties merged, trailing unknown intervals dropped; flags and
/// voxel source kept. Throws ValueError naming the cell (i, j) and interval for a top below
/// the one under it or a top that is not finite.
StackGrid canonicalize(const StackGrid& grid);

} // namespace strata
