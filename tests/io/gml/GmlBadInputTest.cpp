// Bad SBRT-GML input: malformed, truncated, inconsistent and forged documents fail with a
// ParseError "file:line:column: problem"; failed writes leave the existing file untouched.

#include "GmlTestUtil.hpp"

#include <limits>

namespace strata::io {
namespace {
using namespace gmltest;
using test::TempDir;

/// Two cells: (0,0) holds material 1 up to 1.5 m and 2 up to 2.5 m above z_base = -50 m;
/// (1,0) holds material 3 up to 4 m.
StackGrid knownGrid() {
    StackGridBuilder b(smallGrid(2, 1), -50.0, sampleMaterials());
    b.appendStack(std::vector<MaterialId>{1, 2}, std::vector<float>{1.5f, 2.5f});
    b.appendStack(std::vector<MaterialId>{3}, std::vector<float>{4.0f});
    return b.finish();
}

struct KnownFile {
    explicit KnownFile(GmlEncoding e, std::uint32_t tile = 64) {
        writeGml(knownGrid(), path, encodingOptions(e, tile));
    }
    TempDir dir{"gml_bad"};
    std::filesystem::path path = dir / "known.gml";
};

TEST(GmlBadInput, MissingFileIsAnIoError) {
    TempDir dir("gml_bad");
    EXPECT_THROW((void)readGml(dir / "nothing.gml"), IoError);
}

TEST(GmlBadInput, MalformedXmlNamesLineAndColumn) {
    KnownFile f(GmlEncoding::Compact);
    editFile(f.path, "</sbrt:Stacks>", "</sbrt:Stack>");
    auto message = expectReadError(f.path, "malformed XML");
    EXPECT_NE(message.find("Stack"), std::string::npos) << message;
}

TEST(GmlBadInput, TruncatedFiles) {
    for (auto e : {GmlEncoding::Standard, GmlEncoding::Compact}) {
        KnownFile f(e);
        const std::string bytes = test::readFile(f.path);
        for (double fraction : {0.1, 0.5, 0.9, 0.99}) {
            SCOPED_TRACE(fraction);
            test::writeFile(f.path, bytes.substr(0, std::size_t(double(bytes.size()) * fraction)));
            expectReadError(f.path, "");
        }
    }
}

TEST(GmlBadInput, NotAnSbrtDocument) {
    TempDir dir("gml_bad");
    test::writeFile(dir / "other.xml", "<?xml version=\"1.0\"?>\n<kml><Document/></kml>\n");
    expectReadError(dir / "other.xml", "not an SBRT-GML document");
    test::writeFile(dir / "text.gml", "just text\n");
    expectReadError(dir / "text.gml", "malformed XML");
    expectReadError(ogcDir() / "examples/cis/1.1/gml/examples-1.1/20_3D_height.xml",
                    "no sbrt:StackModel");
}

TEST(GmlBadInput, NonFiniteTops) {
    for (const char* bad : {"NaN", "INF", "-INF", "1e99", "x"}) {
        SCOPED_TRACE(bad);
        KnownFile c(GmlEncoding::Compact);
        editFile(c.path, "<s>1 1.5 2 2.5</s>", std::string("<s>1 ") + bad + " 2 2.5</s>");
        auto message = expectReadError(c.path, "is not a finite number");
        // The column points at the token: "<s>1 " is 5 characters.
        EXPECT_NE(message.find(":6: top"), std::string::npos) << message;
        KnownFile s(GmlEncoding::Standard);
        editFile(s.path, "<cis:C>-48.5</cis:C>", std::string("<cis:C>") + bad + "</cis:C>");
        expectReadError(s.path, "is not a finite number");
    }
}

TEST(GmlBadInput, DecreasingAndRepeatedTops) {
    KnownFile c(GmlEncoding::Compact);
    editFile(c.path, "<s>1 1.5 2 2.5</s>", "<s>1 2.5 2 1.5</s>");
    expectReadError(c.path, "tops must strictly increase");
    KnownFile z(GmlEncoding::Compact);
    editFile(z.path, "<s>1 1.5 2 2.5</s>", "<s>1 0 2 2.5</s>");
    expectReadError(z.path, "tops must strictly increase");
    KnownFile s(GmlEncoding::Standard);
    editFile(s.path, "<cis:C>-47.5</cis:C>", "<cis:C>-49</cis:C>");
    expectReadError(s.path, "is not above the one below");
}

TEST(GmlBadInput, UnknownMaterialIds) {
    KnownFile c(GmlEncoding::Compact);
    editFile(c.path, "<s>1 1.5 2 2.5</s>", "<s>1 1.5 9 2.5</s>");
    auto message = expectReadError(c.path, "material id 9 is not in the sbrt:MaterialTable");
    EXPECT_NE(message.find(":10: "), std::string::npos) << "column of the token 9: " << message;
    KnownFile big(GmlEncoding::Compact);
    editFile(big.path, "<s>1 1.5 2 2.5</s>", "<s>70000 1.5 2 2.5</s>");
    expectReadError(big.path, "is not a material id");
    KnownFile s(GmlEncoding::Standard);
    editFile(s.path, "<cis:V>3</cis:V>", "<cis:V>4</cis:V>");
    expectReadError(s.path, "material id 4 is not in the sbrt:MaterialTable");
}

TEST(GmlBadInput, CountsThatDoNotMatch) {
    KnownFile tuples(GmlEncoding::Compact);
    editFile(tuples.path, "<s>1 1.5 2 2.5</s>", "<s>1 1.5 2</s>");
    expectReadError(tuples.path, "not a whole number of (2-value) intervals");
    KnownFile cells(GmlEncoding::Compact);
    editFile(cells.path, "\n<s>3 4</s>", "");
    expectReadError(cells.path, "1 stacks for the 2 cells of the tile");
    KnownFile total(GmlEncoding::Compact);
    editFile(total.path, "intervals=\"3\"", "intervals=\"4\"");
    expectReadError(total.path, "declares 4");
    KnownFile heights(GmlEncoding::Standard);
    editFile(heights.path, "<cis:C>-47.5</cis:C>", "");
    expectReadError(heights.path, "2 values for 1 heights");
    KnownFile props(GmlEncoding::Compact);
    editFile(props.path, "fields=\"material top\"", "fields=\"material top density\"");
    expectReadError(props.path, "");
}

TEST(GmlBadInput, AxisLabelsThatDoNotMatch) {
    KnownFile srs(GmlEncoding::Compact);
    editFile(srs.path, "srs=\"EPSG:28992\"", "srs=\"EPSG:4326\"");
    expectReadError(srs.path, "does not match the model's SRS 'EPSG:4326'");
    KnownFile label(GmlEncoding::Standard);
    editFile(label.path, "<cis:RegularAxis axisLabel=\"Y\"", "<cis:RegularAxis axisLabel=\"N\"");
    expectReadError(label.path, "axis label 'N' where the axisLabels say 'Y'");
    KnownFile grid(GmlEncoding::Compact);
    editFile(grid.path, "<cis:GeneralGrid srsName=", "<cis:GeneralGrid axisLabels=\"X H Y\" x=");
    expectReadError(grid.path, "");
}

TEST(GmlBadInput, OverlappingPartitions) {
    KnownFile f(GmlEncoding::Standard);
    std::string text = test::readFile(f.path);
    const auto begin = text.find("<cis:Partition>");
    const auto end = text.find("</cis:Partition>") + std::string("</cis:Partition>").size();
    ASSERT_NE(begin, std::string::npos);
    text.insert(end, "\n" + text.substr(begin, end - begin)); // the first stack twice
    test::writeFile(f.path, text);
    editFile(f.path, "intervals=\"3\"", "intervals=\"5\"");
    auto message = expectReadError(f.path, "overlaps the partition at line");
    EXPECT_NE(message.find("cell (0, 0)"), std::string::npos) << message;
}

TEST(GmlBadInput, PartitionsOutsideTheGrid) {
    KnownFile f(GmlEncoding::Compact, 1);
    editFile(f.path, "nx=\"2\"", "nx=\"1\"");
    expectReadError(f.path, "lie outside the grid of 1 x 1 cells");
}

TEST(GmlBadInput, HugeDeclaredGridInATinyFile) {
    KnownFile f(GmlEncoding::Compact);
    editFile(f.path, "nx=\"2\" ny=\"1\"", "nx=\"1000000\" ny=\"1000000\"");
    expectReadError(f.path, "refusing it");
}

TEST(GmlBadInput, TileWithoutItsDomainOrRefsElsewhere) {
    KnownFile f(GmlEncoding::Standard);
    std::string text = test::readFile(f.path);
    const auto begin = text.find("<cis:GeneralGridCoverage gml:id=\"s0_0\"");
    const auto end = text.find("</cis:GeneralGridCoverage>", begin) + 26;
    text.replace(begin, end - begin, "<cis:CoverageRef>http://example.org/stack</cis:CoverageRef>");
    test::writeFile(f.path, text);
    expectReadError(f.path, "partitions hold their stacks inline");
}

TEST(GmlBadWrite, NothingIsOverwrittenOnFailure) {
    TempDir dir("gml_bad");
    auto path = dir / "model.gml";
    writeGml(knownGrid(), path);
    const std::string before = test::readFile(path);
    GmlWriteOptions bad;
    bad.tileSize = 0;
    EXPECT_THROW(writeGml(knownGrid(), path, bad), ValueError);
    // A failure in the middle of the document: no absolute height can carry a top of 1e-30 m
    // above z_base = 1e9 m, which the standard encoding finds only while writing that stack.
    StackGridBuilder b(smallGrid(2, 1), 1e9, sampleMaterials());
    b.appendStack(std::vector<MaterialId>{1}, std::vector<float>{1.0f});
    b.appendStack(std::vector<MaterialId>{1}, std::vector<float>{1e-30f});
    try {
        writeGml(b.finish(), path, encodingOptions(GmlEncoding::Standard));
        ADD_FAILURE() << "wrote an unrepresentable top";
    } catch (const ValueError& e) {
        EXPECT_NE(std::string(e.what()).find("use the compact encoding"), std::string::npos);
    }
    EXPECT_EQ(test::readFile(path), before);
    for (const auto& entry : std::filesystem::directory_iterator(dir.path()))
        EXPECT_EQ(entry.path().filename(), "model.gml") << "left behind: " << entry.path();
    EXPECT_THROW(writeGml(knownGrid(), dir / "no" / "such" / "dir.gml"), IoError);
}

} // namespace
} // namespace strata::io
