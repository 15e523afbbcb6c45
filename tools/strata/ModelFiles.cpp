#include "ModelFiles.hpp"

#include "strata/core/VoxelConversion.hpp"
#include "strata/io/borehole/LayerModel.hpp"
#include "strata/io/gml/StackGml.hpp"
#include "strata/io/netcdf/StackNetcdf.hpp"
#include "strata/io/voxel/RawVoxels.hpp"
#include "strata/util/Error.hpp"

#include <algorithm>
#include <cctype>

namespace strata::cli {

namespace {
std::string lowerExtension(const std::filesystem::path& p) {
    auto e = p.extension().string();
    std::transform(e.begin(), e.end(), e.begin(), [](unsigned char c) { return std::tolower(c); });
    return e;
}

FileFormat fromExtension(const std::filesystem::path& path) {
    auto e = lowerExtension(path);
    if (e == ".json" || e == ".raw") return FileFormat::RawVoxels;
    if (e == ".gml" || e == ".xml") return FileFormat::Gml;
    if (e == ".vtu") return FileFormat::Vtu;
    if (e == ".csv" || e == ".ags" || e == ".txt") return FileFormat::Boreholes;
    throw UnsupportedError(path.string() + ": cannot tell the format from the extension '" + e +
                           "'; use .nc (NetCDF), .gml (SBRT-GML), .json/.raw (raw voxels), .vtu (VTK, output "
                           "only) or give --format");
}
} // namespace

const char* formatName(FileFormat format) {
    switch (format) {
    case FileFormat::StackNetcdf: return "stacks";
    case FileFormat::VoxelNetcdf: return "voxels";
    case FileFormat::RawVoxels: return "raw";
    case FileFormat::Vtu: return "vtu";
    case FileFormat::Gml: return "gml";
    case FileFormat::Boreholes: return "boreholes";
    case FileFormat::LayerModel: return "layers";
    }
    return "?";
}

namespace {
constexpr FileFormat kFormats[] = {FileFormat::StackNetcdf, FileFormat::VoxelNetcdf,
                                   FileFormat::RawVoxels,   FileFormat::Vtu,
                                   FileFormat::Gml,         FileFormat::Boreholes,
                                   FileFormat::LayerModel};
} // namespace

std::vector<std::string> formatNames() {
    std::vector<std::string> names;
    for (auto f : kFormats) names.push_back(formatName(f));
    return names;
}

FileFormat parseFormat(const std::string& name) {
    for (auto f : kFormats)
        if (name == formatName(f)) return f;
    throw ValueError("--format '" + name +
                     "' is not one of stacks, voxels, raw, vtu, gml, boreholes, layers");
}

FileFormat detectInputFormat(const std::filesystem::path& path,
                             const std::optional<std::string>& format) {
    auto f = format ? parseFormat(*format)
             : (lowerExtension(path) == ".nc" || lowerExtension(path) == ".nc4")
                 ? (io::isStackNetcdf(path)         ? FileFormat::StackNetcdf
                    : io::isLayerModelNetcdf(path) ? FileFormat::LayerModel
                                                   : FileFormat::VoxelNetcdf)
                 : fromExtension(path);
    if (f == FileFormat::Vtu)
        throw UnsupportedError(path.string() + ": VTK files are an export format; strata "
                               "writes them but does not read them");
    // A .xml input that is not SBRT-GML is a BRO XML borehole delivery (BHR-GT, BHR-G, BHR-P).
    if (!format && f == FileFormat::Gml && lowerExtension(path) == ".xml" && !io::isSbrtGml(path))
        return FileFormat::Boreholes;
    return f;
}

FileFormat detectOutputFormat(const std::filesystem::path& path,
                              const std::optional<std::string>& format, FileFormat input) {
    auto f = format ? parseFormat(*format)
             : (lowerExtension(path) == ".nc" || lowerExtension(path) == ".nc4")
                 ? (input == FileFormat::StackNetcdf ? FileFormat::VoxelNetcdf
                                                     : FileFormat::StackNetcdf)
                 : fromExtension(path);
    if (f == FileFormat::Boreholes || f == FileFormat::LayerModel)
        throw UnsupportedError(path.string() + ": " + formatName(f) +
                               " files are inputs only; write stacks (.nc), .gml or voxels");
    return f;
}

StackGrid loadStacks(const std::filesystem::path& path, FileFormat format,
                     const LoadOptions& options) {
    StackBuildOptions build;
    build.threads = options.threads;
    build.progress = options.progress;
    switch (format) {
    case FileFormat::StackNetcdf: return io::readStackNetcdf(path);
    case FileFormat::VoxelNetcdf: {
        auto voxel = options.voxel;
        voxel.progress = options.progress;
        return io::readVoxelNetcdfAsStacks(path, voxel, build);
    }
    case FileFormat::RawVoxels: return buildStacks(io::readRawVoxels(path), build);
    case FileFormat::Gml: {
        io::GmlReadOptions gml;
        gml.progress = options.progress;
        return io::readGml(path, gml);
    }
    case FileFormat::LayerModel: {
        io::LayerModelReadOptions layers;
        for (const auto& l : options.legends) layers.legendCsvs.emplace_back(l);
        return io::readLayerModel(path, layers);
    }
    case FileFormat::Boreholes:
        throw UnsupportedError(path.string() + ": borehole logs become a model through "
                               "'strata convert' (layer-cake interpolation), not directly");
    case FileFormat::Vtu: break;
    }
    throw UnsupportedError(path.string() + ": unknown format");
}

} // namespace strata::cli
