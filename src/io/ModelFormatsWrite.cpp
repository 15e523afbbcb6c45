// writeModel: one call for every writable format.

#include "strata/io/ModelFormats.hpp"

#include "strata/core/VoxelConversion.hpp"
#include "strata/io/gml/StackGml.hpp"
#include "strata/io/netcdf/QuadStackNetcdf.hpp"
#include "strata/io/netcdf/StackNetcdf.hpp"
#include "strata/io/voxel/RawVoxels.hpp"
#include "strata/io/voxel/VoxelNetcdf.hpp"
#include "strata/io/vtk/VtuExport.hpp"
#include "strata/util/Error.hpp"

namespace strata::io {

void writeModel(const StackGrid& grid, const std::filesystem::path& path,
                const ModelWriteOptions& options) {
    const auto format = options.format ? *options.format : detectWriteFormat(path);
    switch (format) {
    case ModelFormat::StackNetcdf:
        writeStackNetcdf(grid, path, {options.deflateLevel, options.progress});
        return;
    case ModelFormat::Vtu:
        writeVtu(grid, path);
        return;
    case ModelFormat::QuadStack: {
        quadstack::BuildOptions build;
        build.blockSize = options.quadstackBlock;
        build.quantumM = options.quadstackQuantumM;
        writeQuadStackNetcdf(quadstack::buildQuadStack(grid, build), path,
                             {options.deflateLevel, options.progress});
        return;
    }
    case ModelFormat::Gml: {
        GmlWriteOptions gml;
        gml.encoding = options.gmlEncoding;
        gml.tileSize = options.gmlTileSize;
        gml.keepAllMaterials = options.gmlKeepAllMaterials;
        gml.progress = options.progress;
        writeGml(grid, path, gml);
        return;
    }
    case ModelFormat::VoxelNetcdf:
    case ModelFormat::RawVoxels: {
        auto volume = toVoxels(grid, defaultVoxelSpec(grid, options.dzM));
        if (format == ModelFormat::VoxelNetcdf)
            writeVoxelNetcdf(volume, path,
                             {options.voxelVariable, options.deflateLevel, options.progress});
        else
            writeRawVoxels(volume, path);
        return;
    }
    case ModelFormat::Boreholes:
    case ModelFormat::LayerModel:
        break;
    }
    throw UnsupportedError(path.string() + ": " + modelFormatName(format) +
                           " files are inputs only; write stacks (.nc), .gml or voxels");
}

} // namespace strata::io
