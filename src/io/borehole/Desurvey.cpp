#include "io/borehole/Desurvey.hpp"

#include "strata/util/Text.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace strata::io::detail {

namespace {
constexpr double kRadPerDeg = std::numbers::pi / 180.0;

/// Offset of `lengthM` metres along one straight section.
HolePoint step(const HoleSection& s, double lengthM) {
    const double incl = s.inclinationDeg * kRadPerDeg;
    const double horizontal = lengthM * std::cos(incl);
    HolePoint p;
    p.verticalM = lengthM * std::sin(incl);
    if (s.azimuthDeg) {
        const double az = *s.azimuthDeg * kRadPerDeg;
        p.dxM = horizontal * std::sin(az);
        p.dyM = horizontal * std::cos(az);
    }
    return p;
}
} // namespace

HolePoint pointAlong(const std::vector<HoleSection>& sections, double alongM) {
    HolePoint at;
    if (sections.empty()) {
        at.verticalM = alongM;
        return at;
    }
    for (std::size_t k = 0; k < sections.size(); ++k) {
        const double from = k == 0 ? 0.0 : sections[k].fromM;
        const double to = k + 1 < sections.size() ? sections[k + 1].fromM : INFINITY;
        if (alongM <= from)
            break;
        const auto d = step(sections[k], std::min(alongM, to) - from);
        at.dxM += d.dxM, at.dyM += d.dyM, at.verticalM += d.verticalM;
    }
    return at;
}

void desurvey(field::Borehole& hole, const std::vector<HoleSection>& sections) {
    double deepest = 0.0;
    for (const auto& v : hole.intervals)
        deepest = std::max(deepest, v.baseDepthM);
    for (auto& v : hole.intervals) {
        const auto mid = pointAlong(sections, 0.5 * (v.topDepthM + v.baseDepthM));
        v.midX = hole.x + mid.dxM;
        v.midY = hole.y + mid.dyM;
        v.topDepthM = pointAlong(sections, v.topDepthM).verticalM;
        v.baseDepthM = pointAlong(sections, v.baseDepthM).verticalM;
    }
    const auto centre = pointAlong(sections, 0.5 * deepest);
    hole.x += centre.dxM;
    hole.y += centre.dyM;
}

void desurveyHoles(field::BoreholeSet& set, HoleSections sections) {
    for (auto& hole : set.holes) {
        auto o = sections.find(hole.id);
        if (o == sections.end())
            continue;
        auto& list = o->second;
        std::stable_sort(list.begin(), list.end(),
                         [](const auto& a, const auto& b) { return a.fromM < b.fromM; });
        if (std::all_of(list.begin(), list.end(),
                        [](const HoleSection& s) { return s.inclinationDeg == 90.0; }))
            continue;
        const auto& first = *std::find_if(list.begin(), list.end(), [](const HoleSection& s) {
            return s.inclinationDeg != 90.0;
        });
        std::string what = shortestDecimal(first.inclinationDeg) + " degrees below horizontal";
        what += first.azimuthDeg ? ", azimuth " + shortestDecimal(*first.azimuthDeg) + " degrees"
                                 : std::string(", azimuth unknown: moved down only");
        if (list.size() > 1)
            what += ", " + std::to_string(list.size()) + " sections";
        desurvey(hole, list);
        set.notes.push_back({field::ReadNoteKind::Desurveyed, hole.id, hole.source,
                             "borehole '" + hole.id + "' is inclined (" + what +
                                 "): desurveyed to true vertical depths, placed at half its "
                                 "logged length"});
    }
}

} // namespace strata::io::detail
