// Unit legend CSVs: plain code,name tables, and the real REGIS II and GeoTOP unit tables.

#include "io/borehole/BoreholeTestUtil.hpp"

#include "strata/io/borehole/UnitLegend.hpp"
#include "strata/util/Error.hpp"
#include "support/TempDir.hpp"

#include <gtest/gtest.h>

namespace strata::io {
namespace {

using test::errorOf;

std::filesystem::path regisDir() { return test::realData() / "regis_layer_model_noord_holland"; }

TEST(UnitLegend, PlainTablesWithAndWithoutHeader) {
    test::TempDir dir("legend_plain");
    auto p = dir / "l.csv";
    test::writeFile(p, "Code;Name;R;G;B\r\nLC;\"London Clay; grey\";10;20;30\r\n;note\r\n");
    auto l = readUnitLegendCsv(p);
    ASSERT_EQ(l.size(), 1u);
    EXPECT_EQ(l.at("LC").name, "London Clay; grey");
    EXPECT_EQ(l.at("LC").colour, (Rgb{10, 20, 30}));
    test::writeFile(p, "CLAY,clay\nSAND,sand\n");
    l = readUnitLegendCsv(p);
    EXPECT_EQ(l.at("SAND").name, "sand");
    EXPECT_FALSE(l.at("SAND").colour);
}

TEST(UnitLegend, ErrorsNameFileAndLine) {
    test::TempDir dir("legend_bad");
    auto p = dir / "l.csv";
    struct Case {
        std::string text, expect;
    };
    const Case cases[] = {
        {"code,name\nA,x\nA,y\n", ":3: unit 'A' is already defined on line 2"},
        {"code,name\nA,\n", ":2: the name of unit 'A' is empty"},
        {"code,name,r,g,b\nA,x,1,2,256\n", ":2: blue = '256' is not an integer 0-255"},
        {"a,b,c\n", ":1: not a unit legend"},
    };
    for (const auto& c : cases) {
        test::writeFile(p, c.text);
        auto m = errorOf<ParseError>([&] { readUnitLegendCsv(p); });
        EXPECT_EQ(m.rfind(p.string() + c.expect, 0), 0u) << m;
    }
    EXPECT_THROW(readUnitLegendCsv(dir / "missing.csv"), IoError);
}

TEST(UnitLegend, RealRegisAndGeotopTables) {
    if (!std::filesystem::exists(regisDir() / "regis_ii_unit_names.csv"))
        FAIL() << "the real test data (shared/data/real beside the checkout) is missing: expected " << regisDir();
    auto regis = readUnitLegendCsv(regisDir() / "regis_ii_unit_names.csv");
    EXPECT_EQ(regis.at("HLc").name, "Holocene afzettingen, complexe eenheid");
    EXPECT_EQ(regis.at("NUhlc").name, regis.at("HLc").name); // the new code is an alias
    EXPECT_EQ(regis.at("NUhlc").code, "NUhlc");
    EXPECT_EQ(regis.at("BXz1").name, "Formatie van Boxtel, eerste zandige eenheid");
    auto geotop = readUnitLegendCsv(regisDir() / "REF_GTP_STR_UNIT.csv");
    EXPECT_EQ(geotop.size(), 106u);
    EXPECT_EQ(geotop.at("NASC").name, "Formatie van Naaldwijk, Laagpakket van Schoorl");
    EXPECT_EQ(geotop.at("NASC").colour, (Rgb{255, 255, 160}));
    std::vector<UnitLegend> both{regis, geotop};
    ASSERT_NE(findUnit(both, "NAZA"), nullptr);
    EXPECT_EQ(findUnit(both, "NAZA")->name, "Formatie van Naaldwijk, Laagpakket van Zandvoort");
    EXPECT_EQ(findUnit(both, "nope"), nullptr);
}

} // namespace
} // namespace strata::io
