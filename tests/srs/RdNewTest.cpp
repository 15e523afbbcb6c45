// Amersfoort / RD New (EPSG:28992, EPSG:7415): the projection against the worked example of
// EPSG Guidance Note 7-2, WGS 84 positions against PROJ (through GDAL's gdaltransform, which
// has no correction grid here either), round trips over the Netherlands, heights untouched.

#include "srs/RdNew_detail.hpp"
#include "strata/srs/Transform.hpp"
#include "strata/util/Error.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <string>

namespace strata::srs {
namespace {

const Srs kWgs84 = Srs::epsg(4326);
const Srs kWgs84h = Srs::epsg(4979);
const Srs kRd = Srs::epsg(28992);
const Srs kRdNap = Srs::epsg(7415);

TEST(RdNewTest, theProjectionMatchesTheEpsgWorkedExample) {
    // EPSG Guidance Note 7-2, method 9809: 53 N, 6 E on Amersfoort is E 196105.283 m,
    // N 557057.739 m.
    double x = 0.0, y = 0.0;
    detail::amersfoortToRd({53.0, 6.0}, x, y);
    EXPECT_NEAR(x, 196105.283, 1e-3);
    EXPECT_NEAR(y, 557057.739, 1e-3);
    const auto back = detail::rdToAmersfoort(196105.283, 557057.739);
    EXPECT_NEAR(back.latDeg, 53.0, 1e-8); // 1e-8 degrees: a millimetre
    EXPECT_NEAR(back.lonDeg, 6.0, 1e-8);
    // The false origin is the projection's origin, the tower in Amersfoort.
    const auto origin = detail::rdToAmersfoort(155000.0, 463000.0);
    EXPECT_NEAR(origin.latDeg, 52.0 + 9.0 / 60.0 + 22.178 / 3600.0, 1e-10);
    EXPECT_NEAR(origin.lonDeg, 5.0 + 23.0 / 60.0 + 15.5 / 3600.0, 1e-10);
}

TEST(RdNewTest, wgs84PositionsAgreeWithProjToAMillimetre) {
    // gdaltransform -s_srs EPSG:4979 -t_srs EPSG:28992 (GDAL 3.6, PROJ 9.1, Debian 12).
    struct Case {
        double lat, lon, x, y;
    };
    const Case cases[] = {
        {53.0, 6.0, 196139.437205562, 557179.09381213},
        {52.3676, 4.9041, 122096.809264213, 486744.86099183},  // Amsterdam
        {50.8514, 5.6910, 176395.001607977, 317996.1904227},   // Maastricht
        {53.2194, 6.5665, 233769.704921884, 582065.416664093}, // Groningen
        {51.4, 3.3, 9767.06006388922, 381061.633502666},       // Zeeland, the grid's west
        {53.5, 7.2, 275291.772799063, 614166.776170925},       // east of the Ems
    };
    for (const auto& c : cases) {
        const Coord3 rd = convert(kWgs84, kRd, {c.lat, c.lon, 0.0});
        EXPECT_NEAR(rd.x, c.x, 1e-3) << c.lat << " " << c.lon;
        EXPECT_NEAR(rd.y, c.y, 1e-3) << c.lat << " " << c.lon;
        const Coord3 g = convert(kRd, kWgs84, {c.x, c.y, 0.0});
        EXPECT_NEAR(g.x, c.lat, 1e-8) << c.x << " " << c.y;
        EXPECT_NEAR(g.y, c.lon, 1e-8) << c.x << " " << c.y;
    }
    // The bundled GeoTOP sample's south-west corner.
    const Coord3 corner = convert(kRd, kWgs84, {98000.0, 486000.0, 0.0});
    EXPECT_NEAR(corner.x, 52.3589337686677, 1e-8);
    EXPECT_NEAR(corner.y, 4.55045105864936, 1e-8);
}

TEST(RdNewTest, roundTripsOverTheNetherlandsAndUtmAreExact) {
    const Transform toUtm(kRdNap, Srs::epsg(32631)), back(Srs::epsg(32631), kRdNap);
    double worst = 0.0;
    for (double x = -7000.0; x <= 300000.0; x += 15350.0)
        for (double y = 289000.0; y <= 629000.0; y += 17000.0) {
            const Coord3 p{x, y, -12.5};
            const Coord3 q = back.apply(toUtm.apply(p));
            worst = std::max({worst, std::abs(q.x - p.x), std::abs(q.y - p.y)});
            EXPECT_EQ(q.z, p.z) << "heights pass unchanged";
            const Coord3 r = convert(kWgs84, kRd, convert(kRd, kWgs84, p));
            worst = std::max({worst, std::abs(r.x - p.x), std::abs(r.y - p.y)});
        }
    EXPECT_LT(worst, 1e-6) << "metres";
}

TEST(RdNewTest, napHeightsPassUnchangedAndGapsStayGaps) {
    // Strata carries no quasi-geoid: a NAP height is neither an ellipsoidal height nor turned
    // into one, so it leaves the conversion as it came in, in both directions.
    const Coord3 g = convert(kRdNap, kWgs84h, {155000.0, 463000.0, -31.25});
    EXPECT_EQ(g.z, -31.25);
    EXPECT_EQ(convert(kWgs84h, kRdNap, {52.0, 5.0, 7.5}).z, 7.5);
    const Coord3 gap = convert(kRd, kWgs84, {std::nan(""), 463000.0, 2.0});
    EXPECT_TRUE(std::isnan(gap.x) && std::isnan(gap.y));
    EXPECT_EQ(gap.z, 2.0);
    EXPECT_TRUE(kRd.isConvertible());
    EXPECT_TRUE(kRdNap.isConvertible());
}

TEST(RdNewTest, pointsThatAreNotOnTheGridSayWhy) {
    try {
        (void)convert(kWgs84, kRd, {-52.0, -175.0, 0.0}); // the antipode's side
        FAIL();
    } catch (const ValueError& e) {
        EXPECT_NE(std::string(e.what()).find("more than 90 degrees from the origin"),
                  std::string::npos)
            << e.what();
    }
    EXPECT_THROW((void)convert(kRd, kWgs84, {INFINITY, 0.0, 0.0}), ValueError);
    EXPECT_THROW((void)convert(kRd, kWgs84, {155000.0, 1e300, 0.0}), ValueError);
}

} // namespace
} // namespace strata::srs
