// The temporal method's decisions, without a device.
#include <gtest/gtest.h>

#include "render/temporal_state.h"

namespace tavs::render {
namespace {

HistoryKey key() {
    HistoryKey k;
    k.width = k.height = 64;
    k.steps = 16;
    k.lights = {frame::LightState{}, frame::LightState{}};
    k.cameraVolumeCounts = {0, 0};
    return k;
}

TEST(TemporalState, FirstFrameAndInvalidHistoryAreFull) {
    TemporalState s;
    EXPECT_EQ(s.decide(key(), false, false, true, false, std::nullopt).mode, TemporalMode::Full);
    auto d = s.decide(key(), true, false, true, false, std::nullopt);
    EXPECT_EQ(d.mode, TemporalMode::Full);
    EXPECT_EQ(d.reason, "no history");
}

TEST(TemporalState, MovingObjectsAreMaskedNothingMovedIsReused) {
    TemporalState s;
    s.committed({TemporalMode::Full, "no history"}, key());
    EXPECT_EQ(s.decide(key(), true, false, true, false, std::nullopt).mode, TemporalMode::Masked);
    auto d = s.decide(key(), true, false, false, false, std::nullopt);
    EXPECT_EQ(d.mode, TemporalMode::Reused);
    EXPECT_EQ(d.reason, "nothing moved");
}

TEST(TemporalState, EveryInvalidationNamesItsReason) {
    TemporalState s;
    s.committed({TemporalMode::Full, ""}, key());
    HistoryKey k = key();
    k.width = 65;
    EXPECT_EQ(s.decide(k, true, false, true, false, std::nullopt).reason, "resized");
    k = key();
    k.camera.position.x = 1.0f;
    EXPECT_EQ(s.decide(k, true, false, true, false, std::nullopt).reason, "camera changed");
    k = key();
    k.lights[1].radiance.x = 2.0f;  // any light
    EXPECT_EQ(s.decide(k, true, false, true, false, std::nullopt).reason, "light changed");
    k = key();
    k.lights.pop_back();
    EXPECT_EQ(s.decide(k, true, false, true, false, std::nullopt).reason, "light changed");
    k = key();
    k.sigmaS.y = 0.5f;
    EXPECT_EQ(s.decide(k, true, false, true, false, std::nullopt).reason, "settings or medium changed");
    k = key();
    k.shadow.size = 2048;
    EXPECT_EQ(s.decide(k, true, false, true, false, std::nullopt).reason, "settings or medium changed");
    k = key();
    k.cameraVolumeCounts[1] = 1;
    EXPECT_EQ(s.decide(k, true, false, true, false, std::nullopt).reason, "camera entered or left a shadow");
    EXPECT_EQ(s.decide(key(), true, true, false, false, std::nullopt).reason, "reset requested");
    EXPECT_EQ(s.decide(key(), true, false, true, true, std::nullopt).reason, "camera near a moving object's shadow");
}

TEST(TemporalState, PeriodicRefreshEveryNFrames) {
    TemporalSettings ts;
    ts.refresh = 3;
    TemporalState s(ts);
    std::vector<TemporalMode> modes;
    for (int f = 0; f < 7; ++f) {
        auto d = s.decide(key(), f > 0, false, true, false, std::nullopt);
        modes.push_back(d.mode);
        s.committed(d, key());
    }
    using M = TemporalMode;
    EXPECT_EQ(modes, (std::vector<M>{M::Full, M::Masked, M::Masked, M::Full, M::Masked, M::Masked, M::Full}));
}

TEST(TemporalState, TooMuchMovedSkipsTheMaskAndProbesAgain) {
    TemporalSettings ts;
    ts.maskThreshold = 0.5f;
    ts.probeInterval = 4;
    TemporalState s(ts);
    s.committed({TemporalMode::Full, ""}, key());
    std::vector<TemporalMode> modes;
    for (int f = 0; f < 9; ++f) {
        auto d = s.decide(key(), true, false, true, false, 0.8);  // every measurement says 80 % covered
        modes.push_back(d.mode);
        s.committed(d, key());
    }
    using M = TemporalMode;
    EXPECT_EQ(modes,
              (std::vector<M>{M::Full, M::Full, M::Full, M::Masked, M::Full, M::Full, M::Full, M::Masked, M::Full}));
    // The next probe measures coverage below the threshold: masking resumes and stays on.
    int untilProbe = 0;
    for (TemporalDecision d; d.mode != M::Masked; ++untilProbe) {
        d = s.decide(key(), true, false, true, false, 0.1);
        s.committed(d, key());
    }
    EXPECT_LE(untilProbe, 4);
    for (int f = 0; f < 3; ++f) {
        auto d = s.decide(key(), true, false, true, false, 0.1);
        EXPECT_EQ(d.mode, M::Masked);
        s.committed(d, key());
    }
}

}  // namespace
}  // namespace tavs::render
