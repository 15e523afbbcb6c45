// SBRT-GML with the other formats: GML -> NetCDF -> GML and voxels -> GML -> voxels, bit-exact.

#include "GmlTestUtil.hpp"
#include "strata/core/VoxelConversion.hpp"
#include "strata/io/netcdf/StackNetcdf.hpp"
#include "support/SyntheticModel.hpp"

namespace strata::io {
namespace {
using namespace gmltest;
using test::TempDir;

StackGrid syntheticGrid() {
    test::LayeredSpec spec;
    spec.nx = 19;
    spec.ny = 13;
    spec.nz = 50;
    spec.nodata = 255;
    auto volume = test::makeLayeredVolume(spec);
    volume.legend = test::geotopLithoklasseLegend();
    return buildStacks(volume);
}

TEST(GmlInterop, GmlToNetcdfToGml) {
    TempDir dir("gml_interop");
    for (auto e : {GmlEncoding::Standard, GmlEncoding::Compact}) {
        SCOPED_TRACE(std::string(gmlEncodingName(e)));
        const StackGrid grid = syntheticGrid();
        writeGml(grid, dir / "a.gml", encodingOptions(e, 6));
        const StackGrid fromGml = readGml(dir / "a.gml");
        writeStackNetcdf(fromGml, dir / "a.nc");
        const StackGrid fromNc = readStackNetcdf(dir / "a.nc");
        EXPECT_TRUE(fromNc == grid);
        writeGml(fromNc, dir / "b.gml", encodingOptions(e, 6));
        EXPECT_EQ(test::readFile(dir / "a.gml"), test::readFile(dir / "b.gml"))
            << "the same model writes the same bytes";
    }
}

TEST(GmlInterop, VoxelsToGmlToVoxels) {
    TempDir dir("gml_interop");
    test::LayeredSpec spec;
    spec.nx = 11;
    spec.ny = 9;
    spec.nz = 30;
    spec.nodata = 255;
    const VoxelVolume volume = test::makeLayeredVolume(spec);
    const StackGrid grid = buildStacks(volume);
    for (auto e : {GmlEncoding::Standard, GmlEncoding::Compact}) {
        writeGml(grid, dir / "v.gml", encodingOptions(e));
        const StackGrid back = readGml(dir / "v.gml");
        const VoxelVolume voxels = toVoxels(back, defaultVoxelSpec(back));
        EXPECT_EQ(voxels.data, volume.data);
        EXPECT_EQ(voxels.geometry.nz, volume.geometry.nz);
    }
}

} // namespace
} // namespace strata::io
