// Axis order, labels, units, kinds and names of every CRS Strata knows, and the standard-zone
// helper.

#include "srs/SrsTestSupport.hpp"
#include "strata/srs/Srs.hpp"
#include "strata/util/Error.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <string>
#include <vector>

using namespace strata;
using namespace strata::srs;
using strata::srs::test::contains;

namespace {

std::vector<AxisDirection> directions(const Srs& s) {
    std::vector<AxisDirection> d;
    for (const Axis& a : s.axes()) {
        d.push_back(a.direction);
    }
    return d;
}

std::string abbreviations(const Srs& s) {
    std::string text;
    for (const Axis& a : s.axes()) {
        text += (text.empty() ? "" : " ") + a.abbreviation;
    }
    return text;
}

} // namespace

TEST(SrsAxesTest, wgs84GeographicAxisOrders) {
    using D = AxisDirection;
    Srs s4326 = Srs::epsg(4326);
    EXPECT_EQ(s4326.kind(), SrsKind::Geographic2D);
    EXPECT_EQ(s4326.dimension(), 2);
    EXPECT_EQ(s4326.axisLabels(), "Lat Long");  // as in the CIS 1.1 examples
    EXPECT_EQ(abbreviations(s4326), "Lat Lon"); // as in EPSG
    EXPECT_EQ(s4326.uomLabels(), "deg deg");
    EXPECT_EQ(directions(s4326), (std::vector<D>{D::North, D::East}));
    EXPECT_EQ(s4326.name(), "WGS 84");

    Srs s4979 = Srs::epsg(4979);
    EXPECT_EQ(s4979.kind(), SrsKind::Geographic3D);
    EXPECT_EQ(s4979.axisLabels(), "Lat Long h");
    EXPECT_EQ(s4979.uomLabels(), "deg deg m");
    EXPECT_EQ(directions(s4979), (std::vector<D>{D::North, D::East, D::Up}));

    EXPECT_EQ(Srs::crs84().axisLabels(), "Long Lat");
    EXPECT_EQ(directions(Srs::crs84()), (std::vector<D>{D::East, D::North}));
    EXPECT_EQ(Srs::crs84().kind(), SrsKind::Geographic2D);
    EXPECT_EQ(Srs::crs84h().axisLabels(), "Long Lat h");
    EXPECT_EQ(Srs::crs84h().dimension(), 3);
}

TEST(SrsAxesTest, geocentricAndLocalAxes) {
    using D = AxisDirection;
    Srs g = Srs::epsg(4978);
    EXPECT_EQ(g.kind(), SrsKind::Geocentric);
    EXPECT_EQ(g.axisLabels(), "X Y Z");
    EXPECT_EQ(g.uomLabels(), "m m m");
    EXPECT_EQ(directions(g), (std::vector<D>{D::GeocentricX, D::GeocentricY, D::GeocentricZ}));

    Srs enu = Srs::local({52.0, 4.0, 0.0});
    EXPECT_EQ(enu.axisLabels(), "E N U");
    EXPECT_EQ(enu.uomLabels(), "m m m");
    EXPECT_EQ(directions(enu), (std::vector<D>{D::East, D::North, D::Up}));
    EXPECT_TRUE(enu.isConvertible());
    EXPECT_TRUE(contains(enu.name(), "lat 52 deg"));
}

TEST(SrsAxesTest, everyUtmCodeIsEastingNorthingAndConvertible) {
    for (int zone = 1; zone <= 60; ++zone) {
        for (bool north : {true, false}) {
            Srs s = Srs::epsg((north ? 32600 : 32700) + zone);
            EXPECT_EQ(s, Srs::utm(zone, north));
            EXPECT_TRUE(s.isConvertible()) << s.shortId();
            EXPECT_EQ(s.kind(), SrsKind::Projected);
            EXPECT_EQ(s.axisLabels(), "E N");
            EXPECT_EQ(s.uomLabels(), "m m");
            EXPECT_EQ(s.name(), "WGS 84 / UTM zone " + std::to_string(zone) + (north ? "N" : "S"));
        }
    }
    // Neighbouring numbers are not UTM codes.
    for (int code : {32600, 32662, 32700, 32762}) {
        EXPECT_FALSE(Srs::epsg(code).isConvertible()) << code;
    }
}

TEST(SrsAxesTest, upsCodesListNorthingFirstExcept5041And5042) {
    using D = AxisDirection;
    Srs n = Srs::epsg(32661);
    EXPECT_EQ(n.axisLabels(), "N E");
    EXPECT_EQ(n.name(), "WGS 84 / UPS North (N,E)");
    EXPECT_EQ(directions(n), (std::vector<D>{D::South, D::South}));
    EXPECT_EQ(n.axes()[0].meridianDeg, 180.0);
    EXPECT_EQ(n.axes()[1].meridianDeg, 90.0);
    Srs s = Srs::epsg(32761);
    EXPECT_EQ(s.axisLabels(), "N E");
    EXPECT_EQ(directions(s), (std::vector<D>{D::North, D::North}));
    EXPECT_EQ(s.axes()[0].meridianDeg, 0.0);
    EXPECT_EQ(Srs::epsg(5041).axisLabels(), "E N");
    EXPECT_EQ(Srs::epsg(5042).axisLabels(), "E N");
    for (int code : {32661, 32761, 5041, 5042}) {
        EXPECT_TRUE(Srs::epsg(code).isConvertible()) << code;
        EXPECT_FALSE(Srs::epsg(code).axes()[0].meridianDeg == std::nullopt) << code;
    }
    EXPECT_EQ(Srs::epsg(32631).axes()[0].meridianDeg, std::nullopt);
}

TEST(SrsAxesTest, carriedCrsKnowTheirAxesButAreNotConvertible) {
    using D = AxisDirection;
    struct Case {
        int code;
        const char* labels;
        SrsKind kind;
        std::vector<D> dirs;
        const char* name;
    };
    // RD New and ETRS89 are convertible (RdNewTest, Etrs89 below); their axes are checked
    // here with the carried ones.
    const std::vector<int> convertible = {28992, 7415, 4258, 25831};
    for (int code : convertible) EXPECT_TRUE(Srs::epsg(code).isConvertible()) << code;
    const std::vector<Case> cases = {
        {28992, "X Y", SrsKind::Projected, {D::East, D::North}, "Amersfoort / RD New"},
        {7415,
         "X Y H",
         SrsKind::Compound,
         {D::East, D::North, D::Up},
         "Amersfoort / RD New + NAP height"},
        {27700, "E N", SrsKind::Projected, {D::East, D::North}, "OSGB36 / British National Grid"},
        {5709, "H", SrsKind::Vertical, {D::Up}, "NAP height"},
        {4258, "Lat Long", SrsKind::Geographic2D, {D::North, D::East}, "ETRS89"},
        {25831, "E N", SrsKind::Projected, {D::East, D::North}, "ETRS89 / UTM zone 31N"},
        {3035, "Y X", SrsKind::Projected, {D::North, D::East}, "ETRS89-extended / LAEA Europe"},
    };
    for (const Case& c : cases) {
        Srs s = Srs::epsg(c.code);
        EXPECT_EQ(s.axisLabels(), c.labels) << c.code;
        EXPECT_EQ(s.kind(), c.kind) << c.code;
        EXPECT_EQ(directions(s), c.dirs) << c.code;
        EXPECT_EQ(s.dimension(), int(c.dirs.size())) << c.code;
        EXPECT_EQ(s.name(), c.name) << c.code;
        EXPECT_TRUE(s.isAxisOrderKnown()) << c.code;
        if (std::find(convertible.begin(), convertible.end(), c.code) == convertible.end()) {
            EXPECT_FALSE(s.isConvertible()) << c.code;
        }
    }
    EXPECT_EQ(Srs::epsg(7415).uomLabels(), "m m m");
}

TEST(SrsAxesTest, utmForPointFollowsStandardZonesAndExceptions) {
    struct Case {
        double lat, lon;
        int code;
    };
    const std::vector<Case> cases = {
        {52.37, 4.90, 32631},   // Amsterdam
        {60.39, 5.32, 32632},   // Bergen: Norway's zone 32V reaches west to 3 E
        {60.39, 2.50, 32631},   // west of 3 E stays in 31V
        {78.22, 15.63, 32633},  // Longyearbyen: Svalbard's 33X spans 9-21 E
        {79.00, 8.00, 32631},   // Svalbard 31X spans 0-9 E
        {80.00, 32.00, 32635},  // Svalbard 35X spans 21-33 E
        {-33.92, 18.42, 32734}, // Cape Town
        {10.0, 180.0, 32601},   // the antimeridian belongs to zone 1
        {10.0, -180.0, 32601},  {10.0, 179.99, 32660},
        {10.0, 539.0, 32660},                        // any finite longitude: 539 E is 179 W
        {84.5, 0.0, 32661},                          // beyond 84 N: UPS North
        {90.0, 0.0, 32661},     {-80.5, 0.0, 32761}, // beyond 80 S: UPS South
        {0.0, 3.0, 32631},                           // the equator is north
    };
    for (const Case& c : cases) {
        EXPECT_EQ(Srs::utmForPoint(c.lat, c.lon), Srs::epsg(c.code)) << c.lat << " " << c.lon;
    }
    EXPECT_THROW(Srs::utmForPoint(std::nan(""), 0.0), ValueError);
    EXPECT_THROW(Srs::utmForPoint(91.0, 0.0), ValueError);
    EXPECT_THROW(Srs::utmForPoint(0.0, INFINITY), ValueError);
}

TEST(SrsAxesTest, convertibleListNamesTheSupportedSet) {
    std::string list = convertibleSrsList();
    for (const char* id : {"EPSG:4326", "EPSG:4979", "OGC:CRS84", "EPSG:4978", "EPSG:32601-32660",
                           "EPSG:32701-32760", "EPSG:32661", "EPSG:32761", "ENU:"}) {
        EXPECT_TRUE(contains(list, id)) << id;
    }
}
