#pragma once
/// @file StratColumn.hpp
/// @brief The stratigraphic column of a layer-cake model: its units top to bottom, given or
/// inferred from borehole logs that may contradict each other.

#include "strata/field/BoreholeLog.hpp"
#include "strata/model/ModelWarning.hpp"

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

namespace strata::model {

/// Units of a layer-cake model, top to bottom (unit codes as in LogInterval::unit).
struct StratColumn {
    std::vector<std::string> units; ///< codes, youngest (top) first, unique
    /// Interval pairs of the logs that the order contradicts (see precedenceCounts).
    std::uint64_t contradictions = 0;
    bool isExact = true; ///< true if the order was proven optimal (or was given)
};

/// How to obtain the column.
struct ColumnOptions {
    /// The column top to bottom; if unset it is inferred from the logs.
    std::optional<std::vector<std::string>> units;
    /// Make any contradiction (and any logged unit missing from a given column) an error.
    bool strictOrder = false;
    /// Up to this many units the order is found exactly (dynamic programming over subsets,
    /// O(2^n n^2) time, 2^n x 8 bytes: 16 units take about 6 ms); beyond, a heuristic.
    /// Values above 20 are treated as 20.
    std::uint32_t exactUnitLimit = 16;
};

/// Pairwise precedence counts between units: counts[a][b] is the number of pairs of runs in
/// the same hole with a run of unit a above a run of unit b (a run = consecutive intervals of
/// one unit, merged; unknown and empty-unit intervals are skipped).
struct PrecedenceCounts {
    std::vector<std::string> units;                 ///< index -> code, sorted by code
    std::vector<std::vector<std::uint64_t>> counts; ///< counts[a][b], a above b
};

/// Count precedences over all holes: O(sum over holes of runs^2).
PrecedenceCounts precedenceCounts(const field::BoreholeSet& set);

/// Number of run pairs that the order `units` contradicts.
std::uint64_t orderCost(const PrecedenceCounts& counts, const std::vector<std::string>& units);

/// The column: the given one, or the order that contradicts the fewest run pairs of the logs
/// (a weighted linear-ordering / feedback-arc-set problem). Up to exactUnitLimit units it is
/// exact; ties go to the order closest to the units' mean elevations (top first). Beyond, it
/// starts from the mean-elevation order and moves single units to their best position until
/// no move helps (a local optimum: usually within a few per cent of the optimum, O(n^2) per
/// pass). Appends one OrderContradiction warning per borehole that logs two units in the
/// opposite order (naming it, its source and the units) and one UnitNotInColumn warning per
/// borehole logging a unit a given column lacks. Throws ValueError instead if strictOrder, and
/// for a given column with a repeated or empty code.
StratColumn inferColumn(const field::BoreholeSet& set, const ColumnOptions& options,
                        std::vector<ModelWarning>& warnings);

} // namespace strata::model
