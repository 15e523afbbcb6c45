#include "RdNew_detail.hpp"

#include <GeographicLib/Geocentric.hpp>

#include <array>
#include <cmath>
#include <numbers>

namespace strata::srs::detail {
namespace {

constexpr double kDeg = std::numbers::pi / 180.0;

/// The projection's constants (EPSG:28992): Bessel 1841, the origin at the Onze Lieve
/// Vrouwetoren in Amersfoort, scale 0.9999079, false origin (155 km, 463 km).
struct Sterea {
    double e = 0.0, e2 = 0.0;       // eccentricity and its square
    double lat0 = 0.0, lon0 = 0.0;  // latitude and longitude of origin, radians
    double rk2 = 0.0;               // 2 R k0, metres (R: radius of the conformal sphere)
    double n = 0.0, c = 0.0;        // the conformal sphere's exponent and constant
    double sinChi0 = 0.0, cosChi0 = 0.0, chi0 = 0.0;
    static constexpr double kA = 6377397.155, kInvF = 299.1528128, kK0 = 0.9999079;
    static constexpr double kFalseE = 155000.0, kFalseN = 463000.0;

    Sterea() {
        const double f = 1.0 / kInvF;
        e2 = f * (2.0 - f);
        e = std::sqrt(e2);
        lat0 = (52.0 + 9.0 / 60.0 + 22.178 / 3600.0) * kDeg;
        lon0 = (5.0 + 23.0 / 60.0 + 15.5 / 3600.0) * kDeg;
        const double s0 = std::sin(lat0);
        const double rho0 = kA * (1.0 - e2) / std::pow(1.0 - e2 * s0 * s0, 1.5);
        const double nu0 = kA / std::sqrt(1.0 - e2 * s0 * s0);
        rk2 = 2.0 * std::sqrt(rho0 * nu0) * kK0;
        n = std::sqrt(1.0 + e2 * std::pow(std::cos(lat0), 4) / (1.0 - e2));
        const double w1 = std::pow((1.0 + s0) / (1.0 - s0) *
                                       std::pow((1.0 - e * s0) / (1.0 + e * s0), e),
                                   n);
        const double sinChi00 = (w1 - 1.0) / (w1 + 1.0);
        c = (n + s0) * (1.0 - sinChi00) / ((n - s0) * (1.0 + sinChi00));
        const double w2 = c * w1;
        chi0 = std::asin((w2 - 1.0) / (w2 + 1.0));
        sinChi0 = std::sin(chi0);
        cosChi0 = std::cos(chi0);
    }
};

const Sterea& sterea() {
    static const Sterea s;
    return s;
}

/// Amersfoort -> WGS 84 geocentric, position vector convention: X' = T + (1 + s) R X with R
/// the small-angle rotation; the parameters of PROJ's EPSG:28992 definition (towgs84).
struct Helmert {
    std::array<double, 3> t{565.417, 50.3319, 465.552}; // metres
    std::array<std::array<double, 3>, 3> m{};           // (1 + s) R
    std::array<std::array<double, 3>, 3> inv{};         // its inverse

    Helmert() {
        const double arcsec = kDeg / 3600.0;
        const double rx = -0.398957 * arcsec, ry = 0.343988 * arcsec, rz = -1.8774 * arcsec;
        const double s = 1.0 + 4.0725e-6;
        m = {{{s, -s * rz, s * ry}, {s * rz, s, -s * rx}, {-s * ry, s * rx, s}}};
        const double det = m[0][0] * (m[1][1] * m[2][2] - m[1][2] * m[2][1]) -
                           m[0][1] * (m[1][0] * m[2][2] - m[1][2] * m[2][0]) +
                           m[0][2] * (m[1][0] * m[2][1] - m[1][1] * m[2][0]);
        for (int r = 0; r < 3; ++r)
            for (int k = 0; k < 3; ++k) {
                // Cofactor of element (k, r), as the inverse is the transposed cofactors.
                const int r0 = (k + 1) % 3, r1 = (k + 2) % 3, c0 = (r + 1) % 3, c1 = (r + 2) % 3;
                inv[r][k] = (m[r0][c0] * m[r1][c1] - m[r0][c1] * m[r1][c0]) / det;
            }
    }
};

const Helmert& helmert() {
    static const Helmert h;
    return h;
}

const GeographicLib::Geocentric& bessel() {
    static const GeographicLib::Geocentric g(Sterea::kA, 1.0 / Sterea::kInvF);
    return g;
}

} // namespace

LatLonDeg rdToAmersfoort(double xM, double yM) {
    const Sterea& s = sterea();
    const double de = xM - Sterea::kFalseE, dn = yM - Sterea::kFalseN;
    const double g = s.rk2 * std::tan(std::numbers::pi / 4.0 - s.chi0 / 2.0);
    const double h = 2.0 * s.rk2 * std::tan(s.chi0) + g;
    const double i = std::atan(de / (h + dn));
    const double j = std::atan(de / (g - dn)) - i;
    const double chi = s.chi0 + 2.0 * std::atan((dn - de * std::tan(j / 2.0)) / s.rk2);
    const double lambda = j + 2.0 * i + s.lon0;
    const double lon = (lambda - s.lon0) / s.n + s.lon0;
    const double sinChi = std::sin(chi);
    const double psi = 0.5 * std::log((1.0 + sinChi) / (s.c * (1.0 - sinChi))) / s.n;
    double lat = 2.0 * std::atan(std::exp(psi)) - std::numbers::pi / 2.0;
    // Newton on the isometric latitude; converges to double precision in a few steps.
    for (int it = 0; it < 12; ++it) {
        const double sl = std::sin(lat);
        const double psiI = std::log(std::tan(lat / 2.0 + std::numbers::pi / 4.0) *
                                     std::pow((1.0 - s.e * sl) / (1.0 + s.e * sl), s.e / 2.0));
        const double next =
            lat - (psiI - psi) * std::cos(lat) * (1.0 - s.e2 * sl * sl) / (1.0 - s.e2);
        const bool done = std::abs(next - lat) < 1e-14;
        lat = next;
        if (done) break;
    }
    return {lat / kDeg, lon / kDeg};
}

void amersfoortToRd(const LatLonDeg& p, double& xM, double& yM) {
    const Sterea& s = sterea();
    const double lat = p.latDeg * kDeg, lon = p.lonDeg * kDeg;
    const double dl = s.n * (lon - s.lon0);
    const double sl = std::sin(lat);
    const double w = s.c * std::pow((1.0 + sl) / (1.0 - sl) *
                                        std::pow((1.0 - s.e * sl) / (1.0 + s.e * sl), s.e),
                                    s.n);
    const double chi = std::asin((w - 1.0) / (w + 1.0));
    const double b = 1.0 + std::sin(chi) * s.sinChi0 + std::cos(chi) * s.cosChi0 * std::cos(dl);
    xM = Sterea::kFalseE + s.rk2 * std::cos(chi) * std::sin(dl) / b;
    yM = Sterea::kFalseN +
         s.rk2 * (std::sin(chi) * s.cosChi0 - std::cos(chi) * s.sinChi0 * std::cos(dl)) / b;
}

bool nearRdOrigin(const LatLonDeg& p) {
    const Sterea& s = sterea();
    const double cosArc = std::sin(p.latDeg * kDeg) * std::sin(s.lat0) +
                          std::cos(p.latDeg * kDeg) * std::cos(s.lat0) *
                              std::cos(p.lonDeg * kDeg - s.lon0);
    return cosArc > 0.0;
}

LatLonDeg amersfoortToWgs84(const LatLonDeg& p) {
    const Helmert& hm = helmert();
    double x[3], h = 0.0;
    bessel().Forward(p.latDeg, p.lonDeg, 0.0, x[0], x[1], x[2]);
    double y[3];
    for (int r = 0; r < 3; ++r)
        y[r] = hm.t[std::size_t(r)] + hm.m[std::size_t(r)][0] * x[0] +
               hm.m[std::size_t(r)][1] * x[1] + hm.m[std::size_t(r)][2] * x[2];
    LatLonDeg out;
    GeographicLib::Geocentric::WGS84().Reverse(y[0], y[1], y[2], out.latDeg, out.lonDeg, h);
    return out;
}

LatLonDeg wgs84ToAmersfoort(const LatLonDeg& p) {
    // The inverse Helmert of p at height 0 lands about 42 m below the Bessel ellipsoid, where
    // the horizontal shift differs by millimetres from that at height 0: a few fixed-point
    // steps on the forward map make the two exact inverses.
    const Helmert& hm = helmert();
    double y[3], h = 0.0;
    GeographicLib::Geocentric::WGS84().Forward(p.latDeg, p.lonDeg, 0.0, y[0], y[1], y[2]);
    for (int r = 0; r < 3; ++r) y[r] -= hm.t[std::size_t(r)];
    double x[3];
    for (int r = 0; r < 3; ++r)
        x[r] = hm.inv[std::size_t(r)][0] * y[0] + hm.inv[std::size_t(r)][1] * y[1] +
               hm.inv[std::size_t(r)][2] * y[2];
    LatLonDeg q;
    bessel().Reverse(x[0], x[1], x[2], q.latDeg, q.lonDeg, h);
    for (int it = 0; it < 4; ++it) {
        const LatLonDeg f = amersfoortToWgs84(q);
        q.latDeg += p.latDeg - f.latDeg;
        q.lonDeg += std::remainder(p.lonDeg - f.lonDeg, 360.0);
    }
    return q;
}

} // namespace strata::srs::detail
