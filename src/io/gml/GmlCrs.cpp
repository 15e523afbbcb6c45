#include "io/gml/GmlCrs.hpp"

#include "strata/srs/Srs.hpp"
#include "strata/util/Error.hpp"

#include <optional>

namespace strata::io::gml {

namespace {
std::string compound(const std::string& horizontal) {
    return "http://www.opengis.net/def/crs-compound?1=" + horizontal + "&2=" + kUnspecifiedHeight;
}

CrsAxes projected(std::string uri, const char* e, const char* n, const char* h) {
    return {
        std::move(uri), {e, n, h}, {"m", "m", "m"}, {AxisRole::X, AxisRole::Y, AxisRole::Height}};
}

/// Which model coordinate an axis of the srs layer's catalogue carries.
AxisRole roleOf(const srs::Axis& a) {
    switch (a.direction) {
    case srs::AxisDirection::East:
    case srs::AxisDirection::GeocentricX: return AxisRole::X;
    case srs::AxisDirection::North:
    case srs::AxisDirection::GeocentricY: return AxisRole::Y;
    case srs::AxisDirection::Up:
    case srs::AxisDirection::GeocentricZ: return AxisRole::Height;
    case srs::AxisDirection::South: break; // polar grid axes: the label says which
    }
    return a.label == "N" ? AxisRole::Y : AxisRole::X;
}
} // namespace

CrsAxes crsForSrs(const std::string& text) {
    std::optional<srs::Srs> s;
    try {
        if (!text.empty()) s = srs::Srs::parse(text);
    } catch (const Error&) {
        // Not an identifier the srs layer reads (WKT, PROJ text, another authority).
    }
    if (!s) {
        if (text.rfind("http://", 0) == 0 || text.rfind("https://", 0) == 0)
            return projected(text, "x", "y", "h");
        return projected(kUnspecifiedCrs, "x", "y", "h");
    }
    const auto axes = s->axes();
    // Unknown code: most CRSs used for geological models are projected, easting first.
    if (axes.empty() || axes.size() > 3) return projected(compound(s->ogcUri()), "x", "y", "h");
    CrsAxes c;
    c.uri = axes.size() == 3 ? s->ogcUri() : compound(s->ogcUri());
    bool geographic = false;
    for (std::size_t a = 0; a < axes.size(); ++a) {
        c.labels[a] = axes[a].label;
        c.uoms[a] = axes[a].unit;
        c.roles[a] = roleOf(axes[a]);
        geographic = geographic || axes[a].unit == "deg";
    }
    if (axes.size() == 2) {
        // Heights above an unnamed datum: ellipsoidal-style "h" beside degrees, "H" beside metres.
        c.labels[2] = geographic ? "h" : "H";
        c.uoms[2] = "m";
        c.roles[2] = AxisRole::Height;
    }
    return c;
}

} // namespace strata::io::gml
