#pragma once
// The input options that info and sample share: the model file and how to read it.

#include "Streams.hpp"
#include "ModelFiles.hpp"

#include <optional>
#include <string>

namespace CLI {
class App;
} // namespace CLI

namespace strata::cli {

/// A model file to read and how.
struct ModelInputArgs {
    std::string input;                       ///< the model file
    std::optional<std::string> inputFormat;  ///< --input-format
    std::optional<std::string> variable;     ///< --var of a voxel NetCDF input
    std::optional<std::string> legend;       ///< --legend of a voxel input
    bool quiet = false;                      ///< no progress display
};

/// Declare FILE, --input-format, --var, --legend and --quiet.
void declareModelInput(CLI::App& app, ModelInputArgs& args);

/// Read the model as stacks (progress on a terminal); also returns its detected format.
StackGrid loadModelInput(const ModelInputArgs& args, const Streams& s, FileFormat& format);

} // namespace strata::cli
