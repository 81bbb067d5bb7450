// tavs-profile sweep: the configuration grid, one measured point per configuration, the Pareto front
// and the sweep CSV.
#pragma once
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "tools/profile/metrics.h"
#include "tools/profile/plot.h"
#include "vk/gpu_timer.h"

namespace tavs::profile {

struct SweepConfig {
    std::string method;
    std::string march = "plain";  // plain | minmax
    uint32_t steps = 64;
    std::optional<uint32_t> refresh;  // temporal only
    uint32_t width = 0, height = 0;
    uint32_t scale = 1;  // reduced-resolution marching
};

struct SweepPoint {
    SweepConfig config;
    size_t frames = 0;
    double medianGpuMs = 0.0;  // GPU frame without the read-back passes (they only serve the measurement)
    double medianCpuMs = 0.0;
    ErrorMetrics error;
    bool pareto = false;
};

// method x march x scale x steps x refresh x size; refresh applies to temporal only (other methods get one
// point).
std::vector<SweepConfig> buildGrid(const std::vector<std::string>& methods, const std::vector<uint32_t>& steps,
                                   const std::vector<uint32_t>& refreshes,
                                   const std::vector<std::pair<uint32_t, uint32_t>>& sizes,
                                   const std::vector<std::string>& marches = {"plain"},
                                   const std::vector<uint32_t>& scales = {1});
// Marks points no other point of the same size beats in both time and error.
void markPareto(std::vector<SweepPoint>& points);
double renderMs(const vk::FrameTimings& t);
std::string sweepCsv(const std::vector<SweepPoint>& points);
std::string seriesLabel(const SweepConfig& c, bool withSize);
PlotData sweepPlot(const std::vector<SweepPoint>& points, const std::string& title);

}  // namespace tavs::profile
