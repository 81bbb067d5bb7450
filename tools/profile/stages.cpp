#include "tools/profile/stages.h"

namespace tavs::profile {

std::string stageName(uint8_t id) {
    const auto s = frameStageFromId(id);
    return s ? std::string(frameStageName(*s)) : std::string("unstaged");
}

StageTimes stageTimes(const vk::FrameTimings& t) {
    StageTimes out;
    for (const auto& p : t.passes) {
        if (const auto s = frameStageFromId(p.stage)) {
            out.ms[stageId(*s)] += p.ms();
            out.ran[stageId(*s)] = true;
        } else {
            out.unstagedMs += p.ms();
        }
    }
    return out;
}

StageSummary summarizeStages(const RunResult& run, bool temporalMethod) {
    StageSummary out;
    std::array<std::vector<double>, kFrameStageCount> samples;
    std::array<size_t, kFrameStageCount> ran{};
    std::vector<double> gpuFrame, coverage;
    for (const auto& f : run.frames) {
        if (!f.timed) continue;
        const StageTimes st = stageTimes(f.gpu);
        for (uint8_t i = 0; i < kFrameStageCount; ++i) {
            samples[i].push_back(st.ms[i]);
            ran[i] += st.ran[i];
        }
        gpuFrame.push_back(f.gpu.gpuMs);
    }
    const double frameMean = tools::summarize("", gpuFrame).mean;
    for (uint8_t i = 0; i < kFrameStageCount; ++i) {
        if (ran[i] == 0) continue;
        tools::PassStats s = tools::summarize(stageName(i), samples[i]);
        s.frames = ran[i];
        s.skipped = samples[i].size() - ran[i];
        s.share = frameMean > 0 ? s.mean / frameMean : 0.0;
        out.stages.push_back(s);
    }
    out.temporal = temporalMethod;
    if (!temporalMethod) return out;
    auto& d = out.decisions;
    for (const auto& f : run.frames) {
        const std::string mode = render::temporalModeName(f.temporal.mode);
        ++d.frames;
        ++d.modes[mode];
        ++d.reasons[mode][f.temporal.reason];
        if (f.maskCoverage) coverage.push_back(*f.maskCoverage);
    }
    d.coverage = tools::summarize("mask coverage", coverage);
    return out;
}

void printStageSummary(std::FILE* out, const StageSummary& s) {
    std::fprintf(out, "%-24s %7s %9s %9s %9s %7s\n", "stage", "frames", "mean ms", "median", "p95", "share");
    for (const auto& st : s.stages)
        std::fprintf(out, "%-24s %7zu %9.3f %9.3f %9.3f %6.1f%%\n", st.name.c_str(), st.frames, st.mean, st.median,
                     st.p95, 100.0 * st.share);
    if (!s.temporal) return;
    const auto& d = s.decisions;
    std::fprintf(out, "temporal: %zu frame(s):", d.frames);
    const char* sep = " ";
    for (const char* mode : {"full", "masked", "reused"}) {
        const auto it = d.modes.find(mode);
        std::fprintf(out, "%s%s %zu", sep, mode, it == d.modes.end() ? size_t(0) : it->second);
        sep = ", ";
        const auto r = d.reasons.find(mode);
        if (r == d.reasons.end()) continue;
        std::fprintf(out, " (");
        const char* rs = "";
        for (const auto& [reason, n] : r->second) {
            std::fprintf(out, "%s%s %zu", rs, reason.c_str(), n);
            rs = ", ";
        }
        std::fprintf(out, ")");
    }
    std::fprintf(out, "\n");
    if (d.coverage.frames)
        std::fprintf(
            out,
            "          mask coverage %.1f%% mean, %.1f%% median, %.1f%% min, %.1f%% max over %zu masked frame(s)\n",
            100.0 * d.coverage.mean, 100.0 * d.coverage.median, 100.0 * d.coverage.min, 100.0 * d.coverage.max,
            d.coverage.frames);
    else
        std::fprintf(out, "          mask coverage: no masked frame measured\n");
}

}  // namespace tavs::profile
