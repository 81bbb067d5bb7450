// The measured frame loop shared by `tavs-profile` and `tavs-profile sweep`: renders frames
// k = 0..warmup+N-1 at t = k/fps with two frames in flight and records, for every measured frame, the
// per-pass GPU times, the passes the frame graph planned, and the CPU time spent on it.
#pragma once
#include <cstdint>
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "render/renderer.h"
#include "tools/profile/progress.h"
#include "vk/context.h"
#include "vk/gpu_timer.h"

namespace tavs::profile {

struct FrameRecord {
    uint64_t frame = 0;
    double time = 0.0;              // animation time t = k / fps
    std::vector<std::string> plan;  // passes that ran (the compiled plan), in execution order
    vk::FrameTimings gpu;           // their GPU times; gpu.passes is empty when timed == false
    bool timed = false;
    render::TemporalDecision temporal;   // the temporal method's decision (mode full for the other methods)
    std::optional<double> maskCoverage;  // masked frames: fraction of the pixels the mask marched again
    double recordMs = 0, submitMs = 0, waitMs = 0;
    double cpuMs() const { return recordMs + submitMs + waitMs; }
    // Wall-clock starts (ms since the run began) for the trace.
    double recordStartMs = 0, submitStartMs = 0, waitStartMs = 0;
};

struct RunConfig {
    render::RendererSettings settings;  // framesInFlight is forced to 2
    int frames = 10, warmup = 2;
    double fps = 30.0;
    std::vector<render::Aov> readback;  // read back on the compared frames only
    int readbackEvery = 0;              // 0: the last frame only; K: every Kth measured frame and the last
};

struct RunResult {
    std::vector<FrameRecord> frames;  // measured frames only (warm-up frames are rendered, not kept)
    int framesRequested = 0;
    bool interrupted = false;
    double wallMs = 0.0;
};

// Whether measured frame k (0-based frame number, counting warm-up) is one whose AOVs are read back.
bool isComparedFrame(const RunConfig& c, uint64_t k);

// Receives each read-back AOV after its frame's fence (linear RGBA float, row 0 at the top).
using ImageSink = std::function<void(uint64_t frame, render::Aov aov, std::vector<float>&& rgba)>;

// Runs the loop; stops early (interrupted = true) after the current frame when Ctrl-C is pressed.
RunResult runFrames(const vk::Context& ctx, const scene::Scene& scene, const RunConfig& config, const ImageSink& sink,
                    Progress* progress);

std::vector<std::string> planNames(const graph::CompiledPlan& plan);

}  // namespace tavs::profile
