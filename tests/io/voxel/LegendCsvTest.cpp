// Legend CSV files: code,name[,r,g,b] with an optional header and quoted names.

#include "strata/io/voxel/VoxelNetcdf.hpp"
#include "strata/util/Error.hpp"
#include "support/TempDir.hpp"

#include <gtest/gtest.h>

namespace strata::io {
namespace {

Legend parse(const test::TempDir& dir, const std::string& text) {
    auto path = dir / "legend.csv";
    test::writeFile(path, text);
    return readLegendCsv(path);
}

std::string parseError(const test::TempDir& dir, const std::string& text) {
    try {
        parse(dir, text);
    } catch (const ParseError& e) {
        return e.what();
    }
    ADD_FAILURE() << "no ParseError for:\n" << text;
    return {};
}

TEST(VoxelLegendCsv, HeaderQuotesColoursCrlfAndBlankLines) {
    test::TempDir dir("legend_ok");
    auto l = parse(dir, "\xEF\xBB\xBF"
                        "code,name,r,g,b\r\n"
                        "1,\"veen, organisch\",157,78,64\r\n"
                        "\r\n"
                        "  2 , klei \r\n"
                        "-127,\"say \"\"air\"\"\"\n"
                        "5,zand fijn,255,255,0");
    ASSERT_EQ(l.size(), 4u);
    EXPECT_EQ(l.at(1).name, "veen, organisch");
    EXPECT_EQ(l.at(1).code, "1");
    EXPECT_EQ(l.at(1).colour, (Rgb{157, 78, 64}));
    EXPECT_EQ(l.at(2).name, "klei");
    EXPECT_FALSE(l.at(2).colour);
    EXPECT_EQ(l.at(-127).name, "say \"air\"");
    EXPECT_EQ(l.at(5).colour, (Rgb{255, 255, 0}));
}

TEST(VoxelLegendCsv, NoHeader) {
    test::TempDir dir("legend_noheader");
    auto l = parse(dir, "0,antropogeen\n1,veen\n");
    ASSERT_EQ(l.size(), 2u);
    EXPECT_EQ(l.at(0).name, "antropogeen");
}

TEST(VoxelLegendCsv, ErrorsNameFileAndLine) {
    test::TempDir dir("legend_errors");
    const std::string file = (dir / "legend.csv").string();
    struct Case {
        std::string text, expect;
    };
    const Case cases[] = {
        {"code,name\n1,clay\nsand,2\n", ":3: code 'sand' is not an integer label"},
        {"1,clay\n2,sand\n\n1,peat\n", ":4: code 1 is already defined on line 1"},
        {"1,clay,1,2,300\n", ":1: blue = '300' is not an integer 0-255"},
        {"1,clay,1,2\n", ":1: expected code,name or code,name,r,g,b but found 4 fields"},
        {"1,\"clay\n", ":1:3: the quoted field opened here is never closed (no closing double "
                        "quote before the end of the file)"},
        {"code,name\n\n7,\n", ":3: the name of code 7 is empty"},
    };
    for (const auto& c : cases) {
        auto m = parseError(dir, c.text);
        EXPECT_EQ(m, file + c.expect) << c.text;
    }
    EXPECT_THROW(readLegendCsv(dir / "missing.csv"), IoError);
}

} // namespace
} // namespace strata::io
