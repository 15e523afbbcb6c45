// SBRT-GML round trips: write, read back, and compare every field bit for bit, in both
// encodings, on synthetic models and extreme cases.

#include "GmlTestUtil.hpp"
#include "strata/core/VoxelConversion.hpp"
#include "support/SyntheticModel.hpp"

#include <cmath>
#include <limits>

namespace strata::io {
namespace {
using namespace gmltest;
using test::TempDir;

/// Write, read back, expect equality including the exact bits of every float.
StackGrid roundTrip(const StackGrid& grid, const std::filesystem::path& path,
                    const GmlWriteOptions& options) {
    writeGml(grid, path, options);
    StackGrid back = readGml(path);
    EXPECT_TRUE(back == grid) << "round trip through " << path << " changed the grid";
    EXPECT_EQ(back.tops().size(), grid.tops().size());
    if (back.tops().size() == grid.tops().size() && !grid.tops().empty()) {
        EXPECT_EQ(std::memcmp(back.tops().data(), grid.tops().data(), grid.tops().size_bytes()), 0);
    }
    return back;
}

class GmlRoundTrip : public ::testing::TestWithParam<GmlEncoding> {
  protected:
    GmlWriteOptions options(std::uint32_t tile = 64) const {
        return encodingOptions(GetParam(), tile);
    }
    TempDir m_dir{"gml"};
};

TEST_P(GmlRoundTrip, SyntheticModelWithNodataAndLegend) {
    test::LayeredSpec spec;
    spec.nx = 23;
    spec.ny = 17;
    spec.nz = 60;
    spec.nodata = 255;
    auto volume = test::makeLayeredVolume(spec);
    volume.legend = test::geotopLithoklasseLegend();
    StackGrid grid = buildStacks(volume);
    ASSERT_GT(grid.intervalCount(), grid.cellCount());
    auto back = roundTrip(grid, m_dir / "model.gml", options(8));
    EXPECT_EQ(back.voxelSource(), grid.voxelSource());
    EXPECT_EQ(back.grid().srs, "EPSG:7415");
}

TEST_P(GmlRoundTrip, PropertiesFlagsAndColours) {
    StackGrid grid = patternGrid(5, 4, 4);
    const std::size_t n = grid.intervalCount();
    PropertyColumn density{"density", "kg/m3", {}}, perm{"k v", "", {}}, odd{"9:x y", "m/d", {}};
    for (std::size_t k = 0; k < n; ++k) {
        // NaN is no value (an overlay's piece outside an input): it must come back as NaN.
        density.values.push_back(k % 7 == 3 ? std::numeric_limits<float>::quiet_NaN()
                                            : 1800.0f + 0.37f * float(k));
        perm.values.push_back(k % 3 ? std::ldexp(1.0f, -int(k % 40)) : -0.0f);
        odd.values.push_back(k % 5 ? std::numeric_limits<float>::denorm_min() * float(k)
                                   : std::numeric_limits<float>::infinity());
    }
    grid.addProperty(density);
    grid.addProperty(perm);
    grid.addProperty(odd);
    std::vector<std::uint8_t> flags(grid.cellCount(), 0);
    flags[0] = flags[7] = kCellFlagBorehole; // cell 0 has an empty stack
    grid.setCellFlags(flags);
    auto back = roundTrip(grid, m_dir / "props.gml", options(3));
    ASSERT_EQ(back.properties().size(), 3u);
    EXPECT_EQ(back.properties()[1].name, "k v");
    EXPECT_EQ(back.properties()[1].unit, "");
    EXPECT_TRUE(std::signbit(back.properties()[1].values[0])) << "-0 must stay -0";
    EXPECT_EQ(back.materials().at(3).name, "gravel & \"coarse\" <wet>");
    EXPECT_EQ(back.materials().at(1).colour, (Rgb{0, 146, 0}));
    EXPECT_FALSE(back.materials().at(2).colour.has_value());
    EXPECT_EQ(back.cellFlags()[0], kCellFlagBorehole);
}

TEST_P(GmlRoundTrip, AllFlagsZeroStayPresent) {
    StackGrid grid = patternGrid(3, 2);
    grid.setCellFlags(std::vector<std::uint8_t>(grid.cellCount(), 0));
    auto back = roundTrip(grid, m_dir / "flags0.gml", options());
    EXPECT_EQ(back.cellFlags().size(), grid.cellCount());
}

TEST_P(GmlRoundTrip, SingleCellRowAndColumn) {
    roundTrip(patternGrid(1, 1), m_dir / "one.gml", options());
    roundTrip(patternGrid(1, 9), m_dir / "column.gml", options(4));
    roundTrip(patternGrid(9, 1), m_dir / "row.gml", options(4));
}

TEST_P(GmlRoundTrip, EmptyStacksAndEmptyTiles) {
    StackGrid grid = patternGrid(7, 6, 2);
    ASSERT_EQ(grid.stack(0).size(), 0u);
    auto back = roundTrip(grid, m_dir / "holes.gml", options(2));
    EXPECT_EQ(back.stack(4).size(), 0u);
    // A model whose left half is empty: its tiles are not written at all.
    StackGridBuilder b(smallGrid(8, 2), 0.0, sampleMaterials());
    for (std::uint32_t c = 0; c < 16; ++c) {
        if (c % 8 < 4)
            b.appendStack({}, {});
        else
            b.appendStack(std::vector<MaterialId>{1}, std::vector<float>{1.5f});
    }
    roundTrip(b.finish(), m_dir / "half.gml", options(2));
}

TEST_P(GmlRoundTrip, ModelWithoutIntervals) {
    StackGrid grid = patternGrid(4, 3, 1);
    ASSERT_EQ(grid.intervalCount(), 0u);
    auto back = roundTrip(grid, m_dir / "empty.gml", options());
    EXPECT_EQ(back.intervalCount(), 0u);
}

TEST_P(GmlRoundTrip, HugeCoordinatesAndSmallCells) {
    StackGridBuilder b(Grid2D{1.0e7 + 0.1, 1.0e7 - 0.3, 0.1, 0.1, 3, 2, "EPSG:3857"}, 1234.567,
                       sampleMaterials());
    for (int c = 0; c < 6; ++c)
        b.appendStack(std::vector<MaterialId>{1, 2},
                      std::vector<float>{0.1f * float(c + 1), 0.1f * float(c + 1) + 1e-4f});
    auto back = roundTrip(b.finish(), m_dir / "far.gml", options(2));
    EXPECT_EQ(back.grid().x0, 1.0e7 + 0.1);
    EXPECT_EQ(back.zBase(), 1234.567);
}

TEST_P(GmlRoundTrip, HairThinIntervals) {
    StackGridBuilder b(smallGrid(2, 1), -50.0, sampleMaterials());
    std::vector<MaterialId> m;
    std::vector<float> top;
    float z = 10.0f;
    for (int k = 0; k < 40; ++k) {
        m.push_back(MaterialId(1 + k % 3));
        top.push_back(z);
        z = std::nextafter(z, 100.0f); // one float ulp thick
    }
    b.appendStack(m, top);
    b.appendStack(std::vector<MaterialId>{2}, std::vector<float>{1e-6f});
    roundTrip(b.finish(), m_dir / "thin.gml", options());
}

TEST_P(GmlRoundTrip, ThousandsOfIntervalsInOneStack) {
    // More than one s element holds (kMaxIntervalsPerElement = 32768): continues in c elements.
    StackGridBuilder b(smallGrid(2, 2), 0.0, sampleMaterials());
    std::vector<MaterialId> m;
    std::vector<float> top;
    for (int k = 0; k < 70000; ++k) {
        m.push_back(MaterialId(1 + k % 3));
        top.push_back(0.01f * float(k + 1));
    }
    b.appendStack(m, top);
    b.appendStack({}, {});
    b.appendStack(std::vector<MaterialId>(m.begin(), m.begin() + 3000),
                  std::vector<float>(top.begin(), top.begin() + 3000));
    b.appendStack(std::vector<MaterialId>{3}, std::vector<float>{4.0f});
    roundTrip(b.finish(), m_dir / "deep.gml", options());
}

TEST_P(GmlRoundTrip, GeographicAndOtherSrs) {
    for (const char* srs : {"EPSG:4326", "", "EPSG:32631", "EPSG:99999", "EPSG:7415",
                            "urn:ogc:def:crs:EPSG::27700", "+proj=longlat +datum=WGS84"}) {
        SCOPED_TRACE(srs);
        auto back = roundTrip(patternGrid(3, 4, 5, srs), m_dir / "srs.gml", options(2));
        EXPECT_EQ(back.grid().srs, srs);
    }
}

TEST_P(GmlRoundTrip, UnusedMaterialsLeftOutKeepIds) {
    StackGridBuilder b(smallGrid(2, 1), 0.0, sampleMaterials());
    b.appendStack(std::vector<MaterialId>{3}, std::vector<float>{1.0f});
    b.appendStack(std::vector<MaterialId>{3, 1}, std::vector<float>{1.0f, 2.0f});
    StackGrid grid = b.finish();
    GmlWriteOptions o = options();
    o.keepAllMaterials = false;
    auto path = m_dir / "some.gml";
    writeGml(grid, path, o);
    StackGrid back = readGml(path);
    EXPECT_EQ(std::vector<MaterialId>(back.materialIds().begin(), back.materialIds().end()),
              std::vector<MaterialId>(grid.materialIds().begin(), grid.materialIds().end()));
    ASSERT_EQ(back.materials().size(), 4u);
    EXPECT_EQ(back.materials().at(3), grid.materials().at(3));
    EXPECT_EQ(back.materials().at(1), grid.materials().at(1));
    EXPECT_EQ(back.materials().at(2), Material{}) << "unused id 2 is an empty placeholder";
    EXPECT_EQ(test::readFile(path).find("fine sand"), std::string::npos);
}

TEST_P(GmlRoundTrip, WideOffsetsOnRequest) {
    StackGrid grid = patternGrid(6, 5);
    auto path = m_dir / "wide.gml";
    writeGml(grid, path, options());
    GmlReadOptions ro;
    ro.narrowOffsetLimit = 10;
    StackGrid wide = readGml(path, ro);
    EXPECT_EQ(wide.offsets().width(), OffsetWidth::Wide64);
    EXPECT_TRUE(wide == grid);
}

TEST_P(GmlRoundTrip, SameInputSameBytes) {
    StackGrid grid = patternGrid(5, 5, 3);
    writeGml(grid, m_dir / "a.gml", options(2));
    writeGml(grid, m_dir / "b.gml", options(2));
    EXPECT_EQ(test::readFile(m_dir / "a.gml"), test::readFile(m_dir / "b.gml"));
}

INSTANTIATE_TEST_SUITE_P(Encodings, GmlRoundTrip,
                         ::testing::Values(GmlEncoding::Standard, GmlEncoding::Compact),
                         [](const auto& param) {
                             return std::string(gmlEncodingName(param.param));
                         });

TEST(GmlWriter, TileSizesThatDoNotDivideTheGrid) {
    TempDir dir("gml");
    StackGrid grid = patternGrid(11, 7, 4);
    for (std::uint32_t tile : {1u, 2u, 3u, 5u, 64u, 4096u}) {
        SCOPED_TRACE(tile);
        roundTrip(grid, dir / "tiles.gml", encodingOptions(GmlEncoding::Compact, tile));
    }
}

TEST(GmlWriter, EncodingNames) {
    EXPECT_EQ(parseGmlEncoding("standard"), GmlEncoding::Standard);
    EXPECT_EQ(parseGmlEncoding(gmlEncodingName(GmlEncoding::Compact)), GmlEncoding::Compact);
    EXPECT_THROW(parseGmlEncoding("binary"), ValueError);
}

TEST(GmlWriter, ReportsProgressToOne) {
    TempDir dir("gml");
    double last = -1.0;
    GmlWriteOptions o;
    o.progress = [&](std::string_view, double f) {
        EXPECT_GE(f, last);
        last = f;
    };
    writeGml(patternGrid(9, 9), dir / "p.gml", o);
    EXPECT_EQ(last, 1.0);
    EXPECT_TRUE(isSbrtGml(dir / "p.gml"));
    EXPECT_FALSE(isSbrtGml(dir / "missing.gml"));
}

} // namespace
} // namespace strata::io
