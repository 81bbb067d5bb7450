// `tavs-profile sweep SCENE ...`: run time against error over method x march x steps x refresh (x size).
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <sstream>

#include <CLI/CLI.hpp>

#include "core/error.h"
#include "io/image_io.h"
#include "tools/common/cli_options.h"
#include "tools/common/cli_parse.h"
#include "tools/profile/commands.h"
#include "tools/profile/files.h"
#include "tools/profile/outputs.h"
#include "tools/profile/reference.h"
#include "tools/profile/signal.h"
#include "tools/profile/stats.h"
#include "tools/profile/sweep.h"

namespace tavs::profile {
namespace {

std::vector<std::string> splitList(const std::string& text, const char* option) {
    std::vector<std::string> out;
    std::stringstream ss(text);
    std::string item;
    while (std::getline(ss, item, ','))
        if (!item.empty()) out.push_back(item);
    if (out.empty()) throwBadInput(std::string(option) + ": empty list");
    return out;
}

std::vector<uint32_t> parseUints(const std::string& text, const char* option, uint32_t lo, uint32_t hi) {
    std::vector<uint32_t> out;
    for (const auto& s : splitList(text, option)) {
        char* end = nullptr;
        const unsigned long v = std::strtoul(s.c_str(), &end, 10);
        if (s[0] == '-' || *end != '\0' || v < lo || v > hi)
            throwBadInput(std::string(option) + ": '" + s + "' is not an integer in " + std::to_string(lo) + ".." +
                          std::to_string(hi));
        if (std::find(out.begin(), out.end(), uint32_t(v)) == out.end()) out.push_back(uint32_t(v));
    }
    std::sort(out.begin(), out.end());
    return out;
}

struct Measured {
    RunResult run;
    FrameImages images;
};

Measured measure(const vk::Context& ctx, const scene::Scene& scene, RunConfig config, render::Aov aov,
                 Progress& progress) {
    Measured m;
    config.readback = {aov};
    m.run = runFrames(
        ctx, scene, config, [&](uint64_t k, render::Aov, std::vector<float>&& px) { m.images[k] = std::move(px); },
        &progress);
    return m;
}

}  // namespace

int sweepCommand(int argc, char** argv) {
    CLI::App app{
        "tavs-profile sweep: run time against error. For every configuration of the grid method x march x scale x\n"
        "steps x refresh (x size), renders warmup+N frames, takes the median GPU frame time and the error of the\n"
        "compared frames against a reference (method full, --reference-steps), cached in --cache.\n"
        "Writes --csv (one row per configuration), --svg and --png (the plot, Pareto front marked).\n"
        "Exit codes: 0 success, 2 bad arguments or input, 1 runtime failure, 130 interrupted."};
    tools::SceneOptions so;
    tools::addSceneOptions(app, so);
    // The grid replaces the single-configuration options.
    app.remove_option(app.get_option("--method"));
    app.remove_option(app.get_option("--steps"));
    app.remove_option(app.get_option("--refresh"));
    app.remove_option(app.get_option("--scale"));
    std::string methods = "full,hybrid", marches = "plain,minmax", scales = "1", stepsList = "8,16,32,64,128",
                refreshList = "0", sizes;
    int frames = 3, warmup = 1, every = 0;
    double fps = 30.0, tolerance = 1e-3;
    uint32_t referenceSteps = 1024;
    std::string cacheDir = "out/cache", csv = "out/sweep.csv", svg = "out/sweep.svg", png = "out/sweep.png",
                aovName = "scatter";
    bool rebuild = false, progressFlag = false, quiet = false;
    app.add_option("--methods", methods, "comma-separated methods: full, hybrid, temporal")->capture_default_str();
    app.add_option("--marches", marches, "comma-separated ways to visit the cells: plain, minmax")
        ->capture_default_str();
    app.add_option("--scales", scales,
                   "comma-separated march scales: 1, 2, 4 (reduced-resolution marching)")
        ->capture_default_str();
    app.add_option("--steps-list", stepsList, "comma-separated marching steps")->capture_default_str();
    app.add_option("--refresh-list", refreshList, "comma-separated full-frame intervals (temporal only)")
        ->capture_default_str();
    app.add_option("--sizes", sizes, "comma-separated WxH sizes (default: --size)");
    app.add_option("--frames", frames, "measured frames per configuration")->capture_default_str();
    app.add_option("--warmup", warmup, "frames rendered before measuring")->capture_default_str();
    app.add_option("--fps", fps, "animation clock: frame k is at t = k / fps")->capture_default_str();
    app.add_option("--every", every, "compare every Kth measured frame too (0: the last frame only)")
        ->capture_default_str();
    app.add_option("--aov", aovName, "image compared: scatter or beauty")->capture_default_str();
    app.add_option("--tolerance", tolerance,
                   "per-channel tolerance, relative to the reference's peak, for frac_above_tol")
        ->capture_default_str();
    app.add_option("--reference-steps", referenceSteps, "steps of the reference render (method full)")
        ->capture_default_str();
    app.add_option("--cache", cacheDir, "reference cache folder")->capture_default_str();
    app.add_flag("--rebuild-reference", rebuild, "render the reference even if it is cached (and replace it)");
    app.add_option("--csv", csv, "sweep table, one row per configuration")->capture_default_str();
    app.add_option("--svg", svg, "plot as SVG, a .svg file (empty: none)")->capture_default_str();
    app.add_option("--png", png, "plot as PNG, a .png file (empty: none)")->capture_default_str();
    app.add_flag("--progress", progressFlag, "report progress on stderr even when it is not a terminal");
    app.add_flag("--quiet", quiet, "do not print the table");
    if (const auto exitCode = tools::parseOrExit(app, argc, argv, "tavs-profile")) return *exitCode;
    const auto methodList = splitList(methods, "--methods");
    for (const auto& m : methodList) tools::checkMethodName(m, "--methods");
    const auto marchList = splitList(marches, "--marches");
    for (const auto& m : marchList)
        if (!tools::marchModeFromName(m)) throwBadInput("--marches: '" + m + "' is not plain or minmax");
    const auto steps = parseUints(stepsList, "--steps-list", 1, 4096);
    const auto scaleList = parseUints(scales, "--scales", 1, 4);
    for (uint32_t s : scaleList)
        if (s == 3) throwBadInput("--scales: must be 1, 2 or 4, not 3");
    const auto refreshes = parseUints(refreshList, "--refresh-list", 0, 100000);
    std::vector<std::pair<uint32_t, uint32_t>> sizeList;
    for (const auto& s : splitList(sizes.empty() ? so.size : sizes, "--sizes")) {
        uint32_t w = 0, h = 0;
        tools::parseSize(s, w, h);
        sizeList.push_back({w, h});
    }
    if (frames < 1 || frames > 100000) throwBadInput("--frames: must be between 1 and 100000");
    if (warmup < 0 || warmup > 100000) throwBadInput("--warmup: must be between 0 and 100000");
    if (every < 0) throwBadInput("--every: must be >= 0");
    if (!(fps > 0.0) || !std::isfinite(fps)) throwBadInput("--fps: must be > 0");
    if (!(tolerance > 0.0) || !std::isfinite(tolerance)) throwBadInput("--tolerance: must be > 0");
    if (referenceSteps < 1 || referenceSteps > 4096) throwBadInput("--reference-steps: must be between 1 and 4096");
    const auto aov = render::aovFromName(aovName);
    if (!aov || (*aov != render::Aov::Scatter && *aov != render::Aov::Beauty))
        throwBadInput("--aov: expected scatter or beauty");
    prepareOutputPath(csv, "--csv");
    if (!svg.empty()) {
        requirePlotFormat(svg, PlotFormat::Svg, "--svg");
        prepareOutputPath(svg, "--svg");
    }
    if (!png.empty()) {
        requirePlotFormat(png, PlotFormat::Png, "--png");
        prepareOutputPath(png, "--png");
    }
    const auto grid = buildGrid(methodList, steps, refreshes, sizeList, marchList, scaleList);
    for (const auto& c : grid) {  // every configuration's settings are valid before anything renders
        tools::SceneOptions o = so;
        o.method = c.method, o.march = c.march, o.steps = c.steps, o.refresh = c.refresh, o.scale = c.scale,
        o.size = std::to_string(c.width) + "x" + std::to_string(c.height);
        (void)tools::rendererSettings(o);
    }

    const std::string scenePath = so.scenePath.empty() ? tools::defaultScenePath() : so.scenePath;
    scene::Scene scene = tools::loadSceneWithOverrides(so, "tavs-profile");
    const FileDigest digest = hashFile(scenePath);
    installInterruptHandler();
    auto ctx = vk::Context::createHeadless();
    Progress progress(progressFlag, "");
    ReferenceCache cache(cacheDir);
    std::vector<SweepPoint> points;
    bool interrupted = false;

    for (auto [w, h] : sizeList) {
        if (interruptRequested()) break;
        tools::SceneOptions ro = so;
        ro.method = "full", ro.steps = referenceSteps, ro.refresh.reset(), ro.scale = 1,
        ro.size = std::to_string(w) + "x" + std::to_string(h);
        RunConfig rc;
        rc.settings = tools::rendererSettings(ro);
        rc.frames = frames, rc.warmup = warmup, rc.fps = fps, rc.readbackEvery = every, rc.readback = {*aov};
        std::vector<uint64_t> compared;
        for (int k = warmup; k < warmup + frames; ++k)
            if (isComparedFrame(rc, uint64_t(k))) compared.push_back(uint64_t(k));
        RunInfo ri;
        ri.method = "full", ri.settings = rc.settings, ri.medium = scene.medium;
        nlohmann::json what = {{"scene_fnv1a64", digest.hex},
                               {"image", imageSettingsJson(ri)},
                               {"aov", aovName},
                               {"frames", compared},
                               {"fps", fps},
                               {"version", TAVS_VERSION}};
        const ReferenceKey key = referenceKey(what);
        std::optional<FrameImages> reference = rebuild ? std::nullopt : cache.load(key, compared, w, h);
        if (reference) {
            std::fprintf(stderr, "tavs-profile: reference %ux%u full/%u steps: cached (%s)\n", w, h, referenceSteps,
                         cache.manifestPath(key).c_str());
        } else {
            std::fprintf(stderr, "tavs-profile: reference %ux%u full/%u steps: rendering\n", w, h, referenceSteps);
            progress.setLabel("tavs-profile: reference");
            Measured m = measure(*ctx, scene, rc, *aov, progress);
            if (m.run.interrupted) {
                interrupted = true;
                break;  // an incomplete reference is neither cached nor used
            }
            cache.store(key, m.images, w, h);
            std::fprintf(stderr, "tavs-profile: reference stored in %s\n", cache.manifestPath(key).c_str());
            reference = std::move(m.images);
        }
        for (const auto& c : grid) {
            if (c.width != w || c.height != h) continue;
            if (interruptRequested()) break;
            tools::SceneOptions o = so;
            o.method = c.method, o.march = c.march, o.steps = c.steps, o.refresh = c.refresh, o.scale = c.scale,
            o.size = ro.size;
            RunConfig cfg = rc;
            cfg.settings = tools::rendererSettings(o);
            progress.setLabel("tavs-profile: " + seriesLabel(c, false) + " " + std::to_string(c.steps) + " steps");
            Measured m = measure(*ctx, scene, cfg, *aov, progress);
            if (m.run.interrupted) {
                interrupted = true;
                break;  // a configuration cut short has no error for its last frame: leave it out
            }
            SweepPoint p;
            p.config = c;
            std::vector<double> gpu, cpu;
            for (const auto& f : m.run.frames) {
                if (f.timed) gpu.push_back(renderMs(f.gpu));
                cpu.push_back(f.cpuMs());
            }
            p.frames = m.run.frames.size();
            p.medianGpuMs = median(gpu);
            p.medianCpuMs = median(cpu);
            std::vector<ErrorMetrics> errs;
            for (uint64_t k : compared)
                errs.push_back(compareImages(m.images.at(k), reference->at(k), w, h, tolerance));
            p.error = combine(errs);
            points.push_back(p);
        }
        if (interrupted) break;
    }
    interrupted = interrupted || interruptRequested();
    markPareto(points);
    io::writeTextAtomic(csv, sweepCsv(points));
    if (!points.empty()) {
        const PlotData plot = sweepPlot(points, "tavs: frame time against error (" + ctx->info().deviceName + ")");
        if (!svg.empty()) writePlot(svg, plot);
        if (!png.empty()) writePlot(png, plot);
    }
    if (!quiet) {
        std::printf("tavs-profile sweep: %zu configuration(s), %d frame(s) (+%d warm-up) each, %s AOV, on %s (%s)\n",
                    points.size(), frames, warmup, aovName.c_str(), ctx->info().deviceName.c_str(),
                    ctx->info().driverInfo.c_str());
        std::printf("%-10s %-6s %5s %6s %7s %9s %10s %10s %11s %9s %10s %s\n", "method", "march", "scale", "steps",
                    "refresh", "size", "gpu ms", "cpu ms", "rmse rel", "max rel", "psnr dB", "pareto");
        for (const auto& p : points)
            std::printf("%-10s %-6s %5u %6u %7s %9s %10.3f %10.3f %11.3e %9.3e %10.2f %s\n", p.config.method.c_str(),
                        p.config.march.c_str(), p.config.scale, p.config.steps,
                        p.config.refresh ? std::to_string(*p.config.refresh).c_str() : "-",
                        (std::to_string(p.config.width) + "x" + std::to_string(p.config.height)).c_str(), p.medianGpuMs,
                        p.medianCpuMs, p.error.rmseRel, p.error.maxAbsRel, p.error.psnrDb, p.pareto ? "*" : "");
    }
    if (ctx->validationErrorCount() > 0) {
        std::fprintf(stderr, "tavs-profile: error: %u Vulkan validation errors\n", ctx->validationErrorCount());
        return 1;
    }
    if (interrupted) {
        std::fprintf(stderr, "tavs-profile: interrupted after %zu configuration(s); partial results written\n",
                     points.size());
        return kInterruptedExitCode;
    }
    return 0;
}

}  // namespace tavs::profile
