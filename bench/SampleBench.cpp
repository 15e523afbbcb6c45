// Random point sampling (ns/point): dense uint8 array lookup (baseline), the naive SBR, and
// StackGrid point-by-point and batched, on the same points in the same run.

#include "Datasets.hpp"
#include "NaiveStacks.hpp"

#include "strata/core/VoxelConversion.hpp"

#include <benchmark/benchmark.h>

#include <cmath>
#include <random>
#include <string>

using namespace strata;

namespace {
constexpr std::size_t kPoints = 1 << 20;

std::vector<Point3> randomPoints(const VoxelVolume& v) {
    std::mt19937_64 rng(12345);
    const auto& g = v.geometry.grid;
    std::uniform_real_distribution<double> x(g.x0, g.x0 + g.nx * g.dx), y(g.y0, g.y0 + g.ny * g.dy),
        z(v.geometry.zBase, v.geometry.zBase + v.geometry.nz * v.geometry.dz);
    std::vector<Point3> p(kPoints);
    for (auto& q : p) q = {x(rng), y(rng), z(rng)};
    return p;
}

void setRate(benchmark::State& state) {
    state.counters["ns_per_point"] = benchmark::Counter(
        double(kPoints) * 1e-9, benchmark::Counter::kIsIterationInvariantRate | benchmark::Counter::kInvert);
}

void dense(benchmark::State& state, char name) {
    const auto& v = bench::dataset(name, VoxelOrder::XFastest);
    auto pts = randomPoints(v);
    std::vector<std::uint8_t> out(kPoints);
    for (auto _ : state) {
        for (std::size_t k = 0; k < kPoints; ++k) out[k] = bench::denseLabelAt(v, pts[k]);
        benchmark::DoNotOptimize(out.data());
    }
    setRate(state);
}

void naive(benchmark::State& state, char name) {
    const auto& v = bench::dataset(name, VoxelOrder::ZFastest);
    auto s = bench::naiveEncode(v);
    auto pts = randomPoints(v);
    std::vector<std::uint16_t> out(kPoints);
    for (auto _ : state) {
        for (std::size_t k = 0; k < kPoints; ++k) out[k] = s.sample(pts[k]);
        benchmark::DoNotOptimize(out.data());
    }
    setRate(state);
}

void strataPoint(benchmark::State& state, char name) {
    const auto& v = bench::dataset(name, VoxelOrder::ZFastest);
    auto g = buildStacks(v);
    auto pts = randomPoints(v);
    std::vector<MaterialId> out(kPoints);
    for (auto _ : state) {
        for (std::size_t k = 0; k < kPoints; ++k) out[k] = g.sample(pts[k]);
        benchmark::DoNotOptimize(out.data());
    }
    setRate(state);
}

void strataBatch(benchmark::State& state, char name) {
    const auto& v = bench::dataset(name, VoxelOrder::ZFastest);
    auto g = buildStacks(v);
    auto pts = randomPoints(v);
    std::vector<MaterialId> out(kPoints);
    for (auto _ : state) {
        g.sample(pts, out);
        benchmark::DoNotOptimize(out.data());
    }
    setRate(state);
}
} // namespace

int main(int argc, char** argv) {
    benchmark::Initialize(&argc, argv);
    for (char d : {'A', 'B', 'C'}) {
        std::string D(1, d);
        benchmark::RegisterBenchmark(("dense_uint8/" + D).c_str(), dense, d)->Unit(benchmark::kMillisecond);
        benchmark::RegisterBenchmark(("naive_sbr/" + D).c_str(), naive, d)->Unit(benchmark::kMillisecond);
        benchmark::RegisterBenchmark(("strata_point/" + D).c_str(), strataPoint, d)->Unit(benchmark::kMillisecond);
        benchmark::RegisterBenchmark(("strata_batch/" + D).c_str(), strataBatch, d)->Unit(benchmark::kMillisecond);
    }
    benchmark::RunSpecifiedBenchmarks();
    benchmark::Shutdown();
    return 0;
}
