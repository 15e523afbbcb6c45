// The format table: names, detection by extension and content, and every writable format
// read back through readModel to the same stacks (or voxels) as were written.

#include "strata/io/ModelFormats.hpp"
#include "strata/core/VoxelConversion.hpp"
#include "strata/io/netcdf/StackNetcdf.hpp"
#include "strata/util/Error.hpp"
#include "support/SyntheticModel.hpp"
#include "support/TempDir.hpp"

#include <gtest/gtest.h>
#include <netcdf.h>

#include <set>

namespace strata::io {
namespace {

StackGrid smallModel() {
    test::LayeredSpec s;
    s.nx = 7, s.ny = 5, s.nz = 23;
    auto v = test::makeLayeredVolume(s);
    v.legend = {{1, {"clay", "1", Rgb{1, 2, 3}}}, {2, {"sand", "2", std::nullopt}}};
    return buildStacks(v);
}

ModelWriteOptions writeAs(ModelFormat f) {
    ModelWriteOptions o;
    o.format = f;
    return o;
}

ModelReadOptions readAs(ModelFormat f) {
    ModelReadOptions o;
    o.format = f;
    return o;
}

TEST(ModelFormatsTest, quadStackOutputsByNameOrFormat) {
    EXPECT_EQ(detectWriteFormat("model.qs.nc"), ModelFormat::QuadStack);
    EXPECT_EQ(detectWriteFormat("MODEL.QS.NC4"), ModelFormat::QuadStack);
    EXPECT_EQ(detectWriteFormat("model.nc"), ModelFormat::StackNetcdf);
    EXPECT_EQ(detectWriteFormat("qs.nc"), ModelFormat::StackNetcdf);
    EXPECT_EQ(detectWriteFormat("model.nc", std::string("quadstack")), ModelFormat::QuadStack);
}

TEST(ModelFormatsTest, namesAreUniqueAndParseBack) {
    std::set<std::string> seen;
    for (const auto& f : modelFormats()) {
        EXPECT_TRUE(seen.insert(f.name).second) << f.name;
        EXPECT_EQ(parseModelFormat(f.name), f.format);
        EXPECT_STREQ(modelFormatName(f.format), f.name);
        EXPECT_FALSE(f.extensions.empty()) << f.name;
        EXPECT_TRUE(f.canRead || f.canWrite) << f.name;
    }
    EXPECT_EQ(modelFormatNames(), (std::vector<std::string>{"stacks", "voxels", "raw", "vtu", "gml",
                                                            "boreholes", "layers", "quadstack"}));
    try {
        parseModelFormat("tiff");
        FAIL() << "no throw";
    } catch (const ValueError& e) {
        EXPECT_STREQ(
            e.what(),
            "--format 'tiff' is not one of stacks, voxels, raw, vtu, gml, boreholes, layers, "
            "quadstack");
    }
}

TEST(ModelFormatsTest, helpListsEveryFormatOnItsOwnLine) {
    auto help = modelFormatsHelp();
    EXPECT_EQ(std::count(help.begin(), help.end(), '\n'), std::ptrdiff_t(modelFormats().size()));
    for (const auto& f : modelFormats())
        EXPECT_NE(help.find(std::string("  ") + f.name), std::string::npos);
}

TEST(ModelFormatsTest, outputFormatFollowsExtensionAndInput) {
    EXPECT_EQ(detectWriteFormat("a.nc"), ModelFormat::StackNetcdf);
    EXPECT_EQ(detectWriteFormat("a.NC4", {}, ModelFormat::StackNetcdf), ModelFormat::VoxelNetcdf);
    EXPECT_EQ(detectWriteFormat("a.nc", {}, ModelFormat::Gml), ModelFormat::StackNetcdf);
    EXPECT_EQ(detectWriteFormat("a.gml"), ModelFormat::Gml);
    EXPECT_EQ(detectWriteFormat("a.xml"), ModelFormat::Gml);
    EXPECT_EQ(detectWriteFormat("a.json"), ModelFormat::RawVoxels);
    EXPECT_EQ(detectWriteFormat("a.vtu"), ModelFormat::Vtu);
    EXPECT_EQ(detectWriteFormat("a.out", std::string("voxels")), ModelFormat::VoxelNetcdf);
    EXPECT_THROW(detectWriteFormat("a.csv"), UnsupportedError);
    EXPECT_THROW(detectWriteFormat("a.nc", std::string("layers")), UnsupportedError);
    try {
        detectWriteFormat("model.tif");
        FAIL() << "no throw";
    } catch (const UnsupportedError& e) {
        EXPECT_NE(std::string(e.what()).find(
                      "model.tif: cannot tell the format from the extension '.tif'"),
                  std::string::npos)
            << e.what();
        // The list comes from the table: every extension with what it is for.
        EXPECT_NE(std::string(e.what()).find(".vtu (vtu output)"), std::string::npos) << e.what();
        EXPECT_NE(std::string(e.what()).find(".ags (boreholes input)"), std::string::npos)
            << e.what();
    }
    try {
        detectReadFormat("logs.xlsx");
        FAIL() << "no throw";
    } catch (const UnsupportedError& e) {
        EXPECT_NE(std::string(e.what()).find("logs.xlsx: a spreadsheet workbook is not read; save "
                                             "the sheet as CSV (UTF-8)"),
                  std::string::npos)
            << e.what();
    }
}

TEST(ModelFormatsTest, inputFormatFollowsExtensionAndContent) {
    test::TempDir dir("formats_detect");
    auto g = smallModel();
    writeModel(g, dir / "stacks.nc");
    writeModel(g, dir / "voxels.nc", writeAs(ModelFormat::VoxelNetcdf));
    writeModel(g, dir / "model.gml");
    test::writeFile(dir / "bro.xml", "<?xml version=\"1.0\"?><dispatchDocument/>");
    EXPECT_EQ(detectReadFormat(dir / "stacks.nc"), ModelFormat::StackNetcdf);
    EXPECT_EQ(detectReadFormat(dir / "voxels.nc"), ModelFormat::VoxelNetcdf);
    EXPECT_EQ(detectReadFormat(dir / "model.gml"), ModelFormat::Gml);
    EXPECT_EQ(detectReadFormat(dir / "bro.xml"), ModelFormat::Boreholes);
    EXPECT_EQ(detectReadFormat(dir / "bro.xml", std::string("gml")), ModelFormat::Gml);
    EXPECT_EQ(detectReadFormat("logs.ags"), ModelFormat::Boreholes);
    EXPECT_EQ(detectReadFormat("model.raw"), ModelFormat::RawVoxels);
    EXPECT_THROW(detectReadFormat("model.vtu"), UnsupportedError);
    EXPECT_THROW(readModel("logs.csv"), UnsupportedError); // the caller builds borehole models
}

TEST(ModelFormatsTest, aForgedClassicHeaderIsWalkedBeforeLibnetcdfSeesIt) {
    // Detection asks libnetcdf for the strata_format attribute; libnetcdf's classic header
    // parser allocates what a forged header declares (here 2^30 variables: 8 GB of
    // pointers), so detection walks a classic header first and leaves a damaged one to the
    // voxel reader's error. The ASan test preset caps allocations (max_allocation_size_mb),
    // so there this test dies if libnetcdf parses the header.
    test::TempDir dir("formats_forged");
    const auto ok = dir / "ok.nc";
    int id = 0, dims[3], var = 0;
    ASSERT_EQ(nc_create(ok.c_str(), NC_CLOBBER, &id), NC_NOERR);
    nc_def_dim(id, "z", 2, &dims[0]);
    nc_def_dim(id, "y", 2, &dims[1]);
    nc_def_dim(id, "x", 2, &dims[2]);
    nc_def_var(id, "v", NC_BYTE, 3, dims, &var);
    ASSERT_EQ(nc_close(id), NC_NOERR);
    auto bytes = test::readFile(ok);
    // CDF-1: magic, numrecs, NC_DIMENSION, 3, three dimensions of 12 bytes, no global
    // attributes (8 bytes), then NC_VARIABLE and the variable count at byte 64.
    ASSERT_EQ(bytes.substr(0, 4), std::string("CDF\x01"));
    ASSERT_EQ(bytes.substr(60, 8), std::string("\0\0\0\x0b\0\0\0\x01", 8));
    bytes.replace(64, 4, std::string("\x3f\xff\xff\xff", 4));
    test::writeFile(dir / "forged.nc", bytes);
    EXPECT_EQ(detectReadFormat(dir / "forged.nc"), ModelFormat::VoxelNetcdf);
    try {
        (void)readModel(dir / "forged.nc");
        ADD_FAILURE() << "a forged header was read";
    } catch (const ParseError& e) {
        EXPECT_NE(std::string(e.what()).find("forged.nc: the classic NetCDF header is damaged"),
                  std::string::npos)
            << e.what();
    }
    EXPECT_EQ(detectReadFormat(ok), ModelFormat::VoxelNetcdf); // a valid one is looked into
}

TEST(ModelFormatsTest, everyWritableFormatReadsBackTheSameModel) {
    test::TempDir dir("formats_roundtrip");
    const auto g = smallModel();
    const auto voxels = toVoxels(g, defaultVoxelSpec(g));
    for (const auto& f : modelFormats()) {
        if (!f.canWrite)
            continue;
        const auto path = dir / (std::string("model") + f.extensions.front());
        writeModel(g, path, writeAs(f.format));
        ASSERT_TRUE(std::filesystem::exists(path)) << f.name;
        if (!f.canRead)
            continue;
        auto r = readModel(path, readAs(f.format));
        EXPECT_EQ(r.grid(), g.grid()) << f.name;
        if (f.format == ModelFormat::StackNetcdf || f.format == ModelFormat::Gml) {
            EXPECT_EQ(r.offsets(), g.offsets()) << f.name;
            EXPECT_TRUE(
                std::equal(r.tops().begin(), r.tops().end(), g.tops().begin(), g.tops().end()))
                << f.name;
        }
        // Every format: the same material names at every voxel centre.
        auto back = toVoxels(r, defaultVoxelSpec(g));
        ASSERT_EQ(back.data.size(), voxels.data.size()) << f.name;
        EXPECT_EQ(back.data, voxels.data) << f.name;
    }
}

TEST(ModelFormatsTest, stackInputsWrittenToNcBecomeVoxelsAndOptionsArePassed) {
    test::TempDir dir("formats_options");
    auto g = smallModel();
    auto w = writeAs(detectWriteFormat(dir / "a.nc", {}, ModelFormat::StackNetcdf));
    w.deflateLevel = 0;
    w.voxelVariable = "labels";
    writeModel(g, dir / "a.nc", w);
    EXPECT_FALSE(isStackNetcdf(dir / "a.nc"));
    ModelReadOptions read;
    read.voxel.variable = "labels";
    auto r = readModel(dir / "a.nc", read);
    EXPECT_EQ(toVoxels(r, defaultVoxelSpec(g)).data, toVoxels(g, defaultVoxelSpec(g)).data);
    ModelWriteOptions standard, compact;
    standard.gmlEncoding = GmlEncoding::Standard;
    compact.gmlTileSize = 2;
    writeModel(g, dir / "std.gml", standard);
    writeModel(g, dir / "cmp.gml", compact);
    EXPECT_NE(test::readFile(dir / "std.gml"), test::readFile(dir / "cmp.gml"));
    EXPECT_EQ(readModel(dir / "std.gml").tops().size(), readModel(dir / "cmp.gml").tops().size());
}

} // namespace
} // namespace strata::io
