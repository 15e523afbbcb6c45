// Borehole CSV layouts of real exports read by default column names (geost tables, US well
// tops), the unit column preferred among several (noted), RFC 4180 records, and holes left
// out for a missing position or ground level.

#include "io/borehole/BoreholeTestUtil.hpp"

#include "strata/io/borehole/BoreholeRead.hpp"
#include "strata/util/Error.hpp"
#include "support/TempDir.hpp"

#include <gtest/gtest.h>

#include <cmath>

namespace strata::io {
namespace {

using field::ReadNoteKind;
using test::errorOf;
using test::hole;

std::size_t countNotes(const field::BoreholeSet& set, ReadNoteKind kind) {
    std::size_t n = 0;
    for (const auto& note : set.notes)
        n += note.kind == kind;
    return n;
}

const field::ReadNote* findNote(const field::BoreholeSet& set, ReadNoteKind kind) {
    for (const auto& note : set.notes)
        if (note.kind == kind)
            return &note;
    return nullptr;
}

TEST(BoreholeCsvLayout, GeostTablePrefersTheStratigraphicColumn) {
    test::TempDir dir("bhcsv_geost");
    auto path = dir / "geost.csv";
    test::writeFile(path, "nr,x,y,surface,end,top,bottom,lith,strat_2003\n"
                          "B31,120000,480000,1.5,10,0,2.5,K,NAWA\n"
                          "B31,120000,480000,1.5,10,2.5,10,Z,BXWI\n");
    auto set = readBoreholes(path);
    const auto& b = hole(set, "B31");
    EXPECT_DOUBLE_EQ(b.collarZ, 1.5);
    ASSERT_EQ(b.intervals.size(), 2u);
    EXPECT_EQ(b.intervals[0].unit, "NAWA");
    EXPECT_DOUBLE_EQ(b.intervals[1].baseDepthM, 10.0);
    const auto* note = findNote(set, ReadNoteKind::ColumnChoice);
    ASSERT_NE(note, nullptr);
    EXPECT_EQ(note->source, path.string() + ":1");
    EXPECT_NE(note->message.find("'strat_2003'"), std::string::npos) << note->message;
    EXPECT_NE(note->message.find("lith"), std::string::npos) << note->message;

    // Only the lithology: taken without a note.
    test::writeFile(path, "nr,x,y,surface,end,top,bottom,lith\nB1,1,2,3,4,0,4,K\n");
    set = readBoreholes(path);
    EXPECT_EQ(hole(set, "B1").intervals[0].unit, "K");
    EXPECT_EQ(countNotes(set, ReadNoteKind::ColumnChoice), 0u);
}

TEST(BoreholeCsvLayout, UsWellTopsNameAltitudeTopBaseFormation) {
    test::TempDir dir("bhcsv_tops");
    auto path = dir / "tops.csv";
    test::writeFile(path, "name,x,y,altitude,top,base,formation,md\n"
                          "W-1,500000,4100000,120,0,35,Alluvium,35\n"
                          "W-1,500000,4100000,120,35,80,Ogallala,80\n"
                          "W-2,501000,4100000,118,0,40,Alluvium,40\n");
    auto set = readBoreholes(path);
    ASSERT_EQ(set.holes.size(), 2u);
    EXPECT_DOUBLE_EQ(hole(set, "W-1").collarZ, 120.0);
    EXPECT_EQ(hole(set, "W-1").intervals[1].unit, "Ogallala");
    EXPECT_EQ(set.units.at("Alluvium").name, "Alluvium"); // `name` is the hole, not the unit
}

TEST(BoreholeCsvLayout, MoreDefaultNames) {
    test::TempDir dir("bhcsv_names");
    auto path = dir / "logs.csv";
    const std::pair<const char*, const char*> layouts[] = {
        {"id,x,y,ground_level,top,bottom,geology_code\n", "A,1,2,3,0,1,c\n"},
        {"id,x,y,maaiveld,top,base,lith\n", "A,1,2,3,0,1,c\n"},
        {"id,x,y,elevation,from,to,formation\n", "A,1,2,3,0,1,c\n"},
        {"nr;x;y;surface;top;bottom;strat\n", "A;1;2;3,0;0;1;c\n"},
    };
    for (const auto& [header, row] : layouts) {
        test::writeFile(path, std::string(header) + row);
        auto set = readBoreholes(path);
        ASSERT_EQ(set.holes.size(), 1u) << header;
        EXPECT_DOUBLE_EQ(set.holes[0].collarZ, 3.0) << header;
        EXPECT_EQ(set.holes[0].intervals.at(0).unit, "c") << header;
    }
}

TEST(BoreholeCsvLayout, HeadersWithUnitsSpacesAndCamelCaseAreFound) {
    // Spreadsheet exports: "Hole ID", "X (m)", "Z [m NAP]", "Depth From (m)", "BoreholeID".
    test::TempDir dir("bhcsv_headers");
    test::writeFile(dir / "a.csv", "Hole ID,X (m),Y (m),Z [m NAP],Depth From (m),Depth To (m),"
                                   "Lithology\nA,10,20,1.5,0,3,sand\n");
    test::writeFile(dir / "b.csv", "BoreholeID;Easting;Northing;Elevation;Top;Bottom;Formation\n"
                                   "A;10;20;1,5;0;3;sand\n");
    for (const char* name : {"a.csv", "b.csv"}) {
        SCOPED_TRACE(name);
        const auto set = readBoreholes(dir / name);
        const auto& h = hole(set, "A");
        EXPECT_EQ(h.x, 10.0);
        EXPECT_EQ(h.collarZ, 1.5);
        ASSERT_EQ(h.intervals.size(), 1u);
        EXPECT_EQ(h.intervals[0].baseDepthM, 3.0);
        EXPECT_EQ(h.intervals[0].unit, "sand");
    }
}

TEST(BoreholeCsvLayout, AHeaderUnitOtherThanTheOneReadIsAnError) {
    // Feet read as metres would put every depth 3.28 times too shallow.
    test::TempDir dir("bhcsv_header_units");
    const auto path = dir / "ft.csv";
    test::writeFile(path, "id,x,y,z (ft),from [ft],to [ft],unit\nA,0,0,10,0,10,sand\n");
    auto m = errorOf<ParseError>([&] { readBoreholes(path); });
    EXPECT_EQ(m, path.string() + ":1: column 'from [ft]' gives depths in feet; read them with "
                                 "--depth-unit ft (library option depthUnit)");
    BoreholeReadOptions o;
    o.depthUnit = LengthUnit::Foot;
    m = errorOf<ParseError>([&] { readBoreholes(path, o); });
    EXPECT_NE(m.find("column 'z (ft)' gives collar elevations in feet"), std::string::npos) << m;
    o.elevationUnit = LengthUnit::Foot;
    const auto set = readBoreholes(path, o);
    const auto& h = hole(set, "A");
    EXPECT_NEAR(h.collarZ, 3.048, 1e-9);
    EXPECT_NEAR(h.intervals.at(0).baseDepthM, 3.048, 1e-9);
    m = errorOf<ParseError>([&] {
        test::writeFile(path, "id,x,y,z,from (m),to (m),unit\nA,0,0,10,0,10,sand\n");
        readBoreholes(path, o);
    });
    EXPECT_NE(m.find("column 'from (m)' gives depths in metres, but --depth-unit ft was given"),
              std::string::npos)
        << m;
}

TEST(BoreholeCsvLayout, MissingColumnNamesTheOptionAndTheColumns) {
    test::TempDir dir("bhcsv_missing");
    auto path = dir / "logs.csv";
    test::writeFile(path, "x,y,z,from,to,unit\n1,2,3,0,1,c\n");
    auto m = errorOf<ParseError>([&] { readBoreholes(path); });
    EXPECT_EQ(m, path.string() + ":1: no hole id column; name it with --columns id=NAME (library "
                                 "option columns.id); the file's columns are x, y, z, from, to, "
                                 "unit");
}

TEST(BoreholeCsvLayout, QuotedLineBreaksCrlfAndDecimalCommas) {
    test::TempDir dir("bhcsv_rfc");
    auto path = dir / "logs.csv";
    test::writeFile(path, "\xEF\xBB\xBFid;x;y;z;from;to;unit;remark\r\n"
                          "A;1,5;2;3;0;1,25;c;\"wet;\r\nsoft\"\r\n"
                          "A;1,5;2;3;1,25;2;d;\r\n");
    auto set = readBoreholes(path);
    const auto& a = hole(set, "A");
    EXPECT_DOUBLE_EQ(a.x, 1.5);
    ASSERT_EQ(a.intervals.size(), 2u);
    EXPECT_DOUBLE_EQ(a.intervals[0].baseDepthM, 1.25);
    EXPECT_EQ(a.intervals[1].source, path.string() + ":4"); // the record after the 2-line one
}

TEST(BoreholeCsvLayout, HoleWithoutPositionIsLeftOutWithANote) {
    test::TempDir dir("bhcsv_nopos");
    auto path = dir / "logs.csv";
    test::writeFile(path, "id,x,y,z,from,to,unit\n"
                          "A,1,2,3,0,1,c\n"
                          "B,,,3,0,1,c\n"
                          "B,,,3,1,2,d\n");
    auto set = readBoreholes(path);
    ASSERT_EQ(set.holes.size(), 1u);
    ASSERT_EQ(countNotes(set, ReadNoteKind::MissingPosition), 1u);
    const auto* note = findNote(set, ReadNoteKind::MissingPosition);
    EXPECT_EQ(note->hole, "B");
    EXPECT_EQ(note->source, path.string() + ":3");
    BoreholeReadOptions strict;
    strict.strict = true;
    auto m = errorOf<ParseError>([&] { readBoreholes(path, strict); });
    EXPECT_EQ(m.rfind(path.string() + ":3: borehole 'B' has no position", 0), 0u) << m;

    // Two files: the collar row is left out, and so are its intervals.
    auto collars = dir / "collars.csv", intervals = dir / "intervals.csv";
    test::writeFile(collars, "id,x,y,z\nA,1,2,3\nB,,,4\n");
    test::writeFile(intervals, "id,from,to,unit\nA,0,1,c\nB,0,1,c\n");
    set = readBoreholes(collars, intervals);
    ASSERT_EQ(set.holes.size(), 1u);
    EXPECT_EQ(findNote(set, ReadNoteKind::MissingPosition)->source, collars.string() + ":3");
}

TEST(BoreholeCsvLayout, HoleWithoutGroundLevelIsLeftOutOrKept) {
    test::TempDir dir("bhcsv_nogl");
    auto path = dir / "logs.csv";
    // B's second row gives a ground level: the hole stays out (its first row decided).
    test::writeFile(path, "id,x,y,z,from,to,unit\nA,1,2,3,0,1,c\nB,5,6,,0,1,c\nB,5,6,4,1,2,d\n");
    auto set = readBoreholes(path);
    ASSERT_EQ(set.holes.size(), 1u);
    const auto* note = findNote(set, ReadNoteKind::MissingGroundLevel);
    ASSERT_NE(note, nullptr);
    EXPECT_EQ(note->hole, "B");
    EXPECT_EQ(note->source, path.string() + ":3");

    BoreholeReadOptions keep;
    keep.keepMissingGroundLevel = true;
    test::writeFile(path, "id,x,y,z,from,to,unit\nA,1,2,3,0,1,c\nB,5,6,,0,1,c\nB,5,6,,1,2,d\n");
    set = readBoreholes(path, keep);
    ASSERT_EQ(set.holes.size(), 2u);
    EXPECT_TRUE(std::isnan(hole(set, "B").collarZ));
    EXPECT_EQ(hole(set, "B").intervals.size(), 2u);
    EXPECT_EQ(countNotes(set, ReadNoteKind::MissingGroundLevel), 0u);
}

} // namespace
} // namespace strata::io
