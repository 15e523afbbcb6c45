#pragma once
// Internal: rebuild a grid with new per-interval materials and a compacted material table,
// shared by reclass, classifyProperty, extractMaterial and removeMaterial.

#include "strata/core/StackGrid.hpp"

#include <cstdint>
#include <functional>
#include <optional>
#include <span>
#include <string_view>

namespace strata::algebra::detail {

/// The material interval `interval` (global index) of the source grid takes, as an id of the
/// extended table.
using IntervalMaterial = std::function<MaterialId(std::uint64_t interval)>;

/// Rebuild `grid` with the same tops, the materials `materialOf` gives (ids of `extended`),
/// the property columns `keepColumns` (indices into grid.properties(); an interval that
/// becomes unknown gets 0 in every column, as unknown holds no data), the cell flags and the
/// voxel source. The result's table is unknown followed by the materials of `extended` that
/// some result interval uses, in their `extended` id order (so ids are compact and the order
/// does not depend on the data's layout). With `fill`, every stack that ends below
/// fill->top gets one more interval of material fill->material (an id of `extended`) up to it.
struct Fill {
    MaterialId material = 0; ///< id in the extended table
    float top = 0.0f;        ///< metres above z_base
};
StackGrid buildRelabelled(const StackGrid& grid, const MaterialTable& extended,
                          std::span<const std::size_t> keepColumns,
                          const IntervalMaterial& materialOf,
                          std::optional<Fill> fill = std::nullopt);

/// buildRelabelled where the new material depends on the old one only: `byMaterial[m]` is
/// the id in `extended` that material m of the grid becomes (one entry per grid material).
/// A table lookup instead of a call per interval: the operators it serves are bound by it.
StackGrid buildRelabelled(const StackGrid& grid, const MaterialTable& extended,
                          std::span<const std::size_t> keepColumns,
                          std::span<const MaterialId> byMaterial,
                          std::optional<Fill> fill = std::nullopt);

/// Index of the property column called `name`; throws ValueError naming the columns (and the
/// nearest name) if there is none. `operation` names the caller in the message.
std::size_t propertyIndex(const StackGrid& grid, std::string_view name, std::string_view operation);

} // namespace strata::algebra::detail
