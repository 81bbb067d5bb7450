// What the temporal method skips and when it recomputes everything, proven from the frame graph's plan
// and the timing report, with the image checked against the per-frame hybrid result.
#include <algorithm>

#include <gtest/gtest.h>

#include "frame/casters.h"
#include "frame/frame_setup.h"
#include "support/gpu_test.h"
#include "support/image_diff.h"
#include "temporal/temporal_scenes.h"
#include "temporal/temporal_sequence.h"

namespace tavs::test {
namespace {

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
    std::vector<float> frame(double t, bool reset = false, bool shadowMaps = false) {
        render::FrameRequest req;
        req.time = t;
        req.reset = reset;
        req.readShadowMaps = shadowMaps;
        req.readback = {render::Aov::Scatter};
        run_.frame(frame_, req);
        return r().readAov(render::Aov::Scatter, frame_++);
    }
    render::Renderer& r() { return run_.renderer(); }

private:
    TestRenderer run_;
    uint64_t frame_ = 0;

public:
    uint64_t lastFrame() const { return frame_ - 1; }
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
            EXPECT_FALSE(inPlan(run.r(), pass)) << pass;
            EXPECT_FALSE(timed(run.r(), pass)) << pass;
        }
        EXPECT_TRUE(inPlan(run.r(), "readback_scatter"));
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
    EXPECT_TRUE(inPlan(run.r(), "motion_mask"));
    EXPECT_TRUE(inPlan(run.r(), "scatter_masked"));
    EXPECT_TRUE(inPlan(run.r(), "surface_masked")) << "masked frames redraw only the masked surface pixels";
    EXPECT_FALSE(inPlan(run.r(), "surface"));

    scene::Camera cam = scene.camera;
    cam.cameraToWorld = lookAtCameraToWorld({2.3f, 1.7f, 2.6f}, {-0.2f, 1.4f, -0.4f});
    expectRecomputed(run, hybrid, 0.2, "camera changed", [&](render::Renderer& r) { r.setCamera(cam); });
    EXPECT_FALSE(inPlan(run.r(), "motion_mask"));
    EXPECT_TRUE(inPlan(run.r(), "scatter_hybrid"));
    EXPECT_TRUE(inPlan(run.r(), "surface"));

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
            EXPECT_FALSE(inPlan(run.r(), "motion_mask"));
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
                EXPECT_FALSE(inPlan(temporal.r(), pass)) << "frame " << k << ": " << pass;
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

// The room with its own mover replaced by a small box in a corner of the spot light's square shadow
// frustum but outside its cone (where the spot window is 0), drifting along the same ray from the light,
// and a camera looking away from it. The box is drawn into the shadow map, yet its shadow falls only
// where the light reaches nothing: no ray's lit part meets it.
struct OutsideConeScene {
    scene::Scene scene;
    glm::vec3 poses[2];  // the box's centre at t = 0 and at the end of its motion
    float half = 0.05f;
};

// cameraSeesIt: the camera stands below the light on the cone's far side and looks at the box instead.
OutsideConeScene outsideConeScene(bool cameraSeesIt = false) {
    OutsideConeScene o;
    scene::Scene& s = o.scene;
    s = temporalScene(Motion::Translation);
    s.animations[0].channels.clear();
    const frame::LightState light = frame::lightState(s.lights[0], s.boundsMin, s.boundsMax);
    // Towards the frustum's corner: 0.73 rad off the axis (the cone's half-angle is 0.6, the corner's 0.81).
    const glm::vec4 w = glm::inverse(light.viewProj) * glm::vec4(0.85f, 0.85f, 0.5f, 1.0f);
    const glm::vec3 dir = glm::normalize(glm::vec3(w) / w.w - light.position);
    o.poses[0] = light.position + 1.3f * dir;
    o.poses[1] = light.position + 1.6f * dir;
    const uint32_t n =
        addMovingMesh(s, boxMesh("corner", glm::vec3(-o.half), glm::vec3(o.half), {0.5f, 0.5f, 0.5f}), o.poses[0]);
    s.animations[0].channels.push_back(
        channel(n, scene::Path::Translation, {0.0f, 1.0f}, {glm::vec4(o.poses[0], 0.0f), glm::vec4(o.poses[1], 0.0f)}));
    // The camera stands past the box (seen from the cone's axis) and looks back across the lit floor.
    glm::vec3 away = o.poses[0] - light.position;
    away.y = 0.0f;
    away = glm::normalize(away);
    if (cameraSeesIt) {
        const glm::vec3 eye = light.position + glm::vec3(0.0f, -2.6f, 0.0f) - 1.2f * away;
        s.camera.cameraToWorld = lookAtCameraToWorld(eye, 0.5f * (o.poses[0] + o.poses[1]));
    } else {
        const glm::vec3 eye = glm::vec3(o.poses[0].x, 1.4f, o.poses[0].z) + 0.4f * away;
        s.camera.cameraToWorld = lookAtCameraToWorld(eye, eye - 2.0f * away - glm::vec3(0.0f, 0.8f, 0.0f));
    }
    scene::updateMotionFlags(s);
    finishScene(s);
    return o;
}

// A mover whose shadow falls only outside the light's cone (every ray's lit interval misses it) and that
// the camera does not see re-marches nothing: the frames after the first reuse the history, equal to
// hybrid, although the mover is in the light's frustum and moves in the shadow map.
TEST_F(TemporalSkip, AMoverShadowingOnlyOutsideTheConeReMarchesNothing) {
    const OutsideConeScene o = outsideConeScene();
    TemporalRun temporal(o.scene, frame::ScatterMethod::Temporal);
    TemporalRun hybrid(o.scene, frame::ScatterMethod::Hybrid);
    std::vector<float> firstMap;
    for (int k = 0; k < 5; ++k) {
        const double t = 0.2 * k;
        const auto got = temporal.frame(t);
        const auto want = hybrid.frame(t, false, true);
        // The box is in the shadow map, and moves there.
        const auto map = hybrid.r().readShadowMap(0, hybrid.lastFrame());
        if (k == 0) firstMap = map;
        if (k == 4) {
            EXPECT_NE(map, firstMap) << "the box does not move in the shadow map";
        }
        if (k == 0) {
            // The preconditions: in the light's frustum and outside the camera's at every pose, and the
            // spot has something to scatter that the camera sees.
            const frame::CameraState& cam = temporal.r().camera();
            for (const glm::vec3& c : o.poses) {
                EXPECT_TRUE(frame::boxMayIntersectFrustum(temporal.r().light().viewProj, c - o.half, c + o.half));
                EXPECT_FALSE(frame::boxMayIntersectFrustum(cam.proj * cam.view, c - o.half, c + o.half));
            }
            ASSERT_GT(rgbPeak(want), 0.0f);
        }
        const auto& d = temporal.r().lastTemporal();
        if (k > 0) {
            EXPECT_EQ(d.mode, render::TemporalMode::Reused) << "frame " << k << ": " << d.reason;
            for (const char* pass : {"motion_mask", "scatter_masked", "scatter_hybrid", "shadow_volumes"})
                EXPECT_FALSE(inPlan(temporal.r(), pass)) << "frame " << k << ": " << pass;
        }
        EXPECT_LE(diffAgainst(got, want).worst, 1e-4f * rgbPeak(want)) << "frame " << k;
    }
}

// The same box seen by the camera: it changes the pixels it covers, but it casts nothing the light's
// values can see, so the mask holds its footprint alone (no slabs): every masked pixel lies within the
// screen rectangle of the box's corners at the two poses. The frames equal hybrid's.
TEST_F(TemporalSkip, AMoverInViewCastingOutsideTheConeMasksOnlyItsFootprint) {
    const OutsideConeScene o = outsideConeScene(true);
    const uint32_t size = 64;
    const int frames = 5;
    const Sequence t = renderSequence(o.scene, frame::ScatterMethod::Temporal, frames, size, 16, 256);
    const Sequence h = renderSequence(o.scene, frame::ScatterMethod::Hybrid, frames, size, 16, 256);
    const frame::CameraState cam = frame::cameraState(o.scene.camera, 1.0f);
    glm::vec2 lo(1e9f), hi(-1e9f);
    for (int k = 0; k < frames; ++k)
        for (int c = 0; c < 8; ++c) {
            // The box's centre moves linearly from poses[0] to poses[1] over 1 s; frame k is at k / 30 s.
            const glm::vec3 centre = glm::mix(o.poses[0], o.poses[1], float(k) / 30.0f);
            const glm::vec3 p = centre + o.half * glm::vec3(c & 1 ? 1 : -1, c & 2 ? 1 : -1, c & 4 ? 1 : -1);
            const glm::vec4 clip = cam.proj * cam.view * glm::vec4(p, 1.0f);
            ASSERT_GT(clip.w, 0.0f);
            const glm::vec2 px = (glm::vec2(clip) / clip.w * 0.5f + 0.5f) * float(size);
            ASSERT_TRUE(px.x > 0 && px.y > 0 && px.x < size && px.y < size) << "the camera must see the box";
            lo = glm::min(lo, px);
            hi = glm::max(hi, px);
        }
    for (int k = 1; k < frames; ++k) {
        ASSERT_EQ(t.decisions[size_t(k)].mode, render::TemporalMode::Masked) << "frame " << k;
        size_t masked = 0, outside = 0;
        for (uint32_t y = 0; y < size; ++y)
            for (uint32_t x = 0; x < size; ++x) {
                if (t.mask[size_t(k)][4 * (size_t(y) * size + x)] < 0.5f) continue;
                ++masked;
                const glm::vec2 c(float(x) + 0.5f, float(y) + 0.5f);
                outside += c.x < lo.x - 1.0f || c.y < lo.y - 1.0f || c.x > hi.x + 1.0f || c.y > hi.y + 1.0f;
            }
        EXPECT_GT(masked, 0u) << "frame " << k;
        EXPECT_EQ(outside, 0u) << "frame " << k << ": the mask reaches past the box's footprint";
        EXPECT_EQ(t.surface[size_t(k)], h.surface[size_t(k)]) << "frame " << k;
        EXPECT_LE(diffAgainst(t.scatter[size_t(k)], h.scatter[size_t(k)]).worst, 1e-4f * rgbPeak(h.scatter[size_t(k)]))
            << "frame " << k;
    }
}

}  // namespace
}  // namespace tavs::test

namespace tavs::test {
namespace {

// A camera between the spot light and a convex mover, above it: outside the mover's shadow and its slabs,
// but inside the pyramid the mask draws for them (passes/mask_pyramid.h), whose faces a ray from there may
// never cross. Every frame the mover moves is full, and equals the per-frame hybrid image.
TEST_F(TemporalSkip, ACameraInsideAMaskPyramidRendersFull) {
    scene::Scene s = temporalScene(Motion::Translation);
    s.animations[0].channels.clear();
    const uint32_t n = addMovingMesh(s, boxMesh("under", glm::vec3(-0.15f), glm::vec3(0.15f), {0.6f, 0.5f, 0.4f}),
                                     {-0.2f, 1.0f, -0.15f});
    s.animations[0].channels.push_back(
        channel(n, scene::Path::Translation, {0.0f, 1.0f, 2.0f},
                {{-0.2f, 1.0f, -0.15f, 0}, {-0.1f, 1.0f, -0.1f, 0}, {-0.2f, 1.0f, -0.15f, 0}}));
    s.camera.cameraToWorld = lookAtCameraToWorld({-0.2f, 1.75f, -0.1f}, {1.5f, 0.0f, 1.0f});
    scene::updateMotionFlags(s);
    finishScene(s);
    TemporalRun temporal(s, frame::ScatterMethod::Temporal);
    TemporalRun hybrid(s, frame::ScatterMethod::Hybrid);
    for (int k = 0; k < 4; ++k) {
        const double t = k / 30.0;
        const auto got = temporal.frame(t);
        const auto want = hybrid.frame(t);
        if (k > 0) {
            EXPECT_EQ(temporal.r().lastTemporal().reason, std::string("camera near a moving object's shadow"));
        }
        EXPECT_LE(diffAgainst(got, want).worst, 1e-4f * rgbPeak(want)) << "frame " << k;
    }
}

}  // namespace
}  // namespace tavs::test
