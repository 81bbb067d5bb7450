// `tavs-profile SCENE ...`: one configuration, many frames, per-pass statistics and the files.
#include <cmath>
#include <cstdio>

#include <CLI/CLI.hpp>

#include "core/error.h"
#include "io/image_io.h"
#include "tools/common/cli_options.h"
#include "tools/common/cli_parse.h"
#include "tools/profile/commands.h"
#include "tools/profile/files.h"
#include "tools/profile/frame_plot.h"
#include "tools/profile/outputs.h"
#include "tools/profile/signal.h"

namespace tavs::profile {

int profileCommand(int argc, char** argv) {
    CLI::App app{
        "tavs-profile: per-pass GPU timing of tavs frames (two frames in flight).\n"
        "Renders frames k = 0..warmup+N-1 at t = k/fps, measures the last N, prints a table per pass.\n"
        "`tavs-profile sweep --help`: run time against error over a grid of settings.\n"
        "Exit codes: 0 success, 2 bad arguments or input, 1 runtime failure, 130 interrupted (Ctrl-C;\n"
        "everything measured so far is still written)."};
    tools::SceneOptions so;
    tools::addSceneOptions(app, so);
    int frames = 100, warmup = 5;
    double fps = 30.0;
    std::string csv, json, trace, plot;
    bool progressFlag = false, quiet = false;
    app.add_option("--frames", frames, "measured frames N")->capture_default_str();
    app.add_option("--warmup", warmup, "frames rendered before measuring (pipelines, caches, history)")
        ->capture_default_str();
    app.add_option("--fps", fps, "animation clock: frame k is at t = k / fps")->capture_default_str();
    app.add_option("--csv", csv, "write one row per frame and pass: frame,stage,pass,begin_ms,end_ms,ms");
    app.add_option("--json", json,
                   "write the summary (device, settings, scene hash, per-pass and per-stage statistics, attribution)");
    app.add_option("--trace", trace, "write a Chrome trace-event JSON (chrome://tracing, ui.perfetto.dev)");
    app.add_option("--plot", plot,
                   "draw the run (.png or .svg): a stacked bar of stage times per frame; for the temporal method "
                   "the decision under each bar and the mask coverage");
    app.add_flag("--progress", progressFlag, "report progress on stderr even when it is not a terminal");
    app.add_flag("--quiet", quiet, "do not print the table");
    if (const auto exitCode = tools::parseOrExit(app, argc, argv, "tavs-profile")) return *exitCode;
    if (frames < 1 || frames > 1000000) throwBadInput("--frames: must be between 1 and 1000000");
    if (warmup < 0 || warmup > 100000) throwBadInput("--warmup: must be between 0 and 100000");
    if (!(fps > 0.0) || !std::isfinite(fps)) throwBadInput("--fps: must be > 0");
    RunConfig config;
    config.settings = tools::rendererSettings(so);
    config.frames = frames;
    config.warmup = warmup;
    config.fps = fps;
    if (!csv.empty()) prepareOutputPath(csv, "--csv");
    if (!json.empty()) prepareOutputPath(json, "--json");
    if (!trace.empty()) prepareOutputPath(trace, "--trace");
    if (!plot.empty()) {
        plotFormatOf(plot, "--plot");
        prepareOutputPath(plot, "--plot");
    }

    RunInfo info;
    info.scenePath = so.scenePath.empty() ? tools::defaultScenePath() : so.scenePath;
    scene::Scene scene = tools::loadSceneWithOverrides(so, "tavs-profile");
    info.scene = hashFile(info.scenePath);
    info.method = so.method;
    info.refresh = so.refresh;
    info.settings = config.settings;
    info.medium = scene.medium;
    info.frames = frames;
    info.warmup = warmup;
    info.fps = fps;

    installInterruptHandler();
    auto ctx = vk::Context::createHeadless();
    info.device = &ctx->info();
    Progress progress(progressFlag, "tavs-profile:");
    RunResult run = runFrames(*ctx, scene, config, {}, &progress);
    const bool interrupted = run.interrupted || interruptRequested();

    const Summary summary = summarize(run, config.settings.method == frame::ScatterMethod::Temporal);
    if (!csv.empty()) io::writeTextAtomic(csv, framesCsv(run));
    if (!json.empty()) writeJsonAtomic(json, summaryJson(info, run, summary));
    if (!trace.empty()) writeJsonAtomic(trace, traceJson(info, run));
    if (!plot.empty())
        writeFramePlot(plot, run,
                       {"tavs-profile " + so.method + ", " + std::to_string(info.settings.width) + "x" +
                            std::to_string(info.settings.height) + ", " + std::to_string(run.frames.size()) +
                            " frames on " + ctx->info().deviceName,
                        config.settings.method == frame::ScatterMethod::Temporal});
    if (!quiet) {
        const std::string scale =
            info.settings.marchScale > 1 ? ", march scale " + std::to_string(info.settings.marchScale) : "";
        std::printf("tavs-profile: %zu/%d frame(s) (+%d warm-up) %ux%u, method %s, %u steps%s on %s (%s)%s\n",
                    run.frames.size(), frames, warmup, info.settings.width, info.settings.height, so.method.c_str(),
                    info.settings.steps, scale.c_str(), ctx->info().deviceName.c_str(), ctx->info().driverInfo.c_str(),
                    interrupted ? ", interrupted" : "");
        printSummary(stdout, summary, run);
    }
    if (ctx->validationErrorCount() > 0) {
        std::fprintf(stderr, "tavs-profile: error: %u Vulkan validation errors\n", ctx->validationErrorCount());
        return 1;
    }
    if (interrupted) {
        std::fprintf(stderr, "tavs-profile: interrupted after %zu measured frame(s); partial results written\n",
                     run.frames.size());
        return kInterruptedExitCode;
    }
    return 0;
}

}  // namespace tavs::profile
