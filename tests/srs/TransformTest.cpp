// Geocentric and local ENU conversions, axis swaps, heights, NaN and infinity, unsupported
// CRSs and the batch API.

#include "strata/srs/Transform.hpp"
#include "srs/SrsTestSupport.hpp"
#include "strata/util/Error.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <string>
#include <vector>

using namespace strata;
using namespace strata::srs;
using namespace strata::srs::test;

namespace {

const Srs kWgs84 = Srs::epsg(4326);
const Srs kWgs84h = Srs::epsg(4979);
const Srs kEcef = Srs::epsg(4978);
constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
constexpr double kPi = 3.14159265358979323846;

// Closed-form WGS 84 geocentric coordinates, independent of GeographicLib.
Coord3 ecefClosedForm(double latDeg, double lonDeg, double hM) {
    const double e2 = kF * (2.0 - kF);
    const double phi = latDeg * kPi / 180.0;
    const double lam = lonDeg * kPi / 180.0;
    const double n = kA / std::sqrt(1.0 - e2 * std::sin(phi) * std::sin(phi));
    return {(n + hM) * std::cos(phi) * std::cos(lam), (n + hM) * std::cos(phi) * std::sin(lam),
            (n * (1.0 - e2) + hM) * std::sin(phi)};
}

bool allNaN(const Coord3& p) { return std::isnan(p.x) && std::isnan(p.y) && std::isnan(p.z); }

} // namespace

TEST(GeocentricTest, knownValuesOnTheAxes) {
    Coord3 x = convert(kWgs84h, kEcef, {0.0, 0.0, 0.0});
    EXPECT_NEAR(x.x, 6378137.0, kTolExactM);
    EXPECT_NEAR(x.y, 0.0, kTolExactM);
    EXPECT_NEAR(x.z, 0.0, kTolExactM);
    Coord3 y = convert(kWgs84h, kEcef, {0.0, 90.0, 0.0});
    EXPECT_NEAR(y.x, 0.0, kTolExactM);
    EXPECT_NEAR(y.y, 6378137.0, kTolExactM);
    Coord3 z = convert(kWgs84h, kEcef, {90.0, 0.0, 0.0});
    EXPECT_NEAR(z.z, kA * (1.0 - kF), kTolExactM); // the semi-minor axis, 6356752.314245 m
    EXPECT_NEAR(z.z, 6356752.314245179, kTolExactM);
    Coord3 up = convert(kWgs84h, kEcef, {0.0, 0.0, 1000.0});
    EXPECT_NEAR(up.x, 6379137.0, kTolExactM);
}

TEST(GeocentricTest, matchesClosedFormAndProj) {
    struct Case {
        double lat, lon, h;
    };
    for (Case c : {Case{60.39299, 5.32415, 100.0}, Case{-85.0, -120.0, -2500.0},
                   Case{-33.3, 179.5, 8848.0}, Case{45.0, -45.0, 1e6}}) {
        Coord3 p = convert(kWgs84h, kEcef, {c.lat, c.lon, c.h});
        Coord3 ref = ecefClosedForm(c.lat, c.lon, c.h);
        EXPECT_NEAR(p.x, ref.x, 1e-6);
        EXPECT_NEAR(p.y, ref.y, 1e-6);
        EXPECT_NEAR(p.z, ref.z, 1e-6);
    }
    // PROJ (gdaltransform to +proj=geocent), printed to 1 micrometre.
    Coord3 bergen = convert(kWgs84h, kEcef, {60.39299, 5.32415, 100.0});
    EXPECT_NEAR(bergen.x, 3145530.451318, 1e-5);
    EXPECT_NEAR(bergen.y, 293139.331242, 1e-5);
    EXPECT_NEAR(bergen.z, 5522326.473810, 1e-5);
}

TEST(GeocentricTest, roundTripsIncludingPolesAndAntimeridian) {
    Transform toEcef(kWgs84h, kEcef);
    Transform back = toEcef.inverse();
    for (double lat : {-90.0, -89.9, -45.0, 0.0, 1e-12, 33.3, 89.9999, 90.0}) {
        for (double lon : {-180.0, -179.9, -3.0, 0.0, 90.0, 179.9, 180.0}) {
            for (double h : {-10000.0, 0.0, 8848.0, 100000.0}) {
                Coord3 x = toEcef.apply({lat, lon, h});
                Coord3 g = back.apply(x);
                EXPECT_NEAR(g.x, lat, kTolDeg);
                if (std::fabs(lat) < 90.0) {
                    EXPECT_NEAR(lonDiffDeg(g.y, lon), 0.0, kTolDeg) << lat << " " << lon;
                }
                EXPECT_NEAR(g.z, h, kTolM);
                Coord3 x2 = toEcef.apply(g);
                EXPECT_NEAR(x2.x, x.x, kTolM);
                EXPECT_NEAR(x2.y, x.y, kTolM);
                EXPECT_NEAR(x2.z, x.z, kTolM);
            }
        }
    }
}

TEST(LocalFrameTest, originMapsToZero) {
    for (LocalFrame f : {LocalFrame{52.1, 4.3, -40.0}, LocalFrame{0, 0, 0}, LocalFrame{90, 0, 0},
                         LocalFrame{-33.9, 180.0, 1200.0}}) {
        Coord3 p = convert(kWgs84h, Srs::local(f), {f.latDeg, f.lonDeg, f.heightM});
        EXPECT_NEAR(p.x, 0.0, kTolExactM * 1e3);
        EXPECT_NEAR(p.y, 0.0, kTolExactM * 1e3);
        EXPECT_NEAR(p.z, 0.0, kTolExactM * 1e3);
    }
}

TEST(LocalFrameTest, oneDegreeAtTheEquatorMatchesClosedForm) {
    Srs enu = Srs::local({0.0, 0.0, 0.0});
    // 1 deg north: north = geocentric Z, up = X - a; about 110.6 km north of the origin.
    Coord3 n = convert(kWgs84h, enu, {1.0, 0.0, 0.0});
    Coord3 ref = ecefClosedForm(1.0, 0.0, 0.0);
    EXPECT_NEAR(n.x, 0.0, kTolM);
    EXPECT_NEAR(n.y, ref.z, kTolM);
    EXPECT_NEAR(n.z, ref.x - kA, kTolM);
    EXPECT_GT(n.y, 110e3);
    EXPECT_LT(n.y, 112e3);
    // 1 deg east on the equator: east = a sin(1 deg), up = a (cos(1 deg) - 1).
    Coord3 e = convert(kWgs84h, enu, {0.0, 1.0, 0.0});
    EXPECT_NEAR(e.x, kA * std::sin(kPi / 180.0), kTolM);
    EXPECT_NEAR(e.y, 0.0, kTolM);
    EXPECT_NEAR(e.z, kA * (std::cos(kPi / 180.0) - 1.0), kTolM);
}

TEST(LocalFrameTest, roundTripsAroundSeveralOrigins) {
    for (LocalFrame f : {LocalFrame{52.1, 4.3, -40.0}, LocalFrame{89.99, 10.0, 0.0},
                         LocalFrame{-10.0, 179.9, 3000.0}}) {
        Transform toEnu(kWgs84h, Srs::local(f));
        for (double dlat : {-0.5, 0.0, 0.001, 0.5}) {
            for (double dlon : {-0.5, 0.0, 0.2}) {
                for (double h : {-500.0, 0.0, 250.0}) {
                    double lat = std::min(90.0, f.latDeg + dlat);
                    Coord3 local = toEnu.apply({lat, f.lonDeg + dlon, h});
                    Coord3 g = toEnu.inverse().apply(local);
                    EXPECT_NEAR(g.x, lat, kTolDeg);
                    if (lat < 90.0) { // longitude is arbitrary at the pole
                        EXPECT_NEAR(lonDiffDeg(g.y, f.lonDeg + dlon), 0.0, kTolDeg);
                    }
                    EXPECT_NEAR(g.z, h, kTolM);
                }
            }
        }
    }
}

TEST(LocalFrameTest, convertsToUtmAndGeocentricDirectly) {
    Srs enu = Srs::local({52.0, 4.0, 0.0});
    Srs utm = Srs::epsg(32631);
    Coord3 o = convert(enu, utm, {0.0, 0.0, 0.0});
    Coord3 ref = convert(kWgs84, utm, {52.0, 4.0, 0.0});
    EXPECT_NEAR(o.x, ref.x, kTolM);
    EXPECT_NEAR(o.y, ref.y, kTolM);
    // 100 m north in the frame is about 100 m of northing (grid convergence and scale aside).
    Coord3 north = convert(enu, utm, {0.0, 100.0, 0.0});
    EXPECT_NEAR(north.y - o.y, 100.0, 0.1);
    Coord3 ecef = convert(enu, kEcef, {0.0, 0.0, 0.0});
    Coord3 ecefRef = ecefClosedForm(52.0, 4.0, 0.0);
    EXPECT_NEAR(ecef.x, ecefRef.x, kTolM);
    EXPECT_NEAR(ecef.z, ecefRef.z, kTolM);
}

TEST(AxisOrderTest, crs84AndEpsg4326SwapAxesExactly) {
    Coord3 p = convert(kWgs84, Srs::crs84(), {52.1, 4.3, 7.0});
    EXPECT_EQ(p, (Coord3{4.3, 52.1, 7.0}));
    EXPECT_EQ(convert(Srs::crs84(), kWgs84, p), (Coord3{52.1, 4.3, 7.0}));
    EXPECT_EQ(convert(kWgs84h, Srs::crs84h(), {-33.9, 18.4, 12.0}), (Coord3{18.4, -33.9, 12.0}));
    // The same point through UTM from either order lands on the same metre.
    Coord3 a = convert(kWgs84, Srs::epsg(32631), {52.1, 4.3, 0.0});
    Coord3 b = convert(Srs::crs84(), Srs::epsg(32631), {4.3, 52.1, 0.0});
    EXPECT_EQ(a, b);
    // Geographic to geographic copies longitudes; it does not normalise them.
    EXPECT_EQ(convert(kWgs84, Srs::crs84(), {10.0, 370.0, 0.0}).x, 370.0);
}

TEST(HeightTest, twoDimensionalZIsTakenAsEllipsoidalHeightIn3D) {
    Coord3 x = convert(kWgs84, kEcef, {0.0, 0.0, 100.0});
    EXPECT_NEAR(x.x, kA + 100.0, kTolExactM);
    Coord3 g = convert(kEcef, kWgs84, {kA + 100.0, 0.0, 0.0});
    EXPECT_NEAR(g.z, 100.0, kTolExactM);
    EXPECT_EQ(convert(kWgs84, kWgs84h, {52.0, 4.0, -3.5}), (Coord3{52.0, 4.0, -3.5}));
    Coord3 utm = convert(kWgs84h, Srs::epsg(32631), {52.0, 4.0, 43.25});
    EXPECT_EQ(utm.z, 43.25);
}

TEST(NaNTest, nanPropagatesToDependentOutputsAndNeverThrows) {
    Srs utm = Srs::epsg(32631);
    Coord3 a = convert(kWgs84, utm, {kNaN, 4.0, 5.0});
    EXPECT_TRUE(std::isnan(a.x) && std::isnan(a.y));
    EXPECT_EQ(a.z, 5.0); // z is carried, not computed
    Coord3 b = convert(utm, kWgs84, {500000.0, kNaN, 5.0});
    EXPECT_TRUE(std::isnan(b.x) && std::isnan(b.y));
    EXPECT_EQ(b.z, 5.0);
    EXPECT_TRUE(allNaN(convert(kWgs84, kEcef, {52.0, 4.0, kNaN}))); // h is read here
    EXPECT_TRUE(allNaN(convert(kEcef, kWgs84h, {kNaN, 0.0, 0.0})));
    EXPECT_TRUE(allNaN(convert(Srs::local({52, 4, 0}), kWgs84, {1.0, kNaN, 0.0})));
    EXPECT_TRUE(allNaN(convert(kWgs84h, Srs::local({52, 4, 0}), {52.0, kNaN, 0.0})));
    Coord3 c = convert(Srs::epsg(32661), Srs::crs84(), {kNaN, 2e6, 1.0});
    EXPECT_TRUE(std::isnan(c.x) && std::isnan(c.y));
}

TEST(DomainTest, infinityAndBadLatitudesAreValueErrors) {
    const double inf = std::numeric_limits<double>::infinity();
    EXPECT_THROW(convert(kWgs84, Srs::epsg(32631), {91.0, 0.0, 0.0}), ValueError);
    EXPECT_THROW(convert(kWgs84, Srs::epsg(32631), {-90.5, 0.0, 0.0}), ValueError);
    EXPECT_THROW(convert(Srs::crs84(), kEcef, {0.0, 95.0, 0.0}), ValueError); // lat is 2nd
    EXPECT_THROW(convert(kWgs84, kEcef, {inf, 0.0, 0.0}), ValueError);
    EXPECT_THROW(convert(kWgs84, Srs::epsg(32631), {52.0, inf, 0.0}), ValueError);
    EXPECT_THROW(convert(kEcef, kWgs84, {inf, 0.0, 0.0}), ValueError);
    EXPECT_THROW(convert(kWgs84h, kEcef, {0.0, 0.0, -inf}), ValueError);
    EXPECT_THROW(convert(Srs::epsg(32631), kWgs84, {inf, 0.0, 0.0}), ValueError);
    try {
        (void)convert(kWgs84, kEcef, {91.0, 0.0, 0.0});
        FAIL();
    } catch (const ValueError& e) {
        EXPECT_TRUE(contains(e.what(), "latitude 91 deg")) << e.what();
        EXPECT_TRUE(contains(e.what(), "[-90, 90]")) << e.what();
    }
}

TEST(UnsupportedTest, convertingAnUnsupportedCrsNamesItAndTheSupportedSet) {
    for (int code : {27700, 5709, 2056, 31370}) {
        for (bool asSource : {true, false}) {
            Srs other = Srs::epsg(code);
            try {
                (void)(asSource ? Transform(other, kWgs84) : Transform(kWgs84, other));
                ADD_FAILURE() << code;
            } catch (const UnsupportedError& e) {
                std::string msg = e.what();
                EXPECT_TRUE(contains(msg, "EPSG:" + std::to_string(code))) << msg;
                EXPECT_TRUE(contains(msg, "EPSG:32601-32660")) << msg;
                EXPECT_TRUE(contains(msg, "OGC:CRS84")) << msg;
            }
        }
    }
    try {
        (void)toGeodetic(Srs::epsg(27700), {400000.0, 100000.0, 0.0});
        FAIL();
    } catch (const UnsupportedError& e) {
        EXPECT_TRUE(contains(e.what(), "EPSG:27700 (OSGB36 / British National Grid)")) << e.what();
    }
    EXPECT_THROW(fromGeodetic(Srs::epsg(27700), {51.5, 0.0, 0.0}), UnsupportedError);
}

TEST(TransformTest, identityIsAllowedForAnyCrsAndCopies) {
    Transform rd(Srs::epsg(28992), Srs::parse("urn:ogc:def:crs:EPSG::28992"));
    EXPECT_TRUE(rd.isIdentity());
    Coord3 p{155000.0, 463000.0, kNaN};
    Coord3 q = rd.apply(p);
    EXPECT_EQ(q.x, p.x);
    EXPECT_EQ(q.y, p.y);
    EXPECT_TRUE(std::isnan(q.z));
    EXPECT_FALSE(Transform(kWgs84, kWgs84h).isIdentity());
}

TEST(TransformTest, spanApplyMatchesPointApplyAndNamesTheFailingPoint) {
    Transform t(kWgs84, Srs::epsg(32631));
    std::vector<Coord3> in = {{52.0, 4.0, 1.0}, {-10.0, 2.0, 2.0}, {0.0, 7.0, 3.0}};
    std::vector<Coord3> out(in.size());
    t.apply(in, out);
    for (std::size_t i = 0; i < in.size(); ++i) {
        EXPECT_EQ(out[i], t.apply(in[i]));
    }
    std::vector<Coord3> inPlace = in;
    t.apply(std::span<Coord3>(inPlace));
    EXPECT_EQ(inPlace, out);
    t.inverse().apply(std::span<Coord3>(inPlace));
    for (std::size_t i = 0; i < in.size(); ++i) {
        EXPECT_NEAR(inPlace[i].x, in[i].x, kTolDeg);
        EXPECT_NEAR(inPlace[i].y, in[i].y, kTolDeg);
        EXPECT_EQ(inPlace[i].z, in[i].z);
    }
    std::vector<Coord3> bad = {{52.0, 4.0, 0.0}, {52.0, 5.0, 0.0}, {45.0, 12.0, 0.0}};
    try {
        t.apply(std::span<Coord3>(bad));
        FAIL();
    } catch (const ValueError& e) {
        EXPECT_TRUE(contains(e.what(), "point 2 (EPSG:4326 -> EPSG:32631)")) << e.what();
    }
    EXPECT_NE(bad[1].x, 52.0); // converted before the failure
    EXPECT_EQ(bad[2].x, 45.0); // the failing point is untouched
    std::vector<Coord3> shortOut(2);
    EXPECT_THROW(t.apply(in, shortOut), ValueError);
}

TEST(TransformTest, inverseSwapsSourceAndTarget) {
    Transform t(Srs::crs84(), Srs::local({52, 4, 0}));
    EXPECT_EQ(t.source(), Srs::crs84());
    EXPECT_EQ(t.inverse().source(), Srs::local({52, 4, 0}));
    EXPECT_EQ(t.inverse().target(), Srs::crs84());
    Transform copy = t; // copies share the set-up and behave the same
    EXPECT_EQ(copy.apply({4.1, 52.1, 3.0}), t.apply({4.1, 52.1, 3.0}));
}

TEST(TransformTest, geodeticEdgeFunctionsApplyAxisOrderOnce) {
    Geodetic g = toGeodetic(Srs::crs84(), {4.3, 52.1, 7.0});
    EXPECT_EQ(g, (Geodetic{52.1, 4.3, 7.0}));
    EXPECT_EQ(fromGeodetic(kWgs84, g), (Coord3{52.1, 4.3, 7.0}));
    Coord3 ne = fromGeodetic(Srs::epsg(32661), {85.0, 45.0, 0.0});
    Geodetic back = toGeodetic(Srs::epsg(32661), ne);
    EXPECT_NEAR(back.latDeg, 85.0, kTolDeg);
    EXPECT_NEAR(back.lonDeg, 45.0, kTolDeg);
}
