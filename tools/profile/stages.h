// Per-stage view of a profile run: every frame's pass times summed by the stage each pass declared
// (core/frame_stage.h), statistics per stage over the timed frames, and for the temporal method the
// decision counts (with their reasons) and the mask coverage.
#pragma once
#include <array>
#include <cstdio>
#include <map>
#include <string>
#include <vector>

#include "core/frame_stage.h"
#include "tools/common/timing_table.h"
#include "tools/profile/run.h"

namespace tavs::profile {

// "upload", "shadow", ...; "unstaged" for an id that names no stage.
std::string stageName(uint8_t id);

// One frame's GPU time per stage (0 where no pass of the stage ran), and whether each stage ran.
struct StageTimes {
    std::array<double, kFrameStageCount> ms{};
    std::array<bool, kFrameStageCount> ran{};
    double unstagedMs = 0.0;  // passes whose id names no stage (the graph refuses them: always 0)
};
StageTimes stageTimes(const vk::FrameTimings& t);

struct TemporalSummary {
    size_t frames = 0;                                             // frames recorded with the temporal method
    std::map<std::string, size_t> modes;                           // "full" / "masked" / "reused" -> frames
    std::map<std::string, std::map<std::string, size_t>> reasons;  // mode -> reason -> frames
    tools::PassStats coverage;                                     // over masked frames whose coverage arrived
};

struct StageSummary {
    // Per stage that ran in some timed frame, in FrameStage order: mean / median / p95 of its per-frame time
    // over all timed frames (0 in frames without it), `frames` = frames it ran in, share = mean / mean
    // GPU frame.
    std::vector<tools::PassStats> stages;
    bool temporal = false;
    TemporalSummary decisions;
};

StageSummary summarizeStages(const RunResult& run, bool temporalMethod);
void printStageSummary(std::FILE* out, const StageSummary& s);

}  // namespace tavs::profile
