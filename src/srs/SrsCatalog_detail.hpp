#pragma once
/// @file SrsCatalog_detail.hpp
/// @brief Private: the built-in table of CRSs Strata knows (name, kind, axes) and, for the
/// convertible ones, how Transform reaches WGS 84 geodetic coordinates from them.

#include "strata/srs/Srs.hpp"

#include <string>
#include <vector>

namespace strata::srs::detail {

/// How a convertible CRS maps to WGS 84 geodetic latitude, longitude, height.
enum class Method : std::uint8_t {
    None,             ///< not convertible (carried as an identifier only)
    LatLon,           ///< geographic, (lat, lon[, h]) order: EPSG:4326, EPSG:4979
    LonLat,           ///< geographic, (lon, lat[, h]) order: OGC:CRS84, OGC:CRS84h
    Geocentric,       ///< GeographicLib::Geocentric: EPSG:4978
    Utm,              ///< GeographicLib::UTMUPS in zone `zone`, (E, N) order
    UpsNorthingFirst, ///< GeographicLib::UTMUPS zone 0, (N, E) order: EPSG:32661, 32761
    UpsEastingFirst,  ///< GeographicLib::UTMUPS zone 0, (E, N) order: EPSG:5041, 5042
    LocalEnu,         ///< GeographicLib::LocalCartesian around the Srs's LocalFrame
    RdNew,            ///< Amersfoort / RD New (RdNew_detail.hpp), (x, y[, H]) order
};

/// One row of the table.
struct CrsEntry {
    std::string name;       ///< EPSG/OGC name, e.g. "WGS 84 / UTM zone 31N"
    SrsKind kind{};         ///< kind of CRS
    std::vector<Axis> axes; ///< axes in the CRS's own order
    Method method{};        ///< conversion method, Method::None if not convertible
    int zone = 0;           ///< UTM zone 1-60 (Method::Utm only)
    bool north = true;      ///< hemisphere (UTM and UPS only)
};

/// The entry of EPSG code `code`, or null when Strata does not know it.
const CrsEntry* findEpsg(int code);
/// The entry of OGC:CRS84.
const CrsEntry& crs84Entry();
/// The entry of OGC:CRS84h.
const CrsEntry& crs84hEntry();
/// The entry shared by every local ENU frame (the origin lives in the Srs).
const CrsEntry& localEnuEntry();

/// Lets the conversion code read an Srs's table entry without making it public API.
struct SrsAccess {
    /// The table entry of `srs`, null for an unknown EPSG code.
    static const CrsEntry* entry(const Srs& srs) { return srs.m_entry; }
};

} // namespace strata::srs::detail
