// UTM and UPS: reference values, round trips over every zone, the Norway and Svalbard
// exceptions, the antimeridian, the poles and points far outside a zone.
//
// Reference values come from an independent implementation: PROJ 9 through GDAL
// (`echo "lon lat" | gdaltransform -s_srs "+proj=longlat +datum=WGS84" -t_srs EPSG:xxxx`),
// printed to 0.1 mm. gdaltransform prints UPS in (E, N) order; EPSG:32661/32761 are (N, E).

#include "srs/SrsTestSupport.hpp"
#include "strata/srs/Transform.hpp"
#include "strata/util/Error.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <string>
#include <vector>

using namespace strata;
using namespace strata::srs;
using namespace strata::srs::test;

namespace {

/// A geographic point and its coordinates in one projected CRS (in that CRS's axis order).
struct Reference {
    double latDeg;
    double lonDeg;
    int epsg;
    double x;
    double y;
};

const Srs kWgs84 = Srs::epsg(4326);

Coord3 project(double latDeg, double lonDeg, int epsg, double z = 0.0) {
    return convert(kWgs84, Srs::epsg(epsg), {latDeg, lonDeg, z});
}

void expectRoundTrip(double latDeg, double lonDeg, const Transform& toGrid) {
    Coord3 grid = toGrid.apply({latDeg, lonDeg, 0.0});
    Coord3 back = toGrid.inverse().apply(grid);
    EXPECT_NEAR(back.x, latDeg, kTolDeg) << toGrid.target().shortId() << " " << lonDeg;
    // Longitude error as arc on the ground (times cos lat): near a pole a degree of longitude
    // shrinks to nothing, and at the pole itself longitude is arbitrary.
    EXPECT_NEAR(lonDiffDeg(back.y, lonDeg) * std::cos(latDeg * 3.14159265358979323846 / 180.0), 0.0,
                kTolDeg)
        << toGrid.target().shortId() << " " << latDeg << " " << lonDeg;
    Coord3 again = toGrid.apply(back);
    EXPECT_NEAR(again.x, grid.x, kTolM) << toGrid.target().shortId();
    EXPECT_NEAR(again.y, grid.y, kTolM) << toGrid.target().shortId();
}

} // namespace

TEST(UtmTest, matchesProjReferenceValues) {
    const std::vector<Reference> refs = {
        {0.0, 0.0, 32631, 166021.4431, 0.0}, // 3 deg west of the central meridian
        {0.0, 6.0, 32631, 833978.5569, 0.0}, // the zone's east edge
        {0.0, 3.0, 32631, 500000.0, 0.0},
        {-33.9249, 18.4241, 32734, 261881.5985, 6243182.3545},
        {60.39299, 5.32415, 32632, 297477.3070, 6700830.0632},
        {85.0, 45.0, 32661, 1607232.3119, 2392767.6881},    // (N, E)
        {85.0, 45.0, 5041, 2392767.6881, 1607232.3119},     // (E, N)
        {-85.0, -120.0, 32761, 1722271.3043, 1518959.7883}, // (N, E)
    };
    for (const Reference& r : refs) {
        Coord3 p = project(r.latDeg, r.lonDeg, r.epsg);
        EXPECT_NEAR(p.x, r.x, kTolM) << r.epsg << " at " << r.latDeg << ", " << r.lonDeg;
        EXPECT_NEAR(p.y, r.y, kTolM) << r.epsg << " at " << r.latDeg << ", " << r.lonDeg;
        Coord3 g = convert(Srs::epsg(r.epsg), kWgs84, {r.x, r.y, 0.0});
        EXPECT_NEAR(g.x, r.latDeg, 1e-8) << r.epsg; // references are rounded to 0.1 mm
        EXPECT_NEAR(lonDiffDeg(g.y, r.lonDeg), 0.0, 1e-8) << r.epsg;
    }
}

TEST(UtmTest, roundTripsWithin1mmAnd1e9DegOverEveryZoneIncludingEdges) {
    for (int zone = 1; zone <= 60; ++zone) {
        const double cm = 6.0 * zone - 183.0;
        for (bool north : {true, false}) {
            Transform t(kWgs84, Srs::utm(zone, north));
            for (double dlon : {-3.0, -2.999999, -1.7, 0.0, 0.3, 2.5, 3.0}) {
                for (double lat = 0.0; lat <= 84.0; lat += 3.5) {
                    expectRoundTrip(north ? lat : -std::min(lat, 80.0), cm + dlon, t);
                }
                expectRoundTrip(north ? 84.0 : -80.0, cm + dlon, t); // band limits
            }
        }
    }
}

TEST(UtmTest, explicitCodeWinsOverNorwayException) {
    // Bergen lies in Norway's widened zone 32V; EPSG:32631 still means zone 31.
    const double lat = 60.39299;
    const double lon = 5.32415;
    EXPECT_EQ(Srs::utmForPoint(lat, lon), Srs::epsg(32632));
    Coord3 z31 = project(lat, lon, 32631);
    Coord3 z32 = project(lat, lon, 32632);
    EXPECT_NEAR(z31.x, 628077.1548, kTolM); // east of 3 E: easting above 500 km
    EXPECT_NEAR(z31.y, 6697437.8617, kTolM);
    EXPECT_NEAR(z32.x, 297477.3070, kTolM); // west of 9 E: easting below 500 km
    EXPECT_NEAR(z32.y, 6700830.0632, kTolM);
    expectRoundTrip(lat, lon, Transform(kWgs84, Srs::epsg(32631)));
}

TEST(UtmTest, explicitCodesOnSvalbardUseTheRequestedZone) {
    // (80 N, 21 E), where Svalbard's standard zone is 35X: every code 32631-32637 is honoured.
    const std::vector<Reference> refs = {
        {80.0, 21.0, 32631, 843561.5135, 8935200.3468},
        {80.0, 21.0, 32632, 731032.1820, 8905504.6310},
        {80.0, 21.0, 32633, 616114.6513, 8887579.0077},
        {80.0, 21.0, 32634, 500000.0000, 8881585.8160},
        {80.0, 21.0, 32635, 383885.3487, 8887579.0077},
        {80.0, 21.0, 32636, 268967.8180, 8905504.6310},
        {80.0, 21.0, 32637, 156438.4865, 8935200.3468},
        {78.2232, 15.6267, 32633, 514278.7151, 8683355.4695}, // Longyearbyen, standard 33X
        {78.2232, 15.6267, 32634, 377737.1353, 8688895.8174},
        {79.0, 8.0, 32632, 478699.9247, 8770156.4819}, // standard zone there is 31X
    };
    EXPECT_EQ(Srs::utmForPoint(80.0, 21.0), Srs::epsg(32635));
    for (const Reference& r : refs) {
        Coord3 p = project(r.latDeg, r.lonDeg, r.epsg);
        EXPECT_NEAR(p.x, r.x, kTolM) << r.epsg;
        EXPECT_NEAR(p.y, r.y, kTolM) << r.epsg;
        expectRoundTrip(r.latDeg, r.lonDeg, Transform(kWgs84, Srs::epsg(r.epsg)));
    }
}

TEST(UtmTest, beyondTheExtendedZoneIsValueErrorQuotingPointAndZone) {
    // PROJ extrapolates Longyearbyen into zone 37 to easting -19034.4559 m; GeographicLib's
    // extended zone ends at easting 0, and Strata refuses rather than extrapolate.
    try {
        (void)project(78.2232, 15.6267, 32637);
        FAIL() << "zone 37 accepted a point 23 degrees west of its central meridian";
    } catch (const ValueError& e) {
        std::string msg = e.what();
        EXPECT_TRUE(contains(msg, "lat 78.2232 deg")) << msg;
        EXPECT_TRUE(contains(msg, "lon 15.6267 deg")) << msg;
        EXPECT_TRUE(contains(msg, "WGS 84 / UTM zone 37N (EPSG:32637)")) << msg;
    }
    EXPECT_THROW(project(45.0, 12.0, 32631), ValueError); // PROJ: easting 1209 km
    EXPECT_THROW(project(0.0, 93.0, 32631), ValueError);  // 90 deg from the central meridian
    EXPECT_THROW(project(90.0, 0.0, 32631), ValueError);  // the pole is UPS territory
    // Reverse: an easting outside [0, 1000] km names the zone too.
    try {
        (void)convert(Srs::epsg(32631), kWgs84, {1.5e6, 5e6, 0.0});
        FAIL();
    } catch (const ValueError& e) {
        EXPECT_TRUE(contains(e.what(), "EPSG:32631")) << e.what();
        EXPECT_TRUE(contains(e.what(), "easting 1500000 m")) << e.what();
    }
}

TEST(UtmTest, insideTheExtendedZoneOutsideTheStandardOneIsAccepted) {
    // 4 deg east of the central meridian at the equator (1 deg past the zone edge): easting
    // about 945 km, within GeographicLib's [0, 1000] km, and it round-trips.
    Coord3 p = project(0.0, 7.0, 32631);
    EXPECT_GT(p.x, 900e3);
    EXPECT_LT(p.x, 1000e3);
    expectRoundTrip(0.0, 7.0, Transform(kWgs84, Srs::epsg(32631)));
    expectRoundTrip(60.0, 10.5, Transform(kWgs84, Srs::epsg(32631))); // 7.5 deg off at 60 N
}

TEST(UtmTest, otherHemisphereContinuesAcrossTheEquator) {
    Coord3 south = project(-1.0, 3.0, 32631); // a north code, a southern point
    EXPECT_NEAR(south.x, 500000.0, kTolM);
    EXPECT_NEAR(south.y, -110530.1588, kTolM);
    Coord3 north = project(1.0, 3.0, 32731); // a south code, a northern point
    EXPECT_NEAR(north.y, 10110530.1588, kTolM);
    Coord3 far = project(-60.0, -179.0, 32660);
    EXPECT_NEAR(far.x, 723020.0736, kTolM);
    EXPECT_NEAR(far.y, -6658157.2024, kTolM);
    expectRoundTrip(-1.0, 3.0, Transform(kWgs84, Srs::epsg(32631)));
    expectRoundTrip(1.0, 3.0, Transform(kWgs84, Srs::epsg(32731)));
    expectRoundTrip(-60.0, -179.0, Transform(kWgs84, Srs::epsg(32660)));
}

TEST(UtmTest, antimeridianInZones1And60) {
    for (double lon : {180.0, -180.0}) {
        Coord3 z1 = project(10.0, lon, 32601);
        EXPECT_NEAR(z1.x, 171071.2639, kTolM) << lon;
        EXPECT_NEAR(z1.y, 1106908.8542, kTolM) << lon;
        Coord3 z60 = project(10.0, lon, 32660);
        EXPECT_NEAR(z60.x, 828928.7361, kTolM) << lon;
        EXPECT_NEAR(z60.y, 1106908.8542, kTolM) << lon;
        Coord3 z60s = project(10.0, lon, 32760);
        EXPECT_NEAR(z60s.y, 11106908.8542, kTolM) << lon;
    }
    for (int code : {32601, 32660, 32701, 32760}) {
        Transform t(kWgs84, Srs::epsg(code));
        for (double lon : {180.0, -180.0, 179.999999, -179.999999, 178.0, -178.0}) {
            expectRoundTrip(code < 32700 ? 45.0 : -45.0, lon, t);
        }
    }
}

TEST(UtmTest, polesUseUps) {
    Coord3 n = project(90.0, 0.0, 32661);
    EXPECT_NEAR(n.x, 2000000.0, kTolM);
    EXPECT_NEAR(n.y, 2000000.0, kTolM);
    Coord3 s = project(-90.0, 123.0, 32761);
    EXPECT_NEAR(s.x, 2000000.0, kTolM);
    EXPECT_NEAR(s.y, 2000000.0, kTolM);
    for (int code : {32661, 5041}) {
        Transform t(kWgs84, Srs::epsg(code));
        // The extended UPS square reaches about 82.8 N along the grid axes.
        for (double lat : {90.0, 89.999999, 87.0, 84.0, 83.0}) {
            for (double lon : {-180.0, -90.0, 0.0, 45.0, 135.0, 180.0}) {
                expectRoundTrip(lat, lon, t);
            }
        }
    }
    for (int code : {32761, 5042}) {
        Transform t(kWgs84, Srs::epsg(code));
        // ... and about 78.4 S.
        for (double lat : {-90.0, -89.999999, -85.0, -80.0, -78.5}) {
            for (double lon : {-180.0, -60.0, 0.0, 100.0}) {
                expectRoundTrip(lat, lon, t);
            }
        }
    }
    // The axis swap between the (N,E) and (E,N) twins is exact.
    Coord3 ne = project(85.0, 45.0, 32661);
    Coord3 en = project(85.0, 45.0, 5041);
    EXPECT_EQ(ne.x, en.y);
    EXPECT_EQ(ne.y, en.x);
}

TEST(UtmTest, upsRefusesTheOtherHemisphereAndLowLatitudes) {
    try {
        (void)project(-85.0, 0.0, 32661); // GeographicLib alone would project from the S pole
        FAIL();
    } catch (const ValueError& e) {
        EXPECT_TRUE(contains(e.what(), "southern hemisphere")) << e.what();
        EXPECT_TRUE(contains(e.what(), "EPSG:32661")) << e.what();
    }
    EXPECT_THROW(project(85.0, 0.0, 32761), ValueError);
    EXPECT_THROW(project(60.0, 0.0, 32661), ValueError);
    EXPECT_THROW(convert(Srs::epsg(32661), kWgs84, {0.0, 0.0, 0.0}), ValueError);
}

TEST(UtmTest, twoDimensionalConversionsCarryZUnchanged) {
    Transform t(kWgs84, Srs::epsg(32631));
    for (double z : {0.0, -12.75, 3.4e38, -0.0}) {
        Coord3 p = t.apply({52.0, 4.0, z});
        EXPECT_EQ(std::signbit(p.z), std::signbit(z));
        EXPECT_EQ(p.z, z);
        EXPECT_EQ(t.inverse().apply(p).z, z);
    }
    Coord3 p = t.apply({52.0, 4.0, std::nan("")});
    EXPECT_TRUE(std::isnan(p.z));
    EXPECT_TRUE(std::isfinite(p.x) && std::isfinite(p.y)); // a missing height spoils nothing
}
