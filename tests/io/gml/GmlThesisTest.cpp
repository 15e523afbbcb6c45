// The hand-written dialect of thesis figure 4.7, made well-formed, is read tolerantly.

#include "GmlTestUtil.hpp"

namespace strata::io {
namespace {
using namespace gmltest;
using test::TempDir;

std::filesystem::path thesisFile() {
    return sourceDir() / "tests" / "io" / "gml" / "data" / "thesis-figure-4.7.gml";
}

TEST(GmlThesis, FigureFourSevenReadsAsTwoStacks) {
    ASSERT_TRUE(isSbrtGml(thesisFile()));
    StackGrid g = readGml(thesisFile());
    // Lat is the row axis (y), Long the column axis (x): 1 column, 2 rows of 1 x 1 cells.
    EXPECT_EQ(g.grid().nx, 1u);
    EXPECT_EQ(g.grid().ny, 2u);
    EXPECT_EQ(g.grid().dx, 1.0);
    EXPECT_EQ(g.zBase(), 0.0);
    ASSERT_EQ(g.materials().size(), 3u);
    EXPECT_EQ(g.materials().at(1).name, "ground");
    EXPECT_EQ(g.materials().at(1).code, "0");
    EXPECT_EQ(g.materials().at(2).name, "water");
    EXPECT_EQ(g.materials().at(0).name, "undefined");
    // Stack (0, 0): ground from 0 to 2.5 m, water from 2.5 to 5 m.
    const StackView s = g.stack(CellIndex{0, 0});
    ASSERT_EQ(s.size(), 2u);
    EXPECT_EQ(s.material[0], 1);
    EXPECT_EQ(s.top[0], 2.5f);
    EXPECT_EQ(s.material[1], 2);
    EXPECT_EQ(s.top[1], 5.0f);
    // Stack (0, 1) starts at 1 m: unknown below, then water to 3 m and ground to 4 m.
    const StackView t = g.stack(CellIndex{0, 1});
    ASSERT_EQ(t.size(), 3u);
    EXPECT_EQ(t.material[0], kUnknownMaterial);
    EXPECT_EQ(t.top[0], 1.0f);
    EXPECT_EQ(t.material[2], 1);
    EXPECT_EQ(t.top[2], 4.0f);
}

TEST(GmlThesis, ConvertsToTheStandardEncodings) {
    TempDir dir("gml_thesis");
    StackGrid g = readGml(thesisFile());
    for (auto e : {GmlEncoding::Standard, GmlEncoding::Compact}) {
        writeGml(g, dir / "thesis.gml", encodingOptions(e));
        EXPECT_TRUE(readGml(dir / "thesis.gml") == g);
        EXPECT_EQ(xmllint(dir / "thesis.gml", kAdeSchemaUrl).status, 0);
    }
}

TEST(GmlThesis, InconsistentFigureIsReported) {
    TempDir dir("gml_thesis");
    auto path = dir / "bad.gml";
    test::writeFile(path, test::readFile(thesisFile()));
    editFile(path, "<materialSet> 0 1 </materialSet>", "<materialSet> 0 </materialSet>");
    expectReadError(path, "1 materials for 2 displacement positions");
    test::writeFile(path, test::readFile(thesisFile()));
    editFile(path, "<materialSet> 1 0 </materialSet>", "<materialSet> 1 7 </materialSet>");
    expectReadError(path, "material code '7' is not in materialSet");
}

} // namespace
} // namespace strata::io
