// The repair rules of every borehole reader, on small CSV logs with the quirks of real files:
// overlaps of centimetres and millimetres, float noise, duplicates, gaps, intervals inside the
// one above; each repair a note naming hole, file and line, and an error under strict reading.

#include "io/borehole/BoreholeTestUtil.hpp"

#include "strata/io/borehole/BoreholeRead.hpp"
#include "strata/util/Error.hpp"
#include "support/TempDir.hpp"

#include <gtest/gtest.h>

namespace strata::io {
namespace {

using field::ReadNoteKind;
using test::errorOf;
using test::hole;
using test::kTolM;

constexpr const char* kHeader = "id,x,y,z,from,to,unit\n";

field::BoreholeSet readLog(const test::TempDir& dir, const std::string& rows,
                           const BoreholeReadOptions& o = {}) {
    test::writeFile(dir / "log.csv", kHeader + rows);
    return readBoreholes(dir / "log.csv", o);
}

std::size_t countOf(const field::BoreholeSet& set, ReadNoteKind kind) {
    std::size_t n = 0;
    for (const auto& note : set.notes)
        n += note.kind == kind ? 1 : 0;
    return n;
}

const field::ReadNote& onlyNote(const field::BoreholeSet& set, ReadNoteKind kind) {
    for (const auto& note : set.notes)
        if (note.kind == kind)
            return note;
    ADD_FAILURE() << "no note of kind " << field::readNoteKindName(kind);
    throw std::runtime_error("missing note");
}

TEST(BoreholeRepair, DecimetreOverlapStartsTheLowerIntervalAtTheUpperBase) {
    // A driller's description overlapping the logged core by 0.1 m (a real AGS 4 file).
    test::TempDir dir("repair_overlap");
    auto set = readLog(dir, "H,0,0,10,0,19.97,CLAY\nH,0,0,10,19.97,20.10,SAND\n"
                            "H,0,0,10,20.00,23.00,GRAVEL\n");
    const auto& h = hole(set, "H");
    ASSERT_EQ(h.intervals.size(), 3u);
    EXPECT_NEAR(h.intervals[2].topDepthM, 20.10, kTolM);
    EXPECT_NEAR(h.intervals[2].baseDepthM, 23.00, kTolM);
    const auto& n = onlyNote(set, ReadNoteKind::Overlap);
    EXPECT_EQ(n.hole, "H");
    EXPECT_EQ(n.source, (dir / "log.csv").string() + ":4");
    EXPECT_NE(n.message.find("interval 20-23 m overlaps interval 19.97-20.1 m"), std::string::npos)
        << n.message;
    EXPECT_NE(n.message.find("now starts at 20.1 m"), std::string::npos) << n.message;
    EXPECT_TRUE(field::isRepair(n.kind));
}

TEST(BoreholeRepair, StrictReadingRefusesTheSameRepairAsAnError) {
    test::TempDir dir("repair_strict");
    BoreholeReadOptions strict;
    strict.strict = true;
    auto m = errorOf<ParseError>([&] {
        readLog(dir, "H,0,0,10,19.97,20.10,SAND\nH,0,0,10,20.00,23.00,GRAVEL\n", strict);
    });
    EXPECT_NE(m.find((dir / "log.csv").string() + ":3: borehole 'H': interval 20-23 m overlaps"),
              std::string::npos)
        << m;
    EXPECT_NE(m.find("--strict"), std::string::npos) << m;
}

TEST(BoreholeRepair, AnUpsideDownIntervalIsLeftOutNotTheFile) {
    // One row with from and to swapped among good holes: that interval goes, with its line.
    test::TempDir dir("repair_upside");
    const std::string rows = "A,0,0,5,0,3,sand\nA,0,0,5,9,3,clay\nB,100,0,5,0,4,sand\n";
    auto set = readLog(dir, rows);
    ASSERT_EQ(set.holes.size(), 2u);
    EXPECT_EQ(hole(set, "A").intervals.size(), 1u);
    EXPECT_EQ(hole(set, "B").intervals.size(), 1u);
    const auto& n = onlyNote(set, ReadNoteKind::BadDepth);
    EXPECT_EQ(n.source, (dir / "log.csv").string() + ":3");
    EXPECT_EQ(n.message,
              "borehole 'A': base depth 3 m is above the top depth 9 m: the interval is left out");
    EXPECT_TRUE(field::isRepair(n.kind));
    BoreholeReadOptions strict;
    strict.strict = true;
    auto m = errorOf<ParseError>([&] { readLog(dir, rows, strict); });
    EXPECT_NE(m.find(":3: borehole 'A': base depth 3 m is above the top depth 9 m"),
              std::string::npos)
        << m;
}

TEST(BoreholeRepair, ALogWrittenWithNegativeDepthsIsReadAsDepths) {
    // Depths as negative numbers below the collar, as some exports write them; a hole with
    // one interval above the collar among positive depths loses only that interval.
    test::TempDir dir("repair_negative");
    auto set = readLog(dir, "A,0,0,5,0,-3,sand\nA,0,0,5,-3,-9.5,clay\n"
                            "B,100,0,5,-1,2,peat\nB,100,0,5,2,4,sand\n");
    const auto& a = hole(set, "A");
    ASSERT_EQ(a.intervals.size(), 2u);
    EXPECT_EQ(a.intervals[0].topDepthM, 0.0);
    EXPECT_EQ(a.intervals[0].baseDepthM, 3.0);
    EXPECT_EQ(a.intervals[1].baseDepthM, 9.5);
    EXPECT_EQ(a.intervals[1].unit, "clay");
    const auto& b = hole(set, "B");
    ASSERT_EQ(b.intervals.size(), 1u);
    EXPECT_EQ(b.intervals[0].unit, "sand");
    ASSERT_EQ(countOf(set, ReadNoteKind::BadDepth), 2u);
    EXPECT_NE(set.notes[0].message.find("borehole 'A': every depth is negative"),
              std::string::npos)
        << set.notes[0].message;
    bool aboveCollar = false;
    for (const auto& n : set.notes)
        aboveCollar = aboveCollar || n.message == "borehole 'B': top depth -1 m is above the "
                                                  "collar (depths are measured downward from "
                                                  "it): the interval is left out";
    EXPECT_TRUE(aboveCollar);
}

TEST(BoreholeRepair, MissingValuesLeaveOutWhatTheyTouchNotTheFile) {
    // A data frame's export: NaN and N/A for missing numbers, an empty base depth.
    test::TempDir dir("repair_missing");
    auto set = readLog(dir, "A,0,0,NaN,0,3,sand\n"   // no ground level: hole left out
                            "B,N/A,5,2,0,4,sand\n"   // no position: hole left out
                            "C,10,0,5,0,2,peat\nC,10,0,5,2,,clay\nC,10,0,5,nan,6,sand\n"
                            "D,20,0,5,0,4,sand\n");
    ASSERT_EQ(set.holes.size(), 2u);
    const auto& c = hole(set, "C");
    ASSERT_EQ(c.intervals.size(), 1u); // the rows without a base or a top are left out
    EXPECT_EQ(c.intervals[0].unit, "peat");
    EXPECT_EQ(hole(set, "D").intervals.size(), 1u);
    EXPECT_EQ(countOf(set, ReadNoteKind::MissingGroundLevel), 1u);
    EXPECT_EQ(countOf(set, ReadNoteKind::MissingPosition), 1u);
    ASSERT_EQ(countOf(set, ReadNoteKind::MissingDepth), 2u);
    const auto& n = onlyNote(set, ReadNoteKind::MissingDepth);
    EXPECT_EQ(n.source, (dir / "log.csv").string() + ":5");
    EXPECT_EQ(n.message, "borehole 'C': interval without a base depth (to is empty or not a "
                         "value): left out");
    // A unit code that reads like a missing value stays a unit.
    set = readLog(dir, "E,0,0,1,0,2,NA\n");
    EXPECT_EQ(hole(set, "E").intervals.at(0).unit, "NA");
    BoreholeReadOptions strict;
    strict.strict = true;
    EXPECT_THROW(readLog(dir, "C,10,0,5,0,2,peat\nC,10,0,5,2,,clay\n", strict), ParseError);
}

TEST(BoreholeRepair, FloatNoiseIsSnappedWithoutAWord) {
    // 26.189999999999998 after 26.19: a depth written through a float64 round trip.
    test::TempDir dir("repair_noise");
    auto set = readLog(dir, "H,0,0,10,0,26.19,CLAY\nH,0,0,10,26.189999999999998,30,SAND\n");
    const auto& h = hole(set, "H");
    ASSERT_EQ(h.intervals.size(), 2u);
    EXPECT_EQ(h.intervals[1].topDepthM, h.intervals[0].baseDepthM); // exactly, no sliver
    EXPECT_TRUE(set.notes.empty());
    BoreholeReadOptions strict;
    strict.strict = true;
    EXPECT_NO_THROW(readLog(dir, "H,0,0,10,0,26.19,CLAY\nH,0,0,10,26.189999999999998,30,SAND\n",
                            strict));
}

TEST(BoreholeRepair, SubMillimetreDifferencesAreSnappedAndCountedOnce) {
    test::TempDir dir("repair_snap");
    auto set = readLog(dir, "H,0,0,10,0,2.0004,CLAY\nH,0,0,10,2,3,SAND\nH,0,0,10,3.0006,4,PEAT\n");
    const auto& h = hole(set, "H");
    EXPECT_EQ(h.intervals[1].topDepthM, h.intervals[0].baseDepthM);
    EXPECT_EQ(h.intervals[2].topDepthM, h.intervals[1].baseDepthM);
    ASSERT_EQ(set.notes.size(), 1u);
    EXPECT_EQ(set.notes[0].kind, ReadNoteKind::DepthNoise);
    EXPECT_NE(set.notes[0].message.find("2 depth(s) within 0.001 m"), std::string::npos);
    EXPECT_FALSE(field::isRepair(ReadNoteKind::DepthNoise));
}

TEST(BoreholeRepair, ToleranceDecidesWhatIsNoise) {
    // A well-tops table whose tops lie 9 mm above the previous base.
    test::TempDir dir("repair_tol");
    const std::string rows = "W,0,0,5,0,10.009,A\nW,0,0,5,10,20,B\n";
    auto byDefault = readLog(dir, rows);
    EXPECT_EQ(countOf(byDefault, ReadNoteKind::Overlap), 1u);
    EXPECT_NEAR(hole(byDefault, "W").intervals[1].topDepthM, 10.009, kTolM);
    BoreholeReadOptions loose;
    loose.depthToleranceM = 0.01;
    auto snapped = readLog(dir, rows, loose);
    EXPECT_EQ(countOf(snapped, ReadNoteKind::Overlap), 0u);
    EXPECT_EQ(countOf(snapped, ReadNoteKind::DepthNoise), 1u);
}

TEST(BoreholeRepair, DuplicatesAndNestedIntervalsAreDroppedGapsStay) {
    test::TempDir dir("repair_dup");
    auto set = readLog(dir, "H,0,0,10,0,5,CLAY\nH,0,0,10,0,5,CLAY\nH,0,0,10,1,4,SAND\n"
                            "H,0,0,10,6,8,PEAT\n");
    const auto& h = hole(set, "H");
    ASSERT_EQ(h.intervals.size(), 2u);
    EXPECT_EQ(h.intervals[0].unit, "CLAY");
    EXPECT_EQ(h.intervals[1].unit, "PEAT");
    EXPECT_NEAR(h.intervals[1].topDepthM, 6.0, kTolM); // the 5-6 m gap is unknown
    EXPECT_EQ(countOf(set, ReadNoteKind::Duplicate), 1u);
    EXPECT_EQ(countOf(set, ReadNoteKind::Overlap), 1u);
    EXPECT_NE(onlyNote(set, ReadNoteKind::Overlap).message.find("lies within the interval above"),
              std::string::npos);
    const auto& gap = onlyNote(set, ReadNoteKind::Gap);
    EXPECT_NE(gap.message.find("gap of 1 m between 0-5 m and 6-8 m"), std::string::npos)
        << gap.message;
    EXPECT_EQ(gap.source, (dir / "log.csv").string() + ":5");
}

TEST(BoreholeRepair, ThousandsOfIntervalsWithNoiseStayCanonical) {
    // 5000 intervals of 1 cm, every boundary written with float noise of 1e-12 m.
    test::TempDir dir("repair_many");
    std::string rows;
    for (int k = 0; k < 5000; ++k)
        rows += "H,0,0,0," + std::to_string(k * 0.01 + 1e-12) + "," +
                std::to_string((k + 1) * 0.01) + "," + (k % 2 ? "A" : "B") + "\n";
    auto set = readLog(dir, rows);
    const auto& h = hole(set, "H");
    ASSERT_EQ(h.intervals.size(), 5000u);
    for (std::size_t k = 1; k < h.intervals.size(); ++k)
        ASSERT_EQ(h.intervals[k].topDepthM, h.intervals[k - 1].baseDepthM) << k;
    EXPECT_EQ(countOf(set, ReadNoteKind::Overlap) + countOf(set, ReadNoteKind::Gap), 0u);
}

} // namespace
} // namespace strata::io
