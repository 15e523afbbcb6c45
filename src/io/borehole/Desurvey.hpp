#pragma once
// Private to io/borehole: straight (or piecewise straight) inclined holes turned into the
// vertical logs the layer-cake model reads, by the tangent method.

#include "strata/field/BoreholeLog.hpp"

#include <map>
#include <optional>
#include <string>
#include <vector>

namespace strata::io::detail {

/// One straight section of a hole, from `fromM` metres along the hole down to the next
/// section (the last runs on to the end of the hole).
struct HoleSection {
    double fromM = 0.0;            ///< depth along the hole where the section starts, metres
    double inclinationDeg = 90.0;  ///< below horizontal, degrees (90 = vertical down)
    std::optional<double> azimuthDeg; ///< clockwise from grid north, degrees; unknown if unset
};

/// Where a hole is at a depth along it: offsets from the collar.
struct HolePoint {
    double dxM = 0.0;       ///< east offset, SRS units (metres)
    double dyM = 0.0;       ///< north offset, SRS units (metres)
    double verticalM = 0.0; ///< true vertical depth below the collar, metres
};

/// The point of a hole `alongM` metres along it; sections sorted by fromM, the first taken
/// from 0 m. An unknown azimuth moves the point down only.
HolePoint pointAlong(const std::vector<HoleSection>& sections, double alongM);

/// Desurvey a hole whose interval depths are measured along it: depths become true vertical
/// depths, each interval's midX/midY the point of its middle, and the hole's x, y the point
/// at half its logged length (where a single position errs least over its intervals).
void desurvey(field::Borehole& hole, const std::vector<HoleSection>& sections);

/// The orientation sections of the inclined holes of a set, by hole id.
using HoleSections = std::map<std::string, std::vector<HoleSection>>;

/// Desurvey every hole of `set` that has sections (sorted by fromM here; holes whose sections
/// are all vertical are left as they are), each with a Desurveyed note.
void desurveyHoles(field::BoreholeSet& set, HoleSections sections);

} // namespace strata::io::detail
