#include "tools/profile/outputs.h"

#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <map>

#include "io/image_io.h"
#include "tools/common/cli_options.h"
#include "tools/profile/stages.h"

#ifndef TAVS_VERSION
#define TAVS_VERSION "unknown"
#endif

namespace tavs::profile {
namespace {

using nlohmann::json;

json rgb(const glm::vec3& v) { return json::array({v.x, v.y, v.z}); }

json statsJson(const tools::PassStats& s) {
    return {{"frames", s.frames}, {"skipped_frames", s.skipped},
            {"mean_ms", s.mean},  {"median_ms", s.median},
            {"p95_ms", s.p95},    {"min_ms", s.min},
            {"max_ms", s.max},    {"share", s.share}};
}

std::string fmt(double v) {
    char buf[32];
    std::snprintf(buf, sizeof buf, "%.6f", v);
    return buf;
}

// Pass names are ours (identifiers), but quote defensively so the CSV stays parseable.
std::string csvField(const std::string& s) {
    if (s.find_first_of(",\"\n") == std::string::npos) return s;
    std::string out = "\"";
    for (char c : s) out += c == '"' ? std::string("\"\"") : std::string(1, c);
    return out + "\"";
}

}  // namespace

json deviceJson(const vk::DeviceInfo& d) {
    return {{"name", d.deviceName},
            {"driver_name", d.driverName},
            {"driver_info", d.driverInfo},
            {"api_version", std::to_string(VK_API_VERSION_MAJOR(d.apiVersion)) + "." +
                                std::to_string(VK_API_VERSION_MINOR(d.apiVersion)) + "." +
                                std::to_string(VK_API_VERSION_PATCH(d.apiVersion))},
            {"timestamp_period_ns", d.timestampPeriod},
            {"timestamp_valid_bits", d.timestampValidBits}};
}

json imageSettingsJson(const RunInfo& info) {
    const auto& s = info.settings;
    json j = {{"method", info.method},
              {"steps", s.steps},
              {"width", s.width},
              {"height", s.height},
              {"shadow_map", s.shadow.size},
              {"bias", s.shadow.biasConstant},
              {"slope_bias", s.shadow.biasSlope},
              {"pcf", s.surface.pcfRadius},
              {"ambient", s.surface.ambient.x},
              {"sigma_a", rgb(info.medium.sigmaA)},
              {"sigma_s", rgb(info.medium.sigmaS)},
              {"g", info.medium.g}};
    j["refresh"] = info.refresh ? json(*info.refresh) : json(nullptr);
    if (s.marchScale > 1) j["march_scale"] = s.marchScale;  // absent at 1: the keys of scale-1 runs stay as they were
    return j;
}

std::string framesCsv(const RunResult& run) {
    std::string out = "frame,stage,pass,begin_ms,end_ms,ms\n";
    for (const auto& f : run.frames)
        for (const auto& p : f.gpu.passes)
            out += std::to_string(f.frame) + "," + stageName(p.stage) + "," + csvField(p.name) + "," + fmt(p.beginMs) +
                   "," + fmt(p.endMs) + "," + fmt(p.ms()) + "\n";
    return out;
}

json summaryJson(const RunInfo& info, const RunResult& run, const Summary& summary) {
    json j;
    j["tool"] = "tavs-profile";
    j["version"] = TAVS_VERSION;
    j["device"] = deviceJson(*info.device);
    j["settings"] = imageSettingsJson(info);
    j["settings"]["frames"] = info.frames;
    j["settings"]["warmup"] = info.warmup;
    j["settings"]["fps"] = info.fps;
    j["settings"]["frames_in_flight"] = 2;
    j["scene"] = {{"path", info.scenePath}, {"fnv1a64", info.scene.hex}, {"bytes", info.scene.bytes}};
    j["frames_requested"] = run.framesRequested;
    j["frames_measured"] = run.frames.size();
    j["interrupted"] = run.interrupted;
    j["wall_ms"] = run.wallMs;
    std::map<std::string, std::string> stageOf;  // pass name -> the stage it declared
    for (const auto& f : run.frames)
        for (const auto& p : f.gpu.passes) stageOf.emplace(p.name, stageName(p.stage));
    json passes = json::array();
    for (const auto& s : summary.passes) {
        json p = statsJson(s);
        p["name"] = s.name;
        if (auto it = stageOf.find(s.name); it != stageOf.end()) p["stage"] = it->second;
        if (s.name == "frame (GPU)")
            j["gpu_frame"] = p;
        else if (s.name == "frame (CPU)")
            j["cpu_frame"] = p;
        else
            passes.push_back(p);
    }
    j["passes"] = passes;
    json stages = json::array();
    for (const auto& s : summary.stages.stages) {
        json st = statsJson(s);
        st["name"] = s.name;
        stages.push_back(st);
    }
    j["stages"] = stages;
    if (summary.stages.temporal) {
        const auto& d = summary.stages.decisions;
        json t = {{"frames", d.frames}, {"modes", d.modes}, {"reasons", d.reasons}};
        t["mask_coverage"] = statsJson(d.coverage);
        j["temporal"] = t;
    }
    const auto& a = summary.attribution;
    j["attribution"] = {
        {"timed_frames", a.frames},          {"untimed_frames", a.untimedFrames}, {"pass_sum_ms", statsJson(a.passSum)},
        {"gpu_gap_ms", statsJson(a.gpuGap)}, {"cpu_gap_ms", statsJson(a.cpuGap)}, {"coverage", a.coverage},
        {"passes_overlap", a.overlap}};
    json frames = json::array();
    for (const auto& f : run.frames) {
        double sum = 0.0;
        for (const auto& p : f.gpu.passes) sum += p.ms();
        json skipped = json::array();
        for (const auto& s : summary.passes)
            if (s.name.rfind("frame (", 0) != 0 && std::find(f.plan.begin(), f.plan.end(), s.name) == f.plan.end())
                skipped.push_back(s.name);
        json stageMs = json::object();
        const StageTimes st = stageTimes(f.gpu);
        for (uint8_t i = 0; i < kFrameStageCount; ++i)
            if (st.ran[i]) stageMs[stageName(i)] = st.ms[i];
        json temporal = {{"mode", render::temporalModeName(f.temporal.mode)}, {"reason", f.temporal.reason}};
        temporal["mask_coverage"] = f.maskCoverage ? json(*f.maskCoverage) : json(nullptr);
        frames.push_back({{"frame", f.frame},
                          {"time", f.time},
                          {"timed", f.timed},
                          {"gpu_ms", f.gpu.gpuMs},
                          {"pass_sum_ms", sum},
                          {"cpu_ms", f.cpuMs()},
                          {"record_ms", f.recordMs},
                          {"submit_ms", f.submitMs},
                          {"wait_ms", f.waitMs},
                          {"plan", f.plan},
                          {"stages", stageMs},
                          {"temporal", temporal},
                          {"skipped", skipped}});
    }
    j["frames"] = frames;
    return j;
}

json traceJson(const RunInfo& info, const RunResult& run) {
    // Chrome trace events, microseconds. GPU and CPU clocks are not calibrated against each other:
    // each GPU frame is placed at its submission on the CPU clock (it cannot start earlier; with our
    // submit-after-previous-completes loop it starts about then) and never before the previous one ends.
    constexpr int kGpuPid = 1, kCpuPid = 2, kGpuFrameTid = 1, kCpuTid = 1;
    json ev = json::array();
    auto meta = [&](const char* what, int pid, int tid, const std::string& name) {
        json m = {{"ph", "M"}, {"name", what}, {"pid", pid}, {"args", {{"name", name}}}};
        if (tid >= 0) m["tid"] = tid;
        ev.push_back(m);
    };
    meta("process_name", kGpuPid, -1, "GPU: " + info.device->deviceName);
    meta("process_name", kCpuPid, -1, "CPU: tavs-profile");
    meta("thread_name", kGpuPid, kGpuFrameTid, "GPU frames");
    meta("thread_name", kCpuPid, kCpuTid, "record / submit / wait");
    auto complete = [&](const std::string& name, const char* cat, int pid, int tid, double startMs, double durMs,
                        json args) {
        ev.push_back({{"ph", "X"},
                      {"name", name},
                      {"cat", cat},
                      {"pid", pid},
                      {"tid", tid},
                      {"ts", startMs * 1000.0},
                      {"dur", std::max(0.0, durMs) * 1000.0},
                      {"args", std::move(args)}});
    };
    // GPU pass lanes: each run of consecutive passes of one stage is a "stage" event with its passes
    // nested inside it (category = the stage); a run overlapping the previous one goes one lane down.
    std::vector<double> laneEnd;
    double gpuCursor = 0.0;
    for (const auto& f : run.frames) {
        const std::string fn = "frame " + std::to_string(f.frame);
        complete(fn + " record", "cpu", kCpuPid, kCpuTid, f.recordStartMs, f.recordMs, {{"frame", f.frame}});
        complete(fn + " submit", "cpu", kCpuPid, kCpuTid, f.submitStartMs, f.submitMs, {{"frame", f.frame}});
        complete(fn + " wait", "cpu", kCpuPid, kCpuTid, f.waitStartMs, f.waitMs,
                 {{"frame", f.frame}, {"cpu_ms", f.cpuMs()}});
        if (!f.timed) continue;
        const double base = std::max(f.submitStartMs + f.submitMs, gpuCursor);
        complete(fn, "gpu", kGpuPid, kGpuFrameTid, base, f.gpu.gpuMs, {{"frame", f.frame}, {"gpu_ms", f.gpu.gpuMs}});
        const auto& passes = f.gpu.passes;
        for (size_t first = 0; first < passes.size();) {
            size_t last = first;
            double end = passes[first].endMs;
            while (last + 1 < passes.size() && passes[last + 1].stage == passes[first].stage)
                end = std::max(end, passes[++last].endMs);
            const std::string stage = stageName(passes[first].stage);
            const double b = base + passes[first].beginMs;
            size_t lane = 0;
            while (lane < laneEnd.size() && laneEnd[lane] > b + kAttributionEpsilonMs) ++lane;
            if (lane == laneEnd.size()) {
                laneEnd.push_back(0.0);
                meta("thread_name", kGpuPid, int(2 + lane),
                     lane == 0 ? "GPU stages and passes"
                               : "GPU stages and passes (overlap " + std::to_string(lane) + ")");
            }
            laneEnd[lane] = base + end;
            complete(stage, "stage", kGpuPid, int(2 + lane), b, end - passes[first].beginMs,
                     {{"frame", f.frame}, {"ms", end - passes[first].beginMs}});
            for (size_t i = first; i <= last; ++i)
                complete(passes[i].name, stage.c_str(), kGpuPid, int(2 + lane), base + passes[i].beginMs,
                         passes[i].ms(), {{"frame", f.frame}, {"ms", passes[i].ms()}});
            first = last + 1;
        }
        gpuCursor = base + f.gpu.gpuMs;
    }
    return {{"traceEvents", ev},
            {"displayTimeUnit", "ms"},
            {"otherData", {{"device", info.device->deviceName}, {"scene", info.scenePath}}}};
}

void writeJsonAtomic(const std::string& path, const nlohmann::json& j) { io::writeTextAtomic(path, j.dump(2) + "\n"); }

}  // namespace tavs::profile
