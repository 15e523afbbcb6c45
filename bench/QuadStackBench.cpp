// QuadStack against the SBR and the dense volume in the same run (issue targets, thesis tables
// 5.1, 7.7, 7.8): memory and file bytes against the naive {u16 material, u16 top} SBR and its
// xz -6 size, construction time against the SBR build, random point sampling ns/point against
// the SBR and a dense lookup, gstack matching time for stacks of 30-70 intervals, and the
// heightfield codec's sweep of block size and quantum: bytes, measured maximum error, decode
// time.

#include "Datasets.hpp"
#include "NaiveStacks.hpp"

#include "strata/core/VoxelConversion.hpp"
#include "strata/io/ModelFormats.hpp"
#include "strata/io/netcdf/QuadStackNetcdf.hpp"
#include "strata/quadstack/GstackMatching.hpp"
#include "strata/quadstack/QuadStack.hpp"
#include "strata/quadstack/RayBounds.hpp"
#include "strata/render/CpuRenderer.hpp"
#include "strata/render/GlRenderer.hpp"

#include <benchmark/benchmark.h>

#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <map>
#include <memory>
#include <random>
#include <string>

using namespace strata;

namespace {
constexpr std::size_t kPoints = 1 << 20;

// The models: the thesis-sized synthetic A, B, C (voxels), the bundled GeoTOP sample and the
// real REGIS layer model (float heights), each read or built once.
const StackGrid& model(const std::string& name) {
    static std::map<std::string, std::unique_ptr<StackGrid>> cache;
    auto& slot = cache[name];
    if (!slot) {
        if (name.size() == 1)
            slot = std::make_unique<StackGrid>(buildStacks(bench::dataset(name[0], VoxelOrder::ZFastest)));
        else if (name == "sample")
            slot = std::make_unique<StackGrid>(io::readModel(STRATA_SOURCE_DIR "/samples/geotop_sample.nc"));
        else
            slot = std::make_unique<StackGrid>(io::readModel(
                STRATA_SOURCE_DIR "/../shared/data/real/regis_layer_model_noord_holland/small_model.nc"));
    }
    return *slot;
}

std::uint64_t denseVoxels(const StackGrid& g) {
    return g.voxelSource() ? g.cellCount() * g.voxelSource()->nz : 0;
}

// The naive SBR of a grid: u32 offsets, {u16 material, u16 top voxel} per interval; tops are
// voxel indices (for a model not from voxels: centimetres above z_base, as 16 bits allow).
std::vector<std::uint8_t> naiveBytes(const StackGrid& g) {
    const double dz = g.voxelSource() ? g.voxelSource()->dz : 0.01;
    std::vector<std::uint8_t> out((g.cellCount() + 1) * 4 + g.intervalCount() * 4);
    auto* p = out.data();
    auto put32 = [&](std::uint32_t v) { std::memcpy(p, &v, 4), p += 4; };
    for (std::uint64_t c = 0; c <= g.cellCount(); ++c) put32(std::uint32_t(g.offsets()[c]));
    for (std::uint64_t k = 0; k < g.intervalCount(); ++k)
        put32(std::uint32_t(g.materialIds()[k]) |
              (std::uint32_t(std::lround(g.tops()[k] / dz)) & 0xFFFFu) << 16);
    return out;
}

std::uint64_t xzBytes(const std::vector<std::uint8_t>& bytes) {
    auto path = std::filesystem::temp_directory_path() / "strata_bench_naive.bin";
    std::ofstream(path, std::ios::binary).write(reinterpret_cast<const char*>(bytes.data()),
                                                std::streamsize(bytes.size()));
    const std::string cmd = "xz -6 -c '" + path.string() + "' | wc -c";
    std::FILE* f = popen(cmd.c_str(), "r");
    unsigned long long n = 0;
    if (!f || std::fscanf(f, "%llu", &n) != 1) n = 0;
    if (f) pclose(f);
    std::filesystem::remove(path);
    return n;
}

void buildSbr(benchmark::State& state, char name) {
    const auto& v = bench::dataset(name, VoxelOrder::ZFastest);
    for (auto _ : state) {
        auto g = buildStacks(v);
        benchmark::DoNotOptimize(g.tops().data());
    }
}

void buildQuadStack(benchmark::State& state, std::string name, double quantum) {
    const StackGrid& g = model(name);
    quadstack::BuildOptions o;
    o.quantumM = quantum;
    quadstack::QuadStack qs;
    quadstack::BuildStats stats;
    for (auto _ : state) {
        qs = quadstack::buildQuadStack(g, o, &stats);
        benchmark::DoNotOptimize(qs.nodes().data());
    }
    const auto mem = qs.memoryUsage();
    const auto naive = naiveBytes(g);
    auto file = std::filesystem::temp_directory_path() / "strata_bench.qs.nc";
    io::writeQuadStackNetcdf(qs, file);
    const auto voxels = denseVoxels(g);
    state.counters["intervals"] = double(g.intervalCount());
    state.counters["nodes"] = double(qs.nodes().size());
    state.counters["terminal_entries"] = double(qs.terminalEntryCount());
    state.counters["qs_bytes"] = double(mem.totalBytes());
    state.counters["qs_tree_attribute_bytes"] = double(mem.treeBytes + mem.attributeBytes);
    state.counters["qs_heightfield_bytes"] = double(mem.heightfields.total());
    state.counters["sbr_bytes"] = double(g.memoryUsage().totalBytes());
    state.counters["naive_sbr_bytes"] = double(naive.size());
    state.counters["naive_sbr_xz_bytes"] = double(xzBytes(naive));
    state.counters["qs_file_bytes"] = double(std::filesystem::file_size(file));
    state.counters["qs_vs_naive"] = double(mem.totalBytes()) / double(naive.size());
    state.counters["max_error_m"] = stats.maxQuantizationErrorM;
    if (voxels) {
        state.counters["dense_bytes"] = double(voxels * 2); // 16-bit voxels as thesis table 7.8
        state.counters["qs_bits_per_voxel"] = 8.0 * double(mem.totalBytes()) / double(voxels);
        state.counters["sbr_bits_per_voxel"] =
            8.0 * double(g.memoryUsage().totalBytes()) / double(voxels);
    }
    std::filesystem::remove(file);
}

std::vector<Point3> randomPoints(const StackGrid& g) {
    std::mt19937_64 rng(12345);
    const auto& gr = g.grid();
    std::uniform_real_distribution<double> x(gr.x0, gr.x0 + gr.nx * gr.dx),
        y(gr.y0, gr.y0 + gr.ny * gr.dy), z(g.zBase(), g.zBase() + g.maxTop());
    std::vector<Point3> p(kPoints);
    for (auto& q : p) q = {x(rng), y(rng), z(rng)};
    return p;
}

void setRate(benchmark::State& state) {
    state.counters["ns_per_point"] = benchmark::Counter(
        double(kPoints) * 1e-9,
        benchmark::Counter::kIsIterationInvariantRate | benchmark::Counter::kInvert);
}

void sampleDense(benchmark::State& state, char name) {
    const auto& v = bench::dataset(name, VoxelOrder::XFastest);
    const auto pts = randomPoints(model(std::string(1, name)));
    std::vector<std::uint8_t> out(kPoints);
    for (auto _ : state) {
        for (std::size_t k = 0; k < kPoints; ++k) out[k] = bench::denseLabelAt(v, pts[k]);
        benchmark::DoNotOptimize(out.data());
    }
    setRate(state);
}

void sampleSbr(benchmark::State& state, std::string name) {
    const StackGrid& g = model(name);
    const auto pts = randomPoints(g);
    std::vector<MaterialId> out(kPoints);
    for (auto _ : state) {
        for (std::size_t k = 0; k < kPoints; ++k) out[k] = g.sample(pts[k]);
        benchmark::DoNotOptimize(out.data());
    }
    setRate(state);
}

void sampleQuadStack(benchmark::State& state, std::string name, bool accessor) {
    const StackGrid& g = model(name);
    const auto qs = quadstack::buildQuadStack(g);
    auto pts = randomPoints(g);
    if (accessor) // coherent access: points sorted by cell, as a column-by-column sweep
        std::sort(pts.begin(), pts.end(), [&](const Point3& a, const Point3& b) {
            auto ca = g.grid().cellAt(a.x, a.y), cb = g.grid().cellAt(b.x, b.y);
            return g.grid().cellNumber(*ca) < g.grid().cellNumber(*cb);
        });
    std::vector<MaterialId> out(kPoints);
    std::uint64_t wrong = 0;
    for (auto _ : state) {
        if (accessor) {
            quadstack::Accessor acc(qs);
            for (std::size_t k = 0; k < kPoints; ++k) out[k] = acc.sample(pts[k]);
        } else {
            for (std::size_t k = 0; k < kPoints; ++k) out[k] = qs.sample(pts[k]);
        }
        benchmark::DoNotOptimize(out.data());
    }
    for (std::size_t k = 0; k < kPoints; ++k) wrong += out[k] != g.sample(pts[k]);
    state.counters["mismatches"] = double(wrong);
    setRate(state);
}

// Four sibling stacks of m intervals: distinct materials with a few pinched out, or random
// symbols from an alphabet of ten (the hard case of thesis table 5.1).
void matching(benchmark::State& state, bool random) {
    const auto m = std::uint32_t(state.range(0));
    std::mt19937_64 rng(m);
    std::array<std::vector<quadstack::Symbol>, 4> seqs;
    for (auto& s : seqs)
        for (std::uint32_t k = 0; k < m + 4; ++k) {
            if (random) s.push_back(quadstack::Symbol(rng() % 10));
            else if (rng() % 12 != 0) s.push_back(k);
            if (s.size() == m) break;
        }
    std::array<std::span<const quadstack::Symbol>, 4> spans;
    for (int c = 0; c < 4; ++c) spans[c] = seqs[c];
    std::size_t matched = 0;
    for (auto _ : state) {
        auto r = quadstack::matchGstacks(spans);
        matched = r.size();
        benchmark::DoNotOptimize(r.positions.data());
    }
    state.counters["matched"] = double(matched);
}

// Codec sweep on one model: bytes, measured maximum error against the source, time to decode
// every heightfield, random at() time.
void codecSweep(benchmark::State& state, std::string name, std::uint32_t block, double q) {
    const StackGrid& g = model(name);
    quadstack::BuildOptions o;
    o.blockSize = block;
    o.quantumM = q;
    quadstack::BuildStats stats;
    const auto qs = quadstack::buildQuadStack(g, o, &stats);
    const auto& pool = qs.heightfields();
    std::vector<float> values;
    std::uint64_t count = 0;
    for (auto _ : state) {
        count = 0;
        for (std::uint32_t h = 0; h < pool.size(); ++h) {
            values.resize(std::size_t(pool.width(h)) * pool.height(h));
            pool.decode(h, values);
            count += values.size();
        }
        benchmark::DoNotOptimize(values.data());
    }
    // Random reads: two memory reads each.
    std::mt19937_64 rng(7);
    std::vector<std::array<std::uint32_t, 3>> probes(1 << 18);
    for (auto& p : probes) {
        const auto h = std::uint32_t(rng() % pool.size());
        p = {h, std::uint32_t(rng() % pool.width(h)), std::uint32_t(rng() % pool.height(h))};
    }
    const auto t0 = std::chrono::steady_clock::now();
    float sum = 0;
    for (const auto& p : probes) sum += pool.at(p[0], p[1], p[2]);
    benchmark::DoNotOptimize(sum);
    const double atNs =
        std::chrono::duration<double, std::nano>(std::chrono::steady_clock::now() - t0).count() /
        double(probes.size());
    state.counters["heightfield_bytes"] = double(pool.bytes().total());
    state.counters["bits_per_value"] = 8.0 * double(pool.bytes().total()) / double(count);
    state.counters["qs_bytes"] = double(qs.memoryUsage().totalBytes());
    state.counters["max_error_m"] = stats.maxQuantizationErrorM;
    state.counters["decode_ns_per_value"] = benchmark::Counter(
        double(count) * 1e-9,
        benchmark::Counter::kIsIterationInvariantRate | benchmark::Counter::kInvert);
    state.counters["at_ns"] = atNs;
}
// The CPU ray casters at the thesis viewport: the QuadStack directly (thesis 7.3) against its
// stacks, same scene; MRays/s and the bounds' bytes.
render::RenderOptions renderOptions(const std::string& name, const StackGrid& g, double opacity) {
    render::RenderOptions o;
    o.camera.width = 1056;
    o.camera.height = 884;
    o.zScale = name == "sample" ? 30.0 : 1.0;
    if (opacity < 1.0)
        for (MaterialId m = 1; m < g.materials().size(); ++m) o.opacity[m] = opacity;
    return o;
}

void renderCpu(benchmark::State& state, std::string name, bool quadstack, double opacity) {
    const StackGrid& g = model(name);
    const auto qs = quadstack::buildQuadStack(g);
    const auto bounds = quadstack::computeRayBounds(qs);
    const auto upload = makeStackUpload(g);
    const auto scene = render::makeScene(g, renderOptions(name, g, opacity));
    for (auto _ : state) {
        auto rays = quadstack ? render::castRaysCpu(qs, bounds, scene, 0)
                              : render::castRaysCpu(g, upload, scene, 0);
        benchmark::DoNotOptimize(rays.rgba.data());
    }
    state.counters["mrays_per_s"] = benchmark::Counter(
        1056.0 * 884.0 * 1e-6, benchmark::Counter::kIsIterationInvariantRate);
    if (quadstack) state.counters["bounds_bytes"] = double(bounds.bytes());
}

render::GlRenderer& gl() {
    static render::GlRenderer r(0);
    return r;
}

// The OpenGL ray caster, same scenes: the QuadStack read as it is from its five buffers
// against the stacks' tiles; ray pass and compose, upload and compilation left out (one
// render before the timing); the bytes of the storage buffers.
void renderGl(benchmark::State& state, std::string name, bool quadstack, double opacity) {
    const StackGrid& g = model(name);
    const auto qs = quadstack::buildQuadStack(g);
    const auto bounds = quadstack::computeRayBounds(qs);
    const auto scene = render::makeScene(g, renderOptions(name, g, opacity));
    const auto once = [&] { return quadstack ? gl().render(qs, bounds, scene) : gl().render(g, scene); };
    once();
    double rayMs = 0.0;
    for (auto _ : state) {
        auto image = once();
        benchmark::DoNotOptimize(image.rgba.data());
        rayMs += gl().stats().rayPassMs;
    }
    state.counters["mrays_per_s"] = benchmark::Counter(
        1056.0 * 884.0 * 1e-6, benchmark::Counter::kIsIterationInvariantRate);
    state.counters["ray_pass_ms"] = rayMs / double(state.iterations());
    const std::uint64_t storage = gl().stats().bufferBytes - std::uint64_t(1056) * 884 * 24; // without framebuffers
    state.counters["storage_bytes"] = double(storage);
}
} // namespace

int main(int argc, char** argv) {
    benchmark::Initialize(&argc, argv);
    const auto ms = benchmark::kMillisecond;
    for (char d : {'A', 'B', 'C'}) {
        const std::string D(1, d);
        benchmark::RegisterBenchmark(("build/sbr/" + D).c_str(), buildSbr, d)->Unit(ms)->UseRealTime();
        benchmark::RegisterBenchmark(("build/quadstack/" + D).c_str(), buildQuadStack, D, 0.0)
            ->Unit(ms)->UseRealTime();
    }
    benchmark::RegisterBenchmark("build/quadstack/sample", buildQuadStack, "sample", 0.0)->Unit(ms);
    for (double q : {0.0, 0.01})
        benchmark::RegisterBenchmark(("build/quadstack/regis/q=" + std::to_string(q)).c_str(),
                                     buildQuadStack, "regis", q)->Unit(ms);
    for (char d : {'A', 'B', 'C'}) {
        const std::string D(1, d);
        benchmark::RegisterBenchmark(("sample/dense/" + D).c_str(), sampleDense, d)->Unit(ms);
        benchmark::RegisterBenchmark(("sample/sbr/" + D).c_str(), sampleSbr, D)->Unit(ms);
        benchmark::RegisterBenchmark(("sample/quadstack/" + D).c_str(), sampleQuadStack, D, false)
            ->Unit(ms);
        benchmark::RegisterBenchmark(("sample/quadstack_accessor_sorted/" + D).c_str(),
                                     sampleQuadStack, D, true)->Unit(ms);
    }
    benchmark::RegisterBenchmark("match/distinct_pinchouts", matching, false)
        ->DenseRange(30, 70, 10)->Unit(benchmark::kMicrosecond);
    benchmark::RegisterBenchmark("match/random_alphabet10", matching, true)
        ->DenseRange(30, 70, 10)->Unit(benchmark::kMicrosecond);
    for (const char* m : {"regis", "sample", "B"})
        for (std::uint32_t block : {4u, 8u, 16u, 32u})
            for (double q : {0.0, 0.001, 0.01, 0.1}) {
                if (std::string(m) != "regis" && q > 0) continue; // voxel heights: lossless
                benchmark::RegisterBenchmark(("codec/" + std::string(m) + "/block=" +
                                              std::to_string(block) + "/q=" + std::to_string(q))
                                                 .c_str(),
                                             codecSweep, m, block, q)
                    ->Unit(ms);
            }
    for (const char* m : {"A", "B", "sample"})
        for (double opacity : {1.0, 0.05})
            for (bool qsDirect : {false, true})
                benchmark::RegisterBenchmark(
                    ("render_cpu/" + std::string(qsDirect ? "quadstack/" : "stacks/") + m +
                     (opacity < 1 ? "/semi" : "/opaque"))
                        .c_str(),
                    renderCpu, m, qsDirect, opacity)
                    ->Unit(ms)->UseRealTime();
    for (const char* m : {"A", "B", "sample"})
        for (double opacity : {1.0, 0.05})
            for (bool qsDirect : {false, true})
                benchmark::RegisterBenchmark(
                    ("render_gl/" + std::string(qsDirect ? "quadstack/" : "stacks/") + m +
                     (opacity < 1 ? "/semi" : "/opaque"))
                        .c_str(),
                    renderGl, m, qsDirect, opacity)
                    ->Unit(ms)->UseRealTime();
    benchmark::RunSpecifiedBenchmarks();
    benchmark::Shutdown();
}
