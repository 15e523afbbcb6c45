// strata render's ray casters at the thesis viewport (1056x884, every pixel a ray) on the
// thesis datasets A, B, C and the bundled sample: the OSMesa renderer in exact and stepped
// (Nyquist) mode and the CPU reference renderer in the same run, opaque and with every
// material semi-transparent. Counters: MRays/s, GL buffer bytes, peak resident memory.
// For orientation (issue 10): VTK 9.1's GPU ray caster on llvmpipe renders A and B at 20-70
// MRays/s opaque and 0.6-3.3 MRays/s semi-transparent (opacity 0.02 per voxel), in 260-1500 MB.

#include "Datasets.hpp"

#include "strata/core/StackUpload.hpp"
#include "strata/core/VoxelConversion.hpp"
#include "strata/io/ModelFormats.hpp"
#include "strata/render/CpuRenderer.hpp"
#include "strata/render/GlRenderer.hpp"

#include <benchmark/benchmark.h>
#include <sys/resource.h>

#include <cmath>
#include <cstdlib>
#include <map>
#include <memory>
#include <string>

using namespace strata;

namespace {

const StackGrid& model(char d) {
    static std::map<char, std::unique_ptr<StackGrid>> cache;
    auto& slot = cache[d];
    if (!slot) {
        if (d == 'S')
            slot = std::make_unique<StackGrid>(io::readModel(STRATA_SOURCE_DIR "/samples/geotop_sample.nc"));
        else
            slot = std::make_unique<StackGrid>(buildStacks(bench::dataset(d, VoxelOrder::ZFastest)));
    }
    return *slot;
}

render::GlRenderer& gl() {
    static render::GlRenderer r(0);
    return r;
}

// CPU time of the whole process (llvmpipe's threads included), ms: steadier than wall time
// when other work shares the machine.
double processCpuMs() {
    rusage u{};
    getrusage(RUSAGE_SELF, &u);
    return (double(u.ru_utime.tv_sec) + double(u.ru_stime.tv_sec)) * 1e3 +
           (double(u.ru_utime.tv_usec) + double(u.ru_stime.tv_usec)) / 1e3;
}

double peakRssMb() {
    rusage u{};
    getrusage(RUSAGE_SELF, &u);
    return double(u.ru_maxrss) / 1024.0;
}

// The datasets are 160 m (A-C) or 63 m (sample) thick over 8-80 km: heights x 20 to see them.
// Semi-transparent: 0.02 per voxel height (0.5 m), i.e. 1 - 0.98^2 per metre.
render::RenderOptions options(bool translucent, bool stepped, bool flat = false) {
    render::RenderOptions o;
    o.shading.enabled = !flat;
    o.zScale = 20.0;
    o.mode = stepped ? render::SamplingMode::Stepped : render::SamplingMode::Exact;
    // STRATA_BENCH_KERNEL=K fixes the normal kernel (default adaptive), to see its cost.
    if (const char* k = std::getenv("STRATA_BENCH_KERNEL")) o.shading.kernel = unsigned(std::atoi(k));
    if (std::getenv("STRATA_BENCH_NO_SHADING")) o.shading.enabled = false;
    if (translucent)
        for (std::size_t id = 1; id < 64; ++id) o.opacity[MaterialId(id)] = 1.0 - 0.98 * 0.98;
    return o;
}

void setOpacities(render::RenderOptions& o, const StackGrid& g) {
    std::map<MaterialId, double> keep;
    for (const auto& [id, a] : o.opacity)
        if (g.materials().contains(id)) keep[id] = a;
    o.opacity = keep;
}

void report(benchmark::State& state, const render::Camera& cam, double ms) {
    state.counters["mrays_per_s"] = double(cam.width) * cam.height / (ms * 1e3);
    state.counters["peak_rss_mb"] = peakRssMb();
}

void BM_Gl(benchmark::State& state, char d, bool translucent, bool stepped, bool flat) {
    const auto& g = model(d);
    auto o = options(translucent, stepped, flat);
    setOpacities(o, g);
    const auto scene = render::makeScene(g, o);
    gl().render(g, scene); // upload and compile outside the timing
    double ms = 0.0;
    const double cpu0 = processCpuMs();
    for (auto _ : state) {
        gl().render(g, scene);
        const auto& st = gl().stats();
        const double frame = st.rayPassMs + st.composeMs;
        state.SetIterationTime(frame / 1e3);
        ms += frame;
    }
    report(state, scene.camera, ms / double(state.iterations()));
    state.counters["cpu_ms_per_frame"] = (processCpuMs() - cpu0) / double(state.iterations());
    state.counters["ray_pass_ms"] = gl().stats().rayPassMs;
    state.counters["compose_ms"] = gl().stats().composeMs;
    state.counters["gl_buffer_mb"] = double(gl().stats().bufferBytes) / 1048576.0;
    state.counters["intervals"] = double(g.intervalCount());
}

void BM_Cpu(benchmark::State& state, char d, bool translucent) {
    const auto& g = model(d);
    auto o = options(translucent, false);
    setOpacities(o, g);
    const auto up = makeStackUpload(g);
    const auto scene = render::makeScene(g, o);
    double ms = 0.0;
    for (auto _ : state) {
        const auto t = std::chrono::steady_clock::now();
        benchmark::DoNotOptimize(render::renderCpu(g, up, scene, 0));
        const double frame =
            std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t).count();
        state.SetIterationTime(frame / 1e3);
        ms += frame;
    }
    report(state, scene.camera, ms / double(state.iterations()));
}

// The deferred shading pass alone on the CPU (the GL renderer runs it as a GLSL pass).
void BM_CpuShading(benchmark::State& state, char d) {
    const auto& g = model(d);
    const auto o = options(false, false);
    const auto up = makeStackUpload(g);
    const auto scene = render::makeScene(g, o);
    const auto rays = render::castRaysCpu(g, up, scene, 0);
    for (auto _ : state) benchmark::DoNotOptimize(render::shadeCpu(rays, scene, 0));
    state.counters["kernel"] = scene.kernel;
}

void registerAll() {
    for (char d : {'S', 'A', 'B', 'C'}) {
        const std::string n = d == 'S' ? "sample" : std::string(1, d);
        benchmark::RegisterBenchmark(("cpu_shading/" + n).c_str(), BM_CpuShading, d)
            ->Unit(benchmark::kMillisecond)->UseRealTime();
        for (bool tr : {false, true}) {
            const std::string o = tr ? "translucent" : "opaque";
            benchmark::RegisterBenchmark(("gl_exact/" + n + "/" + o).c_str(), BM_Gl, d, tr, false, false)
                ->UseManualTime()->Unit(benchmark::kMillisecond)->MinTime(1.0);
            // Without the shading pass, as VTK renders by default (shading off).
            benchmark::RegisterBenchmark(("gl_exact_unshaded/" + n + "/" + o).c_str(), BM_Gl, d, tr,
                                         false, true)
                ->UseManualTime()->Unit(benchmark::kMillisecond)->MinTime(1.0);
            benchmark::RegisterBenchmark(("gl_stepped/" + n + "/" + o).c_str(), BM_Gl, d, tr, true, false)
                ->UseManualTime()->Unit(benchmark::kMillisecond)->MinTime(1.0);
            benchmark::RegisterBenchmark(("cpu_exact/" + n + "/" + o).c_str(), BM_Cpu, d, tr)
                ->UseManualTime()->Unit(benchmark::kMillisecond)->MinTime(1.0);
        }
    }
}
} // namespace

int main(int argc, char** argv) {
    registerAll();
    benchmark::Initialize(&argc, argv);
    benchmark::RunSpecifiedBenchmarks();
    benchmark::Shutdown();
    return 0;
}
