#pragma once
// Which reader or writer a file name calls for, and loading any supported input as stacks.

#include "strata/core/StackGrid.hpp"
#include "strata/io/voxel/VoxelNetcdf.hpp"
#include "strata/util/Progress.hpp"

#include <filesystem>
#include <optional>
#include <string>
#include <vector>

namespace strata::cli {

/// The file formats the CLI knows.
enum class FileFormat {
    StackNetcdf, ///< SBRT stacks, NetCDF-4/CF ragged arrays ("stacks")
    VoxelNetcdf, ///< dense CF voxel NetCDF, GeoTOP style ("voxels")
    RawVoxels,   ///< raw labels + JSON sidecar ("raw")
    Vtu,         ///< VTK XML unstructured grid of hexahedra, output only ("vtu")
    Gml,         ///< SBRT-GML, an OGC CIS 1.1 coverage with the Strata ADE ("gml")
    Boreholes,   ///< borehole logs, CSV or AGS 4.0 / 3.1, input only ("boreholes")
    LayerModel,  ///< per-unit top/bottom grids in NetCDF (REGIS, nlmod), input only ("layers")
};

/// The --format name of a format.
const char* formatName(FileFormat format);
/// Every --format name, for the options' validators: an unknown name is a usage error.
std::vector<std::string> formatNames();
/// Parse a --format value (throws ValueError listing the accepted names).
FileFormat parseFormat(const std::string& name);
/// Format of an existing input file: from --format if given, else the extension and, for
/// .nc, the file's strata_format attribute. Throws for unknown or not-yet-supported ones.
FileFormat detectInputFormat(const std::filesystem::path& path,
                             const std::optional<std::string>& format);
/// Format of an output file: from --format if given, else the extension; a .nc output is a
/// stack file unless the input is one (then voxels: converting stacks to stacks is a copy).
FileFormat detectOutputFormat(const std::filesystem::path& path,
                              const std::optional<std::string>& format, FileFormat input);

/// How to read inputs.
struct LoadOptions {
    io::VoxelNetcdfReadOptions voxel; ///< variable, coordinates, legend CSV
    unsigned threads = 0;             ///< encoder threads, 0 = all cores
    std::vector<std::string> legends; ///< unit legend CSVs of a layer model
    ProgressFn progress;              ///< progress callback
};

/// Read any supported model as stacks.
StackGrid loadStacks(const std::filesystem::path& path, FileFormat format,
                     const LoadOptions& options);

} // namespace strata::cli
