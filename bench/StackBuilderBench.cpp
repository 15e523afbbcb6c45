// The parallel stack builder on dataset B (thesis table 3.1): canonicalize of a non-canonical
// copy of B's stacks and voxels -> stacks (buildStacks), at 1 and 2 threads, against a serial
// single-pass canonicalisation written the plain way in the same run.

#include "Datasets.hpp"

#include "strata/core/StackGrid.hpp"
#include "strata/core/VoxelConversion.hpp"

#include <benchmark/benchmark.h>

#include <omp.h>

#include <string>
#include <vector>

using namespace strata;

namespace {
/// B's stacks with every interval split in two halves plus a zero-thickness copy and an
/// unknown interval on top: 3 n + 1 raw intervals per stack whose canonical form is B again.
const StackGrid& rawB() {
    static const StackGrid raw = [] {
        auto built = buildStacks(bench::dataset('B', VoxelOrder::ZFastest));
        const auto cells = built.cellCount();
        OffsetArray off(cells + 1, OffsetWidth::Narrow32);
        std::vector<MaterialId> m;
        std::vector<float> t;
        for (std::uint64_t c = 0; c < cells; ++c) {
            off.set(c, m.size());
            auto s = built.stack(c);
            float prev = 0.0f;
            for (std::size_t k = 0; k < s.size(); ++k) {
                for (float top : {prev + (s.top[k] - prev) / 2, s.top[k], s.top[k]}) {
                    m.push_back(s.material[k]);
                    t.push_back(top);
                }
                prev = s.top[k];
            }
            m.push_back(kUnknownMaterial);
            t.push_back(prev + 1.0f);
        }
        off.set(cells, m.size());
        return StackGrid(built.grid(), built.zBase(), built.materials(), off, m, t);
    }();
    return raw;
}

/// The baseline: one serial pass into growing arrays and a prefix sum (no properties).
StackGrid naiveCanonicalize(const StackGrid& in) {
    std::vector<MaterialId> material;
    std::vector<float> top;
    OffsetArray offsets(in.cellCount() + 1, OffsetWidth::Narrow32);
    for (std::uint64_t c = 0; c < in.cellCount(); ++c) {
        offsets.set(c, material.size());
        const std::size_t start = material.size();
        auto s = in.stack(c);
        float prev = 0.0f;
        for (std::size_t k = 0; k < s.size(); ++k) {
            if (s.top[k] == prev) continue;
            prev = s.top[k];
            if (material.size() > start && material.back() == s.material[k])
                top.back() = s.top[k];
            else
                material.push_back(s.material[k]), top.push_back(s.top[k]);
        }
        while (material.size() > start && material.back() == kUnknownMaterial)
            material.pop_back(), top.pop_back();
    }
    offsets.set(in.cellCount(), material.size());
    return StackGrid(in.grid(), in.zBase(), in.materials(), std::move(offsets),
                     std::move(material), std::move(top));
}

void setCounters(benchmark::State& state, const StackGrid& in, const StackGrid& out) {
    state.counters["input_intervals"] = double(in.intervalCount());
    state.counters["intervals"] = double(out.intervalCount());
    state.counters["intervals_per_second"] = benchmark::Counter(
        double(in.intervalCount()), benchmark::Counter::kIsIterationInvariantRate);
}

void naiveCanonicalizeB(benchmark::State& state) {
    const auto& raw = rawB();
    StackGrid g;
    for (auto _ : state) {
        g = naiveCanonicalize(raw);
        benchmark::DoNotOptimize(g.tops().data());
    }
    setCounters(state, raw, g);
}

void canonicalizeB(benchmark::State& state, int threads) {
    const auto& raw = rawB();
    const int before = omp_get_max_threads();
    omp_set_num_threads(threads); // canonicalize uses all cores the OpenMP runtime offers
    StackGrid g;
    for (auto _ : state) {
        g = canonicalize(raw);
        benchmark::DoNotOptimize(g.tops().data());
    }
    omp_set_num_threads(before);
    setCounters(state, raw, g);
    state.counters["threads"] = threads;
}

void buildStacksB(benchmark::State& state, VoxelOrder order, unsigned threads) {
    const auto& v = bench::dataset('B', order);
    StackBuildOptions o;
    o.threads = threads;
    StackGrid g;
    for (auto _ : state) {
        g = buildStacks(v, o);
        benchmark::DoNotOptimize(g.tops().data());
    }
    state.counters["voxels_per_second"] = benchmark::Counter(
        double(v.geometry.voxelCount()), benchmark::Counter::kIsIterationInvariantRate);
    state.counters["intervals"] = double(g.intervalCount());
    state.counters["threads"] = threads;
}
} // namespace

int main(int argc, char** argv) {
    benchmark::Initialize(&argc, argv);
    benchmark::RegisterBenchmark("naive_canonicalize/B", naiveCanonicalizeB)
        ->Unit(benchmark::kMillisecond)->UseRealTime();
    for (int t : {1, 2})
        benchmark::RegisterBenchmark(("canonicalize/B/" + std::to_string(t) + "threads").c_str(),
                                     canonicalizeB, t)
            ->Unit(benchmark::kMillisecond)->UseRealTime();
    for (auto order : {VoxelOrder::ZFastest, VoxelOrder::XFastest})
        for (unsigned t : {1u, 2u})
            benchmark::RegisterBenchmark(
                ("build_stacks/B/" +
                 std::string(order == VoxelOrder::ZFastest ? "zfastest/" : "xfastest/") +
                 std::to_string(t) + "threads")
                    .c_str(),
                buildStacksB, order, t)
                ->Unit(benchmark::kMillisecond)->UseRealTime();
    benchmark::RunSpecifiedBenchmarks();
    benchmark::Shutdown();
    return 0;
}
