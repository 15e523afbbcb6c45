#pragma once
// The CLI's view of the io format table (strata/io/ModelFormats.hpp): the names the commands
// use, and loading an input as stacks.

#include "CrashGuard.hpp"
#include "strata/core/StackGrid.hpp"
#include "strata/io/ModelFormats.hpp"
#include "strata/util/Progress.hpp"

#include <filesystem>
#include <optional>
#include <string>
#include <vector>

namespace strata::cli {

/// The file formats the CLI knows: the io table's.
using FileFormat = io::ModelFormat;

/// The --format name of a format.
inline const char* formatName(FileFormat format) { return io::modelFormatName(format); }
/// Every --format name, for the options' validators: an unknown name is a usage error.
inline std::vector<std::string> formatNames() { return io::modelFormatNames(); }
/// Format of an existing input file (io::detectReadFormat; opening a NetCDF file already
/// decodes its metadata, so under a ReadCrashGuard).
inline FileFormat detectInputFormat(const std::filesystem::path& path,
                                    const std::optional<std::string>& format) {
    ReadCrashGuard guard(path);
    return io::detectReadFormat(path, format);
}
/// Format of an output file (io::detectWriteFormat).
inline FileFormat detectOutputFormat(const std::filesystem::path& path,
                                     const std::optional<std::string>& format, FileFormat input) {
    return io::detectWriteFormat(path, format, input);
}

/// How to read inputs.
struct LoadOptions {
    io::VoxelNetcdfReadOptions voxel; ///< variable, coordinates, legend CSV
    unsigned threads = 0;             ///< encoder threads, 0 = all cores
    std::vector<std::string> legends; ///< unit legend CSVs of a layer model
    ProgressFn progress;              ///< progress callback
};

/// Read any model io::readModel reads as stacks (borehole logs go through
/// buildBoreholeModel instead).
StackGrid loadStacks(const std::filesystem::path& path, FileFormat format,
                     const LoadOptions& options);

} // namespace strata::cli
