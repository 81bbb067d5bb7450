// tavs-bench-temporal: the temporal method's benchmark, after the paper's Table 1.
// For each scene (a box room, one spot light, ONE moving model) it renders the same frames with
//   hybrid       every pixel marched every frame (shadow-volume bounded),
//   temporal     refresh 0: only the motion mask is marched, the rest is the exact history,
//   temporal-r3  the paper's configuration: a full frame every 3 frames,
// interleaved frame by frame (each configuration has its own renderer), so load from other processes
// hits all of them alike; the first --warmup frames are rendered but not timed (lavapipe compiles
// pipeline variants on first use). Per-pass GPU times come from the renderer's timestamps (on lavapipe:
// CPU time of the rasteriser threads); read-back passes are excluded. Every frame's scatter AOV of the
// temporal configurations is compared with hybrid's. `--threshold-sweep` instead compares hybrid with a
// temporal renderer that always masks (maskThreshold above 1), to find the coverage where masking stops
// paying. Prints markdown.
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <map>
#include <memory>
#include <sstream>

#include <CLI/CLI.hpp>

#include "core/error.h"
#include "render/renderer.h"
#include "tools/bench/scenes.h"
#include "tools/common/cli_options.h"
#include "tools/common/cli_parse.h"
#include "vk/command_runner.h"
#include "vk/context.h"

namespace tavs::bench {
namespace {

struct Config {
    std::string name;
    frame::ScatterMethod method = frame::ScatterMethod::Hybrid;
    uint32_t refresh = 0;
    float threshold = 0.5f;
    bool maskEverything = false;  // temporal: every masked frame's mask marks every pixel, marched whole
};

// Pass-name groups of the time split.
enum Group { Mask, March, Volumes, Combine, Other, GroupCount };
// With several lights a pass's name carries its light ("shadow_volumes[light 1]"); `scatter_sum` adds the
// lights' images, which belongs with combining.
int groupOf(const std::string& name) {
    const std::string pass = name.substr(0, name.find('['));
    auto starts = [&](const char* prefix) { return pass.rfind(prefix, 0) == 0; };
    if (pass == "motion_mask" || pass == "lowres_mask") return Mask;
    if (pass == "scatter_sum" || pass == "scatter_sum_masked" || pass == "combine" || pass == "combine_masked")
        return Combine;
    // The march and, at a march scale above 1, the reduced-resolution passes around it.
    if (starts("scatter_") || starts("march_") || starts("lowres_") || starts("refine_") || pass == "upsample" ||
        pass == "distance_minmax")
        return March;
    if (pass == "shadow_volumes" || starts("shadow_silhouettes")) return Volumes;  // _kept: replayed
    return Other;                                                                  // shadow_map, surface
}

struct FrameStat {
    double ms = 0;          // GPU frame: the first pass's start to the last's end (read-backs left out)
    double attributed = 0;  // ... of which inside the passes' own timestamps
    double group[GroupCount] = {};
    std::map<std::string, double> passes;  // ms per timed pass (read-backs too)
    double coverage = 0;  // fraction of pixels marched (mask AOV: masked 1, full 1 everywhere, reused 0)
    double changed = 0;   // hybrid only: fraction of pixels whose scatter differs from the previous frame's
    render::TemporalMode mode = render::TemporalMode::Full;
    std::string reason;
    bool timed = false;
};

struct Run {
    Config config;
    std::unique_ptr<vk::CommandRunner> runner;
    std::unique_ptr<render::Renderer> renderer;
    std::vector<FrameStat> frames;
    // Error against hybrid over all frames.
    double worstRel = 0, sumSq = 0;
    size_t count = 0;
    int worstFrame = -1;
};

struct Options {
    std::string size = "1024x1024";
    int frames = 30, warmup = 2;
    double fps = 30.0;
    std::string scenes = "default,bunny,walker,knot,fan";
    uint32_t steps = 64, shadowMap = 1024, scale = 1;
    bool thresholdSweep = false, maskEverything = false, verbose = false, passSplit = false;
    std::string differential = "on";     // --differential as given
    bool corrects = true;                // ... parsed
    std::string keepSilhouettes = "on";  // --keep-silhouettes as given
    bool keeps = true;                   // ... parsed
    std::string boundsProxies = "on";    // --bounds-proxies as given
    bool proxies = true;                 // ... parsed
    std::string cullHiddenFaces = "on";  // --cull-hidden-faces as given
    bool culls = true;                   // ... parsed
    uint32_t deltaRefresh = render::TemporalSettings{}.deltaRefresh;
    std::string roomFile;
};

double mean(const std::vector<double>& v) {
    double s = 0;
    for (double x : v) s += x;
    return v.empty() ? 0.0 : s / double(v.size());
}

double median(std::vector<double> v) {
    if (v.empty()) return 0.0;
    std::sort(v.begin(), v.end());
    const size_t n = v.size();
    return n % 2 ? v[n / 2] : 0.5 * (v[n / 2 - 1] + v[n / 2]);
}

// Median over the measured frames of base[k] / other[k] (same frame, interleaved: load spikes from other
// processes hit one frame of one configuration, and the median ignores them).
double medianRatio(const std::vector<FrameStat>& base, const std::vector<FrameStat>& other, int warmup,
                   int group = -1) {
    std::vector<double> r;
    for (size_t k = size_t(warmup); k < base.size() && k < other.size(); ++k) {
        if (!base[k].timed || !other[k].timed) continue;
        const double a = group < 0 ? base[k].ms : base[k].group[group],
                     b = group < 0 ? other[k].ms : other[k].group[group];
        if (b > 0) r.push_back(a / b);
    }
    return median(r);
}

std::vector<std::string> split(const std::string& text) {
    std::vector<std::string> out;
    std::stringstream ss(text);
    std::string item;
    while (std::getline(ss, item, ','))
        if (!item.empty()) out.push_back(item);
    return out;
}

struct SceneResult {
    BenchScene scene;
    std::vector<Run> runs;  // runs[0] is hybrid
};

SceneResult benchScene(const vk::Context& ctx, const Options& o, const std::string& name,
                       const std::vector<Config>& configs) {
    SceneResult r;
    r.scene = makeBenchScene(name, o.roomFile);
    render::RendererSettings base;
    tools::parseSize(o.size, base.width, base.height);
    base.steps = o.steps;
    base.shadow.size = o.shadowMap;
    base.marchScale = o.scale;
    base.framesInFlight = 1;
    base.keepSilhouettes = o.keeps;
    base.boundsProxies = o.proxies;
    base.cullHiddenFaces = o.culls;
    for (const auto& c : configs) {
        Run run;
        run.config = c;
        render::RendererSettings s = base;
        s.method = c.method;
        s.temporal.refresh = c.refresh;
        s.temporal.differential = o.corrects && !c.maskEverything;
        s.temporal.deltaRefresh = o.deltaRefresh;
        s.temporal.maskThreshold = c.threshold;
        s.temporal.maskEverything = c.maskEverything;
        run.runner = std::make_unique<vk::CommandRunner>(ctx, 1);
        run.renderer = std::make_unique<render::Renderer>(ctx, s);
        run.renderer->setScene(r.scene.scene);
        r.runs.push_back(std::move(run));
    }
    const size_t pixels = size_t(base.width) * base.height;
    const int total = o.warmup + o.frames;
    std::vector<std::vector<float>> images(r.runs.size());
    std::vector<float> previousHybrid;
    for (int k = 0; k < total; ++k) {
        render::FrameRequest req;
        req.time = double(k) / o.fps;
        // Beauty too: without a beauty read-back (or output) the frame graph culls `combine`.
        req.readback = {render::Aov::Scatter, render::Aov::Mask, render::Aov::Beauty};
        // Rotate the order so no configuration always runs right after another.
        for (size_t j = 0; j < r.runs.size(); ++j) {
            Run& run = r.runs[(j + size_t(k)) % r.runs.size()];
            const size_t idx = size_t(&run - r.runs.data());
            VkCommandBuffer cmd = run.runner->begin(uint64_t(k));
            run.renderer->record(cmd, uint64_t(k), req);
            run.runner->submit();
            run.runner->waitIdle();
            FrameStat f;
            f.mode = run.renderer->lastTemporal().mode;
            f.reason = run.renderer->lastTemporal().reason;
            if (auto t = run.renderer->lastTimings(); t && t->frame == uint64_t(k)) {
                f.timed = true;
                // The frame: from the first pass's start to the last one's end. On lavapipe part of a pass's
                // work can fall between its timestamps and the next pass's, so the passes sum to less.
                double first = 1e300, last = -1e300, sum = 0.0;
                for (const auto& p : t->passes) {
                    f.passes[p.name] += p.ms();
                    if (p.name.rfind("readback_", 0) == 0) continue;
                    sum += p.ms();
                    first = std::min(first, p.beginMs);
                    last = std::max(last, p.endMs);
                    f.group[groupOf(p.name)] += p.ms();
                }
                f.ms = last >= first ? last - first : sum;
                f.attributed = sum;
            }
            const auto mask = run.renderer->readAov(render::Aov::Mask, uint64_t(k));
            size_t marked = 0;
            for (size_t p = 0; p < pixels; ++p) marked += mask[4 * p] > 0.5f;
            f.coverage = double(marked) / double(pixels);
            images[idx] = run.renderer->readAov(render::Aov::Scatter, uint64_t(k));
            run.frames.push_back(f);
        }
        // Error of every other configuration against hybrid (runs[0]) on this frame.
        const auto& h = images[0];
        float peak = 0.0f;
        for (size_t i = 0; i < h.size(); ++i)
            if (i % 4 != 3) peak = std::max(peak, h[i]);
        // The pixels whose value changed since the last frame (beyond rounding, 1e-6 of the peak): the
        // least any method must compute again ("ideal" = hybrid's time times their fraction).
        if (previousHybrid.size() == h.size()) {
            size_t changed = 0;
            for (size_t p = 0; p < pixels; ++p)
                for (size_t c = 0; c < 3; ++c)
                    if (std::abs(h[4 * p + c] - previousHybrid[4 * p + c]) > 1e-6f * peak) {
                        ++changed;
                        break;
                    }
            r.runs[0].frames.back().changed = double(changed) / double(pixels);
        }
        previousHybrid = h;
        for (size_t j = 1; j < r.runs.size(); ++j) {
            Run& run = r.runs[j];
            const auto& t = images[j];
            double worst = 0, sq = 0;
            for (size_t i = 0; i < h.size(); ++i) {
                if (i % 4 == 3) continue;
                const double d = std::abs(double(t[i]) - double(h[i]));
                worst = std::max(worst, d);
                sq += d * d;
            }
            const double rel = peak > 0 ? worst / peak : worst;
            if (run.worstFrame < 0 || rel > run.worstRel) {
                run.worstRel = rel;
                run.worstFrame = k;
            }
            // RMSE relative to the frame's peak, accumulated over all frames.
            run.sumSq += peak > 0 ? sq / (double(peak) * double(peak)) : sq;
            run.count += 3 * pixels;
        }
        if (o.verbose) {
            std::fprintf(stderr, "%s frame %d:", name.c_str(), k);
            for (const auto& run : r.runs) {
                const auto& f = run.frames.back();
                std::fprintf(stderr, "  %s %.1f ms (%s: %s, cov %.3f, mask %.1f, march %.1f, vol %.1f)",
                             run.config.name.c_str(), f.ms, render::temporalModeName(f.mode), f.reason.c_str(),
                             f.coverage, f.group[Mask], f.group[March], f.group[Volumes]);
            }
            std::fprintf(stderr, "\n");
        }
    }
    // Only the statistics outlive the scene: renderers kept alive for every scene of a run held gigabytes by
    // its end, and the last scenes' draws ran two to four times slower than they do alone.
    for (Run& run : r.runs) {
        run.renderer.reset();
        run.runner.reset();
    }
    return r;
}

// Means over the measured frames (k >= warmup).
struct Summary {
    double ms = 0, attributed = 0, group[GroupCount] = {}, coverage = 0, covMin = 1, covMax = 0, maskedCoverage = 0;
    double changed = 0, idealMs = 0;  // hybrid: mean changed fraction, and mean of frame ms x changed fraction
    int full = 0, masked = 0, reused = 0, n = 0;
};

Summary summarize(const Run& run, int warmup) {
    Summary s;
    std::vector<double> ms, attributed, cov, maskedCov, groups[GroupCount], changed, ideal;
    for (size_t k = size_t(warmup); k < run.frames.size(); ++k) {
        const auto& f = run.frames[k];
        if (!f.timed) continue;
        ms.push_back(f.ms);
        attributed.push_back(f.attributed);
        for (int g = 0; g < GroupCount; ++g) groups[g].push_back(f.group[g]);
        cov.push_back(f.coverage);
        changed.push_back(f.changed);
        ideal.push_back(f.ms * f.changed);
        if (f.mode == render::TemporalMode::Masked) {
            maskedCov.push_back(f.coverage);
            s.covMin = std::min(s.covMin, f.coverage);
            s.covMax = std::max(s.covMax, f.coverage);
        }
        s.full += f.mode == render::TemporalMode::Full;
        s.masked += f.mode == render::TemporalMode::Masked;
        s.reused += f.mode == render::TemporalMode::Reused;
    }
    s.n = int(ms.size());
    s.ms = mean(ms);
    s.attributed = mean(attributed);
    for (int g = 0; g < GroupCount; ++g) s.group[g] = mean(groups[g]);
    s.coverage = mean(cov);
    s.changed = mean(changed);
    s.idealMs = mean(ideal);
    s.maskedCoverage = mean(maskedCov);
    if (maskedCov.empty()) s.covMin = s.covMax = 0;
    return s;
}

std::string modes(const Summary& s) {
    char b[64];
    std::snprintf(b, sizeof b, "%dm/%df/%dr", s.masked, s.full, s.reused);
    return b;
}

void printMain(const std::vector<SceneResult>& results, const Options& o) {
    std::printf(
        "\n### Frame rate, mask coverage and error (%s, %d frames after %d warm-up, %u steps, shadow map %u%s)\n\n",
        o.size.c_str(), o.frames, o.warmup, o.steps, o.shadowMap,
        o.scale > 1 ? (", march scale " + std::to_string(o.scale)).c_str() : "");
    std::printf(
        "frame time = GPU time from the first pass's start to the last one's end (read-backs left out); "
        "fps = 1000 / mean frame time; speedup = median over frames of hybrid / temporal frame time (same frame, "
        "interleaved), mean ratio in brackets. changed = pixels whose hybrid scatter differs from the previous "
        "frame's (beyond 1e-6 of the peak); ideal = hybrid's frame time x that fraction, the least a method that "
        "computes only what changed could take, as fps and as a speedup over hybrid.\n\n");
    std::printf(
        "| scene | moving tris | hybrid fps | temporal fps | speedup | frames m/f/r | mask coverage mean (min..max) | "
        "max err / peak | RMSE / peak | "
        "temporal-r3 fps | speedup r3 | r3 max err / peak | changed | ideal fps (speedup) |\n");
    std::printf("|---|---:|---:|---:|---:|---|---|---:|---:|---:|---:|---:|---:|---:|\n");
    for (const auto& r : results) {
        const Summary h = summarize(r.runs[0], o.warmup), t = summarize(r.runs[1], o.warmup),
                      t3 = summarize(r.runs[2], o.warmup);
        std::printf(
            "| %s | %zu | %.3f | %.3f | %.2fx (%.2fx) | %s | %.1f%% (%.1f..%.1f%%) | %.1e | %.1e | %.3f | %.2fx "
            "(%.2fx) | %.1e | %.1f%% | %.1f (%.0fx) |\n",
            r.scene.name.c_str(), r.scene.moverTriangles, 1000.0 / h.ms, 1000.0 / t.ms,
            medianRatio(r.runs[0].frames, r.runs[1].frames, o.warmup), h.ms / t.ms, modes(t).c_str(),
            100 * t.maskedCoverage, 100 * t.covMin, 100 * t.covMax, r.runs[1].worstRel,
            std::sqrt(r.runs[1].sumSq / double(r.runs[1].count)), 1000.0 / t3.ms,
            medianRatio(r.runs[0].frames, r.runs[2].frames, o.warmup), h.ms / t3.ms, r.runs[2].worstRel,
            100 * h.changed, h.idealMs > 0 ? 1000.0 / h.idealMs : 0.0, h.idealMs > 0 ? h.ms / h.idealMs : 0.0);
    }
    std::printf("\n### Time split, ms per frame (mean over the measured frames)\n\n");
    std::printf(
        "| scene | config | frame | mask (motion_mask, lowres_mask) | march (scatter_*; march_*, refine_*, lowres_*, "
        "upsample, distance_minmax) | shadow volumes | combine (+ scatter_sum) "
        "| shadow map + "
        "surface | between passes |\n");
    std::printf("|---|---|---:|---:|---:|---:|---:|---:|---:|\n");
    for (const auto& r : results)
        for (const auto& run : r.runs) {
            const Summary s = summarize(run, o.warmup);
            std::printf("| %s | %s | %.1f | %.1f | %.1f | %.1f | %.1f | %.1f | %.1f |\n", r.scene.name.c_str(),
                        run.config.name.c_str(), s.ms, s.group[Mask], s.group[March], s.group[Volumes],
                        s.group[Combine], s.group[Other], s.ms - s.attributed);
        }
    std::printf("\nScenes:\n");
    for (const auto& r : results) std::printf("- `%s`: %s\n", r.scene.name.c_str(), r.scene.description.c_str());
}

// Per pass and configuration: the mean over the measured frames (0 where the pass did not run) and the
// number of frames it ran in, so a pass that a configuration skips shows as such.
void printPassSplit(const std::vector<SceneResult>& results, const Options& o) {
    std::printf("\n### Per-pass time, ms per frame (mean over the measured frames, 0 where it did not run)\n\n");
    std::printf("| scene | config | pass | mean ms | frames ran |\n|---|---|---|---:|---:|\n");
    for (const auto& r : results)
        for (const auto& run : r.runs) {
            std::map<std::string, std::pair<double, int>> sum;
            int n = 0;
            for (size_t k = size_t(o.warmup); k < run.frames.size(); ++k) {
                if (!run.frames[k].timed) continue;
                ++n;
                for (const auto& [name, ms] : run.frames[k].passes) {
                    sum[name].first += ms;
                    sum[name].second += 1;
                }
            }
            for (const auto& [name, v] : sum)
                std::printf("| %s | %s | %s | %.2f | %d/%d |\n", r.scene.name.c_str(), run.config.name.c_str(),
                            name.c_str(), n ? v.first / n : 0.0, v.second, n);
        }
}

void printSweep(const std::vector<SceneResult>& results, const Options& o) {
    std::printf(
        "\n### Masked vs full marching against mask coverage (%s, %d frames after %d warm-up; temporal always "
        "masks)\n\n",
        o.size.c_str(), o.frames, o.warmup);
    std::printf("ms are means; the ratios are medians over frames of the same-frame ratio (interleaved frames).\n\n");
    std::printf(
        "| scene | coverage | hybrid march | masked: mask + march | (mask+march) / hybrid march | hybrid frame | "
        "masked frame | frame ratio |\n");
    std::printf("|---|---:|---:|---:|---:|---:|---:|---:|\n");
    for (const auto& r : results) {
        const Summary h = summarize(r.runs[0], o.warmup), t = summarize(r.runs[1], o.warmup);
        std::vector<double> marchRatio;
        for (size_t k = size_t(o.warmup); k < r.runs[0].frames.size(); ++k) {
            const auto &a = r.runs[0].frames[k], &b = r.runs[1].frames[k];
            if (a.timed && b.timed && a.group[March] > 0)
                marchRatio.push_back((b.group[Mask] + b.group[March]) / a.group[March]);
        }
        std::printf("| %s | %.1f%% | %.1f | %.1f + %.1f | %.2f | %.1f | %.1f | %.2f |\n", r.scene.name.c_str(),
                    100 * t.maskedCoverage, h.group[March], t.group[Mask], t.group[March], median(marchRatio), h.ms,
                    t.ms, 1.0 / medianRatio(r.runs[0].frames, r.runs[1].frames, o.warmup));
    }
}

// The masked passes on exactly hybrid's pixels (every pixel masked): their per-pixel cost against the
// unmasked passes', same frame.
void printMaskEverything(const std::vector<SceneResult>& results, const Options& o) {
    std::printf("\n### Masked passes on every pixel against the unmasked ones (%s, %d frames after %d warm-up)\n\n",
                o.size.c_str(), o.frames, o.warmup);
    std::printf(
        "The temporal renderer masks every pixel and marches each whole, so each masked pass does the unmasked "
        "pass's work on the same pixels plus its stencil test (and the march's occlusion query); ms are means, "
        "ratios the medians over frames of masked / unmasked on the same frame.\n\n");
    std::printf("| scene | coverage | pass | unmasked ms | masked ms | masked / unmasked |\n");
    std::printf("|---|---:|---|---:|---:|---:|\n");
    const std::pair<const char*, const char*> pairs[] = {
        {"scatter_hybrid", "scatter_masked"}, {"shadow_volumes", "shadow_volumes"}, {"surface", "surface_masked"}};
    for (const auto& r : results) {
        const Summary t = summarize(r.runs[1], o.warmup);
        for (const auto& [plain, masked] : pairs) {
            std::vector<double> ratio;
            double a = 0, b = 0;
            int n = 0;
            for (size_t k = size_t(o.warmup); k < r.runs[0].frames.size() && k < r.runs[1].frames.size(); ++k) {
                const FrameStat &h = r.runs[0].frames[k], &m = r.runs[1].frames[k];
                const auto ph = h.passes.find(plain), pm = m.passes.find(masked);
                // Masked frames only (the temporal renderer's first frame is full).
                if (!h.timed || !m.timed || m.mode != render::TemporalMode::Masked || ph == h.passes.end() ||
                    pm == m.passes.end() || !(ph->second > 0))
                    continue;
                a += ph->second;
                b += pm->second;
                ++n;
                ratio.push_back(pm->second / ph->second);
            }
            if (n == 0) continue;
            std::printf("| %s | %.1f%% | `%s` | %.2f | %.2f | %.2f |\n", r.scene.name.c_str(), 100 * t.maskedCoverage,
                        masked, a / n, b / n, median(ratio));
        }
    }
}

int run(int argc, char** argv) {
    CLI::App app{
        "tavs-bench-temporal: hybrid vs temporal (refresh 0 and 3) on animated box-room scenes; prints markdown "
        "tables.\n"
        "Scenes: bunny, knot (393k triangles), fan, walker, ball, bigball (its shadow over 40% of the view), knotball "
        "(a static 393k-triangle knot, a small moving ball), default "
        "(static bunny + moving torus), "
        "slab:<half-width>; "
        "after a name, +lights<N> (N spot lights) and +dolly (a moving camera). "
        "Exit codes: 0 ok, 2 bad input, 1 runtime failure."};
    Options o;
    app.add_option("--size", o.size, "image size WxH (or N for NxN)")->capture_default_str();
    app.add_option("--frames", o.frames, "measured frames per configuration (after the warm-up)")
        ->capture_default_str();
    app.add_option("--warmup", o.warmup,
                   "frames rendered first and not timed (frame 0 is always a full frame; frame 1 is the first "
                   "masked frame, which compiles the masked pipelines on lavapipe)")
        ->capture_default_str();
    app.add_option("--fps", o.fps, "animation clock: frame k is at t = k / fps")->capture_default_str();
    app.add_option("--scenes", o.scenes, "comma-separated scene names")->capture_default_str();
    app.add_option("--steps", o.steps,
                   "marching steps (RendererSettings::steps: over the lit part of the ray; hybrid marches its share)")
        ->capture_default_str();
    app.add_option("--shadow-map", o.shadowMap, "shadow map size")->capture_default_str();
    app.add_option("--scale", o.scale,
                   "march scale of every configuration, hybrid included (reduced-resolution marching: 1, 2 or 4)")
        ->capture_default_str();
    app.add_option("--room", o.roomFile,
                   "the scene file whose Room, Bunny, light, camera and medium are used (default: bundled)");
    app.add_flag("--threshold-sweep", o.thresholdSweep,
                 "compare hybrid with a temporal renderer that always masks (for the maskThreshold measurement)");
    app.add_flag("--mask-everything", o.maskEverything,
                 "compare the unmasked passes with a temporal renderer whose mask marks every pixel (the masked "
                 "passes' per-pixel cost on the same pixels)");
    app.add_option("--differential", o.differential,
                   "temporal: correct masked pixels whose ray did not change cell by cell (on) or march them whole "
                   "(off)")
        ->capture_default_str();
    app.add_option("--delta-refresh", o.deltaRefresh,
                   "temporal with --differential on: cut the rows into N bands and march the next one whole per "
                   "correcting frame, "
                   "which bounds a pixel's run of corrections to N - 1; 0: never")
        ->capture_default_str();
    app.add_option("--keep-silhouettes", o.keepSilhouettes,
                   "every configuration: replay the static casters' silhouettes while the light holds still (on) or "
                   "extract every caster every frame (off)")
        ->capture_default_str();
    app.add_option("--bounds-proxies", o.boundsProxies,
                   "every configuration: bound the moving casters' shadow volumes by their mask proxies (on) or by "
                   "their own triangles (off)")
        ->capture_default_str();
    app.add_option("--cull-hidden-faces", o.cullHiddenFaces,
                   "every configuration: draw closed meshes seen from outside without their back faces in the surface "
                   "pass (on) or draw every face (off)")
        ->capture_default_str();
    app.add_flag("--verbose", o.verbose, "per-frame lines on stderr");
    app.add_flag("--pass-split", o.passSplit, "also print every pass's mean time per scene and configuration");
    if (const auto exitCode = tools::parseOrExit(app, argc, argv, "tavs-bench-temporal")) return *exitCode;
    if (o.size.find_first_of("xX") == std::string::npos) o.size += "x" + o.size;
    uint32_t w = 0, h = 0;
    tools::parseSize(o.size, w, h);
    if (o.frames < 1 || o.frames > 100000 || o.warmup < 1 || o.warmup > 1000)
        throwBadInput("--frames must be >= 1 and --warmup in 1..1000");
    if (!(o.fps > 0.0)) throwBadInput("--fps: must be > 0");
    tools::checkedMarchScale(o.scale, "--scale");
    o.corrects = tools::parseOnOff(o.differential, "--differential");
    o.keeps = tools::parseOnOff(o.keepSilhouettes, "--keep-silhouettes");
    o.proxies = tools::parseOnOff(o.boundsProxies, "--bounds-proxies");
    o.culls = tools::parseOnOff(o.cullHiddenFaces, "--cull-hidden-faces");
    if (o.roomFile.empty()) o.roomFile = tools::defaultScenePath();
    const auto names = split(o.scenes);
    if (names.empty()) throwBadInput("--scenes: empty list");
    for (const auto& n : names) makeBenchScene(n, o.roomFile);  // validate names before the long run

    std::vector<Config> configs = {{"hybrid", frame::ScatterMethod::Hybrid, 0, 0.5f}};
    if (o.thresholdSweep && o.maskEverything) throwBadInput("--threshold-sweep and --mask-everything: pick one");
    if (o.thresholdSweep) {
        configs.push_back({"temporal-always-masked", frame::ScatterMethod::Temporal, 0, 2.0f});
    } else if (o.maskEverything) {
        configs.push_back({"temporal-mask-everything", frame::ScatterMethod::Temporal, 0, 2.0f, true});
    } else {
        configs.push_back({"temporal", frame::ScatterMethod::Temporal, 0, render::TemporalSettings{}.maskThreshold});
        configs.push_back({"temporal-r3", frame::ScatterMethod::Temporal, 3, render::TemporalSettings{}.maskThreshold});
    }
    auto ctx = vk::Context::createHeadless();
    const char* threads = std::getenv("LP_NUM_THREADS");
    std::printf("tavs-bench-temporal on %s (%s), LP_NUM_THREADS=%s\n", ctx->info().deviceName.c_str(),
                ctx->info().driverInfo.c_str(), threads ? threads : "(unset)");
    std::fflush(stdout);
    std::vector<SceneResult> results;
    const auto t0 = std::chrono::steady_clock::now();
    for (const auto& n : names) {
        results.push_back(benchScene(*ctx, o, n, configs));
        std::fprintf(stderr, "tavs-bench-temporal: %s done (%.0f s)\n", n.c_str(),
                     std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count());
    }
    if (o.thresholdSweep)
        printSweep(results, o);
    else if (o.maskEverything)
        printMaskEverything(results, o);
    else
        printMain(results, o);
    if (o.passSplit) printPassSplit(results, o);
    if (ctx->validationErrorCount() > 0) {
        std::fprintf(stderr, "tavs-bench-temporal: error: %u Vulkan validation errors\n", ctx->validationErrorCount());
        return 1;
    }
    return 0;
}

}  // namespace
}  // namespace tavs::bench

int main(int argc, char** argv) {
    try {
        return tavs::bench::run(argc, argv);
    } catch (const std::exception& e) {
        return tavs::tools::reportError("tavs-bench-temporal", e);
    }
}
