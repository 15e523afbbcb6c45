#pragma once
/// @file Congruence.hpp
/// @brief Congruence of two models (thesis 4.5: local and focal operations combine stacks
/// cell by cell, so both operands must share one grid) and the calls that make two models
/// congruent: align onto another grid by whole cells, merge material tables, re-express
/// heights over another z_base.

#include "strata/core/Grid2D.hpp"
#include "strata/core/MaterialTable.hpp"
#include "strata/core/StackGrid.hpp"

#include <span>
#include <string>
#include <string_view>
#include <vector>

namespace strata::algebra {

/// Relative tolerance of grid comparisons: origins and cell sizes agree when they differ by
/// at most this fraction of the cell size.
inline constexpr double kGridToleranceRel = 1e-9;

/// What differs between two grids; congruent when nothing does.
struct GridDifference {
    bool origin = false;   ///< x0 or y0 differ by more than the tolerance
    bool cellSize = false; ///< dx or dy differ by more than the tolerance
    bool counts = false;   ///< nx or ny differ
    bool srs = false;      ///< both SRSs given and not the same CRS
    std::vector<std::string>
        details; ///< one phrase per difference, e.g. "cell size 10 x 10 against 20 x 20"
    /// True if the grids are congruent.
    bool congruent() const { return !origin && !cellSize && !counts && !srs; }
};

/// True if two SRS identifiers name the same CRS, compared through the srs layer (so
/// `EPSG:28992` equals `urn:ogc:def:crs:EPSG::28992`); an empty identifier matches any, and
/// identifiers the srs layer cannot parse match only when spelled the same.
bool sameSrs(std::string_view a, std::string_view b);

/// Compare two grids: origin and cell size within kGridToleranceRel of the cell size, cell
/// counts exactly, SRS by sameSrs.
GridDifference compareGrids(const Grid2D& a, const Grid2D& b);

/// Throw ValueError unless `a` and `b` (named `nameA`, `nameB` in the message) are
/// congruent. The message says what differs and which call would make them match:
/// `generalize(<finer>, factor = N)` when one cell size is an integer multiple N of the other,
/// `align(<nameB>, <nameA>)` when cell sizes match and the origins differ by whole cells.
void requireCongruent(const Grid2D& a, const Grid2D& b, std::string_view nameA,
                      std::string_view nameB);
/// requireCongruent on the grids of two models.
void requireCongruent(const StackGrid& a, const StackGrid& b, std::string_view nameA,
                      std::string_view nameB);

/// Re-index `grid` onto `target` (same cell size and SRS, origin a whole number of cells
/// away): cells of `target` outside `grid` get empty stacks, cells of `grid` outside `target`
/// are cropped. Heights, materials, properties and cell flags are kept; the result has the
/// target's origin and counts (and its SRS when `grid` has none). Throws ValueError when the
/// cell sizes or SRSs differ or the offset is not whole cells (saying by how much).
StackGrid align(const StackGrid& grid, const Grid2D& target);
/// align onto the grid of another model.
StackGrid align(const StackGrid& grid, const StackGrid& target);

/// Two material tables merged: `a`'s ids unchanged, `b`'s materials mapped onto them.
struct MaterialMerge {
    MaterialTable table;           ///< `a`'s materials, then those of `b` not in `a`
    std::vector<MaterialId> remap; ///< merged id of each id of `b` (remap[0] = 0)
};

/// Merge `b`'s table into `a`'s: a material of `b` is the one of `a` (or one appended before
/// it) with the same name and code; the others are appended in `b`'s id order. Throws
/// ValueError past 65535 materials.
MaterialMerge mergeMaterials(const MaterialTable& a, const MaterialTable& b);

/// The model with every interval's material id m replaced by remap[m], over `table`
/// (intervals that become equal merge, keeping the result canonical). Throws ValueError if
/// `remap` does not cover the grid's table or maps to an id not in `table`.
StackGrid remapMaterials(const StackGrid& grid, std::span<const MaterialId> remap,
                         const MaterialTable& table);

/// The same model with its heights re-expressed above `newZBaseM` (metres above datum): a
/// lower base adds an unknown interval below the old base; a higher one cuts the intervals
/// at it (what lay below is dropped). Tops are shifted in double and rounded to float once,
/// so an interval thinner than the float spacing at its new height (about 1.2e-7 of the
/// height above the new base) vanishes. Throws ValueError for a non-finite base.
StackGrid rebase(const StackGrid& grid, double newZBaseM);

} // namespace strata::algebra
