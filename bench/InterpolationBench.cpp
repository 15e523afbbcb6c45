// Error against run time of the layer-cake interpolators (issue 4): nearest neighbour (the
// baseline), IDW, ordinary kriging and auto (the best of the three by LOOCV per variable) on 400
// scattered points of a known smooth surface at northings near 1e7 m, gridded on 250 x 250 cells
// (error against the truth) and cross-validated leave-one-out in one process; the full layer-cake
// build and its LOOCV (both horizon methods) on a synthetic three-unit site and on the real East
// India Dock logs. Counters: grid_rmse_m / grid_max_m against the truth, loocv_rmse_m,
// seconds_per_fold, rmse_m:<horizon>. Run with --benchmark_format=json for machine-readable output.
// `bench_interpolation --export DIR` instead writes the points, the truth and our results for
// bench/gdal_grid_compare.sh, which runs gdal_grid on the same points and grid.

#include "InterpolationData.hpp"

#include "model/FlatCsvBoreholes.hpp"
#include "model/SyntheticBoreholes.hpp"
#include "strata/model/CrossValidation.hpp"

#include <benchmark/benchmark.h>

#include <cstring>
#include <string>

using namespace strata;
using strata::model::InterpolatorKind;

namespace strata::bench {
int runExport(const std::string& dir);
}

namespace {
void gridSynthetic(benchmark::State& state, InterpolatorKind kind) {
    const auto& c = bench::scatterCase();
    bench::GridRun run;
    for (auto _ : state) {
        run = bench::gridValues(c, kind);
        benchmark::DoNotOptimize(run.values.data());
    }
    auto e = bench::gridError(c, run.values);
    state.counters["points"] = double(c.z.size());
    state.counters["cells"] = double(c.grid.cellCount());
    state.counters["grid_rmse_m"] = e.rmseM;
    state.counters["grid_max_m"] = e.maxM;
}

void loocvSynthetic(benchmark::State& state, InterpolatorKind kind) {
    const auto& c = bench::scatterCase();
    bench::ErrorTime e;
    for (auto _ : state)
        e = bench::leaveOneOut(c, kind);
    state.counters["folds"] = double(c.z.size());
    state.counters["loocv_rmse_m"] = e.rmseM;
    state.counters["loocv_max_m"] = e.maxM;
    state.counters["seconds_per_fold"] = e.seconds / double(c.z.size());
}

// The whole builder: column, picks, 3 variables interpolated on 100 x 100 cells, stacks.
void layerCakeSynthetic(benchmark::State& state, InterpolatorKind kind) {
    static const auto set = model::test::syntheticSet(2000, 31);
    model::LayerCakeOptions o;
    o.cellSizeM = 20.0;
    o.interpolator.kind = kind;
    std::uint64_t intervals = 0;
    for (auto _ : state) {
        auto r = model::buildLayerCake(set, o);
        intervals = r.grid.intervalCount();
        benchmark::DoNotOptimize(intervals);
    }
    state.counters["boreholes"] = double(set.holes.size());
    state.counters["intervals"] = double(intervals);
}

// LOOCV of every horizon through the builder's own stacking: RMSE per horizon, mean, worst.
void crossValidateSet(benchmark::State& state, const field::BoreholeSet& set, InterpolatorKind kind,
                      model::HorizonMethod method, double cellM) {
    InterpolatorKind kinds[] = {kind};
    model::LayerCakeOptions o;
    o.cellSizeM = cellM;
    o.method = method;
    std::vector<model::CrossValidationRecord> rs;
    for (auto _ : state)
        rs = model::crossValidate(set, o, kinds);
    double worst = 0.0, sum = 0.0;
    for (const auto& r : rs) {
        sum += r.rmseM;
        worst = std::max(worst, r.rmseM);
        state.counters["rmse_m:" + r.horizon] = r.rmseM;
    }
    state.counters["horizons"] = double(rs.size());
    state.counters["mean_rmse_m"] = rs.empty() ? 0.0 : sum / double(rs.size());
    state.counters["worst_rmse_m"] = worst;
}

// 400 holes of the synthetic site, a third of them stopping 1 m into unit B.
void crossValidateSynthetic(benchmark::State& state, InterpolatorKind kind,
                            model::HorizonMethod method) {
    static const auto set = model::test::withShallowHoles(model::test::syntheticSet(400, 32));
    crossValidateSet(state, set, kind, method, 20.0);
}

void crossValidateReal(benchmark::State& state, InterpolatorKind kind,
                       model::HorizonMethod method) {
    auto dir = bench::realDataDir();
    if (dir.empty()) {
        state.SkipWithError("no East India Dock data");
        return;
    }
    static const auto set = model::test::readFlatCsvBoreholes(dir);
    crossValidateSet(state, set, kind, method, 10.0);
}

void registerAll() {
    const std::pair<const char*, InterpolatorKind> kinds[] = {
        {"nearest", InterpolatorKind::Nearest},
        {"idw", InterpolatorKind::Idw},
        {"kriging", InterpolatorKind::Kriging},
        {"linear", InterpolatorKind::Linear},
        {"universal-kriging", InterpolatorKind::UniversalKriging},
        {"auto", InterpolatorKind::Auto}};
    for (auto [name, kind] : kinds) {
        std::string n = name;
        benchmark::RegisterBenchmark(("GridSynthetic/" + n).c_str(), gridSynthetic, kind)
            ->Unit(benchmark::kMillisecond);
        benchmark::RegisterBenchmark(("LoocvSynthetic/" + n).c_str(), loocvSynthetic, kind)
            ->Unit(benchmark::kMillisecond);
        benchmark::RegisterBenchmark(("LayerCake2000/" + n).c_str(), layerCakeSynthetic, kind)
            ->Unit(benchmark::kMillisecond);
        for (auto method : {model::HorizonMethod::Thickness, model::HorizonMethod::Depth,
                            model::HorizonMethod::Elevation}) {
            auto m = "/" + std::string(model::horizonMethodName(method));
            benchmark::RegisterBenchmark(("CrossValidateSite400/" + n + m).c_str(),
                                         crossValidateSynthetic, kind, method)
                ->Unit(benchmark::kMillisecond);
            benchmark::RegisterBenchmark(("CrossValidateEastIndiaDock/" + n + m).c_str(),
                                         crossValidateReal, kind, method)
                ->Unit(benchmark::kMillisecond);
        }
    }
}
} // namespace

int main(int argc, char** argv) {
    for (int k = 1; k + 1 < argc; ++k)
        if (std::strcmp(argv[k], "--export") == 0)
            return bench::runExport(argv[k + 1]);
    registerAll();
    benchmark::Initialize(&argc, argv);
    if (benchmark::ReportUnrecognizedArguments(argc, argv))
        return 1;
    benchmark::RunSpecifiedBenchmarks();
    benchmark::Shutdown();
    return 0;
}
