// strata convert IN OUT: voxels (NetCDF, raw) -> stacks (NetCDF), stacks -> voxels.

#include "BoreholeModel.hpp"
#include "Command.hpp"
#include "ModelFiles.hpp"
#include "NumberChecks.hpp"
#include "TerminalProgress.hpp"

#include "strata/io/ModelFormats.hpp"
#include "strata/io/gml/StackGml.hpp"
#include "strata/util/Error.hpp"

#include <chrono>
#include <filesystem>
#include <ostream>

namespace strata::cli {

namespace {
struct ConvertArgs {
    std::vector<std::string> files; // IN... OUT as given
    std::string input, output;      // the first input and the output
    std::vector<std::string> inputs;
    std::optional<std::string> variable, format, inputFormat, legend;
    std::string coords = "centre";
    std::optional<double> dz;
    std::string varName = "lithok";
    int deflate = 4;
    std::string gmlEncoding = "compact";
    std::uint32_t tile = 64;
    bool keepAllMaterials = false;
    unsigned threads = 0;
    bool quiet = false;
    BoreholeArgs boreholes;
};

void writeOutput(const StackGrid& grid, const ConvertArgs& a, FileFormat out,
                 const ProgressFn& progress) {
    io::ModelWriteOptions write;
    write.format = out;
    write.deflateLevel = a.deflate;
    write.voxelVariable = a.varName;
    write.dzM = a.dz;
    write.gmlEncoding = io::parseGmlEncoding(a.gmlEncoding);
    write.gmlTileSize = a.tile;
    write.gmlKeepAllMaterials = a.keepAllMaterials;
    write.progress = progress;
    io::writeModel(grid, a.output, write);
}

// The --format names of the formats that can be written (or read), comma separated.
std::string formatList(bool writable) {
    std::string list;
    for (const auto& f : io::modelFormats())
        if (writable ? f.canWrite : f.canRead) list += (list.empty() ? "" : ", ") + std::string(f.name);
    return list;
}
} // namespace

Runner declareConvert(CLI::App& app) {
    auto a = std::make_shared<ConvertArgs>();
    app.footer(
        "Convert a model between formats. Borehole logs (.csv, .ags, BRO .xml; one or more "
        "files or directories) become a layer-cake model by interpolation. A .nc output is "
        "stack NetCDF, the default for voxel inputs, or voxel NetCDF from a stack input (or "
        "--format voxels). Writers replace OUT only when complete.\n\nFormats (--format, "
        "--input-format; extensions; use):\n" + io::modelFormatsHelp());
    // CLI11 2.1 gives a vector positional every argument, so IN... OUT is split here.
    app.add_option("IN... OUT", a->files, "the input model file (borehole logs: one or more "
                   "files or directories of them), then the output file")
        ->required()->expected(2, CLI::detail::expected_max_vector_size)->type_name("PATH");
    app.parse_complete_callback([a] {
        a->inputs.assign(a->files.begin(), a->files.end() - 1);
        a->output = a->files.back();
        a->input = a->inputs.front();
        for (const auto& in : a->inputs)
            if (!std::filesystem::exists(in))
                throw CLI::ValidationError("IN", "no such file or directory: " + in);
        if (a->inputs.size() > 1 && a->boreholes.intervals)
            throw CLI::ValidationError("--intervals", "pairs one collars CSV with one intervals "
                                       "CSV; give several borehole files without it");
    });
    app.add_option("--var", a->variable, "categorical voxel variable (default: the only "
                                         "integer 3-D variable)");
    app.add_option("--format", a->format, "output format: " + formatList(true))
        ->check(CLI::IsMember(formatNames())); // an unknown name is a usage error (exit 2)
    app.add_option("--input-format", a->inputFormat, "input format: " + formatList(false))
        ->check(CLI::IsMember(formatNames()));
    app.add_option("--coords", a->coords, "voxel coordinates give cell centres or corners")
        ->check(CLI::IsMember({"centre", "center", "corner"}));
    app.add_option("--legend", a->legend, "legend CSV code,name[,r,g,b] naming the materials")
        ->check(CLI::ExistingFile);
    app.add_option("--dz", a->dz, "voxel height in metres when writing voxels from stacks "
                                  "that do not come from voxels")
        ->check(positiveNumber());
    app.add_option("--voxel-var", a->varName, "name of the label variable in voxel output");
    app.add_option("--deflate", a->deflate, "NetCDF deflate level, 0 = uncompressed")
        ->check(CLI::Range(0, 9));
    app.add_option("--gml-encoding", a->gmlEncoding, "SBRT-GML encoding: compact (tiles of "
                   "compact interval lists, the default) or standard (CIS elements only)")
        ->check(CLI::IsMember({"compact", "standard"}));
    app.add_option("--tile", a->tile, "compact GML: cells per tile side")->check(CLI::Range(1, 4096));
    app.add_flag("--keep-all-materials", a->keepAllMaterials,
                 "GML: write every material of the table, not only those the intervals use");
    app.add_option("--threads", a->threads, "threads for encoding (0 = all cores)");
    app.add_flag("-q,--quiet", a->quiet, "no progress display");
    declareBoreholeOptions(app, a->boreholes);
    return [a](const Streams& s) {
        auto t0 = std::chrono::steady_clock::now();
        auto progress = terminalProgress(s.err, a->quiet);
        const bool several = a->inputs.size() > 1 || std::filesystem::is_directory(a->input);
        if (several)
            for (const auto& path : a->inputs)
                if (!std::filesystem::is_directory(path) &&
                    detectInputFormat(path, a->inputFormat) != FileFormat::Boreholes)
                    throw UnsupportedError(path + ": several inputs (or a directory) are read "
                                           "as borehole logs (.csv, .ags, .xml) into one "
                                           "model; this file is not one");
        auto in = several ? FileFormat::Boreholes : detectInputFormat(a->input, a->inputFormat);
        auto out = detectOutputFormat(a->output, a->format, in);
        LoadOptions load;
        load.voxel.variable = a->variable;
        load.voxel.coords = a->coords == "corner" ? io::CoordinateMode::Corner
                                                  : io::CoordinateMode::Centre;
        if (a->legend) load.voxel.legendCsv = *a->legend;
        load.threads = a->threads;
        load.progress = progress;
        for (const auto& l : a->boreholes.legends) load.legends.push_back(l);
        auto grid = in == FileFormat::Boreholes ? buildBoreholeModel(a->inputs, a->boreholes, s)
                                                : loadStacks(a->input, in, load);
        writeOutput(grid, *a, out, progress);
        endProgress(s.err, a->quiet);
        double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
        if (!a->quiet)
            s.err << "strata convert: " << a->input
                  << (a->inputs.size() > 1 ? " and " + std::to_string(a->inputs.size() - 1) +
                                                 " more"
                                           : std::string())
                  << " (" << formatName(in) << ") -> "
                  << a->output << " (" << formatName(out) << "): " << grid.cellCount()
                  << " stacks, " << grid.intervalCount() << " intervals, " << seconds
                  << " s\n";
        return 0;
    };
}

} // namespace strata::cli
