#pragma once
/// @file RdNew_detail.hpp
/// @brief Private: Amersfoort / RD New (EPSG:28992), the Dutch national grid of GeoTOP and
/// REGIS. The oblique stereographic projection of the Bessel 1841 ellipsoid (EPSG method 9809,
/// EPSG Guidance Note 7-2) and the Helmert transformation Amersfoort -> WGS 84 that PROJ and
/// GDAL use for EPSG:28992 when no correction grid is installed. The official RDNAPTRANS adds
/// a correction grid that Strata does not carry: positions agree with it to about a metre.

namespace strata::srs::detail {

/// A geographic position, degrees.
struct LatLonDeg {
    double latDeg = 0.0; ///< latitude, degrees north
    double lonDeg = 0.0; ///< longitude, degrees east
};

/// RD New grid coordinates (x easting, y northing, metres) -> Amersfoort geographic
/// coordinates on the Bessel ellipsoid. NaN results for coordinates no point projects to.
LatLonDeg rdToAmersfoort(double xM, double yM);

/// Amersfoort geographic coordinates -> RD New x and y, metres.
void amersfoortToRd(const LatLonDeg& p, double& xM, double& yM);

/// True within 90 degrees of arc of the projection's origin (Amersfoort): the hemisphere on
/// which Strata uses RD New. The projection reaches almost to the antipode, where grid
/// coordinates of thousands of kilometres mean nothing in practice.
bool nearRdOrigin(const LatLonDeg& p);

/// Amersfoort -> WGS 84 geographic coordinates, both at ellipsoidal height 0 (the height's
/// effect on the horizontal shift is below a millimetre over the Netherlands' relief).
LatLonDeg amersfoortToWgs84(const LatLonDeg& p);

/// WGS 84 -> Amersfoort, the exact inverse of amersfoortToWgs84 (to rounding).
LatLonDeg wgs84ToAmersfoort(const LatLonDeg& p);

} // namespace strata::srs::detail
