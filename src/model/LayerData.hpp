#pragma once
// Private: boreholes checked, deduplicated per cell and reduced to the per-variable scattered
// data that buildLayerCake and crossValidate interpolate. Shared so both see the same data.

#include "strata/core/MaterialTable.hpp"
#include "strata/model/HolePicks.hpp"
#include "strata/model/LayerCake.hpp"

#include <algorithm>
#include <map>
#include <optional>
#include <string>
#include <vector>

namespace strata::model::detail {

/// A borehole kept in the model.
struct PreparedHole {
    const field::Borehole* hole = nullptr;
    Point2 rel;                        // collar relative to the grid origin, metres
    std::optional<std::uint64_t> cell; // its cell, if inside the grid
    HolePicks picks;
    double totalDepthM = 0.0; // base of its deepest interval of any unit, metres
};

/// Scattered values of one variable: the holes that give it and their values.
struct VariableData {
    std::string name;                // "top", "thickness:CODE", "depth:CODE", "elevation:CODE"
    std::vector<Point2> points;      // relative to the grid origin
    std::vector<double> values;      // metres (elevation, thickness or depth)
    std::vector<std::uint32_t> hole; // index into PreparedData::holes
    bool isLowerBound = false;
};

struct PreparedData {
    Grid2D grid;
    double zBase = 0.0;
    StratColumn column;
    MaterialTable materials;
    std::vector<MaterialId> unitMaterial;           // column index -> material id
    std::map<std::string, MaterialId> codeMaterial; // every unit code -> material id
    std::vector<PreparedHole> holes;                // kept holes, input order
    std::vector<ModelWarning> warnings;
    std::size_t cakeUnits = 0; // column units down to the lowest one any hole logs
};

/// Check the logs, resolve column, grid, base and the same-cell rule (throws ValueError).
PreparedData prepare(const field::BoreholeSet& set, const LayerCakeOptions& options);

/// Collar elevations of every kept hole.
VariableData topData(const PreparedData& data);

/// Thickness of column unit k (or the depth of its base below the collar, or its elevation):
/// holes that pass
/// through it, or (if none) the minima of the holes ending in it; empty if no hole reaches it.
VariableData horizonData(const PreparedData& data, std::size_t k, HorizonMethod method);

/// The interpolator and formulation of every variable (top, then units 0 .. cakeUnits - 2) and
/// the seconds spent choosing them (LOOCV of each kind and method tried).
struct KindChoice {
    std::vector<InterpolatorKind> kinds;
    std::vector<HorizonMethod> methods; // methods[0] (the top) is options.method
    std::vector<double> seconds;
};

/// options.interpolator.kind and options.method for every variable, or (Auto) the greedy
/// top-down choice of kind and method by each horizon's LOOCV RMSE that crossValidate reports
/// (see CrossValidation.cpp).
KindChoice chooseKinds(const PreparedData& data, const LayerCakeOptions& options);

/// Depth of the base of unit k below the top (at elevation `topM`), metres, from the one above
/// (`aboveM`) and the interpolated thickness, depth or elevation: the one clamping rule of
/// builder and cross-validation.
inline double stepDown(HorizonMethod method, double aboveM, double predictedM, double topM) {
    switch (method) {
    case HorizonMethod::Thickness:
        return aboveM + std::max(0.0, predictedM);
    case HorizonMethod::Depth:
        return std::max(aboveM, predictedM);
    case HorizonMethod::Elevation:
        break;
    }
    return std::max(aboveM, topM - predictedM);
}

} // namespace strata::model::detail
