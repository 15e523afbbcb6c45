#pragma once
/// @file Srs.hpp
/// @brief Spatial reference system identifiers: parsing the forms users write, writing the OGC
/// URI that GML needs, and the axis order, labels and units of every CRS Strata knows.
///
/// Identifier forms read by Srs::parse (authority and prefixes case-insensitive, surrounding
/// blanks ignored):
/// - short: `EPSG:4326`, `OGC:CRS84`, `OGC:CRS84h` (and WMS's `CRS:84`);
/// - OGC URN, version optional: `urn:ogc:def:crs:EPSG::4326`, `urn:ogc:def:crs:EPSG:9.9.1:4326`,
///   `urn:ogc:def:crs:OGC:1.3:CRS84` (also the legacy `urn:x-ogc:` and
///   `urn:ogc:def:crs:EPSG:4326`);
/// - OGC http or https URI, any version: `http://www.opengis.net/def/crs/EPSG/0/4326`,
///   `https://www.opengis.net/def/crs/OGC/1.3/CRS84`;
/// - a local east-north-up frame, Strata's own form: `ENU:<lat>,<lon>[,<h>]`, e.g.
///   `ENU:52.1,4.3,-40`: origin latitude (degrees), longitude (degrees) and ellipsoidal height
///   (metres, default 0).
///
/// Axis labels (the tokens of CIS/GML `axisLabels`): the EPSG axis abbreviations (`E N`,
/// `X Y Z`, `X Y H` for RD New + NAP), except that geographic CRSs use the labels of the
/// CIS 1.1 examples, `Lat Long` and `Lat Long h` (EPSG abbreviates longitude `Lon`); a local
/// ENU frame uses `E N U`. UPS EPSG:32661 and 32761 are `N E`: EPSG defines them northing first
/// (their easting-first twins are EPSG:5041 and 5042). Units are the GML `uomLabels` tokens
/// `deg` and `m`.

#include <cstdint>
#include <optional>
#include <span>
#include <string>
#include <string_view>

namespace strata::srs {

namespace detail {
struct CrsEntry;
struct SrsAccess;
} // namespace detail

/// Which way a coordinate axis points.
enum class AxisDirection : std::uint8_t {
    North,       ///< geodetic north, or grid north of a projection
    East,        ///< geodetic east, or grid east of a projection
    South,       ///< towards the south (UPS grid axes, along a given meridian)
    Up,          ///< up, along the ellipsoid normal or the gravity vector
    GeocentricX, ///< geocentric X: from the Earth's centre through lat 0, lon 0
    GeocentricY, ///< geocentric Y: from the Earth's centre through lat 0, lon 90 E
    GeocentricZ, ///< geocentric Z: from the Earth's centre through the north pole
};

/// One axis of a CRS, as CIS/GML and EPSG describe it.
struct Axis {
    std::string label;         ///< CIS/GML axisLabels token, e.g. "Lat", "E", "X"
    std::string abbreviation;  ///< EPSG axis abbreviation, e.g. "Lat", "Lon", "E", "H"
    std::string unit;          ///< GML uomLabels token: "deg" (degrees) or "m" (metres)
    AxisDirection direction{}; ///< where the axis points
    /// Meridian the axis runs along (degrees east), for polar grid axes (UPS) only.
    std::optional<double> meridianDeg;
    friend bool operator==(const Axis&, const Axis&) = default;
};

/// What kind of coordinate reference system an Srs is.
enum class SrsKind : std::uint8_t {
    Unknown,      ///< an identifier Strata carries but knows nothing about
    Geographic2D, ///< latitude and longitude on an ellipsoid (e.g. EPSG:4326)
    Geographic3D, ///< latitude, longitude and ellipsoidal height (e.g. EPSG:4979)
    Geocentric,   ///< Earth-centred Cartesian X, Y, Z (e.g. EPSG:4978)
    Projected,    ///< easting and northing of a map projection (e.g. UTM)
    Vertical,     ///< a height alone (e.g. EPSG:5709 NAP height)
    Compound,     ///< a horizontal CRS plus a vertical CRS (e.g. EPSG:7415)
    Local,        ///< a local east-north-up engineering frame around an origin
};

/// Origin of a local east-north-up frame on WGS 84 (GeographicLib::LocalCartesian): x points
/// east, y north, z up along the ellipsoid normal at the origin, all in metres.
struct LocalFrame {
    double latDeg = 0.0;  ///< origin latitude, WGS 84 (degrees, in [-90, 90])
    double lonDeg = 0.0;  ///< origin longitude, WGS 84 (degrees, in [-180, 180])
    double heightM = 0.0; ///< origin height above the WGS 84 ellipsoid (metres)
    friend bool operator==(const LocalFrame&, const LocalFrame&) = default;
};

/// A spatial reference system identifier, a small value type. Every well-formed EPSG code is
/// accepted and carried through untouched; what Strata knows about it (name, axes, kind) comes
/// from a built-in table, and isConvertible() says whether Transform can convert it.
class Srs {
  public:
    // No default constructor: a silently assumed CRS is the bug this layer exists to prevent.

    /// Parses any identifier form listed in the file comment. Throws ValueError quoting the
    /// text and the accepted forms when it is malformed (e.g. `EPSG:abc`, `EPSG:`, an ENU
    /// origin off the globe), UnsupportedError for a well-formed identifier of another
    /// authority (e.g. `ESRI:102100`) or an OGC code other than CRS84 and CRS84h.
    static Srs parse(std::string_view text);
    /// The CRS with EPSG code `code` (> 0); throws ValueError for code <= 0.
    static Srs epsg(int code);
    /// OGC:CRS84, WGS 84 geographic 2D in longitude, latitude order.
    static Srs crs84();
    /// OGC:CRS84h, WGS 84 geographic 3D in longitude, latitude, ellipsoidal height order.
    static Srs crs84h();
    /// WGS 84 / UTM zone `zone` (1-60), north or south: EPSG:326zz or 327zz.
    static Srs utm(int zone, bool north);
    /// The UTM zone GeographicLib's standard rules pick for a point (with the Norway 32V and
    /// Svalbard 31X-37X exceptions), or UPS North/South (EPSG:32661/32761) beyond 84 N / 80 S;
    /// latitude (degrees, [-90, 90]), longitude (degrees, any finite value). Throws ValueError
    /// for NaN, an out-of-range latitude or an infinite longitude.
    static Srs utmForPoint(double latDeg, double lonDeg);
    /// A local east-north-up frame around `origin`; throws ValueError for an origin off the
    /// globe (latitude outside [-90, 90], longitude outside [-180, 180], non-finite height).
    static Srs local(const LocalFrame& origin);

    /// The OGC URI GML srsName needs, e.g. `http://www.opengis.net/def/crs/EPSG/0/4326`,
    /// `http://www.opengis.net/def/crs/OGC/1.3/CRS84`. A local frame has no registered URI;
    /// it is written in its short form `ENU:lat,lon,h` (a valid URI that parse() reads back).
    std::string ogcUri() const;
    /// The short form: `EPSG:4326`, `OGC:CRS84`, `ENU:52.1,4.3,0` (round-trip numbers).
    std::string shortId() const;
    /// Human-readable name, e.g. "WGS 84 / UTM zone 31N"; the short form for unknown codes.
    std::string name() const;

    /// The EPSG code, or nothing for OGC and local identifiers.
    std::optional<int> epsgCode() const;
    /// The origin of a local ENU frame, or nothing for other identifiers.
    std::optional<LocalFrame> localFrame() const;

    /// Kind of CRS; SrsKind::Unknown for an EPSG code outside Strata's table.
    SrsKind kind() const;
    /// Number of coordinates (1 vertical, 2 or 3), 0 when unknown.
    int dimension() const;
    /// The axes in the CRS's own order; empty when Strata does not know the CRS.
    std::span<const Axis> axes() const;
    /// Whether Strata knows the axis order (false for codes outside its table).
    bool isAxisOrderKnown() const { return !axes().empty(); }
    /// The axis labels joined by spaces, for CIS/GML axisLabels, e.g. "Lat Long"; empty if
    /// unknown.
    std::string axisLabels() const;
    /// The axis units joined by spaces, for CIS/GML uomLabels, e.g. "deg deg"; empty if
    /// unknown.
    std::string uomLabels() const;
    /// Whether Transform can convert from and to this CRS (WGS 84 geographic 2D/3D,
    /// geocentric, UTM, UPS and local ENU frames).
    bool isConvertible() const;

    /// Same identifier (authority, code and, for local frames, origin).
    friend bool operator==(const Srs& a, const Srs& b);

  private:
    friend struct detail::SrsAccess;
    enum class Authority : std::uint8_t { Epsg, Ogc, Local };
    Srs(Authority authority, int code, LocalFrame frame);

    Authority m_authority;
    int m_code;                                ///< EPSG code, or the OGC code (see Srs.cpp)
    LocalFrame m_frame;                        ///< origin, meaningful for Authority::Local only
    const detail::CrsEntry* m_entry = nullptr; ///< table entry; null for unknown EPSG codes
};

/// The identifiers Strata can convert, as a sentence for error messages and `--help`.
std::string convertibleSrsList();

} // namespace strata::srs
