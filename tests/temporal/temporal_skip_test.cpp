// What the temporal method skips and when it recomputes everything, proven from the frame graph's plan
// and the timing report, with the image checked against the per-frame hybrid result.
#include <algorithm>

#include <gtest/gtest.h>

#include "support/gpu_test.h"
#include "support/image_diff.h"
#include "temporal/temporal_scenes.h"
#include "temporal/temporal_sequence.h"

namespace tavs::test {
namespace {

bool ran(const render::Renderer& r, const std::string& pass) {
    const auto& p = r.lastPlan().passes;
    return std::any_of(p.begin(), p.end(), [&](const auto& c) { return c.name == pass; });
}

bool timed(render::Renderer& r, const std::string& pass) {
    auto t = r.lastTimings();
    if (!t) return false;
    return std::any_of(t->passes.begin(), t->passes.end(), [&](const auto& p) { return p.name == pass; });
}

class TemporalRun {
public:
    TemporalRun(const scene::Scene& scene, frame::ScatterMethod method, render::TemporalSettings ts = {},
                uint32_t size = 64)
        : run_(scene, settings(method, ts, size)) {}
    static render::RendererSettings settings(frame::ScatterMethod method, render::TemporalSettings ts, uint32_t size) {
        render::RendererSettings s;
        s.width = s.height = size;
        s.method = method;
        s.steps = 16;
        s.shadow.size = 256;
        s.temporal = ts;
        return s;
    }
    std::vector<float> frame(double t, bool reset = false) {
        render::FrameRequest req;
        req.time = t;
        req.reset = reset;
        req.readback = {render::Aov::Scatter};
        run_.frame(frame_, req);
        return r().readAov(render::Aov::Scatter, frame_++);
    }
    render::Renderer& r() { return run_.renderer(); }

private:
    TestRenderer run_;
    uint64_t frame_ = 0;
};

// Applies `change` to both renderers, renders time t on each and expects the temporal one to have
// recomputed everything for `reason`, bit-identical to hybrid.
template <typename Change>
void expectRecomputed(TemporalRun& temporal, TemporalRun& hybrid, double t, const char* reason, Change change) {
    change(temporal.r());
    change(hybrid.r());
    const auto got = temporal.frame(t);
    EXPECT_EQ(temporal.r().lastTemporal().reason, reason);
    EXPECT_EQ(diffAgainst(got, hybrid.frame(t)).worst, 0.0f) << reason;
}

using TemporalSkip = GpuTest;

TEST_F(TemporalSkip, NothingMovedMarchesNothingAndReusesTheHistory) {
    TemporalRun run(temporalScene(Motion::Translation), frame::ScatterMethod::Temporal);
    const auto first = run.frame(0.5);
    EXPECT_EQ(run.r().lastTemporal().mode, render::TemporalMode::Full);
    for (int k = 0; k < 3; ++k) {
        const auto again = run.frame(0.5);  // the same time: no object moved
        EXPECT_EQ(run.r().lastTemporal().mode, render::TemporalMode::Reused);
        EXPECT_EQ(run.r().lastTemporal().reason, "nothing moved");
        // The surface images are kept too: no surface pass, and so no shadow map either.
        for (const char* pass : {"motion_mask", "scatter_masked", "scatter_hybrid", "shadow_volumes", "surface",
                                 "surface_masked", "shadow_map"}) {
            EXPECT_FALSE(ran(run.r(), pass)) << pass;
            EXPECT_FALSE(timed(run.r(), pass)) << pass;
        }
        EXPECT_TRUE(ran(run.r(), "readback_scatter"));
        EXPECT_EQ(again, first) << "the history is the result, bit for bit";
    }
}

TEST_F(TemporalSkip, ChangesOutsideMotionRecomputeEverything) {
    const scene::Scene scene = temporalScene(Motion::Translation);
    TemporalRun run(scene, frame::ScatterMethod::Temporal);
    TemporalRun hybrid(scene, frame::ScatterMethod::Hybrid);
    run.frame(0.0);
    run.frame(0.1);
    EXPECT_EQ(run.r().lastTemporal().mode, render::TemporalMode::Masked);
    EXPECT_TRUE(ran(run.r(), "motion_mask"));
    EXPECT_TRUE(ran(run.r(), "scatter_masked"));
    EXPECT_TRUE(ran(run.r(), "surface_masked")) << "masked frames redraw only the masked surface pixels";
    EXPECT_FALSE(ran(run.r(), "surface"));

    scene::Camera cam = scene.camera;
    cam.cameraToWorld = lookAtCameraToWorld({2.3f, 1.7f, 2.6f}, {-0.2f, 1.4f, -0.4f});
    expectRecomputed(run, hybrid, 0.2, "camera changed", [&](render::Renderer& r) { r.setCamera(cam); });
    EXPECT_FALSE(ran(run.r(), "motion_mask"));
    EXPECT_TRUE(ran(run.r(), "scatter_hybrid"));
    EXPECT_TRUE(ran(run.r(), "surface"));

    scene::Light light = scene.lights[0];
    light.intensity *= 1.5f;
    expectRecomputed(run, hybrid, 0.3, "light changed", [&](render::Renderer& r) { r.setLight(light); });

    scene::Medium medium = scene.medium;
    medium.sigmaS *= 0.5f;
    expectRecomputed(run, hybrid, 0.4, "settings or medium changed", [&](render::Renderer& r) { r.setMedium(medium); });

    run.frame(0.5, true);
    EXPECT_EQ(run.r().lastTemporal().reason, "reset requested");

    run.r().resize(48, 40);
    run.frame(0.6);
    EXPECT_EQ(run.r().lastTemporal().reason, "resized");
    run.frame(0.7);
    EXPECT_EQ(run.r().lastTemporal().mode, render::TemporalMode::Masked);
}

TEST_F(TemporalSkip, PeriodicRefreshLikeThePaper) {
    render::TemporalSettings ts;
    ts.refresh = 3;
    TemporalRun run(temporalScene(Motion::Translation), frame::ScatterMethod::Temporal, ts);
    std::vector<render::TemporalMode> modes;
    for (int k = 0; k < 7; ++k) {
        run.frame(k / 30.0);
        modes.push_back(run.r().lastTemporal().mode);
    }
    using M = render::TemporalMode;
    EXPECT_EQ(modes, (std::vector<M>{M::Full, M::Masked, M::Masked, M::Full, M::Masked, M::Masked, M::Full}));
}

TEST_F(TemporalSkip, TooMuchMovedMarchesEverythingWithoutAMask) {
    // A large slab right under the light: its shadow fills most of the view.
    scene::Scene scene = temporalScene(Motion::Translation);
    scene.meshes.back() = boxMesh("big", {-1.4f, -0.05f, -1.4f}, {1.4f, 0.05f, 1.4f}, {0.5f, 0.5f, 0.5f});
    scene::computeBounds(scene);
    render::TemporalSettings ts;
    ts.maskThreshold = 0.3f;
    ts.probeInterval = 4;
    TemporalRun run(scene, frame::ScatterMethod::Temporal, ts);
    TemporalRun hybrid(scene, frame::ScatterMethod::Hybrid, ts);
    std::vector<render::TemporalDecision> d;
    for (int k = 0; k < 8; ++k) {
        auto t = run.frame(k / 30.0);
        auto h = hybrid.frame(k / 30.0);
        const ImageDiff diff = diffAgainst(t, h);
        EXPECT_LE(diff.worst, 1e-4f * diff.peak) << "frame " << k;
        d.push_back(run.r().lastTemporal());
        if (d.back().reason == "too much moved") {
            EXPECT_FALSE(ran(run.r(), "motion_mask"));
            EXPECT_FALSE(timed(run.r(), "motion_mask"));
        }
    }
    ASSERT_TRUE(run.r().lastMaskCoverage().has_value());
    EXPECT_GT(*run.r().lastMaskCoverage(), 0.3);
    EXPECT_EQ(d[1].mode, render::TemporalMode::Masked);  // the first masked frame measures the coverage
    EXPECT_EQ(d[2].reason, "too much moved");
    EXPECT_TRUE(
        std::any_of(d.begin() + 3, d.end(), [](const auto& x) { return x.reason == "re-measuring mask coverage"; }));
}

// The room with its own mover replaced: `hidden` drifts above the ceiling, behind the spot light and
// above the camera, where neither sees it (outside both frusta at every frame of the test).
scene::Scene hiddenMoverScene() {
    scene::Scene s = temporalScene(Motion::Translation);
    s.animations[0].channels.clear();  // the room's own mover stays put
    const uint32_t n =
        addMovingMesh(s, boxMesh("hidden", glm::vec3(-0.2f), glm::vec3(0.2f), {0.5f, 0.5f, 0.5f}), {2.4f, 6.0f, 2.7f});
    s.animations[0].channels.push_back(channel(n, scene::Path::Translation, {0.0f, 1.0f, 2.0f},
                                               {{2.4f, 6.0f, 2.7f, 0}, {1.6f, 6.4f, 2.0f, 0}, {2.4f, 6.0f, 2.7f, 0}}));
    scene::updateMotionFlags(s);
    finishScene(s);
    return s;
}

// A mover that moves where neither the camera nor the light can see it changes nothing: the history is
// reused (no mask, no march) and equals the per-frame hybrid image.
TEST_F(TemporalSkip, AMoverNeitherCameraNorLightSeesCostsNothing) {
    const scene::Scene scene = hiddenMoverScene();
    const auto items = scene::drawItems(scene);
    ASSERT_TRUE(std::any_of(items.begin(), items.end(), [](const auto& d) { return d.moving; }));
    TemporalRun temporal(scene, frame::ScatterMethod::Temporal);
    TemporalRun hybrid(scene, frame::ScatterMethod::Hybrid);
    for (int k = 0; k < 5; ++k) {
        const double t = k / 30.0;
        const auto got = temporal.frame(t);
        const auto want = hybrid.frame(t);
        const auto& d = temporal.r().lastTemporal();
        if (k == 0) {
            EXPECT_EQ(d.mode, render::TemporalMode::Full);
        } else {
            EXPECT_EQ(d.mode, render::TemporalMode::Reused) << "frame " << k << ": " << d.reason;
            EXPECT_EQ(d.reason, "nothing moved") << "frame " << k;
            for (const char* pass : {"motion_mask", "scatter_masked", "scatter_hybrid", "shadow_volumes"})
                EXPECT_FALSE(ran(temporal.r(), pass)) << "frame " << k << ": " << pass;
        }
        EXPECT_LE(diffAgainst(got, want).worst, 1e-4f * rgbPeak(want)) << "frame " << k;
    }
}

// Several movers, one of which is animated but holds still: only the one that moves is drawn into the
// mask (its coverage equals that of the same scene with the still one not animated at all), and the
// result equals hybrid.
TEST_F(TemporalSkip, OnlyMoversThatMovedAreMasked) {
    auto withStill = [](bool animated) {
        scene::Scene s = temporalScene(Motion::Translation);
        const uint32_t n = addMovingMesh(s, sphereMesh("still", 0.2f, 10, 16), {0.7f, 2.0f, 0.6f});
        if (animated)
            s.animations[0].channels.push_back(
                channel(n, scene::Path::Translation, {0.0f, 2.0f}, {{0.7f, 2.0f, 0.6f, 0}, {0.7f, 2.0f, 0.6f, 0}}));
        scene::updateMotionFlags(s);
        finishScene(s);
        return s;
    };
    const scene::Scene still = withStill(true), plain = withStill(false);
    const auto movers = [](const scene::Scene& s) {
        const auto items = scene::drawItems(s);
        return std::count_if(items.begin(), items.end(), [](const auto& d) { return d.moving; });
    };
    ASSERT_EQ(movers(still), movers(plain) + 1);
    const int frames = 4;
    const Sequence a = renderSequence(still, frame::ScatterMethod::Temporal, frames, 64, 16, 256);
    const Sequence b = renderSequence(plain, frame::ScatterMethod::Temporal, frames, 64, 16, 256);
    const Sequence h = renderSequence(still, frame::ScatterMethod::Hybrid, frames, 64, 16, 256);
    auto maskedPixels = [](const std::vector<float>& mask) {
        size_t n = 0;
        for (size_t p = 0; p < mask.size() / 4; ++p) n += mask[4 * p] > 0.5f;
        return n;
    };
    for (int k = 1; k < frames; ++k) {
        ASSERT_EQ(a.decisions[size_t(k)].mode, render::TemporalMode::Masked) << "frame " << k;
        EXPECT_GT(maskedPixels(a.mask[size_t(k)]), 0u);
        EXPECT_EQ(maskedPixels(a.mask[size_t(k)]), maskedPixels(b.mask[size_t(k)])) << "frame " << k;
        EXPECT_LE(diffAgainst(a.scatter[size_t(k)], h.scatter[size_t(k)]).worst, 1e-4f * rgbPeak(h.scatter[size_t(k)]))
            << "frame " << k;
    }
}

}  // namespace
}  // namespace tavs::test
