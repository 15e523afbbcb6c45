// strata quadstack build IN OUT: the QuadStack of any model Strata reads, with a report.

#include "Cli.hpp"
#include "Command.hpp"
#include "ModelInput.hpp"
#include "NumberChecks.hpp"
#include "QuadStackSummary.hpp"

#include "strata/io/netcdf/QuadStackNetcdf.hpp"
#include "strata/util/Text.hpp"

#include <chrono>
#include <cstdio>
#include <ostream>

namespace strata::cli {

namespace {
struct BuildArgs {
    ModelInputArgs model;
    std::string output;
    std::uint32_t block = 8;
    double quantum = 0.0;
    int deflate = io::QuadStackNetcdfWriteOptions{}.deflateLevel;
    bool json = false;
};

int runBuild(const BuildArgs& a, const Streams& s) {
    FileFormat format;
    const StackGrid grid = loadModelInput(a.model, s, format);
    if (!grid.properties().empty())
        s.err << "strata quadstack: warning: " << a.model.input << ": a QuadStack holds "
              << "materials only; the " << grid.properties().size()
              << " property column(s) are left out\n";
    quadstack::BuildOptions options;
    options.blockSize = a.block;
    options.quantumM = a.quantum;
    quadstack::BuildStats stats;
    const quadstack::QuadStack qs = quadstack::buildQuadStack(grid, options, &stats);
    const auto t0 = std::chrono::steady_clock::now();
    io::writeQuadStackNetcdf(qs, a.output, {a.deflate, {}});
    const double writeSeconds =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    const auto summary = quadStackSummary(qs);
    nlohmann::ordered_json j;
    j["input"] = a.model.input;
    j["output"] = a.output;
    j["stacks"] = grid.cellCount();
    j["intervals"] = grid.intervalCount();
    j["sbr_total_bytes"] = grid.memoryUsage().totalBytes();
    j["total_bytes"] = summary["total_bytes"];
    j["bits_per_voxel"] = bitsPerVoxel(summary["total_bytes"].get<std::uint64_t>(),
                                       qs.cellCount(), qs.voxelSource());
    j["file_bytes"] = std::filesystem::file_size(a.output);
    j["build_seconds"] = stats.seconds;
    j["write_seconds"] = writeSeconds;
    j["matchings"] = stats.matches;
    j["heuristic_matchings"] = stats.heuristicMatches;
    j["propagated_intervals"] = stats.propagated;
    j["quantum_m"] = a.quantum;
    j["max_height_error_m"] = stats.maxQuantizationErrorM;
    j["intervals_removed_by_quantum"] = stats.quantizedRemoved;
    j["quadstack"] = summary;
    if (a.json) {
        s.out << j.dump(2) << "\n";
        return 0;
    }
    char line[320];
    std::snprintf(line, sizeof line,
                  "strata quadstack: %s -> %s: %llu stacks, %llu intervals; %llu bytes in "
                  "memory (%.1f %% of the %llu bytes as stacks), file %llu bytes; built in "
                  "%.3f s, written in %.3f s\n",
                  a.model.input.c_str(), a.output.c_str(),
                  (unsigned long long)grid.cellCount(), (unsigned long long)grid.intervalCount(),
                  (unsigned long long)j["total_bytes"].get<std::uint64_t>(),
                  100.0 * double(j["total_bytes"].get<std::uint64_t>()) /
                      double(std::max<std::uint64_t>(1, j["sbr_total_bytes"].get<std::uint64_t>())),
                  (unsigned long long)j["sbr_total_bytes"].get<std::uint64_t>(),
                  (unsigned long long)j["file_bytes"].get<std::uint64_t>(), stats.seconds,
                  writeSeconds);
    s.out << line;
    if (a.quantum > 0)
        s.out << "heights:     quantised to " << shortestDecimal(a.quantum) << " m: largest error "
              << shortestDecimal(stats.maxQuantizationErrorM) << " m, "
              << stats.quantizedRemoved << " intervals removed\n";
    if (stats.heuristicMatches)
        s.out << "matching:    " << stats.heuristicMatches << " of " << stats.matches
              << " sibling matchings were too large to solve exactly and used pairwise "
                 "alignment (fewer intervals shared, still exact heights)\n";
    printQuadStackSummary(summary, s.out);
    if (!j["bits_per_voxel"].is_null())
        s.out << "bits/voxel:  " << j["bits_per_voxel"].get<double>() << "\n";
    return 0;
}
} // namespace

Runner declareQuadStack(CLI::App& app) {
    app.footer("QuadStack (thesis chapter 5): stacks grouped into gstacks in a quadtree, "
               "intervals common to a region stored once, heights in compressed blocks with "
               "random access. Files are NetCDF-4 (NAME.qs.nc by convention) that convert, "
               "info, sample, render and calc read like any model.");
    app.require_subcommand(1);
    auto* build = app.add_subcommand("build", "Build the QuadStack of a model and write it");
    auto a = std::make_shared<BuildArgs>();
    declareModelInput(*build, a->model);
    build->add_option("OUT", a->output, "QuadStack file to write (NetCDF-4, e.g. model.qs.nc)")
        ->required();
    build->add_option("--block", a->block, "heightfield block side, values (1-64)")
        ->check(CLI::Range(1, 64));
    build->add_option("--quantum", a->quantum,
                      "height quantum, metres: tops move to the nearest multiple (error <= "
                      "quantum/2; thinner intervals vanish); default 0 = lossless")
        ->check(CLI::NonNegativeNumber);
    build->add_option("--deflate", a->deflate, "NetCDF deflate level, 0 = uncompressed")
        ->check(CLI::Range(0, 9));
    build->add_flag("--json", a->json, "the report as JSON");
    build->footer("Lossless by default: heights on the source voxel grid (or a common grid "
                  "found in the data) are stored as integers of that step, others as exact "
                  "float bits.");
    return [a, build](const Streams& s) {
        if (build->parsed()) return runBuild(*a, s);
        return int(kExitUsage);
    };
}

} // namespace strata::cli
