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

} // namespace
} // namespace strata::io
