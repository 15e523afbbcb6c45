#include "ModelFiles.hpp"

namespace strata::cli {

StackGrid loadStacks(const std::filesystem::path& path, FileFormat format,
                     const LoadOptions& options) {
    io::ModelReadOptions read;
    read.format = format;
    read.voxel = options.voxel;
    read.threads = options.threads;
    read.progress = options.progress;
    for (const auto& l : options.legends)
        read.legendCsvs.emplace_back(l);
    ReadCrashGuard guard(path);
    return io::readModel(path, read);
}

} // namespace strata::cli
