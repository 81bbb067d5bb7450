#include "render/temporal_state.h"

namespace tavs::render {

const char* temporalModeName(TemporalMode m) {
    switch (m) {
        case TemporalMode::Full: return "full";
        case TemporalMode::Masked: return "masked";
        case TemporalMode::Reused: return "reused";
    }
    return "?";
}

TemporalDecision TemporalState::decide(const HistoryKey& key, bool historyValid, bool resetRequested, bool moved,
                                       bool cameraNearMover, std::optional<double> lastCoverage) {
    if (resetRequested) return {TemporalMode::Full, "reset requested"};
    if (key_ && !(*key_ == key)) {
        if (key_->width != key.width || key_->height != key.height) return {TemporalMode::Full, "resized"};
        if (!(key_->camera == key.camera)) return {TemporalMode::Full, "camera changed"};
        if (!(key_->lights == key.lights)) return {TemporalMode::Full, "light changed"};
        if (key_->cameraVolumeCounts != key.cameraVolumeCounts)
            return {TemporalMode::Full, "camera entered or left a shadow"};
        return {TemporalMode::Full, "settings or medium changed"};
    }
    if (!historyValid || !key_) return {TemporalMode::Full, "no history"};
    if (settings_.refresh > 0 && framesSinceFull_ + 1 >= settings_.refresh)
        return {TemporalMode::Full, "periodic refresh"};
    if (!moved) return {TemporalMode::Reused, "nothing moved"};
    if (cameraNearMover) return {TemporalMode::Full, "camera near a moving object's shadow"};
    if (skippingMask_) {
        if (framesSinceProbe_ + 1 < settings_.probeInterval) return {TemporalMode::Full, "too much moved"};
        return {TemporalMode::Masked, "re-measuring mask coverage"};
    }
    if (lastCoverage && *lastCoverage > settings_.maskThreshold) {
        skippingMask_ = true;
        framesSinceProbe_ = 0;
        return {TemporalMode::Full, "too much moved"};
    }
    return {TemporalMode::Masked, "moving objects"};
}

void TemporalState::committed(const TemporalDecision& d, const HistoryKey& key) {
    key_ = key;
    if (d.mode == TemporalMode::Full) {
        framesSinceFull_ = 0;
        if (skippingMask_) ++framesSinceProbe_;
    } else {
        ++framesSinceFull_;
    }
    if (d.mode == TemporalMode::Masked) {
        // A probe (or any masked frame) measures coverage again; the next decision looks at it.
        skippingMask_ = false;
        framesSinceProbe_ = 0;
    }
}

}  // namespace tavs::render
