// File size and write time: the stack NetCDF (deflate + shuffle) against the same model as a
// deflated GeoTOP-style voxel NetCDF, on thesis-sized volumes.

#include "Datasets.hpp"

#include "strata/core/VoxelConversion.hpp"
#include "strata/io/netcdf/StackNetcdf.hpp"
#include "strata/io/voxel/VoxelNetcdf.hpp"

#include <benchmark/benchmark.h>

#include <filesystem>
#include <string>

using namespace strata;

namespace {
std::filesystem::path scratch(const std::string& name) {
    auto dir = std::filesystem::temp_directory_path() / "strata_bench_files";
    std::filesystem::create_directories(dir);
    return dir / name;
}

void writeStacks(benchmark::State& state, char name, int level) {
    const auto& v = bench::dataset(name, VoxelOrder::XFastest);
    auto g = buildStacks(v);
    auto path = scratch(std::string("stacks_") + name + ".nc");
    for (auto _ : state) io::writeStackNetcdf(g, path, {level, {}});
    state.counters["file_bytes"] = double(std::filesystem::file_size(path));
    state.counters["bytes_per_interval"] =
        double(std::filesystem::file_size(path)) / double(g.intervalCount());
    state.counters["intervals_per_second"] =
        benchmark::Counter(double(g.intervalCount()), benchmark::Counter::kIsIterationInvariantRate);
    std::filesystem::remove(path);
}

void writeVoxels(benchmark::State& state, char name, int level) {
    const auto& v = bench::dataset(name, VoxelOrder::XFastest);
    auto path = scratch(std::string("voxels_") + name + ".nc");
    for (auto _ : state) io::writeVoxelNetcdf(v, path, {"lithok", level, {}});
    state.counters["file_bytes"] = double(std::filesystem::file_size(path));
    state.counters["voxels_per_second"] = benchmark::Counter(
        double(v.geometry.voxelCount()), benchmark::Counter::kIsIterationInvariantRate);
    std::filesystem::remove(path);
}
} // namespace

int main(int argc, char** argv) {
    benchmark::Initialize(&argc, argv);
    for (char d : {'A', 'B', 'C'}) {
        std::string D(1, d);
        benchmark::RegisterBenchmark(("stack_netcdf/" + D + "/deflate4").c_str(), writeStacks, d, 4)
            ->Unit(benchmark::kMillisecond)->UseRealTime()->Iterations(1);
        benchmark::RegisterBenchmark(("stack_netcdf/" + D + "/uncompressed").c_str(), writeStacks, d, 0)
            ->Unit(benchmark::kMillisecond)->UseRealTime()->Iterations(1);
        benchmark::RegisterBenchmark(("voxel_netcdf/" + D + "/deflate4").c_str(), writeVoxels, d, 4)
            ->Unit(benchmark::kMillisecond)->UseRealTime()->Iterations(1);
    }
    benchmark::RunSpecifiedBenchmarks();
    benchmark::Shutdown();
    return 0;
}
