// Srs identifiers: every accepted spelling, writing back, bad ids, and the axes of every CRS
// Strata knows.

#include "strata/srs/Srs.hpp"
#include "srs/SrsTestSupport.hpp"
#include "strata/util/Error.hpp"

#include <gtest/gtest.h>

#include <string>
#include <vector>

using namespace strata;
using namespace strata::srs;
using strata::srs::test::contains;

TEST(SrsParseTest, shortEpsgFormIsCaseInsensitiveAndTrimmed) {
    for (const char* text : {"EPSG:4326", "epsg:4326", "Epsg:4326", "  EPSG:4326\t\n"}) {
        Srs s = Srs::parse(text);
        EXPECT_EQ(s.epsgCode(), 4326) << text;
        EXPECT_EQ(s, Srs::epsg(4326)) << text;
    }
    EXPECT_EQ(Srs::parse("EPSG:032631"), Srs::epsg(32631)); // leading zeros are harmless
}

TEST(SrsParseTest, ogcUrnFormsWithAndWithoutVersion) {
    for (const char* text : {"urn:ogc:def:crs:EPSG::4326", "urn:ogc:def:crs:EPSG:9.9.1:4326",
                             "URN:OGC:DEF:CRS:epsg::4326", "urn:ogc:def:crs:EPSG:4326",
                             "urn:x-ogc:def:crs:EPSG:4326"}) {
        EXPECT_EQ(Srs::parse(text), Srs::epsg(4326)) << text;
    }
    for (const char* text : {"urn:ogc:def:crs:OGC:1.3:CRS84", "urn:ogc:def:crs:OGC::CRS84",
                             "urn:ogc:def:crs:ogc:1.3:crs84"}) {
        EXPECT_EQ(Srs::parse(text), Srs::crs84()) << text;
    }
    EXPECT_EQ(Srs::parse("urn:ogc:def:crs:OGC::CRS84h"), Srs::crs84h());
}

TEST(SrsParseTest, ogcHttpUriFormsHttpAndHttpsAnyVersion) {
    for (const char* text : {"http://www.opengis.net/def/crs/EPSG/0/32631",
                             "https://www.opengis.net/def/crs/EPSG/0/32631",
                             "http://www.opengis.net/def/crs/EPSG/9.9.1/32631",
                             "HTTP://WWW.OPENGIS.NET/def/crs/epsg/0/32631"}) {
        EXPECT_EQ(Srs::parse(text), Srs::epsg(32631)) << text;
    }
    EXPECT_EQ(Srs::parse("http://www.opengis.net/def/crs/OGC/1.3/CRS84"), Srs::crs84());
    EXPECT_EQ(Srs::parse("https://www.opengis.net/def/crs/OGC/0/CRS84"), Srs::crs84());
    EXPECT_EQ(Srs::parse("http://www.opengis.net/def/crs/OGC/0/CRS84h"), Srs::crs84h());
}

TEST(SrsParseTest, crs84Spellings) {
    for (const char* text : {"OGC:CRS84", "ogc:crs84", "CRS:84"}) {
        EXPECT_EQ(Srs::parse(text), Srs::crs84()) << text;
    }
    EXPECT_EQ(Srs::parse("OGC:CRS84h"), Srs::crs84h());
    EXPECT_FALSE(Srs::crs84().epsgCode());
    EXPECT_NE(Srs::crs84(), Srs::epsg(4326)); // same datum, other axis order: not the same CRS
}

TEST(SrsParseTest, localFrameTextForm) {
    Srs s = Srs::parse("ENU:52.1,4.3,-40");
    ASSERT_TRUE(s.localFrame());
    EXPECT_EQ(*s.localFrame(), (LocalFrame{52.1, 4.3, -40.0}));
    EXPECT_EQ(s.shortId(), "ENU:52.1,4.3,-40");
    EXPECT_EQ(s.kind(), SrsKind::Local);
    EXPECT_EQ(Srs::parse("enu: 52.1 , +4.3 "), Srs::local({52.1, 4.3, 0.0})); // h defaults to 0
    EXPECT_NE(Srs::parse("ENU:52.1,4.3"), Srs::parse("ENU:52.1,4.4"));
    // Round-trip number text: an origin that is not a short decimal survives exactly.
    LocalFrame awkward{0.1 + 0.2, -179.99999999999997, 1e-300};
    EXPECT_EQ(*Srs::parse(Srs::local(awkward).shortId()).localFrame(), awkward);
}

TEST(SrsParseTest, writesOgcUriAndShortForm) {
    EXPECT_EQ(Srs::epsg(4326).ogcUri(), "http://www.opengis.net/def/crs/EPSG/0/4326");
    EXPECT_EQ(Srs::epsg(4326).shortId(), "EPSG:4326");
    EXPECT_EQ(Srs::parse("urn:ogc:def:crs:EPSG::7415").ogcUri(),
              "http://www.opengis.net/def/crs/EPSG/0/7415");
    EXPECT_EQ(Srs::crs84().ogcUri(), "http://www.opengis.net/def/crs/OGC/1.3/CRS84");
    EXPECT_EQ(Srs::crs84().shortId(), "OGC:CRS84");
    EXPECT_EQ(Srs::crs84h().ogcUri(), "http://www.opengis.net/def/crs/OGC/0/CRS84h");
    // A local frame has no registered URI: its short form is written (and read back).
    EXPECT_EQ(Srs::local({52, 4, 0}).ogcUri(), "ENU:52,4,0");
}

TEST(SrsParseTest, everyIdentifierRoundTripsThroughUriAndShortForm) {
    std::vector<Srs> all = {Srs::crs84(), Srs::crs84h(), Srs::local({-33.9, 18.4, 12.5}),
                            Srs::epsg(2056) /* not in Strata's table */};
    for (int code : {4326, 4979, 4978, 32661, 32761, 5041, 5042, 28992, 7415, 27700, 5709}) {
        all.push_back(Srs::epsg(code));
    }
    for (int zone = 1; zone <= 60; ++zone) {
        all.push_back(Srs::utm(zone, true));
        all.push_back(Srs::utm(zone, false));
    }
    for (const Srs& s : all) {
        EXPECT_EQ(Srs::parse(s.ogcUri()), s) << s.ogcUri();
        EXPECT_EQ(Srs::parse(s.shortId()), s) << s.shortId();
    }
}

TEST(SrsParseTest, malformedIdsAreValueErrorsQuotingTextAndAcceptedForms) {
    const std::vector<std::string> bad = {
        "",
        "   ",
        "EPSG",
        "EPSG:",
        ":4326",
        "EPSG:abc",
        "EPSG:-4326",
        "EPSG:+4326",
        "EPSG:0",
        "EPSG:4326.5",
        "EPSG:99999999999",
        "EPSG:4326:1",
        "4326",
        "urn:ogc:def:crs:EPSG:v1:4326",
        "urn:ogc:def:crs:EPSG:0:4326:x",
        "urn:ogc:def:crs:EPSG::",
        "http://www.opengis.net/def/crs/EPSG/4326",
        "http://www.opengis.net/def/crs/EPSG//4326",
        "http://www.opengis.net/def/crs/EPSG/0/4326/",
        "http://example.com/def/crs/EPSG/0/4326",
        "ENU:52",
        "ENU:52,4,0,1",
        "ENU:52,4,x",
        "ENU:91,4,0",
        "ENU:52,181,0",
        "ENU:nan,4",
        "ENU:52,4,inf",
    };
    for (const std::string& text : bad) {
        try {
            (void)Srs::parse(text);
            ADD_FAILURE() << "accepted '" << text << "'";
        } catch (const ValueError& e) {
            std::string msg = e.what();
            EXPECT_TRUE(contains(msg, "accepted forms")) << msg;
            EXPECT_TRUE(contains(msg, "urn:ogc:def:crs:EPSG::")) << msg;
            EXPECT_TRUE(contains(msg, "http(s)://www.opengis.net/def/crs/EPSG/0/")) << msg;
            if (text.find_first_not_of(" ") != std::string::npos) {
                std::string trimmed = text.substr(text.find_first_not_of(" "));
                EXPECT_TRUE(contains(msg, "'" + trimmed.substr(0, 20))) << msg;
            }
        }
    }
}

TEST(SrsParseTest, longBadTextIsQuotedShort) {
    std::string junk = "EPSG:" + std::string(10000, 'x');
    try {
        (void)Srs::parse(junk);
        FAIL();
    } catch (const ValueError& e) {
        EXPECT_LT(std::string(e.what()).size(), 1000u);
    }
}

TEST(SrsParseTest, otherAuthoritiesAndOgcCodesAreUnsupported) {
    for (const char* text :
         {"ESRI:102100", "IGNF:LAMB93", "OGC:Index2D", "urn:ogc:def:crs:OGC:1.3:CRS83",
          "http://www.opengis.net/def/crs/OGC/0/AnsiDate"}) {
        try {
            (void)Srs::parse(text);
            ADD_FAILURE() << "accepted " << text;
        } catch (const UnsupportedError& e) {
            EXPECT_TRUE(contains(e.what(), text)) << e.what();
        }
    }
}

TEST(SrsParseTest, factoryArgumentsAreChecked) {
    EXPECT_THROW(Srs::epsg(0), ValueError);
    EXPECT_THROW(Srs::epsg(-4326), ValueError);
    EXPECT_THROW(Srs::utm(0, true), ValueError);
    EXPECT_THROW(Srs::utm(61, false), ValueError);
    EXPECT_THROW(Srs::local({90.5, 0, 0}), ValueError);
    EXPECT_THROW(Srs::local({0, -180.5, 0}), ValueError);
    EXPECT_THROW(Srs::local({0, 0, std::nan("")}), ValueError);
    EXPECT_NO_THROW(Srs::local({90, 180, -1e4})); // the pole itself is a fine origin
}

TEST(SrsParseTest, unknownEpsgCodeIsCarriedThroughUntouched) {
    Srs s = Srs::parse("urn:ogc:def:crs:EPSG::2056");
    EXPECT_EQ(s.ogcUri(), "http://www.opengis.net/def/crs/EPSG/0/2056");
    EXPECT_EQ(s.shortId(), "EPSG:2056");
    EXPECT_EQ(s.name(), "EPSG:2056");
    EXPECT_EQ(s.kind(), SrsKind::Unknown);
    EXPECT_EQ(s.dimension(), 0);
    EXPECT_TRUE(s.axes().empty());
    EXPECT_FALSE(s.isAxisOrderKnown());
    EXPECT_EQ(s.axisLabels(), "");
    EXPECT_FALSE(s.isConvertible());
}
