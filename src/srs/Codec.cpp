#include "Codec_detail.hpp"

#include "Format_detail.hpp"
#include "RdNew_detail.hpp"
#include "strata/util/Error.hpp"

#include <GeographicLib/Geocentric.hpp>
#include <GeographicLib/UTMUPS.hpp>

#include <cmath>
#include <limits>

namespace strata::srs::detail {
namespace {

using GeographicLib::UTMUPS;

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

std::string pointText(double a, double b, double c) {
    return "(" + formatNumber(a) + ", " + formatNumber(b) + ", " + formatNumber(c) + ")";
}

bool anyNaN(double a, double b, double c) {
    return std::isnan(a) || std::isnan(b) || std::isnan(c);
}

// Infinity is never data, unlike NaN (a gap), so it is refused with the point quoted.
void requireNotInfinite(double a, double b, double c, const std::string& id) {
    if (std::isinf(a) || std::isinf(b) || std::isinf(c)) {
        throw ValueError("point " + pointText(a, b, c) + " in " + id +
                         " has an infinite coordinate");
    }
}

// Latitude and longitude as a 2D or 3D geographic CRS (or a geodetic point) must hold them;
// NaN is a gap and passes.
void requireGeographic(double latDeg, double lonDeg, const std::string& id) {
    if (std::isinf(lonDeg)) {
        throw ValueError("longitude " + formatNumber(lonDeg) + " deg in " + id + " is not finite");
    }
    if (std::fabs(latDeg) > 90.0) {
        throw ValueError("latitude " + formatNumber(latDeg) + " deg in " + id +
                         " not in [-90, 90] deg");
    }
}

Geodetic geographic(double latDeg, double lonDeg, double heightM, const std::string& id) {
    requireGeographic(latDeg, lonDeg, id);
    if (std::isnan(latDeg) || std::isnan(lonDeg)) {
        return {kNaN, kNaN, heightM};
    }
    return {latDeg, lonDeg, heightM};
}

} // namespace

void throwNotConvertible(const Srs& srs, std::string_view context) {
    std::string who = srs.shortId();
    if (srs.name() != who) {
        who += " (" + srs.name() + ")";
    }
    throw UnsupportedError("cannot " + std::string(context) + ": " + who +
                           " is not convertible; Strata converts only between " +
                           convertibleSrsList() +
                           ". Reproject the data beforehand (e.g. with PROJ's cs2cs or GDAL's "
                           "ogr2ogr/gdalwarp), or keep it in its own SRS");
}

Codec::Codec(const Srs& srs)
    : m_method(Method::None), m_zone(0), m_north(true), m_name(srs.name()), m_id(srs.shortId()) {
    const CrsEntry* e = SrsAccess::entry(srs);
    if (e == nullptr || e->method == Method::None) {
        throwNotConvertible(srs, "convert coordinates in " + srs.shortId());
    }
    m_method = e->method;
    m_zone = e->zone;
    m_north = e->north;
    if (m_method == Method::LocalEnu) {
        LocalFrame f = *srs.localFrame();
        m_enu.emplace(f.latDeg, f.lonDeg, f.heightM);
    }
}

std::string Codec::describe() const { return m_name + " (" + m_id + ")"; }

std::string Codec::limits() const {
    if (m_zone != UTMUPS::UPS) {
        return m_north ? "easting [0, 1000] km, northing [-9100, 9600] km"
                       : "easting [0, 1000] km, northing [900, 19600] km";
    }
    return m_north ? "easting and northing [1200, 2800] km" : "easting and northing [700, 3300] km";
}

Geodetic Codec::toGeodetic(const Coord3& p) const {
    switch (m_method) {
    case Method::LatLon:
        return geographic(p.x, p.y, p.z, m_id);
    case Method::LonLat:
        return geographic(p.y, p.x, p.z, m_id);
    case Method::Utm:
    case Method::UpsEastingFirst:
        return projectedToGeodetic(p.x, p.y, p.z);
    case Method::UpsNorthingFirst:
        return projectedToGeodetic(p.y, p.x, p.z);
    case Method::Geocentric:
    case Method::LocalEnu: {
        requireNotInfinite(p.x, p.y, p.z, m_id);
        if (anyNaN(p.x, p.y, p.z)) {
            return {kNaN, kNaN, kNaN};
        }
        Geodetic g;
        if (m_method == Method::Geocentric) {
            GeographicLib::Geocentric::WGS84().Reverse(p.x, p.y, p.z, g.latDeg, g.lonDeg,
                                                       g.heightM);
        } else {
            m_enu->Reverse(p.x, p.y, p.z, g.latDeg, g.lonDeg, g.heightM);
        }
        return g;
    }
    case Method::RdNew: {
        requireNotInfinite(p.x, p.y, p.z, m_id);
        if (std::isnan(p.x) || std::isnan(p.y)) {
            return {kNaN, kNaN, p.z};
        }
        const LatLonDeg a = rdToAmersfoort(p.x, p.y);
        if (!std::isfinite(a.latDeg) || !std::isfinite(a.lonDeg) || !nearRdOrigin(a)) {
            throw ValueError("x " + formatNumber(p.x) + " m, y " + formatNumber(p.y) +
                             " m in " + describe() +
                             " is more than 90 degrees from its origin (Amersfoort)");
        }
        const LatLonDeg w = amersfoortToWgs84(a);
        return {w.latDeg, w.lonDeg, p.z}; // a NAP height stays a NAP height
    }
    case Method::None:
        break;
    }
    throw UnsupportedError("internal: no conversion method for " + m_id);
}

Coord3 Codec::fromGeodetic(const Geodetic& g) const {
    switch (m_method) {
    case Method::LatLon:
    case Method::LonLat: {
        Geodetic c = geographic(g.latDeg, g.lonDeg, g.heightM, "WGS 84 geodetic coordinates");
        return m_method == Method::LatLon ? Coord3{c.latDeg, c.lonDeg, c.heightM}
                                          : Coord3{c.lonDeg, c.latDeg, c.heightM};
    }
    case Method::Utm:
    case Method::UpsEastingFirst:
    case Method::UpsNorthingFirst:
        return geodeticToProjected(g);
    case Method::Geocentric:
    case Method::LocalEnu: {
        requireGeographic(g.latDeg, g.lonDeg, "WGS 84 geodetic coordinates");
        requireNotInfinite(g.latDeg, g.lonDeg, g.heightM, "WGS 84 geodetic coordinates");
        if (anyNaN(g.latDeg, g.lonDeg, g.heightM)) {
            return {kNaN, kNaN, kNaN};
        }
        Coord3 p;
        if (m_method == Method::Geocentric) {
            GeographicLib::Geocentric::WGS84().Forward(g.latDeg, g.lonDeg, g.heightM, p.x, p.y,
                                                       p.z);
        } else {
            m_enu->Forward(g.latDeg, g.lonDeg, g.heightM, p.x, p.y, p.z);
        }
        return p;
    }
    case Method::RdNew: {
        requireGeographic(g.latDeg, g.lonDeg, "WGS 84 geodetic coordinates");
        if (std::isnan(g.latDeg) || std::isnan(g.lonDeg)) {
            return {kNaN, kNaN, g.heightM};
        }
        if (!nearRdOrigin({g.latDeg, g.lonDeg})) {
            throw ValueError("point (lat " + formatNumber(g.latDeg) + " deg, lon " +
                             formatNumber(g.lonDeg) + " deg) is more than 90 degrees from the "
                             "origin of " + describe() + " (Amersfoort)");
        }
        double x = 0.0, y = 0.0;
        amersfoortToRd(wgs84ToAmersfoort({g.latDeg, g.lonDeg}), x, y);
        return {x, y, g.heightM};
    }
    case Method::None:
        break;
    }
    throw UnsupportedError("internal: no conversion method for " + m_id);
}

Geodetic Codec::projectedToGeodetic(double eastingM, double northingM, double z) const {
    if (std::isnan(eastingM) || std::isnan(northingM)) {
        return {kNaN, kNaN, z};
    }
    Geodetic g{0.0, 0.0, z};
    try {
        UTMUPS::Reverse(m_zone, m_north, eastingM, northingM, g.latDeg, g.lonDeg);
    } catch (const GeographicLib::GeographicErr& e) {
        throw ValueError("easting " + formatNumber(eastingM) + " m, northing " +
                         formatNumber(northingM) + " m is outside the extended zone of " +
                         describe() + " (" + limits() + "): " + e.what());
    }
    return g;
}

Coord3 Codec::geodeticToProjected(const Geodetic& g) const {
    requireGeographic(g.latDeg, g.lonDeg, "WGS 84 geodetic coordinates");
    const auto order = [&](double e, double n) {
        return m_method == Method::UpsNorthingFirst ? Coord3{n, e, g.heightM}
                                                    : Coord3{e, n, g.heightM};
    };
    if (std::isnan(g.latDeg) || std::isnan(g.lonDeg)) {
        return order(kNaN, kNaN);
    }
    const std::string where =
        "point (lat " + formatNumber(g.latDeg) + " deg, lon " + formatNumber(g.lonDeg) + " deg)";
    if (m_zone == UTMUPS::UPS && (g.latDeg >= 0.0) != m_north) {
        // GeographicLib would silently project from the other pole.
        throw ValueError(where + " is in the " + (m_north ? "southern" : "northern") +
                         " hemisphere; " + describe() + " covers only the " +
                         (m_north ? "north" : "south") + " polar cap");
    }
    int zone = 0;
    bool northp = true;
    double e = 0.0;
    double n = 0.0;
    try {
        // The zone of the code, never the standard zone; longitude reduced to GeographicLib's
        // accepted range [-540, 540).
        UTMUPS::Forward(g.latDeg, std::remainder(g.lonDeg, 360.0), zone, northp, e, n, m_zone);
    } catch (const GeographicLib::GeographicErr& err) {
        throw ValueError(where + " is too far outside " + describe() +
                         " for GeographicLib's extended zone (" + limits() + "): " + err.what());
    }
    if (northp != m_north) {
        // Continue the northing across the equator in the code's hemisphere; the extended
        // northing limits of both hemispheres map onto each other under this shift.
        n += (m_north ? -1.0 : 1.0) * UTMUPS::UTMShift();
    }
    return order(e, n);
}

} // namespace strata::srs::detail
