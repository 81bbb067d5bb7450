// The temporal method under a camera or light that the scene's animation moves and then stops: while it
// moves every frame is a full frame ("camera changed" / "light changed", from the history key), after it
// stops the history is used again (reused when nothing else moves, masked with a moving occluder), and
// every frame equals hybrid within 1e-4 of the peak. SecondLight: a scene with two lights (spot and point)
// whose second light moves; the first one's view of the scene never changes.
#include <string>

#include <gtest/gtest.h>

#include <glm/gtx/quaternion.hpp>

#include "scene/animation.h"
#include "support/gpu_test.h"
#include "temporal/temporal_scenes.h"
#include "temporal/temporal_sequence.h"

namespace tavs::test {
namespace {

enum class Moves { Camera, Light, SecondLight };

struct Case {
    Moves moves;
    bool occluderMoves;
};

constexpr int kFrames = 12;
constexpr int kLastMovingFrame = 6;  // the motion ends at t = 0.2 s = frame 6 (t = k / 30)

scene::Scene sceneFor(const Case& c) {
    scene::Scene s = temporalScene(Motion::Translation);
    if (!c.occluderMoves) s.animations.clear();
    scene::Animation anim;
    if (c.moves == Moves::Camera) {
        const uint32_t node = addNode(s, rigidTrs(s.camera.cameraToWorld));
        s.camera.node = int(node);
        const glm::vec4 a(glm::vec3(s.camera.cameraToWorld[3]), 0.0f), b = a + glm::vec4(-0.8f, 0.2f, -0.3f, 0.0f);
        anim.channels.push_back(channel(node, scene::Path::Translation, {0.0f, 0.2f, 2.0f}, {a, b, b}));
    } else if (c.moves == Moves::SecondLight) {
        scene::Light point;
        point.type = scene::LightType::Point;
        point.position = {1.2f, 3.0f, 0.9f};
        point.color = {0.7f, 0.85f, 1.0f};
        point.intensity = 8.0f;
        s.lights.push_back(point);
        scene::Trs pose;
        pose.translation = point.position;
        const uint32_t node = addNode(s, pose);
        s.lights[1].node = int(node);
        const glm::vec4 a(point.position, 0.0f), b = a + glm::vec4(-0.7f, -0.2f, -0.4f, 0.0f);
        anim.channels.push_back(channel(node, scene::Path::Translation, {0.0f, 0.2f, 2.0f}, {a, b, b}));
    } else {
        scene::Trs pose;
        pose.translation = s.lights[0].position;
        pose.rotation = glm::rotation(glm::vec3(0, 0, -1), s.lights[0].direction);
        const uint32_t node = addNode(s, pose);
        s.lights[0].node = int(node);
        const glm::vec4 a(s.lights[0].position, 0.0f), b = a + glm::vec4(0.6f, 0.0f, 0.2f, 0.0f);
        anim.channels.push_back(channel(node, scene::Path::Translation, {0.0f, 0.2f, 2.0f}, {a, b, b}));
    }
    anim.duration = 2.0f;
    s.animations.push_back(anim);
    scene::updateMotionFlags(s);
    return s;
}

std::string caseName(const Case& c) {
    const char* what = c.moves == Moves::Camera ? "Camera" : c.moves == Moves::Light ? "Light" : "SecondOfTwoLights";
    return std::string(what) + (c.occluderMoves ? "AndOccluder" : "Alone");
}

class TemporalAnimatedView : public GpuTest, public ::testing::WithParamInterface<Case> {};

TEST_P(TemporalAnimatedView, FullWhileMovingThenHistoryAndEqualsHybrid) {
    const Case c = GetParam();
    const scene::Scene scene = sceneFor(c);
    const uint32_t size = 96;
    const Sequence hybrid = renderSequence(scene, frame::ScatterMethod::Hybrid, kFrames, size, 24, 512);
    const Sequence temporal = renderSequence(scene, frame::ScatterMethod::Temporal, kFrames, size, 24, 512);
    const std::string changed = c.moves == Moves::Camera ? "camera changed" : "light changed";
    int historyFrames = 0;
    for (int k = 0; k < kFrames; ++k) {
        const render::TemporalDecision& d = temporal.decisions[size_t(k)];
        const ImageDiff diff = diffAgainst(temporal.scatter[size_t(k)], hybrid.scatter[size_t(k)]);
        ASSERT_GT(diff.peak, 0.0f) << "frame " << k;
        EXPECT_LE(diff.worst, 1e-4f * diff.peak) << "frame " << k << " (" << d.reason << ")";
        if (k == 0) continue;
        if (k <= kLastMovingFrame) {
            EXPECT_EQ(d.mode, render::TemporalMode::Full) << "frame " << k;
            EXPECT_EQ(d.reason, changed) << "frame " << k;
            // The image really changes from frame to frame while the camera or light moves.
            const ImageDiff step = diffAgainst(hybrid.scatter[size_t(k)], hybrid.scatter[size_t(k - 1)]);
            EXPECT_GT(step.worst, 1e-3f * step.peak) << "frame " << k;
            continue;
        }
        EXPECT_NE(d.reason, changed) << "frame " << k << ": it stopped moving";
        if (!c.occluderMoves) {
            EXPECT_EQ(d.mode, render::TemporalMode::Reused) << "frame " << k << " (" << d.reason << ")";
            EXPECT_EQ(d.reason, "nothing moved");
        }
        historyFrames += d.mode != render::TemporalMode::Full;
    }
    EXPECT_GE(historyFrames, (kFrames - 1 - kLastMovingFrame) / 2) << "most frames after the stop use the history";
}

// Renderer::setCamera / setLight win over the file's animation: from then on the given camera or light
// holds at every time, so the history is reused although the node goes on moving.
TEST_F(GpuTest, ExplicitCameraAndLightWinOverTheAnimation) {
    for (Moves moves : {Moves::Camera, Moves::Light}) {
        const scene::Scene scene = sceneFor({moves, false});
        render::RendererSettings settings;
        settings.width = settings.height = 32;
        settings.method = frame::ScatterMethod::Temporal;
        settings.steps = 16;
        settings.shadow.size = 256;
        TestRenderer run(scene, settings);
        render::Renderer& r = run.renderer();
        run.frame(0, animationFrame(0, 30.0));
        run.frame(1, animationFrame(1, 30.0));
        const std::string changed = moves == Moves::Camera ? "camera changed" : "light changed";
        EXPECT_EQ(r.lastTemporal().reason, changed);
        const glm::vec3 fixedEye(2.0f, 1.5f, 2.5f), fixedLight(-0.5f, 3.8f, 0.0f);
        if (moves == Moves::Camera) {
            scene::Camera camera = scene.camera;
            camera.cameraToWorld = lookAtCameraToWorld(fixedEye, {-0.2f, 1.4f, -0.4f});
            r.setCamera(camera);
        } else {
            scene::Light light = scene.lights[0];
            light.position = fixedLight;
            r.setLight(light);
        }
        for (int k = 2; k <= 4; ++k) {  // the node still moves until frame 6
            run.frame(uint64_t(k), animationFrame(k, 30.0));
            if (moves == Moves::Camera)
                EXPECT_LT(glm::length(r.camera().position - fixedEye), 1e-6f) << "frame " << k;
            else
                EXPECT_LT(glm::length(r.light().position - fixedLight), 1e-6f) << "frame " << k;
            if (k == 2) {
                EXPECT_EQ(r.lastTemporal().reason, changed);
            } else {
                EXPECT_EQ(r.lastTemporal().mode, render::TemporalMode::Reused) << "frame " << k;
            }
        }
    }
}

INSTANTIATE_TEST_SUITE_P(Cases, TemporalAnimatedView,
                         ::testing::Values(Case{Moves::Camera, false}, Case{Moves::Camera, true},
                                           Case{Moves::Light, false}, Case{Moves::Light, true},
                                           Case{Moves::SecondLight, false}, Case{Moves::SecondLight, true}),
                         [](const ::testing::TestParamInfo<Case>& p) { return caseName(p.param); });

}  // namespace
}  // namespace tavs::test
