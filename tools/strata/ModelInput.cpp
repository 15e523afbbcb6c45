#include "ModelInput.hpp"

#include <CLI/CLI.hpp>

#include "TerminalProgress.hpp"

namespace strata::cli {

void declareModelInput(CLI::App& app, ModelInputArgs& a) {
    app.add_option("FILE", a.input, "model file (stack or voxel NetCDF, SBRT-GML, raw voxels, "
                                    "layer-model NetCDF, QuadStack)")
        ->required()->check(CLI::ExistingFile);
    app.add_option("--input-format", a.inputFormat, "input format: stacks, voxels, raw, gml, "
                                                    "layers, quadstack")
        ->check(CLI::IsMember(formatNames())); // an unknown name is a usage error (exit 2)
    app.add_option("--var", a.variable, "categorical variable of a voxel NetCDF input");
    app.add_option("--legend", a.legend, "legend CSV for a voxel input")->check(CLI::ExistingFile);
    app.add_flag("-q,--quiet", a.quiet, "no progress display");
}

StackGrid loadModelInput(const ModelInputArgs& a, const Streams& s, FileFormat& format) {
    format = detectInputFormat(a.input, a.inputFormat);
    LoadOptions load;
    load.voxel.variable = a.variable;
    if (a.legend) load.voxel.legendCsv = *a.legend;
    load.progress = terminalProgress(s.err, a.quiet);
    auto grid = loadStacks(a.input, format, load);
    endProgress(s.err, a.quiet);
    return grid;
}

} // namespace strata::cli
