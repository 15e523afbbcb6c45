// `strata sample` points files: CRLF, ';' with decimal commas, quoted headers, and the
// --columns option (parser and usage errors with exit code 2).

#include "CliTestUtil.hpp"

#include "ColumnsOption.hpp"

#include <CLI/CLI.hpp>

#include "support/GeotopFile.hpp"
#include "support/SyntheticModel.hpp"

#include <gtest/gtest.h>

using namespace strata;
using namespace strata::test;

namespace {

/// A stack model s.nc in `dir`, and the sample output of `points` (LF, plain x,y,z).
std::string makeModelAndReference(const TempDir& dir, const std::string& points) {
    LayeredSpec s;
    s.nx = 6, s.ny = 5, s.nz = 12;
    s.type = VoxelType::Int8;
    s.nodata = -127;
    writeGeotopFile(makeLayeredVolume(s), dir / "geotop.nc");
    EXPECT_EQ(strataCli("convert -q " + q(dir / "geotop.nc") + " " + q(dir / "s.nc")).exitCode, 0);
    writeFile(dir / "lf.csv", points);
    auto r = strataCli("sample " + q(dir / "s.nc") + " --points " + q(dir / "lf.csv"));
    EXPECT_EQ(r.exitCode, 0) << r.err;
    return r.out;
}

const std::string kPoints = "x,y,z\n100050,450050,-3\n100150,450250,-20\n";

} // namespace

TEST(CliColumnsTest, crlfPointsFileSamplesLikeLf) {
    TempDir dir("cli_points_crlf");
    const std::string want = makeModelAndReference(dir, kPoints);
    ASSERT_FALSE(want.empty());
    writeFile(dir / "crlf.csv", "x,y,z\r\n100050,450050,-3\r\n100150,450250,-20\r\n");
    auto r = strataCli("sample " + q(dir / "s.nc") + " --points " + q(dir / "crlf.csv"));
    ASSERT_EQ(r.exitCode, 0) << r.err; // was "the header has no column 'z'"
    EXPECT_EQ(r.out, want);
    writeFile(dir / "semi.csv", "\xEF\xBB\xBF\"x\";y;z\n100050;450050;-3,0\n100150;450250;-20\n");
    auto s = strataCli("sample " + q(dir / "s.nc") + " --points " + q(dir / "semi.csv"));
    ASSERT_EQ(s.exitCode, 0) << s.err;
    EXPECT_NE(s.out.find("100050,450050,-3.0,"), std::string::npos) << s.out;
}

TEST(CliColumnsTest, columnsOptionNamesThePointsColumns) {
    TempDir dir("cli_points_columns");
    const std::string want = makeModelAndReference(dir, kPoints);
    writeFile(dir / "en.csv", "id,E,N,depth\np,100050,450050,-3\nq,100150,450250,-20\n");
    auto r = strataCli("sample " + q(dir / "s.nc") + " --points " + q(dir / "en.csv") +
                       " --columns x=E,y=N,z=depth");
    ASSERT_EQ(r.exitCode, 0) << r.err;
    EXPECT_EQ(r.out, want);
    // Without --columns: the error names the option and lists the file's columns.
    auto m = strataCli("sample " + q(dir / "s.nc") + " --points " + q(dir / "en.csv"));
    EXPECT_EQ(m.exitCode, 1);
    EXPECT_NE(m.err.find("en.csv:1: the header has no column 'x' for x; name it with --columns "
                         "x=NAME; the file's columns are id, E, N, depth"),
              std::string::npos)
        << m.err;
}

TEST(CliColumnsTest, badColumnsOptionIsAUsageError) {
    TempDir dir("cli_points_badcolumns");
    makeModelAndReference(dir, kPoints);
    for (const char* bad : {"x=E,w=N", "x", "x=", "x=E,x=F", "x=E,,y=N"}) {
        auto r = strataCli("sample " + q(dir / "s.nc") + " --points " + q(dir / "lf.csv") +
                           " --columns " + shellQuote(bad));
        EXPECT_EQ(r.exitCode, 2) << bad << ": " << r.err;
        EXPECT_NE(r.err.find("KEY one of x, y, z"), std::string::npos) << bad << ": " << r.err;
    }
}

TEST(CliColumnsTest, parseColumnsOptionChecksEveryPair) {
    const std::vector<std::string> keys = {"id", "x", "unitName"};
    auto m = cli::parseColumnsOption(" x = East , unitname=Unit Name ", keys);
    EXPECT_EQ(m, (cli::ColumnMap{{"x", "East"}, {"unitName", "Unit Name"}}));
    auto message = [&](const std::string& text) {
        try {
            cli::parseColumnsOption(text, keys);
        } catch (const CLI::ValidationError& e) {
            EXPECT_EQ(e.get_exit_code(), int(CLI::ExitCodes::ValidationError));
            return std::string(e.what());
        }
        return std::string("no error");
    };
    EXPECT_EQ(message("z=E"), "--columns: unknown key 'z'; expected KEY=NAME[,KEY=NAME...] with "
                              "KEY one of id, x, unitName");
    EXPECT_NE(message("x").find("'x' has no '='"), std::string::npos);
    EXPECT_NE(message("x= ").find("key 'x' has an empty column name"), std::string::npos);
    EXPECT_NE(message("x=a,X=b").find("key 'x' is given twice"), std::string::npos);
}
