#pragma once
/// @file HolePicks.hpp
/// @brief What one borehole says about the units of a layer-cake column: the thickness of each
/// unit down to the unit it ends in.

#include "strata/field/BoreholeLog.hpp"

#include <cstdint>
#include <string>
#include <vector>

namespace strata::model {

/// Unit thicknesses of one hole in column order.
///
/// Rule (documented for users): a unit's thickness in a hole is the total thickness of all its
/// intervals there, so a unit logged several times (a repeated layer, or one logged out of
/// order) counts once with its total, and the layer-cake model conserves every unit's logged
/// thickness. A gap between two logged intervals (no interval, or an empty or unknown unit) is
/// split at its middle between the units above and below it; a gap at the top goes to the first
/// unit; a gap at the bottom is not counted (the hole's material there is unknown).
/// The hole reaches unit deepestUnit = the lowest unit of the column it logs: units above it
/// have a known thickness (0 if not logged: the unit pinches out there), the hole ends inside
/// that unit so its thickness is only a lower bound, units below are unknown.
struct HolePicks {
    /// Thickness of unit k (column order), metres, for k <= deepestUnit.
    std::vector<double> thicknessM;
    /// Column index of the lowest unit logged; -1 if the hole logs no unit of the column.
    std::int32_t deepestUnit = -1;
    /// Depth of the bottom of the lowest logged interval of a column unit, metres below the
    /// collar: the sum of thicknessM.
    double bottomDepthM = 0.0;

    /// True if the thickness of unit k is known exactly (k < deepestUnit).
    bool isKnown(std::size_t k) const { return std::int64_t(k) < deepestUnit; }
    /// Depth of the base of unit k below the collar, metres (k < deepestUnit).
    double baseDepthM(std::size_t k) const;
};

/// The picks of one hole against a column (units top to bottom). Intervals must not overlap
/// (any order); units not in the column count as gaps. O(intervals log intervals + units).
HolePicks pickHole(const field::Borehole& hole, const std::vector<std::string>& column);

} // namespace strata::model
