#pragma once
/// @file Transform.hpp
/// @brief Coordinate conversions between the WGS 84 CRSs Strata supports, through GeographicLib
/// (thesis 4.5.2, "geometrical transformation": a non-order-increasing operation, so a
/// conversion followed by its inverse gives back the input to within the bounds below).
///
/// Every conversion passes through one canonical form, WGS 84 geodetic latitude, longitude and
/// ellipsoidal height (Geodetic). Axis order is applied exactly once, at that edge: toGeodetic()
/// reads a point in the CRS's own axis order, fromGeodetic() writes one; nothing downstream
/// guesses an order.
///
/// **Accuracy.** UTM and UPS use GeographicLib::UTMUPS (Krueger series for transverse Mercator,
/// Karney 2011, doi:10.1007/s00190-011-0445-3): about 5 nm in both directions over the
/// extended zones below. Geocentric and local ENU use GeographicLib::Geocentric and
/// LocalCartesian (Vermeille 2002, doi:10.1007/s00190-002-0273-6, as amended by Karney):
/// within 7 nm for points within 5000 km of the ellipsoid surface. Geographic to geographic
/// conversions only reorder and copy numbers and are exact.
///
/// **Domain.** Latitudes must lie in [-90, 90] degrees; any finite longitude is accepted and
/// outputs derived from a projection or Cartesian frame have longitudes in [-180, 180]. UTM
/// codes always use the zone of the code, never the point's standard zone (so EPSG:32631 on a
/// point in Norway's 32V gives zone-31 coordinates), over GeographicLib's extended zone:
/// easting in [0, 1000] km, northing in [-9100, 9600] km (north codes) or [900, 19600] km
/// (south codes), longitude within 60 degrees of the central meridian. A point in the other
/// hemisphere than the code continues across the equator (negative northings in 326xx, above
/// 10000 km in 327xx), as PROJ does. UPS eastings and northings must lie in [1200, 2800] km
/// (north) or [700, 3300] km (south), and the point must be in the code's hemisphere. Outside
/// these limits conversion throws ValueError quoting the point and the zone: beyond them the
/// coordinates would not come back through the inverse.
///
/// **Heights.** EPSG:4326, OGC:CRS84, UTM and UPS are 2D: z is not one of their coordinates,
/// and a conversion copies it unchanged (2D to 2D, z in equals z out, bit for bit). In
/// EPSG:4979, OGC:CRS84h, EPSG:4978 and local ENU frames the height is WGS 84 ellipsoidal;
/// converting a 2D CRS into one of them takes the carried z as ellipsoidal height (metres). No
/// geoid model is applied, so a gravity-related height (NAP, mean sea level) carried that way
/// is off by the geoid undulation (about 40 m in the Netherlands, up to about 100 m elsewhere).
///
/// **NaN.** Conversions never throw for NaN: NaN in any coordinate a conversion reads makes
/// every output coordinate computed from it NaN, so gaps in data survive. 2D CRSs never read
/// z, so a NaN z passes through 2D-to-2D conversions without spoiling x and y; geocentric and
/// ENU read all three, so one NaN gives an all-NaN point. Infinite coordinates are ValueError.

#include "strata/srs/Srs.hpp"

#include <memory>
#include <span>

namespace strata::srs {

/// Three coordinates in a CRS's own axis order and units: (lat, lon, h) for EPSG:4979, (lon,
/// lat) for OGC:CRS84, (E, N) for UTM, (N, E) for EPSG:32661, (X, Y, Z) for EPSG:4978, (E, N,
/// U) for a local frame. For 2D CRSs z is a carried height, copied unchanged.
struct Coord3 {
    double x = 0.0; ///< first axis of the CRS (degrees or metres, see Srs::axes())
    double y = 0.0; ///< second axis of the CRS (degrees or metres)
    double z = 0.0; ///< third axis, or the carried height of a 2D CRS (metres)
    friend bool operator==(const Coord3&, const Coord3&) = default;
};

/// WGS 84 geodetic coordinates, the canonical form every conversion passes through.
struct Geodetic {
    double latDeg = 0.0;  ///< latitude (degrees, [-90, 90])
    double lonDeg = 0.0;  ///< longitude (degrees)
    double heightM = 0.0; ///< height above the ellipsoid (metres), or a 2D CRS's carried z
    friend bool operator==(const Geodetic&, const Geodetic&) = default;
};

/// Reads a point given in `srs`'s axis order into WGS 84 geodetic coordinates. Throws
/// UnsupportedError if `srs` is not convertible, ValueError outside the domain in the file
/// comment. For many points make a Transform instead (it sets up the frame once).
Geodetic toGeodetic(const Srs& srs, const Coord3& p);
/// Writes WGS 84 geodetic coordinates as a point in `srs`'s axis order; throws like
/// toGeodetic().
Coord3 fromGeodetic(const Srs& srs, const Geodetic& g);

/// A conversion from one CRS to another, set up once and applied to any number of points.
/// Immutable: apply() may run concurrently from many threads. Copies share the set-up.
/// Cost per point on one core (Release build): about 60 ns for geographic <-> geocentric or ENU,
/// about 0.5 us when a UTM/UPS projection is involved; the identity costs a copy.
class Transform {
  public:
    /// Sets up the conversion `from` -> `to`. The identity (from == to) is always allowed, even
    /// for CRSs Strata cannot convert, so data already in the target SRS passes untouched.
    /// Otherwise throws UnsupportedError naming the CRS that is not convertible and the
    /// convertible set.
    Transform(const Srs& from, const Srs& to);

    /// The CRS points are read in.
    const Srs& source() const;
    /// The CRS points are written in.
    const Srs& target() const;
    /// Whether source() == target(), so apply() copies.
    bool isIdentity() const;
    /// The conversion target() -> source().
    Transform inverse() const;

    /// Converts one point; throws ValueError outside the domain (see the file comment).
    Coord3 apply(const Coord3& p) const;
    /// Converts points in place; on ValueError (naming the point's index) points before it are
    /// already converted and the rest untouched.
    void apply(std::span<Coord3> points) const;
    /// Converts `in` into `out` (same size, else ValueError); may alias exactly.
    void apply(std::span<const Coord3> in, std::span<Coord3> out) const;

  private:
    struct Impl;
    std::shared_ptr<const Impl> m_impl;
};

/// Converts one point `p` from `from` to `to` (a Transform set up and used once).
Coord3 convert(const Srs& from, const Srs& to, const Coord3& p);

} // namespace strata::srs
