// BRO XML boreholes from small documents the tests write: BHR-GT, BHR-G and BHR-P in both
// delivery forms, any prefixes, several holes per file, the SRS choice and its notes, and the
// hostile or broken files the hardened XML input must refuse.

#include "io/borehole/BoreholeTestUtil.hpp"
#include "io/borehole/BroXmlTestDocs.hpp"

#include "strata/io/borehole/BoreholeRead.hpp"
#include "strata/util/Error.hpp"
#include "support/TempDir.hpp"

#include <gtest/gtest.h>

#include <cmath>

namespace strata::io {
namespace {

using test::errorOf;
using test::kTolM;
namespace bro = test::bro;

/// Write `text` as `name` in a fresh folder and read it.
struct Doc {
    test::TempDir dir{"bro_xml"};
    std::filesystem::path path;
    Doc(const std::string& name, const std::string& text) : path(dir / name) {
        test::writeFile(path, text);
    }
    field::BoreholeSet read(const BoreholeReadOptions& o = {}) const {
        return readBoreholes(path, o);
    }
};

bool hasNote(const field::BoreholeSet& s, field::ReadNoteKind kind, const std::string& text) {
    for (const auto& n : s.notes)
        if (n.kind == kind && n.message.find(text) != std::string::npos)
            return true;
    return false;
}

/// The default hole of BroXmlTestDocs, read in RD New on NAP.
void expectDefaultHole(const field::BoreholeSet& s, const std::string& id) {
    EXPECT_EQ(s.srs, "EPSG:28992");
    ASSERT_EQ(s.holes.size(), 1u);
    const auto& h = s.holes[0];
    EXPECT_EQ(h.id, id);
    EXPECT_DOUBLE_EQ(h.x, 155000.5);
    EXPECT_DOUBLE_EQ(h.y, 463000.25);
    EXPECT_DOUBLE_EQ(h.collarZ, 1.25);
    ASSERT_EQ(h.intervals.size(), 2u);
    EXPECT_NEAR(h.intervals[0].topDepthM, 0.0, kTolM);
    EXPECT_NEAR(h.intervals[0].baseDepthM, 1.2, kTolM);
    EXPECT_EQ(h.intervals[0].unit, "zand");
    EXPECT_NEAR(h.intervals[1].topDepthM, 1.2, kTolM);
    EXPECT_NEAR(h.intervals[1].baseDepthM, 3.5, kTolM);
    EXPECT_EQ(h.intervals[1].unit, "klei");
    EXPECT_EQ(s.units.size(), 2u);
    EXPECT_TRUE(s.notes.empty()) << s.notes.front().message;
}

TEST(BroXmlRead, EveryObjectInBothFormsReadsTheSameHole) {
    for (const auto& d : {bro::gt(), bro::g(), bro::p()}) {
        SCOPED_TRACE(d.object);
        Doc dispatch("dispatch.xml", bro::dispatch(d, {bro::Hole{}}));
        EXPECT_EQ(detectBoreholeFormat(dispatch.path), BoreholeFormat::BroXml);
        expectDefaultHole(dispatch.read(), "BHR000000000001");
        bro::Hole h;
        h.id = "HB-7";
        Doc request("request.xml", bro::registration(d, h));
        expectDefaultHole(request.read(), "HB-7");
    }
}

TEST(BroXmlRead, Utf16DocumentsAreDetectedAndRead) {
    // A delivery saved as UTF-16 (little or big endian, with its byte-order mark).
    std::string text = bro::dispatch(bro::gt(), {bro::Hole{}});
    const std::string decl = "encoding=\"UTF-8\"";
    ASSERT_NE(text.find(decl), std::string::npos);
    text.replace(text.find(decl), decl.size(), "encoding=\"UTF-16\"");
    for (bool be : {false, true}) {
        std::string wide = be ? "\xFE\xFF" : "\xFF\xFE";
        for (char c : text) { // the documents are ASCII
            wide += be ? '\0' : c;
            wide += be ? c : '\0';
        }
        Doc d("utf16.xml", wide);
        EXPECT_EQ(detectBoreholeFormat(d.path), BoreholeFormat::BroXml);
        expectDefaultHole(d.read(), "BHR000000000001");
    }
}

TEST(BroXmlRead, PrefixesDoNotMatterOnlyNamespaces) {
    bro::Prefixes odd{"a", "z9", "q", "geo"};
    for (const auto& d : {bro::gt(), bro::g(), bro::p()}) {
        SCOPED_TRACE(d.object);
        expectDefaultHole(Doc("odd.xml", bro::dispatch(d, {bro::Hole{}}, odd)).read(),
                          "BHR000000000001");
        expectDefaultHole(Doc("odd-request.xml", bro::registration(d, bro::Hole{}, odd)).read(),
                          "BHR000000000001");
    }
    // The right local names in a foreign namespace are not BRO elements.
    std::string text = bro::dispatch(bro::gt(), {bro::Hole{}});
    const std::string uri = bro::gt().dsUri;
    text.replace(text.find(uri), uri.size(), "http://example.org/not-bro/dsbhr-gt/2.1");
    auto message = errorOf<ParseError>([&] { Doc("foreign.xml", text).read(); });
    EXPECT_NE(message.find("not a BRO XML document"), std::string::npos) << message;
}

TEST(BroXmlRead, AllBoreholesOfADispatchAreRead) {
    bro::Hole a, b, c;
    a.id = "BHR000000000011";
    b.id = "BHR000000000012";
    b.rd = {{155100.0, 463100.0}};
    b.offset = -0.5;
    b.layers = {{0.0, 0.4, "veen"}, {0.4, 2.0, ""}};
    c.id = "BHR000000000013";
    c.layers = {};
    Doc doc("three.xml", bro::dispatch(bro::g(), {a, b, c}));
    auto s = doc.read();
    ASSERT_EQ(s.holes.size(), 3u);
    EXPECT_EQ(s.holes[0].id, a.id);
    EXPECT_EQ(s.holes[1].id, b.id);
    EXPECT_EQ(s.holes[2].id, c.id);
    EXPECT_DOUBLE_EQ(s.holes[1].x, 155100.0);
    EXPECT_DOUBLE_EQ(s.holes[1].collarZ, -0.5);
    ASSERT_EQ(s.holes[1].intervals.size(), 2u);
    EXPECT_EQ(s.holes[1].intervals[1].unit, "") << "a layer without a soil name is unknown";
    EXPECT_TRUE(s.holes[2].intervals.empty());
    EXPECT_EQ(s.units.size(), 3u); // zand, klei, veen
    const long line = bro::lineOf(test::readFile(doc.path), "<BHR_G_O gml:id=\"BRO_2\">");
    EXPECT_EQ(s.holes[1].source, doc.path.string() + ":" + std::to_string(line));
}

TEST(BroXmlRead, OnlyEtrs89IsReadAsLongitudeLatitudeWithANote) {
    bro::Hole h;
    h.rd.reset();
    h.etrs = {{52.0580097, 5.0152590}};
    auto s = Doc("etrs.xml", bro::dispatch(bro::p(), {h})).read();
    EXPECT_EQ(s.srs, "EPSG:4258");
    ASSERT_EQ(s.holes.size(), 1u);
    EXPECT_DOUBLE_EQ(s.holes[0].x, 5.0152590) << "x is the longitude";
    EXPECT_DOUBLE_EQ(s.holes[0].y, 52.0580097) << "y is the latitude";
    ASSERT_EQ(s.notes.size(), 1u);
    EXPECT_EQ(s.notes[0].kind, field::ReadNoteKind::AssumedSrs);
    EXPECT_NE(s.notes[0].message.find("no datum transformation"), std::string::npos)
        << s.notes[0].message;
    EXPECT_NE(s.notes[0].message.find("1 of 1 boreholes give no RD New"), std::string::npos)
        << s.notes[0].message;
}

TEST(BroXmlRead, OneHoleWithoutRdNewPutsTheWholeFileInEtrs89) {
    bro::Hole a, b;
    b.id = "BHR000000000002";
    b.rd.reset();
    b.etrs = {{52.2, 5.4}};
    Doc doc("mixed.xml", bro::dispatch(bro::gt(), {a, b}));
    auto s = doc.read();
    EXPECT_EQ(s.srs, "EPSG:4258");
    EXPECT_DOUBLE_EQ(s.holes[0].x, 5.3);
    EXPECT_DOUBLE_EQ(s.holes[0].y, 52.1);
    EXPECT_TRUE(hasNote(s, field::ReadNoteKind::AssumedSrs, "1 of 2 boreholes"));
    // Asking for RD New names the hole that has none.
    BoreholeReadOptions o;
    o.srs = "EPSG:28992";
    auto message = errorOf<ParseError>([&] { doc.read(o); });
    EXPECT_NE(message.find("'BHR000000000002' has no position in EPSG:28992"), std::string::npos)
        << message;
    // Asking for ETRS89 when RD New is there takes ETRS89.
    o.srs = "urn:ogc:def:crs:EPSG::4258";
    EXPECT_EQ(Doc("rd.xml", bro::dispatch(bro::gt(), {a})).read(o).srs, "EPSG:4258");
}

TEST(BroXmlRead, VerticalDatumOtherThanNapOrMissingIsNoted) {
    bro::Hole lat, none;
    lat.datum = "LAT";
    lat.offset = -27.5;
    none.datum = "";
    auto s = Doc("lat.xml", bro::dispatch(bro::gt(), {lat})).read();
    EXPECT_DOUBLE_EQ(s.holes.at(0).collarZ, -27.5);
    EXPECT_TRUE(hasNote(s, field::ReadNoteKind::AssumedSrs, "relative to LAT, not NAP"));
    s = Doc("none.xml", bro::dispatch(bro::gt(), {none})).read();
    EXPECT_TRUE(hasNote(s, field::ReadNoteKind::AssumedSrs, "taken as metres above NAP"));
}

TEST(BroXmlRead, HolesWithoutPositionOrSurfaceAreLeftOutWithNotes) {
    bro::Hole placed, lost, floating;
    lost.id = "BHR000000000002";
    lost.rd.reset();
    lost.etrs.reset();
    floating.id = "BHR000000000003";
    floating.offset.reset();
    Doc doc("partial.xml", bro::dispatch(bro::gt(), {placed, lost, floating}));
    auto s = doc.read();
    ASSERT_EQ(s.holes.size(), 1u);
    EXPECT_TRUE(hasNote(s, field::ReadNoteKind::MissingPosition, "'BHR000000000002'"));
    EXPECT_TRUE(hasNote(s, field::ReadNoteKind::MissingGroundLevel, "'BHR000000000003'"));
    BoreholeReadOptions o;
    o.keepMissingGroundLevel = true;
    s = doc.read(o);
    ASSERT_EQ(s.holes.size(), 2u);
    EXPECT_TRUE(std::isnan(s.holes[1].collarZ));
    o = {};
    o.strict = true;
    EXPECT_NE(errorOf<ParseError>([&] { doc.read(o); }).find("strict"), std::string::npos);
}

TEST(BroXmlRead, LowerBoundaryAboveUpperIsLeftOutWithTheLine) {
    bro::Hole h;
    h.layers = {{0.0, 1.0, "zand"}, {2.5, 1.5, "klei"}};
    Doc doc("upside.xml", bro::dispatch(bro::gt(), {h}));
    const std::string text = test::readFile(doc.path);
    // The layer's start tag is the line before its upperBoundary 2.5.
    const long line = bro::lineOf(text, ">2.5<") - 1;
    const auto set = doc.read();
    ASSERT_EQ(set.holes.size(), 1u);
    ASSERT_EQ(set.holes[0].intervals.size(), 1u); // the upside-down layer is left out
    EXPECT_TRUE(hasNote(set, field::ReadNoteKind::BadDepth, "is left out"));
    BoreholeReadOptions strict;
    strict.strict = true;
    auto message = errorOf<ParseError>([&] { doc.read(strict); });
    EXPECT_NE(message.find(doc.path.string() + ":" + std::to_string(line) + ":"), std::string::npos)
        << message;
    EXPECT_NE(message.find("base depth 1.5 m is above the top depth 2.5 m"), std::string::npos)
        << message;
}

TEST(BroXmlRead, OverlappingLayersAreRepairedAndRefusedWhenStrict) {
    bro::Hole h;
    h.layers = {{0.0, 2.0, "zand"}, {1.0, 3.0, "klei"}};
    Doc doc("overlap.xml", bro::dispatch(bro::g(), {h}));
    auto set = doc.read();
    ASSERT_EQ(set.holes.size(), 1u);
    ASSERT_EQ(set.holes[0].intervals.size(), 2u);
    EXPECT_DOUBLE_EQ(set.holes[0].intervals[1].topDepthM, 2.0); // the upper layer is kept
    EXPECT_TRUE(hasNote(set, field::ReadNoteKind::Overlap, "overlaps"));
    BoreholeReadOptions strict;
    strict.strict = true;
    auto message = errorOf<ParseError>([&] { doc.read(strict); });
    EXPECT_NE(message.find("overlaps"), std::string::npos) << message;
    EXPECT_NE(message.find("--strict"), std::string::npos) << message;
}

TEST(BroXmlRead, BadValuesNameTheirElementAndLine) {
    std::string text = bro::dispatch(bro::gt(), {bro::Hole{}});
    const long line = bro::lineOf(text, ">3.5<");
    text.replace(text.find(">3.5<"), 5, ">3,5<");
    auto message = errorOf<ParseError>([&] { Doc("comma.xml", text).read(); });
    EXPECT_NE(message.find(":" + std::to_string(line) + ":"), std::string::npos) << message;
    EXPECT_NE(message.find("lowerBoundary '3,5' is not a number"), std::string::npos) << message;

    text = bro::dispatch(bro::gt(), {bro::Hole{}});
    text.replace(text.find("uom=\"m\">3.5"), 9, "uom=\"cm\">350");
    message = errorOf<ParseError>([&] { Doc("cm.xml", text).read(); });
    EXPECT_NE(message.find("lowerBoundary is in 'cm'"), std::string::npos) << message;

    text = bro::dispatch(bro::gt(), {bro::Hole{}});
    text.replace(text.find("155000.5 463000.25"), 18, "155000.5");
    message = errorOf<ParseError>([&] { Doc("pos.xml", text).read(); });
    EXPECT_NE(message.find("gml:pos '155000.5' needs 2 coordinates"), std::string::npos) << message;

    text = bro::dispatch(bro::gt(), {bro::Hole{}});
    text.replace(text.find("EPSG::28992"), 11, "EPSG::abc");
    message = errorOf<ParseError>([&] { Doc("srs.xml", text).read(); });
    EXPECT_NE(message.find("srsName 'urn:ogc:def:crs:EPSG::abc'"), std::string::npos) << message;
}

TEST(BroXmlRead, SecondDescriptiveLogIsNotedAndIgnored) {
    std::string text = bro::dispatch(bro::gt(), {bro::Hole{}});
    const std::string close = "</bhrcom:descriptiveBoreholeLog>\n";
    const auto at = text.find(close) + close.size();
    text.insert(at, "<bhrcom:descriptiveBoreholeLog>\n<bhrcom:layer>\n"
                    "<bhrcom:upperBoundary uom=\"m\">0</bhrcom:upperBoundary>\n"
                    "<bhrcom:lowerBoundary uom=\"m\">9</bhrcom:lowerBoundary>\n"
                    "</bhrcom:layer>\n</bhrcom:descriptiveBoreholeLog>\n");
    auto s = Doc("two-logs.xml", text).read();
    ASSERT_EQ(s.holes.size(), 1u);
    EXPECT_EQ(s.holes[0].intervals.size(), 2u);
    EXPECT_TRUE(hasNote(s, field::ReadNoteKind::ColumnChoice, "2 descriptive borehole logs"));
}

TEST(BroXmlRead, DoctypeAndExternalEntitiesAreRefused) {
    test::TempDir dir("bro_xxe");
    const std::string secret = "STRATA-BRO-SECRET-51c2";
    test::writeFile(dir / "secret.txt", secret + "\n");
    const std::string body = bro::dispatch(bro::gt(), {bro::Hole{}});
    const std::string afterProlog = body.substr(body.find('\n') + 1);
    const std::pair<std::string, std::string> cases[] = {
        {"<!DOCTYPE dispatchDataResponse [<!ENTITY x SYSTEM \"file://" +
             (dir / "secret.txt").string() + "\">]>",
         "&x;"},
        {"<!DOCTYPE dispatchDataResponse [<!ENTITY a \"aaaa\">]>", "&a;"}};
    for (const auto& [doctype, reference] : cases) {
        auto path = dir / "doctype.xml";
        std::string text = "<?xml version=\"1.0\"?>\n" + doctype + "\n" + afterProlog;
        text.replace(text.find(">zand<"), 6, ">" + reference + "<");
        test::writeFile(path, text);
        auto message = errorOf<ParseError>([&] { readBoreholes(path); });
        EXPECT_NE(message.find("DOCTYPE is not allowed in BRO XML"), std::string::npos) << message;
        EXPECT_NE(message.find(path.string() + ":2:1: "), std::string::npos) << message;
        EXPECT_EQ(message.find(secret), std::string::npos) << message;
    }
}

TEST(BroXmlRead, TruncatedFileIsMalformedXml) {
    const std::string text = bro::dispatch(bro::g(), {bro::Hole{}, bro::Hole{}});
    Doc doc("cut.xml", text.substr(0, text.size() * 2 / 3));
    auto message = errorOf<ParseError>([&] { doc.read(); });
    EXPECT_NE(message.find("malformed XML"), std::string::npos) << message;
    EXPECT_NE(message.find(doc.path.string() + ":"), std::string::npos) << message;
}

TEST(BroXmlRead, NotABoreholeOrNotAFile) {
    auto message = errorOf<ParseError>([] {
        Doc("cpt.xml", "<dispatchDataResponse xmlns=\"http://www.broservices.nl/xsd/dscpt/1.1\">"
                       "<dispatchDocument><CPT_O/></dispatchDocument></dispatchDataResponse>")
            .read();
    });
    EXPECT_NE(message.find("no BRO borehole"), std::string::npos) << message;
    message = errorOf<ParseError>(
        [] { Doc("svg.xml", "<svg xmlns=\"http://www.w3.org/2000/svg\"/>").read(); });
    EXPECT_NE(message.find("not a BRO XML document"), std::string::npos) << message;
    test::TempDir dir("bro_missing");
    BoreholeReadOptions o;
    o.format = BoreholeFormat::BroXml;
    EXPECT_THROW(readBoreholes(dir / "absent.xml", o), IoError);
}

TEST(BroXmlRead, DetectionLooksForMarkupAfterABomAndBlanks) {
    const std::string text = bro::dispatch(bro::p(), {bro::Hole{}});
    // No XML declaration: it must be the very first thing after a BOM.
    Doc doc("bom.xml", "\xEF\xBB\xBF \r\n\t" + text.substr(text.find('\n') + 1));
    EXPECT_EQ(detectBoreholeFormat(doc.path), BoreholeFormat::BroXml);
    expectDefaultHole(doc.read(), "BHR000000000001");
    Doc csv("logs.csv", "id,x,y,z,from,to,unit\nA,1,2,3,0,1,S\n");
    EXPECT_EQ(detectBoreholeFormat(csv.path), BoreholeFormat::Csv);
}

} // namespace
} // namespace strata::io
