// readModel: one call for every readable format.

#include "strata/io/ModelFormats.hpp"

#include "strata/core/VoxelConversion.hpp"
#include "strata/io/borehole/LayerModel.hpp"
#include "strata/io/gml/StackGml.hpp"
#include "strata/io/netcdf/QuadStackNetcdf.hpp"
#include "strata/io/netcdf/StackNetcdf.hpp"
#include "strata/io/voxel/RawVoxels.hpp"
#include "strata/util/Error.hpp"

namespace strata::io {

StackGrid readModel(const std::filesystem::path& path, const ModelReadOptions& options) {
    const auto format = options.format ? *options.format : detectReadFormat(path);
    StackBuildOptions build;
    build.threads = options.threads;
    build.progress = options.progress;
    switch (format) {
    case ModelFormat::StackNetcdf:
        return readStackNetcdf(path);
    case ModelFormat::QuadStack:
        return readQuadStackNetcdf(path).toStackGrid();
    case ModelFormat::VoxelNetcdf: {
        auto voxel = options.voxel;
        voxel.progress = options.progress;
        return readVoxelNetcdfAsStacks(path, voxel, build);
    }
    case ModelFormat::RawVoxels:
        return buildStacks(readRawVoxels(path), build);
    case ModelFormat::Gml: {
        GmlReadOptions gml;
        gml.progress = options.progress;
        return readGml(path, gml);
    }
    case ModelFormat::LayerModel: {
        LayerModelReadOptions layers;
        layers.legendCsvs = options.legendCsvs;
        return readLayerModel(path, layers);
    }
    case ModelFormat::Boreholes:
        throw UnsupportedError(path.string() +
                               ": borehole logs become a model through "
                               "'strata convert' (layer-cake interpolation), not directly");
    case ModelFormat::Vtu:
        break;
    }
    throw UnsupportedError(path.string() + ": VTK files are an export format; strata writes "
                                           "them but does not read them");
}

} // namespace strata::io
