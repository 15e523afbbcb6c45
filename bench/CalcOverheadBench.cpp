// What strata calc spends around the operators on dataset B (issue 9: "overhead (parse, check,
// load, save) below 10 % of the work"): one script timed phase by phase through the library
// calls CalcCommand makes (parseScript, checkProgram, runProgram), its input a stack NetCDF of
// B written once. Each phase runs as its own program with the variables the phase before made.

#include "Datasets.hpp"

#include "strata/core/VoxelConversion.hpp"
#include "strata/io/netcdf/StackNetcdf.hpp"
#include "strata/script/Checker.hpp"
#include "strata/script/Functions.hpp"
#include "strata/script/Interpreter.hpp"
#include "strata/script/Parser.hpp"

#include <benchmark/benchmark.h>
#include <omp.h>

#include <filesystem>
#include <map>
#include <string>
#include <unistd.h>

using namespace strata;
namespace fs = std::filesystem;

namespace {

// The script: a load, the work (reclassification, overlay by rule, a 2 x 2 level of detail,
// a layer removal) and two saves, as a user of the map algebra writes one.
const std::string kLoad = "m = load(input)\n";
const std::string kWork =
    "sand = reclass(m, {\"1\": \"sand\", \"2\": \"sand\", \"3\": \"sand\"}, default = \"other\")\n"
    "w = reclass(m, {\"5\": \"water\"}, default = \"unknown\")\n"
    "wet = overlay(m, w, if(b == \"water\", b, a))\n"
    "g = generalize(wet, factor = 2)\n"
    "r = remove(g, \"7\", collapse = true)\n";
const std::string kSave = "save(sand, out + \"/sand.nc\")\nsave(r, out + \"/lod2.nc\")\n";

// A folder of its own for the input and the outputs, removed at exit.
struct Workspace {
    fs::path dir;
    Workspace() {
        dir = fs::temp_directory_path() / ("strata-bench-calc-" + std::to_string(::getpid()));
        fs::create_directories(dir);
        io::writeStackNetcdf(buildStacks(bench::dataset('B', VoxelOrder::XFastest)), dir / "b.nc");
    }
    ~Workspace() {
        std::error_code ec;
        fs::remove_all(dir, ec);
    }
};
const Workspace& workspace() {
    static const Workspace w;
    return w;
}

std::map<std::string, script::Value> inputs() {
    const auto& w = workspace();
    return {{"input", script::Value::string((w.dir / "b.nc").string())},
            {"out", script::Value::string(w.dir.string())}};
}

const script::FunctionRegistry& registry() { return script::standardFunctions(); }

// Parse and check `text` with the given variables defined, as CalcCommand does.
script::Program checked(const std::string& text, const std::map<std::string, script::Value>& vars) {
    auto program = script::parseScript(text, "overhead.sma");
    script::checkProgram(program, registry(), script::typesOf(vars));
    return program;
}

std::map<std::string, script::Value> run(const script::Program& p,
                                         std::map<std::string, script::Value> vars) {
    script::RunOptions o;
    o.threads = unsigned(omp_get_max_threads());
    return script::runProgram(p, registry(), std::move(vars), o);
}

// The variables after the load, and after the work: the inputs of the later phases.
const std::map<std::string, script::Value>& afterLoad() {
    static const auto v = run(checked(kLoad, inputs()), inputs());
    return v;
}
const std::map<std::string, script::Value>& afterWork() {
    static const auto v = run(checked(kWork, afterLoad()), afterLoad());
    return v;
}

void setThreads(benchmark::State& state, int n) {
    omp_set_num_threads(n ? n : omp_get_num_procs());
    state.counters["threads"] = n ? n : omp_get_num_procs();
}

void parseCheckBench(benchmark::State& state) {
    const std::string text = kLoad + kWork + kSave;
    const auto vars = inputs();
    for (auto _ : state) {
        auto p = checked(text, vars);
        benchmark::DoNotOptimize(p.statements.data());
    }
}

void phaseBench(benchmark::State& state, const std::string* text,
                const std::map<std::string, script::Value>& (*before)(), int threads) {
    setThreads(state, threads);
    const auto vars = before ? before() : inputs();
    const auto program = checked(*text, vars);
    for (auto _ : state) {
        auto out = run(program, vars);
        benchmark::DoNotOptimize(out.size());
    }
}

// The whole script as strata calc runs it (without process start and the summary line).
void wholeBench(benchmark::State& state, int threads) {
    setThreads(state, threads);
    const std::string text = kLoad + kWork + kSave;
    for (auto _ : state) {
        const auto vars = inputs();
        auto out = run(checked(text, vars), vars);
        benchmark::DoNotOptimize(out.size());
    }
}

const std::map<std::string, script::Value>& noVars() {
    static const auto v = inputs();
    return v;
}

} // namespace

int main(int argc, char** argv) {
    benchmark::Initialize(&argc, argv);
    benchmark::RegisterBenchmark("calc_parse_check/B", parseCheckBench)
        ->Unit(benchmark::kMillisecond)
        ->UseRealTime();
    for (int n : {1, 0}) {
        const std::string T = n ? "/1thread" : "/allthreads";
        benchmark::RegisterBenchmark(("calc_load/B" + T).c_str(), phaseBench, &kLoad, &noVars, n)
            ->Unit(benchmark::kMillisecond)
            ->UseRealTime();
        benchmark::RegisterBenchmark(("calc_operators/B" + T).c_str(), phaseBench, &kWork,
                                     &afterLoad, n)
            ->Unit(benchmark::kMillisecond)
            ->UseRealTime();
        benchmark::RegisterBenchmark(("calc_save/B" + T).c_str(), phaseBench, &kSave, &afterWork,
                                     n)
            ->Unit(benchmark::kMillisecond)
            ->UseRealTime();
        benchmark::RegisterBenchmark(("calc_whole_script/B" + T).c_str(), wholeBench, n)
            ->Unit(benchmark::kMillisecond)
            ->UseRealTime();
    }
    benchmark::RunSpecifiedBenchmarks();
    benchmark::Shutdown();
    return 0;
}
