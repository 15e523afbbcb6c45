#pragma once
/// @file Overlay.hpp
/// @brief Overlay (thesis table 4.2/4.3, local n-ary): congruent fields combined piece by
/// piece by a rule over their materials and properties, e.g. thesis equation 4.3 (water wins
/// over ground). Each cell's stacks are split at the union of their boundaries (the thesis'
/// splitting operation), the rule is applied per piece, and the result is merged back to
/// canonical form. Cost O(sum of the inputs' intervals) per cell, in parallel over cells.

#include "strata/core/StackGrid.hpp"

#include <functional>
#include <span>

namespace strata::algebra {

/// One piece of a split cell, as the rule sees it: the inputs are constant over it.
struct OverlayPiece {
    CellIndex cell;                       ///< column and row of the cell
    double bottomM = 0.0;                 ///< bottom of the piece, metres above the datum
    double topM = 0.0;                    ///< top of the piece, metres above the datum
    std::span<const MaterialId> material; ///< material of each input over the piece
    /// Property values of each input over the piece, in that input's properties() order;
    /// empty for an input with no interval there (below its base or above its last top).
    std::span<const std::span<const float>> properties;
};

/// The rule: the result material of a piece, an id of the result table. Called concurrently
/// for different cells, so it must only read shared data; the piece's spans are valid only
/// during the call.
using OverlayRule = std::function<MaterialId(const OverlayPiece&)>;

/// Options of overlay().
struct OverlayOptions {
    /// Boundaries of different inputs closer than this (metres) are snapped together, to the
    /// lowest of them, so a piece thinner than this appears only where some input has an
    /// interval thinner than this. Boundaries of one input are never snapped to each other, so
    /// its own hair-thin intervals survive. 1e-4 m: above the float spacing of heights up to
    /// 1 km above z_base (6e-5 m at 1 km), so two inputs' copies of one surface, rounded in
    /// different z_base frames, meet; and far below any geological thickness. 0 snaps only
    /// equal heights.
    double sliverM = 1e-4;
    unsigned threads = 0; ///< threads, 0 = all cores
    /// The rule's result depends on the pieces' materials only (not on the cell, the heights
    /// or the properties), as for a rule over material names: two inputs are then combined
    /// with the rule called once per pair of materials met (per thread) and no properties
    /// gathered, instead of a call per piece.
    bool ruleReadsMaterialsOnly = false;
    /// The result carries every input's property columns: over each piece, the value of the
    /// input's interval there, NaN (no value) where the input has none (below its base or
    /// above its last top). A column keeps its name unless another input has a column of the
    /// same name; then each is named after its operand: "a.density", "b.density". Pieces that
    /// differ only in these values stay apart.
    bool keepProperties = false;
    /// Use the n-input sweep even for two inputs (the two-input walk gives the same result
    /// faster; this exists so tests can compare the two).
    bool generalSweep = false;
};

/// Combine congruent grids: the result has the grid of inputs[0], z_base the lowest of the
/// inputs' (heights are compared in double-precision world heights, so inputs may have
/// different z_base), the materials `resultTable`, no cell flags, and no property columns
/// unless options.keepProperties.
/// Throws ValueError if there are no inputs, the grids are not congruent (same nx, ny, x0,
/// y0, dx, dy; the message names the first difference), sliverM is negative or not finite,
/// or the rule returns an id not in `resultTable`; an exception from the rule is rethrown.
StackGrid overlay(std::span<const StackGrid* const> inputs, MaterialTable resultTable,
                  const OverlayRule& rule, const OverlayOptions& options = {});

} // namespace strata::algebra
