// Per-pass statistics of a profile run and the check of its own attribution: how much of the GPU frame
// (first begin to last end) the timed passes account for, and how much CPU time lies outside it.
#pragma once
#include <cstdio>
#include <string>
#include <vector>

#include "tools/common/timing_table.h"
#include "tools/profile/run.h"
#include "tools/profile/stages.h"

namespace tavs::profile {

struct Attribution {
    size_t frames = 0;         // timed frames
    tools::PassStats passSum;  // per frame: sum of the pass times
    tools::PassStats gpuGap;   // per frame: GPU frame - sum of passes (idle, barriers between passes)
    tools::PassStats cpuGap;   // per frame: CPU frame - GPU frame (recording, submission, driver, waking up)
    double coverage = 0.0;     // mean over frames of sum / GPU frame
    bool overlap = false;      // some frame's passes sum to more than its GPU frame (they ran concurrently)
    size_t untimedFrames = 0;  // measured frames whose timestamps never arrived
};

struct Summary {
    std::vector<tools::PassStats> passes;  // per pass in first-run order, then "frame (GPU)", "frame (CPU)"
    Attribution attribution;
    StageSummary stages;
    size_t frames = 0;  // timed frames the statistics cover
};

// Tolerance for "the passes fit inside the GPU frame": timestamp rounding only.
constexpr double kAttributionEpsilonMs = 1e-6;

// temporalMethod: also summarise the temporal decisions and the mask coverage.
Summary summarize(const RunResult& run, bool temporalMethod = false);
void printSummary(std::FILE* out, const Summary& s, const RunResult& run);
double median(std::vector<double> v);

}  // namespace tavs::profile
