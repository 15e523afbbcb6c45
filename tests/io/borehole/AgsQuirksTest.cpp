// AGS files as site investigations deliver them: a hole without coordinates or ground level
// among others, a group split into two blocks, straight inclined holes, placeholder
// inclinations, an empty or named grid reference, a file without strata.

#include "io/borehole/BoreholeTestUtil.hpp"

#include "strata/io/borehole/BoreholeRead.hpp"
#include "strata/util/Error.hpp"
#include "support/TempDir.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

namespace strata::io {
namespace {

using field::ReadNoteKind;
using test::errorOf;
using test::hole;

constexpr double kTol = 1e-9;

field::BoreholeSet readAgsText(const test::TempDir& dir, const std::string& text,
                               const BoreholeReadOptions& o = {}) {
    test::writeFile(dir / "site.ags", text);
    return readBoreholes(dir / "site.ags", o);
}

std::vector<const field::ReadNote*> notesOf(const field::BoreholeSet& set, ReadNoteKind kind) {
    std::vector<const field::ReadNote*> found;
    for (const auto& n : set.notes)
        if (n.kind == kind)
            found.push_back(&n);
    return found;
}

/// AGS 4 with LOCA rows given verbatim and two strata per hole A, B, C.
std::string ags4(const std::string& locaRows) {
    return "\"GROUP\",\"LOCA\"\r\n"
           "\"HEADING\",\"LOCA_ID\",\"LOCA_NATE\",\"LOCA_NATN\",\"LOCA_GL\",\"LOCA_GREF\"\r\n"
           "\"UNIT\",\"\",\"m\",\"m\",\"m\",\"\"\r\n"
           "\"TYPE\",\"ID\",\"2DP\",\"2DP\",\"2DP\",\"X\"\r\n" +
           locaRows + "\r\n\"GROUP\",\"GEOL\"\r\n"
           "\"HEADING\",\"LOCA_ID\",\"GEOL_TOP\",\"GEOL_BASE\",\"GEOL_LEG\"\r\n"
           "\"UNIT\",\"\",\"m\",\"m\",\"\"\r\n"
           "\"TYPE\",\"ID\",\"2DP\",\"2DP\",\"PA\"\r\n"
           "\"DATA\",\"A\",\"0\",\"2\",\"CLAY\"\r\n\"DATA\",\"A\",\"2\",\"5\",\"SAND\"\r\n"
           "\"DATA\",\"B\",\"0\",\"1\",\"CLAY\"\r\n\"DATA\",\"B\",\"1\",\"4\",\"SAND\"\r\n"
           "\"DATA\",\"C\",\"0\",\"3\",\"CLAY\"\r\n\"DATA\",\"C\",\"3\",\"6\",\"SAND\"\r\n";
}

TEST(AgsQuirks, AHoleWithoutCoordinatesIsLeftOutNotTheFile) {
    test::TempDir dir("ags_nocoords");
    auto set = readAgsText(dir, ags4("\"DATA\",\"A\",\"100\",\"200\",\"5\",\"\"\r\n"
                                     "\"DATA\",\"B\",\"\",\"\",\"5\",\"\"\r\n"
                                     "\"DATA\",\"C\",\"120\",\"220\",\"4\",\"\"\r\n"));
    ASSERT_EQ(set.holes.size(), 2u);
    EXPECT_EQ(set.holes[0].id, "A");
    EXPECT_EQ(set.holes[1].id, "C");
    auto dropped = notesOf(set, ReadNoteKind::MissingPosition);
    ASSERT_EQ(dropped.size(), 1u);
    EXPECT_EQ(dropped[0]->hole, "B");
    EXPECT_EQ(dropped[0]->source, (dir / "site.ags").string() + ":6");
    EXPECT_NE(dropped[0]->message.find("borehole 'B' has no coordinates"), std::string::npos);
    BoreholeReadOptions strict;
    strict.strict = true;
    auto m = errorOf<ParseError>([&] {
        readAgsText(dir, ags4("\"DATA\",\"A\",\"100\",\"200\",\"5\",\"\"\r\n"
                              "\"DATA\",\"B\",\"\",\"\",\"5\",\"\"\r\n"
                              "\"DATA\",\"C\",\"120\",\"220\",\"4\",\"\"\r\n"),
                    strict);
    });
    EXPECT_NE(m.find("site.ags:6: borehole 'B' has no coordinates"), std::string::npos) << m;
}

TEST(AgsQuirks, AHoleWithoutGroundLevelIsLeftOutOrKeptForADem) {
    test::TempDir dir("ags_nogl");
    const std::string rows = "\"DATA\",\"A\",\"100\",\"200\",\"5\",\"\"\r\n"
                             "\"DATA\",\"B\",\"110\",\"210\",\"\",\"\"\r\n"
                             "\"DATA\",\"C\",\"120\",\"220\",\"4\",\"\"\r\n";
    auto set = readAgsText(dir, ags4(rows));
    EXPECT_EQ(set.holes.size(), 2u);
    auto dropped = notesOf(set, ReadNoteKind::MissingGroundLevel);
    ASSERT_EQ(dropped.size(), 1u);
    EXPECT_NE(dropped[0]->message.find("borehole 'B' has no ground level"), std::string::npos);
    BoreholeReadOptions keep;
    keep.keepMissingGroundLevel = true;
    auto kept = readAgsText(dir, ags4(rows), keep);
    ASSERT_EQ(kept.holes.size(), 3u);
    EXPECT_TRUE(std::isnan(hole(kept, "B").collarZ));
    EXPECT_EQ(hole(kept, "B").intervals.size(), 2u);
}

TEST(AgsQuirks, EmptyGridReferenceIsAnAssumptionSaidOnce) {
    test::TempDir dir("ags_gref");
    auto set = readAgsText(dir, ags4("\"DATA\",\"A\",\"100\",\"200\",\"5\",\"\"\r\n"
                                     "\"DATA\",\"B\",\"110\",\"210\",\"5\",\"\"\r\n"
                                     "\"DATA\",\"C\",\"120\",\"220\",\"4\",\"\"\r\n"));
    EXPECT_EQ(set.srs, "EPSG:27700");
    auto assumed = notesOf(set, ReadNoteKind::AssumedSrs);
    ASSERT_EQ(assumed.size(), 1u);
    EXPECT_NE(assumed[0]->message.find("LOCA_GREF is empty or absent: coordinates assumed to be "
                                       "EPSG:27700"),
              std::string::npos);
    EXPECT_FALSE(field::isRepair(ReadNoteKind::AssumedSrs));
    auto irish = readAgsText(dir, ags4("\"DATA\",\"A\",\"100\",\"200\",\"5\",\"Irish Grid\"\r\n"
                                       "\"DATA\",\"B\",\"110\",\"210\",\"5\",\"\"\r\n"
                                       "\"DATA\",\"C\",\"120\",\"220\",\"4\",\"IG\"\r\n"));
    EXPECT_EQ(irish.srs, "EPSG:29903");
    EXPECT_TRUE(notesOf(irish, ReadNoteKind::AssumedSrs).empty());
    auto m = errorOf<ParseError>([&] {
        readAgsText(dir, ags4("\"DATA\",\"A\",\"100\",\"200\",\"5\",\"OSGB\"\r\n"
                              "\"DATA\",\"B\",\"110\",\"210\",\"5\",\"ITM\"\r\n"
                              "\"DATA\",\"C\",\"120\",\"220\",\"4\",\"\"\r\n"));
    });
    EXPECT_NE(m.find("site.ags:6: LOCA_GREF = 'ITM' differs from 'OSGB'"), std::string::npos)
        << m;
    m = errorOf<ParseError>([&] {
        readAgsText(dir, ags4("\"DATA\",\"A\",\"100\",\"200\",\"5\",\"Mars grid\"\r\n"));
    });
    EXPECT_NE(m.find("LOCA_GREF = 'Mars grid' is not a grid reference"), std::string::npos) << m;
}

TEST(AgsQuirks, AFileWithoutGeolSaysWhatItHas) {
    test::TempDir dir("ags_nogeol");
    const std::string cpt = "\"GROUP\",\"PROJ\"\r\n\"HEADING\",\"PROJ_ID\"\r\n\"DATA\",\"P\"\r\n"
                            "\"GROUP\",\"LOCA\"\r\n\"HEADING\",\"LOCA_ID\",\"LOCA_NATE\"\r\n"
                            "\"DATA\",\"CPT1\",\"1\"\r\n"
                            "\"GROUP\",\"SCPG\"\r\n\"HEADING\",\"LOCA_ID\"\r\n\"DATA\",\"CPT1\"\r\n"
                            "\"GROUP\",\"SCPT\"\r\n\"HEADING\",\"LOCA_ID\",\"SCPT_DPTH\"\r\n"
                            "\"DATA\",\"CPT1\",\"0.5\"\r\n";
    auto m = errorOf<ParseError>([&] { readAgsText(dir, cpt); });
    EXPECT_NE(m.find("site.ags: no GEOL group, so there are no strata to model: the file has "
                     "PROJ, LOCA, SCPG, SCPT (cone tests, which log no strata)"),
              std::string::npos)
        << m;
}

/// AGS 3 with a HOLE group in two blocks: positions in the first, user columns in the second.
const std::string kSplitHole =
    "\"**HOLE\"\r\n"
    "\"*HOLE_ID\",\"*HOLE_NATE\",\"*HOLE_NATN\",\"*HOLE_GL\"\r\n"
    "\"<UNITS>\",\"m\",\"m\",\"m\"\r\n"
    "\"A\",\"1000\",\"2000\",\"10\"\r\n"
    "\"B\",\"1010\",\"2010\",\"\"\r\n"
    "\r\n"
    "\"**HOLE\"\r\n"
    "\"*HOLE_ID\",\"*?HOLE_CONTRACTOR\",\"*HOLE_GL\"\r\n"
    "\"A\",\"Acme Drilling\",\"\"\r\n"
    "\"B\",\"Acme Drilling\",\"11.5\"\r\n"
    "\r\n"
    "\"**GEOL\"\r\n"
    "\"*HOLE_ID\",\"*GEOL_TOP\",\"*GEOL_BASE\",\"*GEOL_LEG\"\r\n"
    "\"A\",\"0\",\"3\",\"CLAY\"\r\n"
    "\"B\",\"0\",\"4\",\"CLAY\"\r\n";

TEST(AgsQuirks, AGroupSplitIntoTwoBlocksIsMergedByItsKey) {
    test::TempDir dir("ags_split");
    auto set = readAgsText(dir, kSplitHole);
    ASSERT_EQ(set.holes.size(), 2u);
    EXPECT_DOUBLE_EQ(hole(set, "A").collarZ, 10.0);
    EXPECT_DOUBLE_EQ(hole(set, "B").collarZ, 11.5); // filled from the second block
    EXPECT_DOUBLE_EQ(hole(set, "B").x, 1010.0);
    auto merged = notesOf(set, ReadNoteKind::MergedGroups);
    ASSERT_EQ(merged.size(), 1u);
    EXPECT_EQ(merged[0]->source, (dir / "site.ags").string() + ":7");
    EXPECT_FALSE(field::isRepair(ReadNoteKind::MergedGroups));
}

/// AGS 3 hole A with HOLE_INCL / HOLE_ORNT, 0-10 m and 10-20 m along the hole.
std::string inclinedAgs3(const std::string& incl, const std::string& ornt) {
    return "\"**HOLE\"\r\n"
           "\"*HOLE_ID\",\"*HOLE_NATE\",\"*HOLE_NATN\",\"*HOLE_GL\",\"*HOLE_INCL\","
           "\"*HOLE_ORNT\",\"*HOLE_TYPE\"\r\n"
           "\"A\",\"1000\",\"2000\",\"10\",\"" + incl + "\",\"" + ornt + "\",\"RC\"\r\n"
           "\"**GEOL\"\r\n"
           "\"*HOLE_ID\",\"*GEOL_TOP\",\"*GEOL_BASE\",\"*GEOL_LEG\"\r\n"
           "\"A\",\"0\",\"10\",\"CLAY\"\r\n"
           "\"A\",\"10\",\"20\",\"SAND\"\r\n";
}

TEST(AgsQuirks, AStraightInclinedHoleIsDesurveyed) {
    // 60 degrees below horizontal towards the east: per metre along the hole sin 60 down and
    // cos 60 = 0.5 east.
    test::TempDir dir("ags_inclined");
    auto set = readAgsText(dir, inclinedAgs3("60", "90"));
    const auto& a = hole(set, "A");
    const double s60 = std::sqrt(3.0) / 2.0;
    ASSERT_EQ(a.intervals.size(), 2u);
    EXPECT_NEAR(a.intervals[0].topDepthM, 0.0, kTol);
    EXPECT_NEAR(a.intervals[0].baseDepthM, 10 * s60, kTol);
    EXPECT_NEAR(a.intervals[1].baseDepthM, 20 * s60, kTol);
    EXPECT_NEAR(a.intervals[0].midX, 1002.5, kTol); // 5 m along: 2.5 m east
    EXPECT_NEAR(a.intervals[1].midX, 1007.5, kTol);
    EXPECT_NEAR(a.intervals[1].midY, 2000.0, kTol);
    EXPECT_NEAR(a.x, 1005.0, kTol); // half its 20 m logged length
    EXPECT_NEAR(a.y, 2000.0, kTol);
    auto d = notesOf(set, ReadNoteKind::Desurveyed);
    ASSERT_EQ(d.size(), 1u);
    EXPECT_NE(d[0]->message.find("60 degrees below horizontal, azimuth 90 degrees"),
              std::string::npos)
        << d[0]->message;
    // Towards the north-west (315 degrees): offsets -sin 45, +cos 45 of the horizontal part.
    auto nw = readAgsText(dir, inclinedAgs3("45", "315"));
    const double h = 10.0 * std::cos(std::numbers::pi / 4); // horizontal at 10 m along
    EXPECT_NEAR(hole(nw, "A").x, 1000.0 - h * std::sin(std::numbers::pi / 4), 1e-9);
    EXPECT_NEAR(hole(nw, "A").y, 2000.0 + h * std::cos(std::numbers::pi / 4), 1e-9);
    EXPECT_NEAR(hole(nw, "A").intervals[1].baseDepthM, 20.0 * std::sin(std::numbers::pi / 4),
                1e-9);
}

TEST(AgsQuirks, PlaceholderInclinationsAreTakenAsVertical) {
    test::TempDir dir("ags_placeholder");
    for (const char* incl : {"0", "9090", "135", "n/a"}) {
        auto set = readAgsText(dir, inclinedAgs3(incl, ""));
        const auto& a = hole(set, "A");
        EXPECT_NEAR(a.intervals[1].baseDepthM, 20.0, kTol) << incl;
        EXPECT_DOUBLE_EQ(a.x, 1000.0) << incl;
        auto bad = notesOf(set, ReadNoteKind::BadOrientation);
        ASSERT_EQ(bad.size(), 1u) << incl;
        EXPECT_NE(bad[0]->message.find("HOLE_INCL = '" + std::string(incl) + "' degrees"),
                  std::string::npos)
            << bad[0]->message;
    }
    auto vertical = readAgsText(dir, inclinedAgs3("90", "0"));
    EXPECT_TRUE(vertical.notes.empty() ||
                notesOf(vertical, ReadNoteKind::BadOrientation).empty());
    EXPECT_TRUE(notesOf(vertical, ReadNoteKind::Desurveyed).empty());
}

TEST(AgsQuirks, AStratumWithoutBaseEndsAtTheFinalDepthOrIsLeftOut) {
    test::TempDir dir("ags_nobase");
    const std::string text =
        "\"**HOLE\"\r\n"
        "\"*HOLE_ID\",\"*HOLE_NATE\",\"*HOLE_NATN\",\"*HOLE_GL\",\"*HOLE_FDEP\"\r\n"
        "\"A\",\"1000\",\"2000\",\"10\",\"12.5\"\r\n"
        "\"B\",\"1010\",\"2000\",\"10\",\"\"\r\n"
        "\"**GEOL\"\r\n"
        "\"*HOLE_ID\",\"*GEOL_TOP\",\"*GEOL_BASE\",\"*GEOL_LEG\"\r\n"
        "\"A\",\"0\",\"4\",\"CLAY\"\r\n"
        "\"A\",\"4\",\"\",\"CHALK\"\r\n"
        "\"B\",\"0\",\"3\",\"CLAY\"\r\n"
        "\"B\",\"3\",\"\",\"CHALK\"\r\n"
        "\"B\",\"\",\"5\",\"SAND\"\r\n";
    auto set = readAgsText(dir, text);
    const auto& a = hole(set, "A");
    ASSERT_EQ(a.intervals.size(), 2u);
    EXPECT_NEAR(a.intervals[1].baseDepthM, 12.5, kTol); // closed at HOLE_FDEP
    EXPECT_EQ(hole(set, "B").intervals.size(), 1u);      // no final depth: left out
    auto notes = notesOf(set, ReadNoteKind::MissingDepth);
    ASSERT_EQ(notes.size(), 3u);
    EXPECT_NE(notes[0]->message.find("ends at the hole's final depth 12.5 m (HOLE_FDEP)"),
              std::string::npos)
        << notes[0]->message;
    EXPECT_NE(notes[1]->message.find("has no GEOL_BASE and the hole no final depth"),
              std::string::npos);
    EXPECT_NE(notes[2]->message.find("GEOL row without GEOL_TOP: left out"), std::string::npos);
    EXPECT_EQ(notes[2]->source, (dir / "site.ags").string() + ":11");
}

} // namespace
} // namespace strata::io

namespace strata::io {
namespace {

TEST(AgsQuirksFile, AFileWhoseEveryHoleIsLeftOutSaysWhy) {
    test::TempDir dir("ags_allout");
    test::writeFile(dir / "site.ags", "\"**HOLE\"\r\n\"*HOLE_ID\",\"*HOLE_NATE\",\"*HOLE_NATN\","
                                      "\"*HOLE_GL\"\r\n\"A\",\"\",\"\",\"5\"\r\n"
                                      "\"**GEOL\"\r\n\"*HOLE_ID\",\"*GEOL_TOP\",\"*GEOL_BASE\","
                                      "\"*GEOL_LEG\"\r\n\"A\",\"0\",\"2\",\"CLAY\"\r\n");
    auto m = test::errorOf<ParseError>([&] { readBoreholes(dir / "site.ags"); });
    EXPECT_NE(m.find("site.ags: no borehole with a position, a ground level and strata is left "
                     "to model: " +
                     (dir / "site.ags").string() + ":3: borehole 'A' has no coordinates"),
              std::string::npos)
        << m;
}

} // namespace
} // namespace strata::io
