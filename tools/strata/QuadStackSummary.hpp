#pragma once
// What `strata info` and `strata quadstack build` report about a QuadStack: the memory
// breakdown of thesis table 7.7 and bits per voxel as table 7.8.

#include "strata/quadstack/QuadStack.hpp"

#include <nlohmann/json.hpp>

#include <iosfwd>

namespace strata::cli {

/// The QuadStack's structure and memory: nodes, leaves, depth, entries, heightfields, bytes
/// of tree + attributes, heightfields and min-max mipmaps (the RayBounds direct rendering
/// builds), and their share of the total.
nlohmann::ordered_json quadStackSummary(const quadstack::QuadStack& qs);

/// Bits per voxel of `bytes` against the model's dense voxel count (the source voxels when it
/// came from voxels, else nothing: JSON null).
nlohmann::ordered_json bitsPerVoxel(std::uint64_t bytes, std::uint64_t cells,
                                    const std::optional<VoxelSource>& source);

/// The summary as the indented lines `strata info` prints.
void printQuadStackSummary(const nlohmann::ordered_json& summary, std::ostream& out);

} // namespace strata::cli
