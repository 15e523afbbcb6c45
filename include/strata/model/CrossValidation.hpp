#pragma once
/// @file CrossValidation.hpp
/// @brief Error against run time of the layer-cake interpolators: leave-one-out
/// cross-validation (LOOCV) of every horizon's elevation at the boreholes.

#include "strata/model/LayerCake.hpp"

#include <limits>
#include <span>
#include <string>
#include <vector>

namespace strata::model {

/// LOOCV error of one horizon under one interpolator.
struct CrossValidationRecord {
    std::string interpolator; ///< a kind's name (see interpolatorName), e.g. "idw" or "auto"
    std::string horizon;      ///< "top" (ground surface) or "base:CODE" (base of unit CODE)
    std::size_t count = 0;    ///< boreholes at which the horizon is known and was predicted
    double rmseM = 0.0;       ///< root mean square error of the elevation, metres
    double maxM = 0.0;        ///< largest absolute error of the elevation, metres
    /// Wall time of this row's own variable (the top surface, or the unit's thickness, depth
    /// or elevation): k-d tree, variogram fit and all folds, seconds. An interpolator's rows sum
    /// to its total (auto's nested LOOCV, a check of the choice, not part of it, is not in it).
    double seconds = 0.0;
    /// The kind that interpolated this horizon's own variable: `interpolator`, or for "auto"
    /// the one it chose (never "auto"); empty = same as `interpolator`.
    std::string chosen;
    /// What the unit's variable holds, "thickness", "depth" or "elevation": options.method, or
    /// for "auto" the one it chose; empty for "top".
    std::string method;
    /// Auto only: the error of this horizon when the choice itself is cross-validated (nested
    /// LOOCV: for each held-out hole every kind and method is chosen again, greedily top-down,
    /// from the other holes alone, which also fit the variograms), so without the optimism of
    /// choosing on the folds; metres. NaN for other kinds and above kNestedMaxHoles holes.
    double nestedRmseM = std::numeric_limits<double>::quiet_NaN();
    /// Auto only: the largest absolute error of the nested LOOCV, metres; NaN as nestedRmseM.
    double nestedMaxM = std::numeric_limits<double>::quiet_NaN();
};

/// Auto runs its whole choice again for each held-out hole to fill nestedRmseM / nestedMaxM:
/// holes x its own cost, so O(holes^2) folds; skipped above this many holes (25 holes and 16
/// units take 0.45 s, 200 holes and 3 units 24 s).
inline constexpr std::size_t kNestedMaxHoles = 50;

/// For each interpolator kind: hold out each borehole in turn, predict the top surface and
/// every unit's thickness (or depth, elevation: options.method) at it from the others, stack
/// them exactly as buildLayerCake does (clamps included), and compare each horizon's predicted
/// elevation with the logged one, at every borehole where that horizon is known (see
/// HolePicks). Uses the same boreholes as buildLayerCake with the same options (same-cell rule
/// applied), one k-d tree per variable (each fold skips the held-out point in the search),
/// folds in parallel. Kriging fits its variogram once on all points, not per fold (standard
/// practice, slightly optimistic). With a top surface callback, "top" compares it with the
/// collars instead (no folds); the callback is called once per borehole, serially. Horizons
/// known at fewer than 2 boreholes get no record. Throws as buildLayerCake does. Cost per
/// kind: O(holes x units x query), about the cost of building a grid of holes cells.
///
/// Auto: the records are those of the kinds and methods buildLayerCake chooses (greedily
/// top-down, for each variable the kind, and for each unit also thickness, depth or elevation,
/// whose horizon gets the lowest LOOCV RMSE given the choices above, see
/// LayerCakeOptions::interpolator), and their seconds include trying all of them. The choice
/// has seen every fold, so these errors are slightly optimistic, as is comparing against the
/// best of several gdal_grid methods per horizon; with a top surface callback the collar
/// interpolation (which only fills its gaps) is chosen by its own LOOCV.
std::vector<CrossValidationRecord> crossValidate(const field::BoreholeSet& set,
                                                 const LayerCakeOptions& options,
                                                 std::span<const InterpolatorKind> kinds);

/// The records as an aligned text table with a header line, one row per record; auto rows name
/// their choice as "auto:kriging" (top) or "auto:kriging/depth" (a unit's base). A column
/// "nested_rmse_m" is added when some record has it ("-" in the others).
std::string formatCrossValidationTable(std::span<const CrossValidationRecord> records);

/// The records as a JSON array of objects {interpolator, horizon, count, rmse_m, max_m,
/// seconds}, plus "chosen" where it differs from the interpolator (auto) and then "method" if
/// set, and "nested_rmse_m" / "nested_max_m" where computed (auto); numbers in shortest
/// round-trip form, one object per line.
std::string formatCrossValidationJson(std::span<const CrossValidationRecord> records);

} // namespace strata::model
