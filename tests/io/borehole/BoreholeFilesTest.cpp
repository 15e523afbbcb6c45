// Several borehole files into one set: files and directories, one SRS, unique hole ids.

#include "io/borehole/BoreholeTestUtil.hpp"

#include "strata/io/borehole/BoreholeRead.hpp"
#include "strata/util/Error.hpp"
#include "support/TempDir.hpp"

#include <gtest/gtest.h>

namespace strata::io {
namespace {

using test::errorOf;
using test::hole;

TEST(BoreholeFiles, FilesAndADirectoryMakeOneSet) {
    test::TempDir dir("bh_files");
    std::filesystem::create_directories(dir / "more");
    test::writeFile(dir / "a.csv", "id,x,y,z,from,to,unit,srs\nA,0,0,1,0,2,CLAY,EPSG:28992\n");
    test::writeFile(dir / "more" / "c.csv", "id,x,y,z,from,to,unit\nC,20,0,1,0,4,PEAT\n");
    test::writeFile(dir / "more" / "b.csv",
                    "id,x,y,z,from,to,unit,srs\nB,10,0,1,0,3,SAND,"
                    "urn:ogc:def:crs:EPSG::28992\n");
    test::writeFile(dir / "more" / "readme.md", "not a borehole file\n");
    auto set = readBoreholeFiles({dir / "a.csv", dir / "more"});
    ASSERT_EQ(set.holes.size(), 3u);
    EXPECT_EQ(set.holes[0].id, "A");
    EXPECT_EQ(set.holes[1].id, "B"); // a directory's files in name order
    EXPECT_EQ(set.holes[2].id, "C");
    EXPECT_EQ(set.srs, "EPSG:28992");
    EXPECT_EQ(set.units.size(), 3u);
    EXPECT_EQ(boreholeFilesIn(dir / "more").size(), 2u);
}

TEST(BoreholeFiles, TheSameHoleInTwoFilesIsAnErrorUnlessIdentical) {
    test::TempDir dir("bh_dup");
    test::writeFile(dir / "a.csv", "id,x,y,z,from,to,unit\nA,0,0,1,0,2,CLAY\n");
    test::writeFile(dir / "b.csv", "id,x,y,z,from,to,unit\nA,0,0,1,0,2,CLAY\nB,5,5,1,0,1,X\n");
    auto set = readBoreholeFiles({dir / "a.csv", dir / "b.csv"});
    EXPECT_EQ(set.holes.size(), 2u);
    ASSERT_EQ(set.notes.size(), 1u);
    EXPECT_EQ(set.notes[0].kind, field::ReadNoteKind::Duplicate);
    EXPECT_NE(set.notes[0].message.find("repeats the identical log of " +
                                        (dir / "a.csv").string() + ":2"),
              std::string::npos);
    test::writeFile(dir / "b.csv", "id,x,y,z,from,to,unit\nA,0,0,1,0,3,CLAY\n");
    auto m = errorOf<ParseError>([&] { readBoreholeFiles({dir / "a.csv", dir / "b.csv"}); });
    EXPECT_NE(m.find((dir / "b.csv").string() + ":2: borehole 'A' is also in " +
                     (dir / "a.csv").string()),
              std::string::npos)
        << m;
}

TEST(BoreholeFiles, FilesInDifferentSrsAreAnErrorNamingBoth) {
    test::TempDir dir("bh_srs");
    test::writeFile(dir / "a.csv", "id,x,y,z,from,to,unit,srs\nA,0,0,1,0,2,CLAY,EPSG:28992\n");
    test::writeFile(dir / "b.csv", "id,x,y,z,from,to,unit,srs\nB,0,0,1,0,2,CLAY,EPSG:27700\n");
    auto m = errorOf<ParseError>([&] { readBoreholeFiles({dir / "a.csv", dir / "b.csv"}); });
    EXPECT_NE(m.find((dir / "b.csv").string() + ": SRS 'EPSG:27700' differs from 'EPSG:28992' of " +
                     (dir / "a.csv").string()),
              std::string::npos)
        << m;
    std::filesystem::create_directories(dir / "empty");
    EXPECT_THROW(readBoreholeFiles({dir / "empty"}), IoError);
}

TEST(BoreholeFiles, AFileInAnotherConvertibleSrsIsConvertedToTheFirstFilesSrs) {
    // A BRO delivery in ETRS89 (lat/lon) beside logs in RD New: the set stays in RD New.
    test::TempDir dir("bh_reproject");
    test::writeFile(dir / "a.csv", "id,x,y,z,from,to,unit,srs\nA,135000,456000,1,0,2,CLAY,EPSG:28992\n");
    // ETRS89 lat/lon of RD (135321.218, 456900.429), as PROJ gives it (Etrs89Test).
    test::writeFile(dir / "b.csv",
                    "id,lat,lon,z,from,to,unit,srs\nB,52.1,5.1,1,0,3,SAND,EPSG:4258\n");
    auto set = readBoreholeFiles({dir / "a.csv", dir / "b.csv"});
    EXPECT_EQ(set.srs, "EPSG:28992");
    const auto& b = hole(set, "B");
    EXPECT_NEAR(b.x, 135321.218, 0.01);
    EXPECT_NEAR(b.y, 456900.429, 0.01);
    EXPECT_EQ(b.collarZ, 1.0); // heights pass unchanged
    ASSERT_EQ(set.notes.size(), 1u);
    EXPECT_EQ(set.notes[0].kind, field::ReadNoteKind::Reprojected);
    EXPECT_FALSE(field::isRepair(set.notes[0].kind));
    EXPECT_EQ(set.notes[0].message, "the holes of this file, in EPSG:4258, were converted to "
                                    "EPSG:28992 of " + (dir / "a.csv").string());
    // The other way round the set is in ETRS89, x = longitude as the readers keep it.
    set = readBoreholeFiles({dir / "b.csv", dir / "a.csv"});
    EXPECT_EQ(set.srs, "EPSG:4258");
    EXPECT_NEAR(hole(set, "A").x, 5.1 - 321.218 / 68600.0, 1e-3); // ~68.6 km per degree here
    EXPECT_NEAR(hole(set, "A").y, 52.1 - 900.429 / 111250.0, 1e-3);
}

TEST(BoreholeFiles, ACollarsTableIsTheCollarsOfTheIntervalTablesBesideIt) {
    // The usual export: collars in one table, intervals in others (CRLF, BOM and all).
    test::TempDir dir("bh_pair");
    test::writeFile(dir / "collars.csv",
                    "\xEF\xBB\xBFhole_id,easting,northing,ground_level_m\r\nA,0,0,1\r\nB,10,0,2\r\n"
                    "C,20,0,3\r\n");
    test::writeFile(dir / "intervals.csv", "hole_id,from,to,unit\nA,0,2,CLAY\nB,0,3,SAND\n");
    test::writeFile(dir / "more_intervals.csv", "hole_id,top,bottom,lith\nC,0,4,PEAT\n");
    auto set = readBoreholeFiles({dir.path()});
    ASSERT_EQ(set.holes.size(), 3u);
    const auto pair = readBoreholes(dir / "collars.csv", dir / "intervals.csv");
    ASSERT_EQ(pair.holes.size(), 3u); // C: a collar without intervals in that pair
    for (int k = 0; k < 2; ++k) {
        EXPECT_EQ(set.holes[std::size_t(k)].id, pair.holes[std::size_t(k)].id);
        EXPECT_EQ(set.holes[std::size_t(k)].collarZ, pair.holes[std::size_t(k)].collarZ);
        ASSERT_EQ(set.holes[std::size_t(k)].intervals.size(), 1u);
        EXPECT_EQ(set.holes[std::size_t(k)].intervals[0].unit,
                  pair.holes[std::size_t(k)].intervals[0].unit);
    }
    const auto& c = hole(set, "C");
    EXPECT_EQ(c.collarZ, 3.0);
    ASSERT_EQ(c.intervals.size(), 1u);
    EXPECT_EQ(c.intervals[0].unit, "PEAT");
    EXPECT_EQ(c.intervals[0].baseDepthM, 4.0);
}

TEST(BoreholeFiles, TwoCollarsTablesForIntervalsAreAnErrorNamingThem) {
    test::TempDir dir("bh_pair2");
    test::writeFile(dir / "a.csv", "id,x,y,z\nA,0,0,1\n");
    test::writeFile(dir / "b.csv", "id,x,y,z\nB,0,0,1\n");
    test::writeFile(dir / "i.csv", "id,from,to,unit\nA,0,1,CLAY\n");
    auto m = errorOf<ParseError>([&] { readBoreholeFiles({dir.path()}); });
    EXPECT_NE(m.find((dir / "a.csv").string() + ", " + (dir / "b.csv").string() +
                     " all hold collars only"),
              std::string::npos)
        << m;
    EXPECT_NE(m.find("--intervals"), std::string::npos) << m;
    // Collars alone are still not a borehole set.
    std::filesystem::remove(dir / "i.csv");
    m = errorOf<ParseError>([&] { readBoreholeFiles({dir.path()}); });
    EXPECT_NE(m.find("no interval depth columns"), std::string::npos) << m;
}

} // namespace
} // namespace strata::io
