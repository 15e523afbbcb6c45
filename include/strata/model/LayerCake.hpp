#pragma once
/// @file LayerCake.hpp
/// @brief Layer-cake models from borehole logs (thesis 3.3): interpolate each unit's thickness,
/// stack the units down from a top surface, and store the result as canonical SBRT stacks.

#include "strata/core/StackGrid.hpp"
#include "strata/field/BoreholeLog.hpp"
#include "strata/model/ModelWarning.hpp"
#include "strata/model/ScatterInterpolator.hpp"
#include "strata/model/StratColumn.hpp"
#include "strata/model/TopSurface.hpp"

#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace strata::model {

/// What is interpolated for each unit below the top surface.
enum class HorizonMethod {
    /// The unit's thickness (isopach method): each unit from the holes that pass through it,
    /// so shallow holes inform the shallow units; errors of deeper horizons add up over the
    /// units above them.
    Thickness,
    /// The depth of the unit's base below the top (cumulative thickness): each horizon from
    /// the holes that reach it, the same points a per-horizon gridding would use; a unit's
    /// thickness is the difference to the horizon above, clamped to >= 0.
    Depth,
    /// The elevation of the unit's base (what gridding each horizon on its own does, e.g. with
    /// gdal_grid), from the holes that reach it, clamped to the base of the unit above so that
    /// horizons still never cross. Independent of the top surface's error: suits a base
    /// smoother than the ground above it (made ground on a levelled terrace).
    Elevation,
};

/// Lower-case name of a method: "thickness", "depth" or "elevation".
std::string_view horizonMethodName(HorizonMethod method);

/// How to build a layer-cake model.
struct LayerCakeOptions {
    /// Cell size of the grid derived from the boreholes' extent, SRS units (metres), > 0.
    double cellSizeM = 10.0;
    /// Margin around the boreholes' extent, SRS units; default one cell.
    std::optional<double> marginM;
    /// An explicit grid (origin, cell size, nx, ny, SRS) instead of the derived one.
    std::optional<Grid2D> grid;
    /// Base of the model, metres above the datum; default the deepest logged depth.
    std::optional<double> zBaseM;
    /// Interpolation of the thicknesses (or depths, elevations) and of the collar surface. Auto
    /// picks, for each variable top-down, the kind (see autoCandidates) and, for each unit's
    /// base, the method (thickness, depth or elevation, see `method`) whose horizon elevation
    /// has the lowest LOOCV RMSE at the boreholes that know it, given the choices above (the
    /// error crossValidate reports, clamps included; ties to `method`, then to the simpler
    /// kind); a variable no hole passes through (minima only) by its own LOOCV, with `method`.
    /// Costs the LOOCV of all five kinds for the top and of fifteen (kind, method) pairs per
    /// unit, about fifteen extra builds of holes cells. VariableFit::chosen and
    /// VariableFit::method record each choice.
    InterpolatorOptions interpolator;
    /// Interpolate thicknesses (the default), depths below the top or elevations. With Auto this
    /// is only the starting point and tie-breaker: each unit's base uses whichever of the three
    /// predicts its horizon better (see `interpolator`).
    HorizonMethod method = HorizonMethod::Thickness;
    /// Given or inferred stratigraphic column, strict order.
    ColumnOptions column;
    /// Top surface (e.g. a DEM); unset = collar elevations interpolated like the thicknesses.
    /// Where it returns NaN the interpolated collar surface is used.
    SurfaceFunction topSurface;
};

/// One interpolated variable of a model and how it was fitted.
struct VariableFit {
    /// "top", "thickness:CODE", "depth:CODE" or "elevation:CODE"
    std::string variable;
    std::size_t points = 0;             ///< boreholes giving a value
    bool isLowerBound = false;          ///< only holes ending inside the unit: values are minima
    std::optional<Variogram> variogram; ///< kriging only
    /// The kind used: options.interpolator.kind, or what Auto chose (never Auto).
    InterpolatorKind chosen = InterpolatorKind::Idw;
    /// What a unit's variable holds: options.method, or what Auto chose (matches `variable`'s
    /// prefix); options.method for "top".
    HorizonMethod method = HorizonMethod::Thickness;
};

/// A built model, with what the user should know about it.
struct LayerCakeResult {
    StackGrid grid;                         ///< canonical stacks; borehole cells flagged
    StratColumn column;                     ///< the column used, top to bottom
    std::vector<ModelWarning> warnings;     ///< in the order found
    std::vector<VariableFit> fits;          ///< one per interpolated variable, top first
    std::vector<std::string> boreholesUsed; ///< ids of the boreholes in the model, input order
};

/// The grid over the boreholes' extent plus `marginM` on each side, origin snapped down to a
/// multiple of the cell size, SRS of the set; at least 1 x 1. Throws ValueError for an empty
/// set, a non-finite collar, a cell size <= 0, or more than 1e9 cells.
Grid2D gridForBoreholes(const field::BoreholeSet& set, double cellSizeM, double marginM);

/// A warning when `grid` has far more cells than `holes` boreholes justify (over 1e6 cells and
/// over 10 000 cells per hole), giving its size and a cell size (a 1-2-5 step, SRS units) for
/// about 250 000 cells; nothing otherwise.
std::optional<std::string> gridSizeAdvice(const Grid2D& grid, std::size_t holes);

/// Build a layer-cake model.
///
/// Column: options.column, else inferred (see inferColumn). Each hole gives every unit's
/// thickness down to the unit it ends in (see HolePicks). Each unit's thickness (or the depth of
/// its base, see HorizonMethod; with Auto chosen per unit) is interpolated from the holes that
/// pass through it (thickness 0 where the hole shows it absent, so units pinch out); a unit no
/// hole passes through uses the minima of the holes ending in it; the lowest unit fills down to
/// the base. Units are stacked down from the top surface with every thickness clamped to >= 0
/// (a depth or elevation to the base of the unit above) and every horizon to >= z_base, so
/// horizons never cross and every stack is valid by construction. Interpolation runs in
/// coordinates relative to the grid origin and in parallel over cells.
///
/// Exactness: in each borehole's cell the surface is its collar, the thicknesses are its own,
/// and the stack equals its log down to its last interval (gaps as unknown, repeated units as
/// logged), up to float rounding of tops (about 1e-7 relative to the height above z_base); the
/// model continues below. Such cells carry kCellFlagBorehole.
///
/// Same cell: when several boreholes fall in one cell (or, outside an explicit grid, at one
/// position) the deepest log is kept (ties: more intervals, then the first read) and the others
/// are left out of the model with a SameCell warning, never an error.
///
/// Throws ValueError for overlapping intervals (naming the borehole and both depth ranges), a
/// negative or non-finite depth, a non-finite collar, no logged unit at all, an invalid grid,
/// and (strict order) contradictions. Cost: O(cells x units x query) with query O(log n + k)
/// for IDW and O(log n + k^3) for kriging, plus the variogram fits.
LayerCakeResult buildLayerCake(const field::BoreholeSet& set, const LayerCakeOptions& options);

} // namespace strata::model
