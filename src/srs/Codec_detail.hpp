#pragma once
/// @file Codec_detail.hpp
/// @brief Private: the one place where a CRS's axis order meets GeographicLib. A Codec reads
/// points of one convertible CRS into WGS 84 geodetic coordinates and writes them back.

#include "SrsCatalog_detail.hpp"
#include "strata/srs/Transform.hpp"

#include <GeographicLib/LocalCartesian.hpp>

#include <optional>
#include <string>
#include <string_view>

namespace strata::srs::detail {

/// Throws UnsupportedError: `srs` cannot be converted; `context` says what was asked, e.g.
/// "convert EPSG:28992 -> EPSG:4326".
[[noreturn]] void throwNotConvertible(const Srs& srs, std::string_view context);

/// Conversion between one convertible CRS and WGS 84 geodetic coordinates. Immutable after
/// construction, so const calls are safe from many threads.
class Codec {
  public:
    /// Sets up `srs` (the local frame's rotation, the UTM zone); throws UnsupportedError if
    /// `srs` is not convertible.
    explicit Codec(const Srs& srs);
    /// A point in the CRS's axis order -> geodetic (see Transform.hpp for domain and NaN).
    Geodetic toGeodetic(const Coord3& p) const;
    /// Geodetic -> a point in the CRS's axis order.
    Coord3 fromGeodetic(const Geodetic& g) const;

  private:
    Geodetic projectedToGeodetic(double eastingM, double northingM, double z) const;
    Coord3 geodeticToProjected(const Geodetic& g) const;
    /// "UTM zone 31N (EPSG:32631)"-style description for messages.
    std::string describe() const;
    /// The extended-zone limits of a UTM or UPS code, for messages.
    std::string limits() const;

    Method m_method;    ///< how the CRS maps to geodetic coordinates
    int m_zone;         ///< UTM zone 1-60, 0 for UPS
    bool m_north;       ///< hemisphere of UTM/UPS codes
    std::string m_name; ///< CRS name, for messages
    std::string m_id;   ///< short identifier, for messages
    /// The frame's rotation and origin, set for Method::LocalEnu only.
    std::optional<GeographicLib::LocalCartesian> m_enu;
};

} // namespace strata::srs::detail
