// Map-algebra operators on stacks against the same operation as a naive loop over the dense
// uint8 volume, in the same run (issue 9): reclassification, overlay (thesis eq. 4.3), layer
// removal, zonal percentage, level of detail (majority 2x2, with the misclassified volume per
// factor). Counters: intervals or voxels touched, bytes of the input and of the result.

#include "Datasets.hpp"
#include "VoxelAlgebra.hpp"

#include "strata/algebra/Generalize.hpp"
#include "strata/algebra/MaterialRef.hpp"
#include "strata/algebra/ObjectOps.hpp"
#include "strata/algebra/Overlay.hpp"
#include "strata/algebra/Reclass.hpp"
#include "strata/algebra/Zonal.hpp"
#include "strata/core/VoxelConversion.hpp"

#include <benchmark/benchmark.h>
#include <omp.h>

#include <map>
#include <memory>
#include <string>

using namespace strata;

namespace {

const VoxelVolume& voxels(char d) { return bench::dataset(d, VoxelOrder::XFastest); }

const StackGrid& stacks(char d) {
    static std::map<char, std::unique_ptr<StackGrid>> cache;
    auto& slot = cache[d];
    if (!slot) slot = std::make_unique<StackGrid>(buildStacks(voxels(d)));
    return *slot;
}

// The operations' parameters, the same on both sides: labels 1-3 are "sand"; label 5 is
// water (overlay) or the removed layer; zones are label / 4 (three units); measured label 2.
constexpr std::uint8_t kWater = 5, kRemoved = 5, kMeasured = 2;

bench::LabelMap sandMap() {
    bench::LabelMap m{};
    for (int l = 1; l < 256; ++l) m[std::size_t(l)] = l <= 3 ? 1 : 2;
    return m;
}
bench::LabelMap waterMap() {
    bench::LabelMap m{};
    m[kWater] = kWater;
    return m;
}
bench::LabelMap zoneMap() {
    bench::LabelMap m{};
    for (int l = 1; l < 256; ++l) m[std::size_t(l)] = std::uint8_t(1 + l / 4);
    return m;
}
std::vector<algebra::ReclassRule> sandRules() {
    return {{"1", "sand"}, {"2", "sand"}, {"3", "sand"}};
}
std::vector<algebra::ReclassRule> zoneRules() {
    std::vector<algebra::ReclassRule> r;
    for (int l = 1; l <= 9; ++l) r.push_back({std::to_string(l), "zone " + std::to_string(1 + l / 4)});
    return r;
}

void threads(benchmark::State& state, unsigned n) {
    omp_set_num_threads(n ? int(n) : omp_get_num_procs());
    state.counters["threads"] = n ? n : omp_get_num_procs();
}

void voxelCounters(benchmark::State& state, const VoxelVolume& v, std::size_t outBytes) {
    state.counters["elements"] = double(v.geometry.voxelCount());
    state.counters["input_bytes"] = double(v.data.size());
    state.counters["result_bytes"] = double(outBytes);
}
void stackCounters(benchmark::State& state, const StackGrid& in, const StackGrid& out) {
    state.counters["elements"] = double(in.intervalCount());
    state.counters["input_bytes"] = double(in.memoryUsage().totalBytes());
    state.counters["result_bytes"] = double(out.memoryUsage().totalBytes());
    state.counters["result_intervals"] = double(out.intervalCount());
}

// The strongest naive baseline: the same loop into an output allocated and touched once, so
// no page faults are timed (a GIS returning a new volume pays them, as the stack operators
// pay for their new arrays).
void voxelReclassReuseBench(benchmark::State& state, char d) {
    const auto& v = voxels(d);
    const auto map = sandMap();
    std::vector<std::uint8_t> out(v.data.size(), 1);
    for (auto _ : state) {
        for (std::size_t k = 0; k < v.data.size(); ++k) out[k] = map[v.data[k]];
        benchmark::DoNotOptimize(out.data());
        benchmark::ClobberMemory();
    }
    voxelCounters(state, v, out.size());
}
void voxelRemoveReuseBench(benchmark::State& state, char d) {
    const auto& v = voxels(d);
    std::vector<std::uint8_t> out(v.data.size(), 1);
    for (auto _ : state) {
        for (std::size_t k = 0; k < v.data.size(); ++k)
            out[k] = v.data[k] == kRemoved ? 0 : v.data[k];
        benchmark::DoNotOptimize(out.data());
        benchmark::ClobberMemory();
    }
    voxelCounters(state, v, out.size());
}

void voxelReclassBench(benchmark::State& state, char d) {
    const auto& v = voxels(d);
    const auto map = sandMap();
    std::size_t bytes = 0;
    for (auto _ : state) {
        auto out = bench::voxelReclass(v, map);
        bytes = out.size();
        benchmark::DoNotOptimize(out.data());
    }
    voxelCounters(state, v, bytes);
}
void stackReclassBench(benchmark::State& state, char d, unsigned n) {
    const auto& s = stacks(d);
    threads(state, n);
    StackGrid out;
    for (auto _ : state) {
        out = algebra::reclass(s, sandRules(), std::string("other"));
        benchmark::DoNotOptimize(out.tops().data());
    }
    stackCounters(state, s, out);
}

void voxelOverlayBench(benchmark::State& state, char d) {
    const auto& v = voxels(d);
    const auto water = bench::voxelReclass(v, waterMap());
    std::size_t bytes = 0;
    for (auto _ : state) {
        auto out = bench::voxelOverlay(v, water, kWater);
        bytes = out.size();
        benchmark::DoNotOptimize(out.data());
    }
    voxelCounters(state, v, bytes);
}
void stackOverlayBench(benchmark::State& state, char d, unsigned n) {
    const auto& s = stacks(d);
    threads(state, n);
    const auto water =
        algebra::reclass(s, {{std::to_string(kWater), "water"}}, std::string("unknown"));
    const MaterialId waterId = algebra::resolveMaterial(water.materials(), "water");
    // Result table: the model's materials plus water; eq. 4.3: water wins over ground.
    MaterialTable table = s.materials();
    const MaterialId resultWater = algebra::findOrAddMaterial(table, "water");
    const StackGrid* inputs[] = {&s, &water};
    auto rule = [&](const algebra::OverlayPiece& p) {
        return p.material[1] == waterId ? resultWater : p.material[0];
    };
    algebra::OverlayOptions o;
    o.ruleReadsMaterialsOnly = true; // as the voxel loop's rule
    StackGrid out;
    for (auto _ : state) {
        out = algebra::overlay(inputs, table, rule, o);
        benchmark::DoNotOptimize(out.tops().data());
    }
    stackCounters(state, s, out);
}

void voxelRemoveBench(benchmark::State& state, char d) {
    const auto& v = voxels(d);
    std::size_t bytes = 0;
    for (auto _ : state) {
        auto out = bench::voxelRemove(v, kRemoved, 0);
        bytes = out.size();
        benchmark::DoNotOptimize(out.data());
    }
    voxelCounters(state, v, bytes);
}
void stackRemoveBench(benchmark::State& state, char d, unsigned n) {
    const auto& s = stacks(d);
    threads(state, n);
    StackGrid out;
    for (auto _ : state) {
        out = algebra::removeMaterial(s, std::to_string(kRemoved));
        benchmark::DoNotOptimize(out.tops().data());
    }
    stackCounters(state, s, out);
}

void voxelZonalBench(benchmark::State& state, char d) {
    const auto& v = voxels(d);
    const auto zones = bench::voxelReclass(v, zoneMap());
    double percent = 0;
    for (auto _ : state) {
        auto c = bench::voxelZonal(v, zones, kMeasured);
        percent = 100.0 * double(c.matching[1]) / double(c.zone[1]);
        benchmark::DoNotOptimize(c);
    }
    voxelCounters(state, v, 0);
    state.counters["zone1_percent"] = percent;
}
void stackZonalBench(benchmark::State& state, char d, unsigned n) {
    const auto& s = stacks(d);
    threads(state, n);
    const auto zones = algebra::reclass(s, zoneRules());
    const MaterialId measured = algebra::resolveMaterial(s.materials(), std::to_string(kMeasured));
    algebra::ZonalResult r;
    for (auto _ : state) {
        r = algebra::zonalPercentage(s, measured, zones);
        benchmark::DoNotOptimize(r.table.rows.data());
    }
    stackCounters(state, s, r.field);
    if (!r.table.rows.empty()) state.counters["zone1_percent"] = r.table.rows[0].percent;
}

void voxelMajorityBench(benchmark::State& state, char d, std::uint32_t f) {
    const auto& v = voxels(d);
    std::size_t bytes = 0;
    for (auto _ : state) {
        auto out = bench::voxelMajority(v, f);
        bytes = out.size();
        benchmark::DoNotOptimize(out.data());
    }
    voxelCounters(state, v, bytes);
}
void stackMajorityBench(benchmark::State& state, char d, std::uint32_t f, unsigned n) {
    const auto& s = stacks(d);
    threads(state, n);
    algebra::LodResult r;
    for (auto _ : state) {
        r = algebra::generalize(s, {f, f, 0});
        benchmark::DoNotOptimize(r.grid.tops().data());
    }
    stackCounters(state, s, r.grid);
    state.counters["misclassified_m3"] = r.misclassifiedVolumeM3;
    state.counters["misclassified_share"] = r.misclassifiedShare();
}

template <class F, class... A> void reg(const std::string& name, F f, A... args) {
    benchmark::RegisterBenchmark(name.c_str(), f, args...)
        ->Unit(benchmark::kMillisecond)
        ->UseRealTime();
}

} // namespace

int main(int argc, char** argv) {
    benchmark::Initialize(&argc, argv);
    for (char d : {'A', 'B'}) {
        const std::string D(1, d);
        reg("voxel_reclass/" + D, voxelReclassBench, d);
        reg("voxel_overlay/" + D, voxelOverlayBench, d);
        reg("voxel_remove/" + D, voxelRemoveBench, d);
        reg("voxel_reclass_reused_output/" + D, voxelReclassReuseBench, d);
        reg("voxel_remove_reused_output/" + D, voxelRemoveReuseBench, d);
        reg("voxel_zonal/" + D, voxelZonalBench, d);
        reg("voxel_majority2/" + D, voxelMajorityBench, d, 2u);
        for (unsigned n : {1u, 0u}) {
            const std::string T = n ? "/1thread" : "/allthreads";
            reg("stack_reclass/" + D + T, stackReclassBench, d, n);
            reg("stack_overlay/" + D + T, stackOverlayBench, d, n);
            reg("stack_remove/" + D + T, stackRemoveBench, d, n);
            reg("stack_zonal/" + D + T, stackZonalBench, d, n);
            reg("stack_majority2/" + D + T, stackMajorityBench, d, 2u, n);
        }
        // Level of detail: misclassified volume against the factor.
        for (std::uint32_t f : {4u, 8u}) {
            reg("voxel_majority" + std::to_string(f) + "/" + D, voxelMajorityBench, d, f);
            reg("stack_majority" + std::to_string(f) + "/" + D, stackMajorityBench, d, f, 0u);
        }
    }
    benchmark::RunSpecifiedBenchmarks();
    benchmark::Shutdown();
    return 0;
}
