// tavs-render: renders frames of a glTF scene headless and writes the requested AOVs (linear EXR) and
// the tonemapped beauty (PNG), then prints the per-pass GPU timing table.
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <sstream>
#include <string>
#include <utility>
#include <vector>

#include <CLI/CLI.hpp>

#include "core/error.h"
#include "io/image_io.h"
#include "render/renderer.h"
#include "tools/common/cli_options.h"
#include "tools/common/cli_parse.h"
#include "tools/common/timing_table.h"
#include "tools/render/renderdoc_capture.h"
#include "vk/command_runner.h"
#include "vk/context.h"

namespace {

std::vector<tavs::render::Aov> parseAovs(const std::string& list) {
    std::vector<tavs::render::Aov> out;
    std::stringstream ss(list);
    std::string item;
    while (std::getline(ss, item, ',')) {
        auto a = tavs::render::aovFromName(item);
        if (!a) tavs::throwBadInput("--aov: unknown AOV '" + item + "' (known: beauty, surface, depth, scatter, mask)");
        if (std::find(out.begin(), out.end(), *a) == out.end()) out.push_back(*a);
    }
    if (out.empty()) tavs::throwBadInput("--aov: empty list");
    return out;
}

// The files a run writes: a run that fails (an exception, or exit 1) removes the ones it wrote, and the
// output folder if it made it, so a failed run leaves no output, never the frames before the failure.
class RunOutputs {
public:
    explicit RunOutputs(std::string dir) : dir_(std::move(dir)), existed_(std::filesystem::exists(dir_)) {}
    ~RunOutputs() {
        if (kept_) return;
        std::error_code ec;
        for (const auto& f : files_) std::filesystem::remove(f, ec);
        if (!existed_ && std::filesystem::is_empty(dir_, ec)) std::filesystem::remove(dir_, ec);
    }
    RunOutputs(const RunOutputs&) = delete;
    RunOutputs& operator=(const RunOutputs&) = delete;
    // The path of output `name`, recorded before it is written (a half-written file goes too).
    std::string add(const std::string& name) {
        files_.push_back(dir_ + "/" + name);
        return files_.back();
    }
    void keep() { kept_ = true; }

private:
    std::string dir_;
    bool existed_;
    bool kept_ = false;
    std::vector<std::string> files_;
};

int run(int argc, char** argv) {
    CLI::App app{
        "tavs-render: volumetric shadows (single scattering through a participating medium), rendered headless.\n"
        "Writes DIR/<aov>_<kkkk>.exr (linear RGB float, row 0 at the top) per requested AOV and\n"
        "DIR/beauty_<kkkk>.png (tonemapped), for frames k = 0..N-1 at times t = k/F.\n"
        "Exit codes: 0 success, 2 bad input or arguments, 1 runtime failure (e.g. a Vulkan error)."};
    tavs::tools::SceneOptions so;
    tavs::tools::addSceneOptions(app, so);
    int frames = 1;
    double fps = 30.0;
    std::string outDir = "out", aovList = "beauty";
    float exposure = 1.0f;
    bool quiet = false;
    int captureFrame = -1;
    app.add_option("--frames", frames, "number of frames to render")->capture_default_str();
    app.add_option("--fps", fps, "frames per second of the animation clock (t = k / fps)")->capture_default_str();
    app.add_option("--out", outDir, "output folder (created if missing)")->capture_default_str();
    app.add_option("--aov", aovList, "comma-separated AOVs to write as EXR: beauty, surface, depth, scatter, mask")
        ->capture_default_str();
    app.add_option("--exposure", exposure, "exposure multiplier for the PNG tonemap")->capture_default_str();
    app.add_flag("--quiet", quiet, "do not print the timing table");
    app.add_option("--capture-frame", captureFrame,
                   "capture frame K with RenderDoc (run under `renderdoccmd capture`; otherwise says how)");
    if (const auto exitCode = tavs::tools::parseOrExit(app, argc, argv, "tavs-render")) return *exitCode;
    if (frames < 1 || frames > 100000) tavs::throwBadInput("--frames: must be between 1 and 100000");
    if (!(fps > 0.0) || !std::isfinite(fps)) tavs::throwBadInput("--fps: must be > 0");
    if (!(exposure > 0.0f) || !std::isfinite(exposure)) tavs::throwBadInput("--exposure: must be > 0");
    if (captureFrame >= frames) tavs::throwBadInput("--capture-frame: must be below --frames");
    const auto aovs = parseAovs(aovList);
    auto settings = tavs::tools::rendererSettings(so);
    tavs::scene::Scene scene = tavs::tools::loadSceneWithOverrides(so, "tavs-render");

    std::error_code ec;
    RunOutputs outputs(outDir);
    std::filesystem::create_directories(outDir, ec);
    if (ec) tavs::throwBadInput("--out: cannot create " + outDir + ": " + ec.message());

    auto ctx = tavs::vk::Context::createHeadless();
    tavs::vk::CommandRunner runner(*ctx, settings.framesInFlight);
    tavs::render::Renderer renderer(*ctx, settings);
    renderer.setScene(scene);
    tavs::tools::TimingTable table;
    std::unique_ptr<tavs::tools::RenderDocCapture> capture;
    if (captureFrame >= 0) {
        capture = tavs::tools::RenderDocCapture::attach(ctx->instance());
        if (!capture) std::fprintf(stderr, "%s\n", tavs::tools::RenderDocCapture::launchHint("tavs-render").c_str());
    }

    std::vector<tavs::render::Aov> readback = aovs;
    if (std::find(readback.begin(), readback.end(), tavs::render::Aov::Beauty) == readback.end())
        readback.push_back(tavs::render::Aov::Beauty);
    for (int k = 0; k < frames; ++k) {
        auto t0 = std::chrono::steady_clock::now();
        tavs::render::FrameRequest req;
        req.time = double(k) / fps;
        req.readback = readback;
        const bool capturing = capture && k == captureFrame;
        if (capturing) capture->begin();
        VkCommandBuffer cmd = runner.begin(uint64_t(k));
        renderer.record(cmd, uint64_t(k), req);
        runner.submit();
        runner.waitIdle();
        if (capturing && !capture->end())
            std::fprintf(stderr, "tavs-render: RenderDoc wrote no capture of frame %d\n", k);
        double cpuMs = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
        if (auto t = renderer.lastTimings(); t && t->frame == uint64_t(k)) table.add(*t, cpuMs);

        char index[16];
        std::snprintf(index, sizeof index, "%04d", k);
        for (auto a : aovs) {
            tavs::io::ImageRgba img{settings.width, settings.height, renderer.readAov(a, uint64_t(k))};
            tavs::io::writeExr(outputs.add(std::string(tavs::render::aovName(a)) + "_" + index + ".exr"), img);
        }
        tavs::io::ImageRgba beauty{settings.width, settings.height,
                                   renderer.readAov(tavs::render::Aov::Beauty, uint64_t(k))};
        tavs::io::writePng(outputs.add(std::string("beauty_") + index + ".png"), beauty, exposure);
    }
    if (ctx->validationErrorCount() > 0) {
        std::fprintf(stderr, "tavs-render: error: %u Vulkan validation errors\n", ctx->validationErrorCount());
        return 1;
    }
    outputs.keep();
    if (!quiet) {
        std::printf("tavs-render: %d frame(s) %ux%u on %s (%s) -> %s/\n", frames, settings.width, settings.height,
                    ctx->info().deviceName.c_str(), ctx->info().driverInfo.c_str(), outDir.c_str());
        table.print(stdout);
    }
    return 0;
}

}  // namespace

int main(int argc, char** argv) {
    try {
        return run(argc, argv);
    } catch (const std::exception& e) {
        return tavs::tools::reportError("tavs-render", e);
    }
}
