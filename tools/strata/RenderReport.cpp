#include "RenderReport.hpp"

#include "strata/core/StackUpload.hpp"
#include "strata/render/CpuRenderer.hpp"
#include "strata/render/GlRenderer.hpp"
#include "strata/util/AtomicFile.hpp"
#include "strata/util/Error.hpp"

#include <nlohmann/json.hpp>

#include <chrono>
#include <cstdio>
#include <fstream>
#include <vector>

namespace strata::cli {

namespace {
struct Row {
    std::string renderer, mode;
    double stepRate = 0.0; // 0 for exact
    double ms = 0.0;
    render::ImageDifference diff;
};

double mrays(const render::Camera& c, double ms) {
    return ms > 0.0 ? double(c.width) * c.height / (ms * 1e3) : 0.0;
}
} // namespace

void renderReport(const StackGrid& grid, const render::RenderOptions& options,
                  render::GlRenderer* gl, unsigned threads, const Streams& s,
                  const std::optional<std::string>& jsonPath) {
    using Clock = std::chrono::steady_clock;
    const auto upload = makeStackUpload(grid);
    auto exactOptions = options;
    exactOptions.mode = render::SamplingMode::Exact;
    const auto refScene = render::makeScene(grid, exactOptions);
    auto t = Clock::now();
    const auto reference = render::renderCpu(grid, upload, refScene, threads);
    const double refMs = std::chrono::duration<double, std::milli>(Clock::now() - t).count();

    std::vector<Row> rows;
    rows.push_back({"cpu", "exact", 0.0, refMs, render::compareImages(reference, reference)});
    const auto run = [&](render::SamplingMode mode, double rate) {
        auto o = options;
        o.mode = mode;
        o.stepRate = rate;
        const auto scene = render::makeScene(grid, o);
        Row r{gl ? "gl" : "cpu", mode == render::SamplingMode::Exact ? "exact" : "stepped",
              mode == render::SamplingMode::Exact ? 0.0 : rate, 0.0, {}};
        render::RenderedImage img;
        if (gl) {
            gl->render(grid, scene); // compile the variant and upload first
            img = gl->render(grid, scene);
            r.ms = gl->stats().rayPassMs + gl->stats().composeMs;
        } else {
            const auto t0 = Clock::now();
            img = render::renderCpu(grid, upload, scene, threads);
            r.ms = std::chrono::duration<double, std::milli>(Clock::now() - t0).count();
        }
        r.diff = render::compareImages(img, reference);
        rows.push_back(r);
    };
    if (gl) run(render::SamplingMode::Exact, 1.0);
    for (double rate : {0.5, 1.0, 2.0, 4.0}) run(render::SamplingMode::Stepped, rate);

    const auto& cam = refScene.camera;
    s.out << "renderer  mode     step rate  time ms  MRays/s  RMSE    PSNR dB  off>2/255\n";
    char line[160];
    for (const auto& r : rows) {
        const std::string rate = r.stepRate > 0.0 ? std::to_string(r.stepRate).substr(0, 4) : "-";
        const std::string psnr = std::isinf(r.diff.psnrDb) ? std::string("inf")
                                                           : std::to_string(r.diff.psnrDb).substr(0, 5);
        std::snprintf(line, sizeof line, "%-9s %-8s %-10s %8.1f %8.2f %7.3f %-8s %8.4f\n",
                      r.renderer.c_str(), r.mode.c_str(), rate.c_str(), r.ms, mrays(cam, r.ms),
                      r.diff.rmse, psnr.c_str(), r.diff.shareOff2);
        s.out << line;
    }
    s.out << "(" << cam.width << "x" << cam.height << " rays; error against the CPU reference, "
          << "exact; step rate 1 = two samples per cell, the Nyquist rate)\n";
    if (!jsonPath) return;
    nlohmann::json j;
    j["width"] = cam.width;
    j["height"] = cam.height;
    if (gl) {
        j["gl_version"] = gl->version();
        j["gl_renderer"] = gl->rendererName();
    }
    for (const auto& r : rows) {
        nlohmann::json e{{"renderer", r.renderer}, {"mode", r.mode}, {"time_ms", r.ms},
                         {"mrays_per_s", mrays(cam, r.ms)}, {"rmse", r.diff.rmse},
                         {"share_off_2", r.diff.shareOff2}};
        e["step_rate"] = r.stepRate > 0.0 ? nlohmann::json(r.stepRate) : nlohmann::json(nullptr);
        e["psnr_db"] = std::isinf(r.diff.psnrDb) ? nlohmann::json(nullptr) : nlohmann::json(r.diff.psnrDb);
        j["runs"].push_back(e);
    }
    AtomicFile file(*jsonPath);
    {
        std::ofstream out(file.tempPath());
        out << j.dump(2) << "\n";
        out.flush();
        if (!out) throw IoError(*jsonPath + ": write error");
    }
    file.commit();
}

} // namespace strata::cli
