// Voxel -> stacks build throughput on thesis-sized volumes, against memcpy of the same volume
// and the naive single-threaded column-walk encoder; memory of the result against the naive
// {u16 material, u16 top} + u32 offsets layout (thesis table 3.1).

#include "Datasets.hpp"
#include "NaiveStacks.hpp"

#include "strata/core/VoxelConversion.hpp"

#include <benchmark/benchmark.h>

#include <cstring>
#include <string>

using namespace strata;

namespace {
void setVoxelRate(benchmark::State& state, const VoxelVolume& v) {
    state.counters["voxels_per_second"] = benchmark::Counter(
        double(v.geometry.voxelCount()), benchmark::Counter::kIsIterationInvariantRate);
    state.SetBytesProcessed(std::int64_t(state.iterations()) * std::int64_t(v.data.size()));
}

void memcpyVolume(benchmark::State& state, char name) {
    const auto& v = bench::dataset(name, VoxelOrder::XFastest);
    std::vector<std::uint8_t> dst(v.data.size(), 1); // touched up front: no page faults timed
    for (auto _ : state) {
        std::memcpy(dst.data(), v.data.data(), v.data.size());
        benchmark::DoNotOptimize(dst.data());
        benchmark::ClobberMemory();
    }
    setVoxelRate(state, v);
}

void naiveBuild(benchmark::State& state, char name, VoxelOrder order) {
    const auto& v = bench::dataset(name, order);
    std::uint64_t bytes = 0, intervals = 0;
    for (auto _ : state) {
        auto s = bench::naiveEncode(v);
        bytes = s.bytes();
        intervals = s.intervals.size();
        benchmark::DoNotOptimize(s.intervals.data());
    }
    setVoxelRate(state, v);
    state.counters["intervals"] = double(intervals);
    state.counters["bytes"] = double(bytes);
    state.counters["bits_per_voxel"] = 8.0 * double(bytes) / double(v.geometry.voxelCount());
}

void strataBuild(benchmark::State& state, char name, VoxelOrder order, unsigned threads) {
    const auto& v = bench::dataset(name, order);
    StackBuildOptions o;
    o.threads = threads;
    StackGrid g;
    for (auto _ : state) {
        g = buildStacks(v, o);
        benchmark::DoNotOptimize(g.tops().data());
    }
    setVoxelRate(state, v);
    auto naive = bench::naiveEncode(v);
    auto mem = g.memoryUsage();
    state.counters["threads"] = double(threads);
    state.counters["intervals"] = double(g.intervalCount());
    state.counters["max_stack"] = double(g.maxStackSize());
    state.counters["bytes"] = double(mem.totalBytes());
    state.counters["bits_per_voxel"] = mem.bitsPerVoxel(v.geometry.voxelCount());
    state.counters["naive_bytes"] = double(naive.bytes());
    state.counters["bytes_vs_naive"] = double(mem.totalBytes()) / double(naive.bytes());
}

const char* orderName(VoxelOrder o) { return o == VoxelOrder::XFastest ? "xfastest" : "zfastest"; }
} // namespace

int main(int argc, char** argv) {
    benchmark::Initialize(&argc, argv);
    for (char d : {'A', 'B', 'C'}) {
        std::string D(1, d);
        benchmark::RegisterBenchmark(("memcpy/" + D).c_str(), memcpyVolume, d)
            ->Unit(benchmark::kMillisecond)->UseRealTime();
        for (auto order : {VoxelOrder::ZFastest, VoxelOrder::XFastest}) {
            std::string O = orderName(order);
            benchmark::RegisterBenchmark(("naive_build/" + D + "/" + O).c_str(), naiveBuild, d, order)
                ->Unit(benchmark::kMillisecond)->UseRealTime();
            for (unsigned t : {1u, 0u})
                benchmark::RegisterBenchmark(
                    ("strata_build/" + D + "/" + O + (t ? "/1thread" : "/allthreads")).c_str(),
                    strataBuild, d, order, t)
                    ->Unit(benchmark::kMillisecond)->UseRealTime();
        }
    }
    benchmark::RunSpecifiedBenchmarks();
    benchmark::Shutdown();
    return 0;
}
