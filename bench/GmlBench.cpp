// SBRT-GML throughput and size: write and read both encodings on thesis datasets A and B, with
// bytes per interval, against writing and reading the stack NetCDF in the same run (the
// baseline; uncompressed, since XML is not compressed either, and deflate 4 for reference).

#include "Datasets.hpp"

#include "strata/core/VoxelConversion.hpp"
#include "strata/io/gml/StackGml.hpp"
#include "strata/io/netcdf/StackNetcdf.hpp"

#include <benchmark/benchmark.h>

#include <filesystem>
#include <map>
#include <string>

using namespace strata;

namespace {
std::filesystem::path scratch(const std::string& name) {
    auto dir = std::filesystem::temp_directory_path() / "strata_bench_gml";
    std::filesystem::create_directories(dir);
    return dir / name;
}

/// The stacks of a dataset, built once.
const StackGrid& stacks(char name) {
    static std::map<char, StackGrid> cache;
    auto it = cache.find(name);
    if (it == cache.end())
        it = cache.emplace(name, buildStacks(bench::dataset(name, VoxelOrder::XFastest))).first;
    return it->second;
}

/// Bytes of the uncompressed stack NetCDF of a dataset (written once, for the size ratio).
double netcdfBytes(char name) {
    static std::map<char, double> cache;
    if (!cache.count(name)) {
        auto path = scratch(std::string("ratio_") + name + ".nc");
        io::writeStackNetcdf(stacks(name), path, {0, {}});
        cache[name] = double(std::filesystem::file_size(path));
        std::filesystem::remove(path);
    }
    return cache[name];
}

void setCounters(benchmark::State& state, const StackGrid& g, double bytes) {
    state.counters["file_bytes"] = bytes;
    state.counters["intervals"] = double(g.intervalCount());
    state.counters["bytes_per_interval"] = bytes / double(g.intervalCount());
    state.counters["MB_per_second"] =
        benchmark::Counter(bytes / 1e6, benchmark::Counter::kIsIterationInvariantRate);
    state.counters["intervals_per_second"] = benchmark::Counter(
        double(g.intervalCount()), benchmark::Counter::kIsIterationInvariantRate);
}

io::GmlWriteOptions options(io::GmlEncoding encoding) {
    io::GmlWriteOptions o;
    o.encoding = encoding;
    return o;
}

void writeGml(benchmark::State& state, char name, io::GmlEncoding encoding) {
    const StackGrid& g = stacks(name);
    auto path = scratch(std::string("w_") + name + ".gml");
    for (auto _ : state)
        io::writeGml(g, path, options(encoding));
    const double bytes = double(std::filesystem::file_size(path));
    setCounters(state, g, bytes);
    state.counters["size_vs_uncompressed_netcdf"] = bytes / netcdfBytes(name);
    std::filesystem::remove(path);
}

void readGml(benchmark::State& state, char name, io::GmlEncoding encoding) {
    const StackGrid& g = stacks(name);
    auto path = scratch(std::string("r_") + name + ".gml");
    io::writeGml(g, path, options(encoding));
    bool same = true;
    for (auto _ : state) {
        StackGrid back = io::readGml(path);
        same = same && back.intervalCount() == g.intervalCount();
        benchmark::DoNotOptimize(back);
    }
    setCounters(state, g, double(std::filesystem::file_size(path)));
    if (!same)
        state.SkipWithError("read back a different interval count");
    std::filesystem::remove(path);
}

void writeNetcdf(benchmark::State& state, char name, int level) {
    const StackGrid& g = stacks(name);
    auto path = scratch(std::string("w_") + name + ".nc");
    for (auto _ : state)
        io::writeStackNetcdf(g, path, {level, {}});
    setCounters(state, g, double(std::filesystem::file_size(path)));
    std::filesystem::remove(path);
}

void readNetcdf(benchmark::State& state, char name, int level) {
    const StackGrid& g = stacks(name);
    auto path = scratch(std::string("r_") + name + ".nc");
    io::writeStackNetcdf(g, path, {level, {}});
    for (auto _ : state)
        benchmark::DoNotOptimize(io::readStackNetcdf(path));
    setCounters(state, g, double(std::filesystem::file_size(path)));
    std::filesystem::remove(path);
}

template <class F, class... Args> void add(const std::string& label, F f, Args... args) {
    benchmark::RegisterBenchmark(label.c_str(), f, args...)
        ->Unit(benchmark::kMillisecond)
        ->UseRealTime()
        ->Iterations(2);
}
} // namespace

int main(int argc, char** argv) {
    benchmark::Initialize(&argc, argv);
    for (char d : {'A', 'B'}) {
        const std::string D(1, d);
        for (auto e : {io::GmlEncoding::Compact, io::GmlEncoding::Standard}) {
            const std::string E(io::gmlEncodingName(e));
            add("gml_write/" + D + "/" + E, writeGml, d, e);
            add("gml_read/" + D + "/" + E, readGml, d, e);
        }
        add("stack_netcdf_write/" + D + "/uncompressed", writeNetcdf, d, 0);
        add("stack_netcdf_read/" + D + "/uncompressed", readNetcdf, d, 0);
        add("stack_netcdf_write/" + D + "/deflate4", writeNetcdf, d, 4);
    }
    benchmark::RunSpecifiedBenchmarks();
    benchmark::Shutdown();
    return 0;
}
