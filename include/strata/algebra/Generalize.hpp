#pragma once
/// @file Generalize.hpp
/// @brief Generalization (level of detail, thesis 4.5.2 and table 4.2): a coarser grid whose
/// cells each cover a block of factorX x factorY input cells, computed on intervals.
///
/// **Materials (rule majority).** At every height the output stack takes the material that
/// covers the largest share of its block's cells at that height; unknown counts as a material,
/// and a tie goes to the known material with the smallest id (unknown wins only alone).
///
/// **Properties (rule thickness, the thesis' weighted sum).** Each output interval holds, per
/// property column, the thickness-weighted mean of the values of the input pieces that make it
/// up: the parts of the block's intervals that lie in the output interval's height range and
/// have its material (all block cells have the same area, so thickness weights are volume
/// weights).
///
/// **Cell flags.** A flag bit is set on an output cell when every input cell of its block has
/// it: a block made only of borehole stacks stays a borehole cell, a mixture does not.
///
/// **Ragged edges.** When nx (ny) is not a multiple of factorX (factorY) the last output column
/// (row) covers the remaining input cells only: its majority is taken over those cells, and the
/// output grid (cells of factorX dx by factorY dy) reaches past the input's east (north) edge
/// by less than one output cell. A factor larger than the grid gives one output column (row).
///
/// **Method and cost.** Per output cell, a sweep over the union of the block's tops (so no
/// height is quantised: every output top is an input top) keeps per-material counts and
/// property sums up to date as each input interval ends; O(n log n) for the n intervals of a
/// block, parallel over output cells, deterministic for any thread count. Factor 1 x 1 returns
/// the input unchanged.

#include "strata/core/StackGrid.hpp"

#include <cstdint>

namespace strata::algebra {

/// Parameters of a level-of-detail generalization.
struct LodSpec {
    std::uint32_t factorX = 2; ///< input columns per output column, >= 1
    std::uint32_t factorY = 2; ///< input rows per output row, >= 1
    unsigned threads = 0;      ///< threads, 0 = all cores
};

/// A generalised model and its error against the input.
struct LodResult {
    StackGrid grid; ///< the generalised model (canonical)
    /// Volume where the generalised model's material differs from the input's, over the
    /// input's extent (cubic metres for a metric SRS: SRS units squared times metres).
    double misclassifiedVolumeM3 = 0.0;
    /// Volume of the input with a known material (same units as misclassifiedVolumeM3).
    double knownVolumeM3 = 0.0;
    /// misclassifiedVolumeM3 / knownVolumeM3, 0 when the input holds no known volume.
    double misclassifiedShare() const {
        return knownVolumeM3 > 0.0 ? misclassifiedVolumeM3 / knownVolumeM3 : 0.0;
    }
};

/// Generalise `input` by the factors of `spec` (see the file comment for the rules). Throws
/// ValueError for a factor of 0.
LodResult generalize(const StackGrid& input, const LodSpec& spec);

} // namespace strata::algebra
