#include "io/gml/GmlCrs.hpp"

#include <charconv>
#include <string_view>

namespace strata::io::gml {

namespace {
/// A CRS we know: its axis labels and units in EPSG axis order.
struct KnownCrs {
    int code;
    int dimension;      // 2 or 3
    bool latitudeFirst; // geographic lat/long order
    const char* labels[3];
    const char* uom; // of the horizontal axes
};

// EPSG axis abbreviations; CIS 1.1 examples spell geographic axes Lat, Long and h.
constexpr KnownCrs kKnown[] = {
    {4326, 2, true, {"Lat", "Long", "h"}, "deg"}, // WGS 84
    {4258, 2, true, {"Lat", "Long", "h"}, "deg"}, // ETRS89
    {4979, 3, true, {"Lat", "Long", "h"}, "deg"}, // WGS 84 3D, ellipsoidal height
    {4937, 3, true, {"Lat", "Long", "h"}, "deg"}, // ETRS89 3D
    {28992, 2, false, {"X", "Y", "H"}, "m"},      // Amersfoort / RD New
    {7415, 3, false, {"X", "Y", "H"}, "m"},       // RD New + NAP height
    {3857, 2, false, {"X", "Y", "H"}, "m"},       // WGS 84 / Pseudo-Mercator
    {27700, 2, false, {"E", "N", "H"}, "m"},      // OSGB 1936 / British National Grid
    {7405, 3, false, {"E", "N", "H"}, "m"},       // British National Grid + ODN height
    {2056, 2, false, {"E", "N", "H"}, "m"},       // CH1903+ / LV95
    {31370, 2, false, {"X", "Y", "H"}, "m"},      // Belge 1972 / Belgian Lambert 72
    {2154, 2, false, {"X", "Y", "H"}, "m"},       // RGF93 / Lambert-93
};

/// ETRS89 / UTM (25828-25838) and WGS 84 / UTM north and south (32601-32660, 32701-32760).
bool isUtm(int code) {
    return (code >= 25828 && code <= 25838) || (code >= 32601 && code <= 32660) ||
           (code >= 32701 && code <= 32760);
}

/// The EPSG code of "EPSG:n", "urn:ogc:def:crs:EPSG::n" or an OGC EPSG URI, or -1.
int epsgCodeOf(std::string_view srs) {
    for (std::string_view prefix : {"EPSG:", "urn:ogc:def:crs:EPSG::", "urn:ogc:def:crs:EPSG:0:",
                                    "http://www.opengis.net/def/crs/EPSG/0/"}) {
        if (srs.substr(0, prefix.size()) != prefix)
            continue;
        auto digits = srs.substr(prefix.size());
        int code = -1;
        auto end = digits.data() + digits.size();
        auto r = std::from_chars(digits.data(), end, code);
        if (r.ec == std::errc() && r.ptr == end && code > 0)
            return code;
    }
    return -1;
}

std::string epsgUri(int code) {
    return "http://www.opengis.net/def/crs/EPSG/0/" + std::to_string(code);
}

std::string compound(const std::string& horizontal) {
    return "http://www.opengis.net/def/crs-compound?1=" + horizontal + "&2=" + kUnspecifiedHeight;
}

CrsAxes projected(std::string uri, const char* e, const char* n, const char* h) {
    return {
        std::move(uri), {e, n, h}, {"m", "m", "m"}, {AxisRole::X, AxisRole::Y, AxisRole::Height}};
}
} // namespace

CrsAxes crsForSrs(const std::string& srs) {
    const int code = epsgCodeOf(srs);
    if (code > 0) {
        for (const auto& k : kKnown) {
            if (k.code != code)
                continue;
            std::string uri = k.dimension == 3 ? epsgUri(code) : compound(epsgUri(code));
            if (!k.latitudeFirst)
                return projected(uri, k.labels[0], k.labels[1], k.labels[2]);
            return {uri,
                    {k.labels[0], k.labels[1], k.labels[2]},
                    {k.uom, k.uom, "m"},
                    {AxisRole::Y, AxisRole::X, AxisRole::Height}};
        }
        if (isUtm(code))
            return projected(compound(epsgUri(code)), "E", "N", "H");
        // Unknown code: most CRSs used for geological models are projected, easting first.
        return projected(compound(epsgUri(code)), "x", "y", "h");
    }
    if (srs.rfind("http://", 0) == 0 || srs.rfind("https://", 0) == 0)
        return projected(srs, "x", "y", "h");
    return projected(kUnspecifiedCrs, "x", "y", "h");
}

} // namespace strata::io::gml
