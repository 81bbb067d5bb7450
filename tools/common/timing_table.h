// Collects per-pass GPU times over frames and prints them as a table (frames, mean, median, p95,
// min, max in ms, share of the frame). Shared by tavs-render and tavs-profile.
#pragma once
#include <cstdio>
#include <map>
#include <string>
#include <vector>

#include "vk/gpu_timer.h"

namespace tavs::tools {

struct PassStats {
    std::string name;
    size_t frames = 0;   // frames with a timing sample
    size_t skipped = 0;  // frames in which the pass did not run (absent from the plan, or untimed without one)
    double mean = 0, median = 0, p95 = 0, min = 0, max = 0, share = 0;
};

class TimingTable {
public:
    void add(const vk::FrameTimings& t, double cpuMs);
    // As add, with the frame's plan (names of the passes that ran): a pass counts as skipped in a frame
    // only if the plan does not list it, and passes that ran are listed in plan order.
    void add(const vk::FrameTimings& t, double cpuMs, const std::vector<std::string>& plan);
    size_t frames() const { return frames_; }
    std::vector<PassStats> stats() const;  // in first-seen order, plus a final "frame (GPU)" row
    void print(std::FILE* out) const;

private:
    std::vector<std::string> order_;
    std::map<std::string, std::vector<double>> samples_;
    std::map<std::string, size_t> ran_;  // frames whose plan listed the pass (or that timed it)
    std::vector<double> gpuFrame_, cpuFrame_;
    size_t frames_ = 0;
};

PassStats summarize(const std::string& name, std::vector<double> v);

}  // namespace tavs::tools
