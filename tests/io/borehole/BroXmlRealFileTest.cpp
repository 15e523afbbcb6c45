// The two real BHR-GT deliveries of ../shared/data/real/bro_xml_bhrgt_geost (from geost's test
// data): a BRO dispatchDataResponse positioned in ETRS89 only (its delivered location is WGS 84)
// on LAT, and a contractor's registrationRequest with unusual prefixes in RD New on NAP.

#include "io/borehole/BoreholeTestUtil.hpp"

#include "strata/io/borehole/BoreholeRead.hpp"

#include <gtest/gtest.h>

#include <vector>

namespace strata::io {
namespace {

using test::kTolM;

std::filesystem::path broDir() { return test::realData() / "bro_xml_bhrgt_geost"; }

#define REQUIRE_BRO_DATA(file)                                                                     \
    if (!std::filesystem::exists(broDir() / file))                                                 \
    FAIL() << "the real test data (shared/data/real beside the checkout) is missing: expected "    \
           << broDir() / file

struct Expected {
    double top, base;
    const char* soil;
};

void expectLayers(const field::Borehole& h, const std::vector<Expected>& want) {
    ASSERT_EQ(h.intervals.size(), want.size());
    for (std::size_t k = 0; k < want.size(); ++k) {
        SCOPED_TRACE(k);
        EXPECT_NEAR(h.intervals[k].topDepthM, want[k].top, kTolM);
        EXPECT_NEAR(h.intervals[k].baseDepthM, want[k].base, kTolM);
        EXPECT_EQ(h.intervals[k].unit, want[k].soil);
    }
}

TEST(BroXmlRealFile, DispatchWithSamplesReadsItsTenLayersInEtrs89) {
    REQUIRE_BRO_DATA("bhrgt_bro_with_samples.xml");
    const auto path = broDir() / "bhrgt_bro_with_samples.xml";
    EXPECT_EQ(detectBoreholeFormat(path), BoreholeFormat::BroXml);
    const auto s = readBoreholes(path);
    // The delivered location is WGS 84 (EPSG:4326), not RD New: the standardized ETRS89 one
    // is read, as longitude / latitude.
    EXPECT_EQ(s.srs, "EPSG:4258");
    ASSERT_EQ(s.holes.size(), 1u);
    const auto& h = s.holes[0];
    EXPECT_EQ(h.id, "BHR000000451664");
    EXPECT_DOUBLE_EQ(h.x, 4.801594320);
    EXPECT_DOUBLE_EQ(h.y, 53.459799140);
    EXPECT_DOUBLE_EQ(h.collarZ, -27.5); // the water bottom, against LAT
    expectLayers(h, {{0.00, 1.00, "siltigZandMetGrind"},
                     {1.00, 1.30, "siltigZandMetGrind"},
                     {1.30, 1.90, "siltigZand"},
                     {1.90, 2.00, "siltigZand"},
                     {2.00, 2.25, "siltigZand"},
                     {2.25, 3.00, "siltigZand"},
                     {3.00, 3.44, "siltigZand"},
                     {3.44, 3.50, "siltigZandMetGrind"},
                     {3.50, 4.00, "siltigZand"},
                     {4.00, 4.90, "siltigZand"}});
    EXPECT_EQ(s.units.size(), 2u);
    ASSERT_EQ(s.notes.size(), 2u);
    EXPECT_EQ(s.notes[0].kind, field::ReadNoteKind::AssumedSrs);
    EXPECT_NE(s.notes[0].message.find("no datum transformation"), std::string::npos);
    EXPECT_EQ(s.notes[1].kind, field::ReadNoteKind::AssumedSrs);
    EXPECT_NE(s.notes[1].message.find("relative to LAT, not NAP"), std::string::npos);
}

TEST(BroXmlRealFile, WiertsemaRegistrationRequestReadsInRdNewOnNap) {
    REQUIRE_BRO_DATA("bhrgt_wiertsema.xml");
    const auto s = readBoreholes(broDir() / "bhrgt_wiertsema.xml");
    EXPECT_EQ(s.srs, "EPSG:28992");
    ASSERT_EQ(s.holes.size(), 1u);
    const auto& h = s.holes[0];
    EXPECT_EQ(h.id, "_87078_HB001"); // objectIdAccountableParty: a request has no broId yet
    EXPECT_DOUBLE_EQ(h.x, 182243.9);
    EXPECT_DOUBLE_EQ(h.y, 335073.8);
    EXPECT_DOUBLE_EQ(h.collarZ, 37.74);
    expectLayers(h, {{0.00, 0.10, "zwakZandigSilt"},
                     {0.10, 0.40, "zwakZandigGrind"},
                     {0.40, 0.70, "klei"},
                     {0.70, 1.70, "zand"},
                     {1.70, 2.20, "zand"}});
    EXPECT_EQ(s.units.size(), 4u);
    EXPECT_EQ(s.units.at("zwakZandigSilt").name, "zwak zandig silt");
    EXPECT_EQ(s.units.at("klei").name, "klei");
    EXPECT_TRUE(s.notes.empty()) << s.notes.front().message;
}

} // namespace
} // namespace strata::io
