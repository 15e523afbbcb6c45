#pragma once
/// @file ObjectOps.hpp
/// @brief Object identification (thesis table 4.2/4.3): extraction and removal of a material,
/// and labelling of connected geobodies. Computed on intervals, never on voxels.

#include "strata/core/StackGrid.hpp"

#include <cstdint>
#include <optional>
#include <string_view>
#include <vector>

namespace strata::algebra {

/// Keep only material `material` (name or code, as resolveMaterial reads it): every other
/// interval becomes unknown. The result table is {unknown, material} (or only unknown if the
/// material does not occur); tops, properties of the kept intervals, cell flags and voxel
/// source are kept. O(n) in intervals, in parallel. Throws ValueError for an unknown name.
StackGrid extractMaterial(const StackGrid& grid, std::string_view material);

/// Options of removeMaterial().
struct RemoveOptions {
    /// If true, the intervals above a removed one drop down by its thickness (the stack
    /// shortens, as if the layer were dug out and the rest settled); else the removed
    /// intervals become unknown and nothing moves.
    bool collapse = false;
};

/// Remove material `material` (name or code): its intervals become unknown, or with
/// options.collapse are cut out of their stacks. The material leaves the result table (the
/// other ids are compacted in order). Tops stay exact for voxel-aligned models: a collapsed
/// top is computed in double precision as the old top less the thickness removed below it.
/// Throws ValueError for an unknown name or for removing "unknown" itself.
StackGrid removeMaterial(const StackGrid& grid, std::string_view material,
                         const RemoveOptions& options = {});

/// Which neighbouring stacks touch.
enum class Connectivity : std::uint8_t {
    Four = 4,  ///< edge neighbours (i +- 1 or j +- 1)
    Eight = 8, ///< edge and corner neighbours
};

/// Options of labelGeobodies().
struct GeobodyOptions {
    Connectivity connectivity = Connectivity::Four; ///< horizontal adjacency of stacks
    unsigned threads = 0;                           ///< threads, 0 = all cores
};

/// One connected body.
struct Geobody {
    std::uint32_t id = 0;        ///< 1..N, the value of the "body" property
    MaterialId material = 0;     ///< its material
    double volumeM3 = 0.0;       ///< sum of dx dy thickness over its intervals, cubic metres
    std::uint64_t intervals = 0; ///< number of its intervals in the (canonical) output grid
    std::uint64_t cells = 0;     ///< number of stacks it occupies
    double zMinM = 0.0;          ///< lowest bottom, metres above the datum
    double zMaxM = 0.0;          ///< highest top, metres above the datum
    CellIndex firstCell;         ///< cell of its first interval (the one that set its id)
};

/// The labelled stacks and their bodies.
struct GeobodyResult {
    StackGrid grid;              ///< the input with a property column "body" appended
    std::vector<Geobody> bodies; ///< bodies[b - 1] has id b
};

/// Label connected geobodies: two intervals of the same material belong to one body if their
/// stacks are neighbours (options.connectivity) and their vertical ranges overlap openly
/// (a common thickness > 0: touching at one height does not connect), or if they are adjacent
/// in one stack (which canonical form merges away). Only `material` is labelled when given,
/// else every known material (each body then holds one material); unknown never is. Ids are
/// given in order of each body's first interval in cell order then height, so they do not
/// depend on threads. The result is the input with a float column "body" (the id, 0 for
/// intervals not labelled; exact up to 2^24 bodies) appended, replacing any column of that
/// name; a zero-thickness interval (non-canonical input) belongs to no body. Union-find over
/// intervals (path halving, root = lowest interval), near-linear in the number of intervals;
/// neighbour scans in parallel over rows; about 10 bytes per interval of working memory.
/// Throws ValueError for an unknown material name or more than 2^24 bodies.
GeobodyResult labelGeobodies(const StackGrid& grid,
                             std::optional<std::string_view> material = std::nullopt,
                             const GeobodyOptions& options = {});

} // namespace strata::algebra
