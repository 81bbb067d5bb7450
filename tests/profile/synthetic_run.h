// Made-up profile frames for the tests of the stage summary and the frame plot (no device needed).
#pragma once
#include <optional>
#include <string>
#include <vector>

#include "core/frame_stage.h"
#include "tools/profile/run.h"

namespace tavs::test {

struct SyntheticPass {
    const char* name;
    FrameStage stage;
    double ms;
};

// A timed frame whose passes run back to back from 0; its GPU frame ends with the last one.
inline profile::FrameRecord syntheticFrame(uint64_t k, const std::vector<SyntheticPass>& passes,
                                           render::TemporalMode mode, const std::string& reason,
                                           std::optional<double> coverage) {
    profile::FrameRecord f;
    f.frame = k;
    f.timed = true;
    f.gpu.frame = k;
    for (const auto& p : passes) {
        f.gpu.passes.push_back({p.name, stageId(p.stage), f.gpu.gpuMs, f.gpu.gpuMs + p.ms});
        f.gpu.gpuMs += p.ms;
    }
    f.temporal = {mode, reason};
    f.maskCoverage = coverage;
    return f;
}

// Frame k of a temporal run that cycles full, masked, reused: about the default scene's proportions.
inline profile::FrameRecord cyclingTemporalFrame(uint64_t k) {
    using S = FrameStage;
    using M = render::TemporalMode;
    struct Row {
        const char* name;
        FrameStage stage;
        double fullMs, maskedMs;  // 0: not in that frame
    };
    static const Row rows[] = {{"shadow_map", S::Shadow, 5, 5},      {"motion_mask", S::Mask, 0, 2},
                               {"surface", S::Surface, 3, 0},        {"surface_masked", S::Surface, 0, 2},
                               {"shadow_volumes", S::Volumes, 4, 0}, {"scatter_hybrid", S::March, 68, 0},
                               {"scatter_masked", S::March, 0, 21},  {"combine", S::Combine, 1, 1}};
    if (k % 3 == 2) return syntheticFrame(k, {{"combine", S::Combine, 1}}, M::Reused, "nothing moved", std::nullopt);
    const bool masked = k % 3 == 1;
    std::vector<SyntheticPass> passes;
    for (const Row& r : rows)
        if (const double ms = masked ? r.maskedMs : r.fullMs; ms > 0) passes.push_back({r.name, r.stage, ms});
    if (!masked) return syntheticFrame(k, passes, M::Full, "no history", std::nullopt);
    return syntheticFrame(k, passes, M::Masked, "moving objects", 0.2 + 0.01 * double(k));
}

}  // namespace tavs::test
