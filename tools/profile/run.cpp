#include "tools/profile/run.h"

#include <chrono>
#include <optional>

#include "core/error.h"
#include "tools/profile/signal.h"
#include "vk/command_runner.h"

namespace tavs::profile {
namespace {

using Clock = std::chrono::steady_clock;

double msBetween(Clock::time_point a, Clock::time_point b) {
    return std::chrono::duration<double, std::milli>(b - a).count();
}

}  // namespace

std::vector<std::string> planNames(const graph::CompiledPlan& plan) {
    std::vector<std::string> out;
    out.reserve(plan.passes.size());
    for (const auto& p : plan.passes) out.push_back(p.name);
    return out;
}

bool isComparedFrame(const RunConfig& c, uint64_t k) {
    if (c.readback.empty() || k < uint64_t(c.warmup)) return false;
    const uint64_t last = uint64_t(c.warmup + c.frames - 1);
    if (k == last) return true;
    return c.readbackEvery > 0 && (k - uint64_t(c.warmup) + 1) % uint64_t(c.readbackEvery) == 0;
}

RunResult runFrames(const vk::Context& ctx, const scene::Scene& scene, const RunConfig& config, const ImageSink& sink,
                    Progress* progress) {
    render::RendererSettings settings = config.settings;
    settings.framesInFlight = 2;
    render::Renderer renderer(ctx, settings);
    renderer.setScene(scene);
    vk::CommandRunner runner(ctx, settings.framesInFlight);

    RunResult result;
    const int total = config.warmup + config.frames;
    result.framesRequested = config.frames;
    const auto start = Clock::now();
    std::optional<FrameRecord> inFlight;
    bool inFlightCompared = false;
    size_t done = 0;

    // Frame k-1 has finished: take its timings and images. Renderer::lastTimings() keeps only the newest
    // completed frame, which is why frame k is submitted only after this (see the loop).
    auto harvest = [&](FrameRecord rec, bool compared) {
        if (auto t = renderer.lastTimings(); t && t->frame == rec.frame) {
            rec.gpu = *t;
            rec.timed = true;
        }
        if (rec.temporal.mode == render::TemporalMode::Masked) rec.maskCoverage = renderer.maskCoverageOf(rec.frame);
        if (compared && sink)
            for (auto a : config.readback) sink(rec.frame, a, renderer.readAov(a, rec.frame));
        if (rec.frame >= uint64_t(config.warmup)) result.frames.push_back(std::move(rec));
        if (progress) progress->update(++done, size_t(total));
    };

    for (int k = 0; k < total; ++k) {
        if (interruptRequested()) {
            result.interrupted = true;
            break;
        }
        FrameRecord rec;
        rec.frame = uint64_t(k);
        rec.time = double(k) / config.fps;
        render::FrameRequest req;
        req.time = rec.time;
        const bool compared = isComparedFrame(config, rec.frame);
        if (compared) req.readback = config.readback;

        // Frames in flight: frame k is recorded (into its own uniform, readback and query slots) while
        // frame k-1 executes. It is submitted only once k-1 has completed and been read, so that no two
        // frames can complete between two reads of the newest-only timing result.
        auto t0 = Clock::now();
        VkCommandBuffer cmd = runner.begin(rec.frame);  // frame k-2's fence: already waited for
        rec.recordStartMs = msBetween(start, t0);
        renderer.record(cmd, rec.frame, req);
        rec.plan = planNames(renderer.lastPlan());
        rec.temporal = renderer.lastTemporal();
        auto t1 = Clock::now();
        rec.recordMs = msBetween(t0, t1);
        if (inFlight) {
            inFlight->waitStartMs = msBetween(start, t1);
            runner.waitIdle();  // only frame k-1 is submitted
            inFlight->waitMs = msBetween(t1, Clock::now());
            harvest(std::move(*inFlight), inFlightCompared);
            inFlight.reset();
        }
        auto t2 = Clock::now();
        rec.submitStartMs = msBetween(start, t2);
        runner.submit();
        rec.submitMs = msBetween(t2, Clock::now());
        inFlight = std::move(rec);
        inFlightCompared = compared;
    }
    if (inFlight) {
        auto t = Clock::now();
        inFlight->waitStartMs = msBetween(start, t);
        runner.waitIdle();
        inFlight->waitMs = msBetween(t, Clock::now());
        harvest(std::move(*inFlight), inFlightCompared);
    }
    if (progress) progress->finish();
    result.wallMs = msBetween(start, Clock::now());
    return result;
}

}  // namespace tavs::profile
