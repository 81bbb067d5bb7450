// The temporal method's frame-to-frame decisions (Lin et al. 2013, Sec. 3, and what we add): recompute
// everything when the history cannot be trusted, reuse everything when nothing moved, skip the mask and
// march everything when the mask would cover too much, and otherwise march only the masked pixels.
// Pure logic, unit-tested without a device.
#pragma once
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include <glm/glm.hpp>

#include "frame/settings.h"
#include "frame/frame_setup.h"

namespace tavs::render {

// Everything besides moving objects that the scatter image depends on. Any change invalidates the history.
struct HistoryKey {
    frame::CameraState camera;
    std::vector<frame::LightState> lights;  // every light, in order
    glm::vec3 sigmaA{0.0f}, sigmaS{0.0f};
    float g = 0.0f;
    uint32_t steps = 0;
    frame::ShadowMapSettings shadow;
    uint32_t width = 0, height = 0;
    std::vector<uint32_t> cameraVolumeCounts;  // per light
    friend bool operator==(const HistoryKey&, const HistoryKey&) = default;
};

struct TemporalSettings {
    uint32_t refresh = 0;  // recompute everything every N frames (the paper's N = 3); 0 = never
    // Mask coverage (fraction of the screen) above which masking is skipped. Measured (docs/temporal.md):
    // masked marching costs 0.16 of full marching at 8% coverage, 0.6 at 27%, 0.92 at 60%, 0.99 at 75%.
    float maskThreshold = 0.8f;
    uint32_t probeInterval = 8;  // while skipping, build the mask again every this many frames to re-measure
    // Differential re-marching (docs/temporal.md): a masked pixel whose ray did not change is corrected by
    // the cells whose visibility changed instead of being marched whole (spot and directional lights with
    // tavs's own shadow map, at most seven lights). The rows are cut into deltaRefresh bands and each light marches
    // the next band whole on each of its correcting frames, so a pixel takes at most deltaRefresh - 1
    // corrections in a row, which bounds their rounding; 0: never (the drift test measures it unbounded).
    bool differential = true;
    uint32_t deltaRefresh = 128;
    // Diagnostics (tavs-bench-temporal --mask-everything): every masked frame's mask marks every pixel, so
    // the masked passes run on exactly the pixels the unmasked ones do and their per-pixel cost compares.
    bool maskEverything = false;
};

enum class TemporalMode { Full, Masked, Reused };
const char* temporalModeName(TemporalMode m);

struct TemporalDecision {
    TemporalMode mode = TemporalMode::Full;
    std::string reason;  // why (for logs, tests and the profiler)
};

class TemporalState {
public:
    explicit TemporalState(const TemporalSettings& s = {}) : settings_(s) {}
    // historyValid: the persistent image holds a complete earlier result; moved: some moving object's
    // transform differs from the one the history was computed with; cameraNearMover: the camera may lie
    // inside a moving object's (dilated) shadow volume; lastCoverage: the last measured mask coverage.
    TemporalDecision decide(const HistoryKey& key, bool historyValid, bool resetRequested, bool moved,
                            bool cameraNearMover, std::optional<double> lastCoverage);
    // The frame was recorded with this decision.
    void committed(const TemporalDecision& d, const HistoryKey& key);
    void reset() { key_.reset(); }
    const TemporalSettings& settings() const { return settings_; }

private:
    TemporalSettings settings_;
    std::optional<HistoryKey> key_;
    uint32_t framesSinceFull_ = 0;
    uint32_t framesSinceProbe_ = 0;
    bool skippingMask_ = false;
};

}  // namespace tavs::render
