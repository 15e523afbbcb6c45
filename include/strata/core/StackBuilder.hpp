#pragma once
/// @file StackBuilder.hpp
/// @brief The parallel stack builder: a per-cell producer runs over cell ranges on all threads
/// into chunk-local sinks that canonicalise as intervals are pushed; one prefix sum then
/// assembles offsets, materials, tops, properties and flags into a StackGrid.

#include "strata/core/StackGrid.hpp"

#include <cstdint>
#include <functional>
#include <limits>
#include <span>
#include <string>
#include <vector>

namespace strata {

/// Name and unit of a property column the builder fills.
struct PropertySpec {
    std::string name; ///< identifier, e.g. "density"
    std::string unit; ///< UCUM unit, empty if dimensionless
};

/// What the built grid is: its geometry, materials, property columns and options.
struct StackBuildSpec {
    Grid2D grid;                          ///< horizontal grid of the result
    double zBase = 0.0;                   ///< base height of every stack, metres above datum
    MaterialTable materials;              ///< every id a producer pushes must be in it
    std::vector<PropertySpec> properties; ///< property columns, in this order
    bool cellFlags = false;               ///< the result has per-cell flags (else none)
    unsigned threads = 0;                 ///< threads, 0 = all cores
    std::uint64_t narrowOffsetLimit = UINT32_MAX; ///< largest count with 32-bit offsets
    std::uint64_t cellsPerChunk = 0;      ///< cells per work unit, 0 = chosen from the grid
    /// Expected number of intervals of the result (e.g. the input's for an operator that
    /// keeps the topology), to size each chunk's buffers once; 0 = grow as needed.
    std::uint64_t intervalHint = 0;
};

/// A spec for a result shaped like `grid`: its horizontal grid, z_base, materials, property
/// columns (names and units) and whether it has cell flags; threads and hints left default.
StackBuildSpec specLike(const StackGrid& grid);

/// The stacks of one range of cells, stored contiguously. Intervals are pushed bottom to top
/// and canonicalised on push: a zero-thickness interval is dropped, an interval equal in
/// material and properties (samePropertyValue: NaN, no value, equals NaN) to the one below
/// extends it, and unknown intervals at the top of
/// a stack are dropped when the stack ends.
class StackSink {
  public:
    /// A sink for stacks with `propertyCount` property values per interval, on grid `grid`
    /// (used only to name cells in errors).
    StackSink(std::size_t propertyCount, const Grid2D* grid = nullptr);

    /// Start the stack of cell `cell` (cells must come in increasing order within a sink).
    void beginStack(std::uint64_t cell);
    /// Finish the current stack: drops its unknown intervals at the top.
    void endStack();
    /// Append interval <material, top>: it spans from the previous top (0 for the first) to
    /// `top`, metres above z_base; `properties` holds one value per property column (missing
    /// values are 0; empty when there are none). Throws ValueError naming the cell (i, j) and
    /// the position in the built stack for a top that is not finite or is below the previous
    /// one.
    [[gnu::always_inline]] void push(MaterialId material, float top,
                                     std::span<const float> properties = {}) {
        if (!(top >= m_lastTop && top <= std::numeric_limits<float>::max())) throwBadTop(top);
        if (top == m_lastTop) return; // zero thickness: the interval holds no volume
        m_lastTop = top;
        if (m_material.size() > m_stackStart && m_material.back() == material &&
            sameProperties(properties)) {
            m_top.back() = top;
            return;
        }
        m_material.push_back(material);
        m_top.push_back(top);
        for (std::size_t p = 0; p < m_values.size(); ++p)
            m_values[p].push_back(p < properties.size() ? properties[p] : 0.0f);
    }
    /// Set the flag bits (CellFlag) of the current cell.
    void setFlags(std::uint8_t flags) { m_flags.back() = flags; }
    /// Number of intervals pushed so far to the current stack (after canonicalisation).
    std::size_t currentSize() const { return m_material.size() - m_stackStart; }
    /// Top of the current stack so far, metres above z_base (0 if empty).
    float currentTop() const { return m_lastTop; }

    /// Intervals of all stacks of this sink.
    std::size_t intervalCount() const { return m_material.size(); }
    /// Stacks begun in this sink.
    std::size_t stackCount() const { return m_counts.size(); }

  private:
    friend struct StackSinkAccess;
    bool sameProperties(std::span<const float> properties) const {
        for (std::size_t p = 0; p < m_values.size(); ++p)
            if (!samePropertyValue(m_values[p].back(), p < properties.size() ? properties[p] : 0.0f))
                return false;
        return true;
    }
    [[noreturn]] void throwBadTop(float top) const;

    const Grid2D* m_grid;
    std::uint64_t m_cell = 0;
    std::size_t m_stackStart = 0;
    float m_lastTop = 0.0f;
    std::vector<std::uint32_t> m_counts;
    std::vector<std::uint8_t> m_flags;
    std::vector<MaterialId> m_material;
    std::vector<float> m_top;
    std::vector<std::vector<float>> m_values;
};

/// Produces the stack of one cell into a sink; called concurrently for different cells, so
/// it must only read shared data. beginStack/endStack are called by the builder.
using StackProducer = std::function<void(std::uint64_t cell, StackSink& sink)>;

/// Build a grid by running `producer` for every cell, in parallel over chunks of cells. The
/// result is canonical, identical for any thread count, and its material ids are checked
/// against the table (ValueError naming the cell). An exception thrown by a producer is
/// rethrown (the one of the lowest cell). With spec.cellsPerChunk = n > 0 the chunks are
/// exactly [p n, (p + 1) n), and the cells of one chunk are produced in increasing order by
/// one thread, so a producer may keep per-chunk state indexed by cell / n.
StackGrid buildStackGrid(const StackBuildSpec& spec, const StackProducer& producer);

} // namespace strata
