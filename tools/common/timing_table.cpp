#include "tools/common/timing_table.h"

#include <algorithm>
#include <cmath>
#include <numeric>

namespace tavs::tools {

PassStats summarize(const std::string& name, std::vector<double> v) {
    PassStats s;
    s.name = name;
    s.frames = v.size();
    if (v.empty()) return s;
    std::sort(v.begin(), v.end());
    s.mean = std::accumulate(v.begin(), v.end(), 0.0) / double(v.size());
    s.median = v.size() % 2 ? v[v.size() / 2] : 0.5 * (v[v.size() / 2 - 1] + v[v.size() / 2]);
    s.p95 = v[std::min(v.size() - 1, size_t(std::ceil(0.95 * double(v.size()))) - 1)];
    s.min = v.front();
    s.max = v.back();
    return s;
}

void TimingTable::add(const vk::FrameTimings& t, double cpuMs) {
    std::vector<std::string> plan;
    for (const auto& p : t.passes) plan.push_back(p.name);
    add(t, cpuMs, plan);
}

void TimingTable::add(const vk::FrameTimings& t, double cpuMs, const std::vector<std::string>& plan) {
    ++frames_;
    for (const auto& name : plan) {
        if (!ran_.count(name)) order_.push_back(name);
        ++ran_[name];
    }
    for (const auto& p : t.passes) {
        if (!ran_.count(p.name)) {  // timed but not in the plan: still report it
            order_.push_back(p.name);
            ran_[p.name] = 1;
        }
        samples_[p.name].push_back(p.ms());
    }
    gpuFrame_.push_back(t.gpuMs);
    cpuFrame_.push_back(cpuMs);
}

std::vector<PassStats> TimingTable::stats() const {
    std::vector<PassStats> out;
    PassStats frame = summarize("frame (GPU)", gpuFrame_);
    for (const auto& name : order_) {
        auto it = samples_.find(name);
        PassStats s = summarize(name, it == samples_.end() ? std::vector<double>{} : it->second);
        s.skipped = frames_ - std::min(frames_, ran_.at(name));
        s.share = frame.mean > 0 ? s.mean * double(s.frames) / double(frames_) / frame.mean : 0.0;
        out.push_back(s);
    }
    frame.share = 1.0;
    out.push_back(frame);
    PassStats cpu = summarize("frame (CPU)", cpuFrame_);
    out.push_back(cpu);
    return out;
}

void TimingTable::print(std::FILE* out) const {
    std::fprintf(out, "%-24s %7s %9s %9s %9s %9s %9s %7s\n", "pass", "frames", "mean ms", "median", "p95", "min", "max",
                 "share");
    for (const auto& s : stats()) {
        std::string mark = s.skipped ? " (skipped in " + std::to_string(s.skipped) + ")" : "";
        if (s.name == "frame (CPU)")
            std::fprintf(out, "%-24s %7zu %9.3f %9.3f %9.3f %9.3f %9.3f %7s\n", s.name.c_str(), s.frames, s.mean,
                         s.median, s.p95, s.min, s.max, "");
        else
            std::fprintf(out, "%-24s %7zu %9.3f %9.3f %9.3f %9.3f %9.3f %6.1f%%%s\n", s.name.c_str(), s.frames, s.mean,
                         s.median, s.p95, s.min, s.max, 100.0 * s.share, mark.c_str());
    }
}

}  // namespace tavs::tools
