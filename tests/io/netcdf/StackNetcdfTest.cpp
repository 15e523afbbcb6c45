// Stack NetCDF: lossless round trips, interoperability with ncdump, and writer atomicity.

#include "io/netcdf/StackNetcdfLayout.hpp"
#include "StackNetcdfTestUtil.hpp"
#include "strata/core/VoxelConversion.hpp"
#include "support/SyntheticModel.hpp"
#include "support/TempDir.hpp"

#include <chrono>
#include <cmath>
#include <cstring>
#include <thread>

namespace strata::io {
namespace {
using namespace testutil;
using test::TempDir;

/// Writer options with a deflate level.
StackNetcdfWriteOptions deflate(int level) {
    StackNetcdfWriteOptions options;
    options.deflateLevel = level;
    return options;
}

/// Write, read back and check the result equals the input in every field.
StackGrid roundTrip(const StackGrid& grid, const std::filesystem::path& path,
                    const StackNetcdfWriteOptions& options = {}) {
    writeStackNetcdf(grid, path, options);
    StackGrid back = readStackNetcdf(path);
    EXPECT_TRUE(back == grid) << "round trip through " << path << " changed the grid";
    // operator== compares floats by value; the format promises the same bits.
    EXPECT_EQ(back.tops().size(), grid.tops().size());
    if (back.tops().size() == grid.tops().size() && !grid.tops().empty()) {
        EXPECT_EQ(std::memcmp(back.tops().data(), grid.tops().data(), grid.tops().size_bytes()),
                  0);
    }
    return back;
}

std::string ncdump(const std::string& args, const std::filesystem::path& file) {
    if (!haveProgram("ncdump")) {
        ADD_FAILURE() << "ncdump not found on PATH; install netcdf-bin";
        return {};
    }
    int status = 0;
    auto out = runCommand("ncdump " + args + " '" + file.string() + "'", status);
    EXPECT_EQ(status, 0) << out;
    return out;
}

TEST(StackNetcdfRoundTrip, SyntheticModelWithNodataAndLegend) {
    TempDir dir("stacknc");
    test::LayeredSpec spec;
    spec.nx = 23;
    spec.ny = 17;
    spec.nz = 60;
    spec.nodata = 255;
    auto volume = test::makeLayeredVolume(spec);
    volume.legend = test::geotopLithoklasseLegend();
    StackGrid grid = buildStacks(volume);
    ASSERT_TRUE(grid.voxelSource().has_value());
    ASSERT_TRUE(grid.voxelSource()->nodata.has_value());
    ASSERT_GT(grid.intervalCount(), grid.cellCount());
    auto back = roundTrip(grid, dir / "model.nc");
    EXPECT_EQ(back.voxelSource(), grid.voxelSource());
    EXPECT_EQ(back.materials(), grid.materials());
    EXPECT_EQ(back.grid().srs, "EPSG:7415");
}

TEST(StackNetcdfRoundTrip, VoxelSourceWithoutNodataAndSignedType) {
    TempDir dir("stacknc");
    test::LayeredSpec spec;
    spec.nx = 5;
    spec.ny = 4;
    spec.nz = 12;
    spec.type = VoxelType::Int16;
    spec.palette = {-3, 7, 300};
    StackGrid grid = buildStacks(test::makeLayeredVolume(spec));
    ASSERT_FALSE(grid.voxelSource()->nodata.has_value());
    auto back = roundTrip(grid, dir / "int16.nc");
    EXPECT_EQ(back.voxelSource()->type, VoxelType::Int16);
}

TEST(StackNetcdfRoundTrip, SingleCell) {
    TempDir dir("stacknc");
    roundTrip(patternGrid(1, 1), dir / "one.nc");
}

TEST(StackNetcdfRoundTrip, OneRowAndOneColumn) {
    TempDir dir("stacknc");
    roundTrip(patternGrid(1, 9), dir / "column.nc");
    roundTrip(patternGrid(9, 1), dir / "row.nc");
}

TEST(StackNetcdfRoundTrip, EmptyStacks) {
    TempDir dir("stacknc");
    StackGrid grid = patternGrid(6, 5, 3);
    ASSERT_EQ(grid.stack(0).size(), 0u);
    auto back = roundTrip(grid, dir / "holes.nc");
    EXPECT_EQ(back.stack(3).size(), 0u);
}

TEST(StackNetcdfRoundTrip, ZeroIntervals) {
    TempDir dir("stacknc");
    StackGrid grid = patternGrid(4, 3, 1);
    ASSERT_EQ(grid.intervalCount(), 0u);
    auto back = roundTrip(grid, dir / "empty.nc");
    EXPECT_EQ(back.intervalCount(), 0u);
    // nc_def_dim treats length 0 as NC_UNLIMITED, so an empty model has 0 records.
    auto header = ncdump("-h", dir / "empty.nc");
    EXPECT_NE(header.find("interval = UNLIMITED ; // (0 currently)"), std::string::npos)
        << header;
}

TEST(StackNetcdfRoundTrip, PropertiesFlagsAndColours) {
    TempDir dir("stacknc");
    StackGrid grid = patternGrid(5, 4, 4);
    const std::size_t n = grid.intervalCount();
    PropertyColumn density{"density", "kg/m3", {}}, perm{"k v", "", {}}, perm2{"k_v", "m/d", {}};
    for (std::size_t k = 0; k < n; ++k) {
        // NaN is no value (an overlay's piece outside an input): it must come back as NaN.
        density.values.push_back(k % 7 == 3 ? std::numeric_limits<float>::quiet_NaN()
                                            : 1800.0f + 0.37f * float(k));
        perm.values.push_back(k % 3 ? std::ldexp(1.0f, -int(k % 40)) : -0.0f);
        perm2.values.push_back(std::numeric_limits<float>::denorm_min() * float(k));
    }
    grid.addProperty(density);
    grid.addProperty(perm);
    grid.addProperty(perm2);
    std::vector<std::uint8_t> flags(grid.cellCount(), 0);
    flags[2] = flags[7] = kCellFlagBorehole;
    grid.setCellFlags(flags);
    auto back = roundTrip(grid, dir / "props.nc");
    ASSERT_EQ(back.properties().size(), 3u);
    EXPECT_EQ(back.properties()[1].name, "k v");
    EXPECT_EQ(back.properties()[1].unit, "");
    EXPECT_EQ(back.properties()[2].name, "k_v");
    EXPECT_TRUE(std::signbit(back.properties()[1].values[0])) << "-0 must stay -0";
    EXPECT_EQ(back.materials().at(1).colour, (Rgb{0, 146, 0}));
    EXPECT_FALSE(back.materials().at(2).colour.has_value());
    EXPECT_EQ(back.materials().at(3).name, "gravel/coarse (wet)");
    EXPECT_EQ(back.cellFlags()[7], kCellFlagBorehole);
    auto header = ncdump("-h", dir / "props.nc");
    EXPECT_NE(header.find("float property_k_v_2(interval)"), std::string::npos) << header;
    EXPECT_NE(header.find("cell_flags:flag_meanings = \"borehole\""), std::string::npos);
}

TEST(StackNetcdfRoundTrip, WideOffsetsFromTheBuilder) {
    TempDir dir("stacknc");
    test::LayeredSpec spec;
    spec.nx = 6;
    spec.ny = 5;
    spec.nz = 20;
    StackBuildOptions build;
    build.narrowOffsetLimit = 10;
    StackGrid grid = buildStacks(test::makeLayeredVolume(spec), build);
    ASSERT_EQ(grid.offsets().width(), OffsetWidth::Wide64);
    auto path = dir / "wide.nc";
    auto back = roundTrip(grid, path);
    // The reader chooses the width from the interval count, as the builders do.
    EXPECT_EQ(back.offsets().width(), OffsetWidth::Narrow32);
    auto wide = readStackNetcdf(path, {.narrowOffsetLimit = 10});
    EXPECT_EQ(wide.offsets().width(), OffsetWidth::Wide64);
    EXPECT_TRUE(std::equal(wide.offsets().wide().begin(), wide.offsets().wide().end(),
                           grid.offsets().wide().begin(), grid.offsets().wide().end()));
    auto exact = readStackNetcdf(path, {.narrowOffsetLimit = grid.intervalCount()});
    EXPECT_EQ(exact.offsets().width(), OffsetWidth::Narrow32);
    EXPECT_TRUE(wide == grid);
}

TEST(StackNetcdfRoundTrip, LargeOriginsAndSmallCells) {
    TempDir dir("stacknc");
    StackGridBuilder b(Grid2D{1.0e7 + 0.1, 1.0e7 - 0.3, 0.1, 0.1, 3, 2, "EPSG:3857"}, 1234.567,
                       sampleMaterials());
    for (int c = 0; c < 6; ++c) {
        std::vector<MaterialId> m{1, 2};
        std::vector<float> top{0.1f * float(c + 1), 0.1f * float(c + 1) + 1e-4f};
        b.appendStack(m, top);
    }
    StackGrid grid = b.finish();
    auto path = dir / "far.nc";
    auto back = roundTrip(grid, path);
    EXPECT_EQ(back.grid().x0, 1.0e7 + 0.1);
    EXPECT_EQ(back.grid().dy, 0.1);
    EXPECT_EQ(back.zBase(), 1234.567);
    EditFile f(path);
    EXPECT_EQ(f.get<double>("x", 2), grid.grid().centreX(2)) << "x holds cell centres";
    EXPECT_EQ(f.get<double>("y", 1), grid.grid().centreY(1));
}

TEST(StackNetcdfRoundTrip, NoSrsMeansNoCrsVariable) {
    TempDir dir("stacknc");
    StackGridBuilder b(smallGrid(2, 1, ""), 0.0, MaterialTable{});
    b.appendStack(std::vector<MaterialId>{0}, std::vector<float>{2.0f});
    b.appendStack({}, {});
    StackGrid grid = b.finish();
    roundTrip(grid, dir / "nosrs.nc");
    auto header = ncdump("-h", dir / "nosrs.nc");
    EXPECT_EQ(header.find("crs"), std::string::npos) << header;
    EXPECT_EQ(header.find("grid_mapping"), std::string::npos) << header;
}

TEST(StackNetcdfRoundTrip, ManyMaterialsAndNoCompression) {
    TempDir dir("stacknc");
    MaterialTable table;
    for (int k = 1; k < 3000; ++k)
        table.add({"material number " + std::to_string(k) + " (Holocene, zand)",
                   std::to_string(k), std::nullopt});
    StackGridBuilder b(smallGrid(3, 3), 5.0, table);
    for (int c = 0; c < 9; ++c)
        b.appendStack(std::vector<MaterialId>{MaterialId(c * 300 + 1), MaterialId(2999)},
                      std::vector<float>{1.0f, 2.0f});
    StackGrid grid = b.finish();
    roundTrip(grid, dir / "many.nc", deflate(0));
    roundTrip(grid, dir / "many9.nc", deflate(9));
}

TEST(StackNetcdfFormat, NcdumpShowsTheCfRaggedArray) {
    TempDir dir("stacknc");
    StackGrid grid = patternGrid(3, 2, 4);
    auto path = dir / "cf.nc";
    writeStackNetcdf(grid, path);
    auto header = ncdump("-h", path);
    for (const char* expected :
         {"stack_size:sample_dimension = \"interval\"", ":Conventions = \"CF-1.8\"",
          ":strata_format = \"sbrt-stacks\"", ":strata_format_version = 1 ;",
          "ushort material(interval)", "float top(interval)", "int stack_size(cell)",
          "material:flag_meanings = \"unknown clay fine_sand gravel_coarse__wet_\"",
          "material:flag_values = 0US, 1US, 2US, 3US", "crs:srs_id = \"EPSG:28992\"",
          "crs:epsg_code = 28992", "top:grid_mapping = \"crs\"",
          "crs:grid_mapping_name = \"oblique_stereographic\"", "crs:false_easting = 155000.",
          "x:standard_name = \"projection_x_coordinate\"", "double z_base"})
        EXPECT_NE(header.find(expected), std::string::npos) << expected << "\n" << header;
    EXPECT_EQ(header.find("featureType"), std::string::npos);
    std::string sizes = "stack_size = ";
    for (std::uint64_t c = 0; c < grid.cellCount(); ++c)
        sizes += (c ? ", " : "") + std::to_string(grid.stack(c).size());
    auto data = ncdump("-v stack_size", path);
    EXPECT_NE(data.find(sizes + " ;"), std::string::npos) << sizes << "\n" << data;
    EXPECT_TRUE(isStackNetcdf(path));
}

TEST(StackNetcdfFormat, SameGridGivesSameBytes) {
    TempDir dir("stacknc");
    StackGrid grid = patternGrid(4, 4, 5);
    writeStackNetcdf(grid, dir / "a.nc");
    // HDF5 can store object times with one-second resolution: make them differ if it does.
    std::this_thread::sleep_for(std::chrono::milliseconds(1100));
    writeStackNetcdf(grid, dir / "b.nc");
    EXPECT_TRUE(test::readFile(dir / "a.nc") == test::readFile(dir / "b.nc"));
}

TEST(StackNetcdfFormat, ProgressReachesOne) {
    TempDir dir("stacknc");
    expectWriteProgress([&](ProgressFn progress) {
        StackNetcdfWriteOptions options;
        options.progress = std::move(progress);
        writeStackNetcdf(patternGrid(5, 5), dir / "p.nc", options);
    });
}

TEST(StackNetcdfFormat, CfFlagWords) {
    EXPECT_EQ(stacknc::cfFlagWord("fine sand", 1), "fine_sand");
    EXPECT_EQ(stacknc::cfFlagWord("zand-grof.2+@x", 1), "zand-grof.2+@x");
    EXPECT_EQ(stacknc::cfFlagWord("klei \xC3\xA9\xC3\xA9n", 1), "klei___n");
    EXPECT_EQ(stacknc::cfFlagWord("", 7), "material_7");
    EXPECT_EQ(stacknc::propertyVarName("k/v 2"), "property_k_v_2");
    EXPECT_EQ(stacknc::epsgCode("EPSG:7415"), 7415);
    EXPECT_EQ(stacknc::epsgCode("EPSG:7415+5709"), -1);
    EXPECT_EQ(stacknc::epsgCode("urn:ogc:def:crs:EPSG::28992"), -1);
}

TEST(StackNetcdfFormat, IsStackNetcdf) {
    TempDir dir("stacknc");
    test::writeFile(dir / "text.nc", "netcdf? no\n");
    EXPECT_FALSE(isStackNetcdf(dir / "text.nc"));
    EXPECT_FALSE(isStackNetcdf(dir / "missing.nc"));
    int id = -1;
    ncOk(nc_create((dir / "plain.nc").c_str(), NC_NETCDF4, &id), "create");
    ncOk(nc_close(id), "close");
    EXPECT_FALSE(isStackNetcdf(dir / "plain.nc"));
    writeStackNetcdf(patternGrid(2, 2), dir / "stacks.nc");
    EXPECT_TRUE(isStackNetcdf(dir / "stacks.nc"));
}

/// Names in a folder, to spot a temporary file left behind.
std::vector<std::string> listing(const std::filesystem::path& dir) {
    std::vector<std::string> names;
    for (const auto& e : std::filesystem::directory_iterator(dir))
        names.push_back(e.path().filename().string());
    std::sort(names.begin(), names.end());
    return names;
}

TEST(StackNetcdfWriter, InvalidGridLeavesTheOldFile) {
    TempDir dir("stacknc");
    auto path = dir / "keep.nc";
    writeStackNetcdf(patternGrid(2, 2), path);
    const std::string before = test::readFile(path);
    OffsetArray offsets(2, OffsetWidth::Narrow32);
    offsets.set(1, 2);
    StackGrid bad(smallGrid(1, 1), 0.0, sampleMaterials(), offsets, {1, 2}, {3.0f, 2.0f});
    EXPECT_THROW(writeStackNetcdf(bad, path), ValueError);
    EXPECT_EQ(test::readFile(path), before);
    EXPECT_EQ(listing(dir.path()), std::vector<std::string>{"keep.nc"});
    EXPECT_THROW(writeStackNetcdf(patternGrid(2, 2), path, deflate(10)), ValueError);
}

TEST(StackNetcdfWriter, FailureWhileWritingLeavesTheOldFile) {
    TempDir dir("stacknc");
    auto path = dir / "keep.nc";
    writeStackNetcdf(patternGrid(2, 2), path);
    const std::string before = test::readFile(path);
    StackNetcdfWriteOptions options;
    options.progress = [](std::string_view, double f) {
        if (f > 0.0) throw IoError("disk full (simulated)");
    };
    EXPECT_THROW(writeStackNetcdf(patternGrid(8, 8), path, options), IoError);
    EXPECT_EQ(test::readFile(path), before);
    EXPECT_EQ(listing(dir.path()), std::vector<std::string>{"keep.nc"});
    EXPECT_TRUE(readStackNetcdf(path) == patternGrid(2, 2));
}

TEST(StackNetcdfWriter, UnwritableFolderThrowsIoError) {
    TempDir dir("stacknc");
    test::writeFile(dir / "file", "x");
    // A regular file as the parent folder fails even for root, unlike permission bits.
    try {
        writeStackNetcdf(patternGrid(2, 2), dir / "file" / "out.nc");
        ADD_FAILURE() << "no error";
    } catch (const IoError& e) {
        EXPECT_NE(std::string(e.what()).find("out.nc"), std::string::npos) << e.what();
    }
    EXPECT_EQ(listing(dir.path()), std::vector<std::string>{"file"});
}

} // namespace
} // namespace strata::io
