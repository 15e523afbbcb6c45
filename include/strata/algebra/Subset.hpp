#pragma once
/// @file Subset.hpp
/// @brief Subset operators of the map algebra (thesis table 4.2, "subset"): a vertical section
/// along a polyline, a horizontal slice at one height, clipping by a box, and horizon surfaces
/// (top, base, thickness of a material) as 2-D rasters.

#include "strata/core/StackGrid.hpp"
#include "strata/field/GridRaster.hpp"

#include <span>
#include <string>
#include <vector>

namespace strata::algebra {

/// Sampling of a section; 0 means "choose" (see section()).
struct SectionOptions {
    double stepM = 0.0; ///< column width along the path, SRS units; 0 = min(dx, dy) / 2
    double dzM = 0.0;   ///< row height, metres; 0 = the finest interval along the path,
                        ///< clamped so the section has 64 to 4096 rows
};

/// Largest number of pixels section() makes (a ValueError beyond, naming step and dz).
inline constexpr std::uint64_t kMaxSectionPixels = std::uint64_t(1) << 28;

/// A vertical cross section along `path` (map coordinates, >= 2 vertices, non-zero length).
/// Columns cover [0, L] of the path length L in equal widths close to options.stepM; column c
/// takes the stack of the cell containing the path point at its centre distance (f_m, thesis
/// 4.4; unknown outside the grid). Rows span [zBase, zBase + highest top along the path] in
/// steps of dz (the last row may reach above); row r holds f_m at height y0 + (r + 1/2) dz, so
/// the raster equals sampling at pixel centres, filled per column by walking the intervals
/// (O(rows + intervals) per column). Throws ValueError for a short, degenerate or non-finite
/// path, a non-positive step or dz, or more than kMaxSectionPixels pixels.
field::MaterialRaster section(const StackGrid& grid, std::span<const field::MapPoint> path,
                              const SectionOptions& options = {});

/// The horizontal slice at world height `heightM` (metres above datum) on the model's grid:
/// f_m at each cell centre. A height exactly at an interval top takes that interval (intervals
/// span (base, top]). Throws ValueError for a non-finite height.
field::MaterialRaster slice(const StackGrid& grid, double heightM);

/// An axis-aligned box in world coordinates: x, y in SRS units, z metres above datum.
struct ClipBox {
    double xmin = 0.0; ///< west edge, SRS units
    double ymin = 0.0; ///< south edge, SRS units
    double zmin = 0.0; ///< bottom, metres above datum
    double xmax = 0.0; ///< east edge, SRS units
    double ymax = 0.0; ///< north edge, SRS units
    double zmax = 0.0; ///< top, metres above datum
};

/// The part of the model inside `box`: the cells whose centres lie in [xmin, xmax] x
/// [ymin, ymax] (a sub-grid of the same cell size), their intervals cut to (zmin, zmax]. The
/// result's zBase is max(zmin, zBase); properties and cell flags are kept. Stacks wholly above
/// or below the box become empty (all unknown). Throws ValueError, quoting the box and the
/// grid extent, when no cell centre is inside the box, and for an inverted or non-finite box:
/// an empty grid is never returned, since no writer or operator has a use for one.
StackGrid clip(const StackGrid& grid, const ClipBox& box);

/// Which horizon of a material surface() maps.
enum class SurfaceKind {
    Top,       ///< highest top of an interval of the material, metres above datum
    Base,      ///< lowest base of an interval of the material, metres above datum
    Thickness, ///< total thickness of the material's intervals in the stack, metres
};

/// The name of a surface kind: "top", "base" or "thickness".
std::string surfaceKindName(SurfaceKind kind);

/// A horizon map of the union of `materials` on the model's grid (ScalarRaster in metres,
/// named "<material names joined by '+'> <kind>"); NaN where no interval of the stack has one
/// of the materials. O(intervals). Throws ValueError for an empty list or an id not in the
/// material table.
field::ScalarRaster surface(const StackGrid& grid, std::span<const MaterialId> materials,
                            SurfaceKind kind);

/// surface() with materials named as resolveMaterial() reads them (names or source codes).
field::ScalarRaster surface(const StackGrid& grid, const std::vector<std::string>& materials,
                            SurfaceKind kind);

} // namespace strata::algebra
