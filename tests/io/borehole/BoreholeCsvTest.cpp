// Borehole CSV tables: one file or two, column names by defaults or options, lat/lon
// collars, feet, srs columns, delimiters, vertical-hole checks and errors with file:line.

#include "io/borehole/BoreholeTestUtil.hpp"

#include "strata/io/borehole/BoreholeRead.hpp"
#include "strata/util/Error.hpp"
#include "support/TempDir.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

namespace strata::io {
namespace {

using test::errorOf;
using test::hole;
using test::kTolM;

struct Pair {
    std::filesystem::path collars, intervals;
};

Pair writePair(const test::TempDir& dir, const std::string& collars, const std::string& intervals) {
    Pair p{dir / "collars.csv", dir / "intervals.csv"};
    test::writeFile(p.collars, collars);
    test::writeFile(p.intervals, intervals);
    return p;
}

TEST(BoreholeCsv, TwoFilesWithDefaultColumnNames) {
    test::TempDir dir("bhcsv_pair");
    auto p = writePair(dir,
                       "Hole ID,Easting,Northing,Elevation,Inclination,Azimuth\r\n"
                       "B2,100.5,200.25,-3.5,-90,45\r\n"
                       "B1,110,210,2.0,0,\r\n"
                       "B3,120,220,1.0,,\r\n",
                       "hole_id,top,base,lithology,legend_name\n"
                       "B1,2.0,5.0,SAND,\"fine sand, silty\"\n"
                       "B1,0,2,CLAY,Clay\n"
                       "B2,0,1.5,,\n"
                       "B2,3,4,CLAY,other name\n");
    auto set = readBoreholes(p.collars, p.intervals);
    EXPECT_EQ(set.srs, "");
    ASSERT_EQ(set.holes.size(), 3u);
    EXPECT_EQ(set.holes[0].id, "B2");
    EXPECT_DOUBLE_EQ(set.holes[0].collarZ, -3.5);
    EXPECT_EQ(set.holes[0].source, p.collars.string() + ":2");
    const auto& b1 = hole(set, "B1");
    ASSERT_EQ(b1.intervals.size(), 2u);
    EXPECT_EQ(b1.intervals[0].unit, "CLAY");
    EXPECT_EQ(b1.intervals[1].source, p.intervals.string() + ":2");
    const auto& b2 = hole(set, "B2");
    EXPECT_EQ(b2.intervals[0].unit, "");                // empty lithology: unknown
    EXPECT_NEAR(b2.intervals[1].topDepthM, 3.0, kTolM); // 1.5-3 m stays a gap
    EXPECT_TRUE(hole(set, "B3").intervals.empty());     // collar without log: kept
    EXPECT_EQ(set.units.at("SAND").name, "fine sand, silty");
    EXPECT_EQ(set.units.at("CLAY").name, "Clay"); // first name wins
    EXPECT_EQ(set.units.size(), 2u);
}

TEST(BoreholeCsv, OneFileLatLonFeetAndSemicolons) {
    test::TempDir dir("bhcsv_one");
    auto path = dir / "logs.csv";
    test::writeFile(path, "borehole;lat;lon;elevation;from;to;unit\n"
                          "W1;52,39;4,56;10;0;10;peat\n"
                          "W1;52,39;4,56;10;10;32,5;sand\n"
                          "W2;52,40;4,57;12;;;\n");
    BoreholeReadOptions o;
    o.depthUnit = LengthUnit::Foot;
    o.elevationUnit = LengthUnit::Foot;
    auto set = readBoreholes(path, o);
    EXPECT_EQ(set.srs, "OGC:CRS84"); // x = longitude, y = latitude
    ASSERT_EQ(set.holes.size(), 2u);
    const auto& w1 = hole(set, "W1");
    EXPECT_DOUBLE_EQ(w1.x, 4.56);
    EXPECT_DOUBLE_EQ(w1.y, 52.39);
    EXPECT_NEAR(w1.collarZ, 3.048, kTolM);
    EXPECT_NEAR(w1.intervals[1].baseDepthM, 32.5 * 0.3048, kTolM);
    EXPECT_TRUE(hole(set, "W2").intervals.empty());
}

TEST(BoreholeCsv, ColumnOptionsAndSrsColumn) {
    test::TempDir dir("bhcsv_opts");
    auto path = dir / "logs.csv";
    test::writeFile(path, "\xEF\xBB\xBFname\tE\tN\tZ\tcrs\tdepth1\tdepth2\tstrat\n"
                          "A\t1\t2\t3\tEPSG:28992\t0\t1\tx\n"
                          "A\t1\t2\t3\tepsg:28992\t1\t2\ty\n");
    BoreholeReadOptions o;
    o.columns.id = "NAME";
    o.columns.x = "e";
    o.columns.y = "n";
    o.columns.from = "depth1";
    o.columns.to = "depth2";
    o.columns.unit = "strat";
    auto set = readBoreholes(path, o);
    EXPECT_EQ(set.srs, "EPSG:28992");
    EXPECT_EQ(hole(set, "A").intervals.size(), 2u);

    o.srs = "EPSG:7415";
    auto m = errorOf<ParseError>([&] { readBoreholes(path, o); });
    EXPECT_EQ(m, path.string() +
                     ":2: srs 'EPSG:28992' differs from 'EPSG:7415' (the srs option); one "
                     "borehole set has one SRS");
    o.srs.clear();
    o.columns.unit = "lithology";
    m = errorOf<ParseError>([&] { readBoreholes(path, o); });
    EXPECT_EQ(m, path.string() + ":1: no column 'lithology' (--columns unit=lithology, library "
                                 "option columns.unit); the file's columns are name, E, N, Z, "
                                 "crs, depth1, depth2, strat");
}

TEST(BoreholeCsv, ErrorsNameFileAndLine) {
    test::TempDir dir("bhcsv_errors");
    const auto path = dir / "logs.csv";
    const std::string header = "id,x,y,z,from,to,unit,dip\n";
    struct Case {
        std::string text, expect;
    };
    const Case cases[] = {
        {header + "A,1,2,3,0,1,c,\nA,1,2,4,1,3,d,\n",
         ":3: borehole 'A': collar (1, 2, 4) differs from the collar at " + path.string() + ":2"},
        {header + "A,1,x,3,0,1,c,\n", ":2:5: borehole 'A': y = 'x' is not a number"},
        {header + ",1,2,3,0,1,c,\n", ":2:1: empty hole id (column id)"},
        {header + "A,1,2,3,0,1,c,,9\n", ":2:16: row has 9 fields but the header (line 1) has 8"},
        {header + "A,1,2,3,0,\"1,c,\n", ":2:11: the quoted field opened here is never closed"},
        {"id,x,y,from,to,unit\n",
         ":1: no collar elevation (ground level) column; name it with --columns z=NAME (library "
         "option columns.z); the file's columns are id, x, y, from, to, unit"},
        {"id,z,from,to,unit\n", ":1: no collar position columns"},
        {"id,x,y,z,unit\n", ":1: no interval depth columns"},
        {"id,x,y,z,from,to\n", ":1: no unit column"},
        {"\n\n", ": the file is empty; expected a CSV header line"},
    };
    for (const auto& c : cases) {
        test::writeFile(path, c.text);
        auto m = errorOf<ParseError>([&] { readBoreholes(path); });
        EXPECT_EQ(m.rfind(path.string() + c.expect, 0), 0u) << m;
    }
    test::writeFile(path, "id,lat,lon,z,from,to,unit\nA,91,0,0,0,1,c\n");
    auto m = errorOf<ValueError>([&] { readBoreholes(path); });
    EXPECT_EQ(m, path.string() + ":2: borehole 'A': latitude 91 degrees not in [-90, 90]");
    EXPECT_THROW(readBoreholes(dir / "missing.csv"), IoError);
}

TEST(BoreholeCsv, IntervalWithoutCollarAndInclinationConventions) {
    test::TempDir dir("bhcsv_nocollar");
    auto p = writePair(dir, "id,x,y,z,incl\nA,0,0,0,0.5\nB,0,0,0,89.5\n",
                       "id,from,to,unit\nA,0,1,c\nC,0,1,c\n");
    // An interval of a hole without a collar is left out with a note, not the file.
    auto set = readBoreholes(p.collars, p.intervals);
    ASSERT_EQ(set.notes.size(), 1u);
    EXPECT_EQ(set.notes[0].kind, field::ReadNoteKind::MissingPosition);
    EXPECT_EQ(set.notes[0].source, p.intervals.string() + ":3");
    EXPECT_NE(set.notes[0].message.find("borehole 'C' has no collar in " + p.collars.string()),
              std::string::npos);
    // inclination: 0.5 degrees from vertical is vertical within the default 1 degree; with a
    // tolerance of 0.1 degrees the hole is desurveyed (89.5 degrees below horizontal).
    test::writeFile(p.intervals, "id,from,to,unit\nA,0,1,c\n");
    auto loose = readBoreholes(p.collars, p.intervals);
    EXPECT_EQ(loose.holes.size(), 2u);
    EXPECT_NEAR(hole(loose, "A").intervals[0].baseDepthM, 1.0, kTolM);
    BoreholeReadOptions tight;
    tight.verticalToleranceDeg = 0.1;
    // (B's 89.5 from vertical is then 0.5 degrees below horizontal: desurveyed too.)
    auto desurveyed = readBoreholes(p.collars, p.intervals, tight);
    ASSERT_EQ(desurveyed.notes.size(), 2u);
    EXPECT_EQ(desurveyed.notes[0].kind, field::ReadNoteKind::Desurveyed);
    EXPECT_EQ(desurveyed.notes[0].hole, "A");
    EXPECT_NEAR(hole(desurveyed, "A").intervals[0].baseDepthM,
                std::sin(89.5 * std::numbers::pi / 180.0), 1e-12);
    tight.verticalToleranceDeg = -1;
    EXPECT_THROW(readBoreholes(p.collars, p.intervals, tight), ValueError);
}

} // namespace
} // namespace strata::io

namespace strata::io {
namespace {

TEST(BoreholeCsv, InclinedHolesAreDesurveyedAndPlaceholdersTakenAsVertical) {
    // dip -60 towards azimuth 180 (south): per metre along the hole sin 60 down, 0.5 south.
    test::TempDir dir("bhcsv_desurvey");
    const auto path = dir / "logs.csv";
    test::writeFile(path, "id,x,y,z,from,to,unit,dip,azimuth\n"
                          "A,100,200,5,0,4,c,-60,180\nA,100,200,5,4,8,d,-60,180\n"
                          "B,300,200,5,0,4,c,9090,\nB,300,200,5,4,8,d,9090,\n"
                          "C,500,200,5,0,4,c,0,\n");
    auto set = readBoreholes(path);
    const auto& a = hole(set, "A");
    const double s60 = std::sqrt(3.0) / 2.0;
    EXPECT_NEAR(a.intervals[1].baseDepthM, 8.0 * s60, 1e-12);
    EXPECT_NEAR(a.intervals[0].midY, 200.0 - 1.0, 1e-12); // 2 m along: 1 m south
    EXPECT_NEAR(a.intervals[0].midX, 100.0, 1e-9);
    EXPECT_NEAR(a.y, 200.0 - 2.0, 1e-12); // half its 8 m length
    EXPECT_NEAR(hole(set, "B").intervals[1].baseDepthM, 8.0, 1e-12);
    EXPECT_NEAR(hole(set, "C").intervals[0].baseDepthM, 4.0, 1e-12);
    std::size_t bad = 0, desurveyed = 0;
    for (const auto& n : set.notes) {
        bad += n.kind == field::ReadNoteKind::BadOrientation;
        desurveyed += n.kind == field::ReadNoteKind::Desurveyed;
    }
    EXPECT_EQ(bad, 2u); // B's 9090 once (its first row decides), C's horizontal dip
    EXPECT_EQ(desurveyed, 1u);
}

} // namespace
} // namespace strata::io
