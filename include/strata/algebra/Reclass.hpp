#pragma once
/// @file Reclass.hpp
/// @brief Reclassification (thesis table 4.2/4.3, local unary): every interval's material is
/// mapped to a new one, e.g. binarization into {solid, air}. Computed on intervals, O(n) in the
/// number of intervals, in parallel; the result is canonical (neighbours that map to the same
/// class merge).

#include "strata/core/StackGrid.hpp"

#include <optional>
#include <string>
#include <utility>
#include <vector>

namespace strata::algebra {

/// One rule of a reclassification: source material (name or code, as resolveMaterial reads
/// it, "unknown" for id 0) -> target material name (an existing material or a new one).
using ReclassRule = std::pair<std::string, std::string>;

/// Map materials: an interval whose material is a source of `mapping` takes its target; any
/// other known material keeps its own, or takes `defaultTo` when that is given. Unknown stays
/// unknown unless "unknown" is mapped explicitly (thesis table 4.3: u maps to u); mapping a
/// material to "unknown" clears it. Mapping "unknown" also fills every stack above its last
/// top up to the model's top, so binarization gives air up to the top of the model box: the
/// top of the source voxel grid (nz dz above z_base) for a grid that came from voxels, else
/// the highest top of the grid. Property columns, tops, cell flags and the voxel source
/// are kept (an interval that becomes unknown gets 0 in every property column).
///
/// Result table: unknown, then the materials of the input table, then the new targets (in
/// mapping order, then `defaultTo`), keeping only those some result interval uses; so ids are
/// compact and deterministic, and a material that disappeared is not listed.
///
/// Throws ValueError if a source names no material (with a did-you-mean) or appears twice.
StackGrid reclass(const StackGrid& grid, const std::vector<ReclassRule>& mapping,
                  std::optional<std::string> defaultTo = std::nullopt);

} // namespace strata::algebra
