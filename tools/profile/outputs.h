// tavs-profile's files: the per-frame CSV, the JSON summary and the Chrome trace-event JSON. Each is
// built in memory and written atomically (temp + rename), so an interrupted run leaves complete files.
#pragma once
#include <optional>
#include <string>

#include <nlohmann/json.hpp>

#include "render/renderer.h"
#include "tools/profile/hash.h"
#include "tools/profile/run.h"
#include "tools/profile/stats.h"
#include "vk/context.h"

namespace tavs::profile {

struct RunInfo {
    const vk::DeviceInfo* device = nullptr;
    std::string scenePath;
    FileDigest scene;
    std::string method;
    std::optional<uint32_t> refresh;
    render::RendererSettings settings;
    scene::Medium medium;  // after the command-line overrides
    int frames = 0, warmup = 0;
    double fps = 30.0;
};

// Everything that changes the rendered image (not frames, warm-up or fps: those change which frames).
nlohmann::json imageSettingsJson(const RunInfo& info);
nlohmann::json deviceJson(const vk::DeviceInfo& d);

std::string framesCsv(const RunResult& run);  // frame,stage,pass,begin_ms,end_ms,ms
nlohmann::json summaryJson(const RunInfo& info, const RunResult& run, const Summary& summary);
nlohmann::json traceJson(const RunInfo& info, const RunResult& run);

void writeJsonAtomic(const std::string& path, const nlohmann::json& j);

}  // namespace tavs::profile
