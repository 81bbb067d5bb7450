#include "tools/profile/stats.h"

#include <algorithm>

namespace tavs::profile {

double median(std::vector<double> v) { return tools::summarize("", std::move(v)).median; }

Summary summarize(const RunResult& run, bool temporalMethod) {
    Summary s;
    tools::TimingTable table;
    std::vector<double> sums, gpuGaps, cpuGaps, coverage;
    for (const auto& f : run.frames) {
        if (!f.timed) {
            ++s.attribution.untimedFrames;
            continue;
        }
        table.add(f.gpu, f.cpuMs(), f.plan);
        double sum = 0.0;
        for (const auto& p : f.gpu.passes) sum += p.ms();
        sums.push_back(sum);
        gpuGaps.push_back(f.gpu.gpuMs - sum);
        cpuGaps.push_back(f.cpuMs() - f.gpu.gpuMs);
        coverage.push_back(f.gpu.gpuMs > 0 ? sum / f.gpu.gpuMs : 1.0);
        if (sum > f.gpu.gpuMs + kAttributionEpsilonMs) s.attribution.overlap = true;
    }
    s.frames = table.frames();
    s.passes = table.stats();
    auto& a = s.attribution;
    a.frames = sums.size();
    a.passSum = tools::summarize("pass sum", sums);
    a.gpuGap = tools::summarize("GPU frame - pass sum", gpuGaps);
    a.cpuGap = tools::summarize("CPU frame - GPU frame", cpuGaps);
    a.coverage = tools::summarize("coverage", coverage).mean;
    s.stages = summarizeStages(run, temporalMethod);
    return s;
}

void printSummary(std::FILE* out, const Summary& s, const RunResult& run) {
    tools::TimingTable table;
    for (const auto& f : run.frames)
        if (f.timed) table.add(f.gpu, f.cpuMs(), f.plan);
    table.print(out);
    const auto& a = s.attribution;
    if (a.frames == 0) {
        std::fprintf(out, "attribution: no timed frames\n");
        return;
    }
    std::fprintf(
        out, "attribution: passes sum to %.3f ms of a %.3f ms GPU frame (%.1f%%); gap %.3f ms mean, %.3f ms max%s\n",
        a.passSum.mean, a.passSum.mean + a.gpuGap.mean, 100.0 * a.coverage, a.gpuGap.mean, a.gpuGap.max,
        a.overlap ? " (passes overlapped in some frames)" : "");
    std::fprintf(
        out, "             CPU frame exceeds the GPU frame by %.3f ms mean (%.3f ms max): record + submit + wake-up\n",
        a.cpuGap.mean, a.cpuGap.max);
    if (a.untimedFrames)
        std::fprintf(out, "             %zu frame(s) had no timestamps and are left out\n", a.untimedFrames);
    printStageSummary(out, s.stages);
}

}  // namespace tavs::profile
