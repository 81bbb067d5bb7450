// Cameras and lights that the scene's animation moves, against the double-precision reference at
// several frames: the renderer evaluates the camera and light nodes at every frame's time, exactly like
// the meshes. The reference is placed analytically (the keyframes' straight line or rotation at
// t = k / 30), not by the engine's own evaluation. Each case also checks that the last frame is far from
// the rest pose's reference, so a renderer that ignored the animation would fail.
// Measured on lavapipe (llvmpipe, LLVM 15.0.6, Mesa 22.3.6), relRMSE at the checked frames: translating
// camera 3.2e-5 / 6.0e-5 / 1.6e-4, under an animated ancestor 3.2e-5 / 6.8e-5 / 1.7e-4, drifting spot
// 3.2e-5 / 2.6e-4 / 4.2e-5, rotating directional 1.0e-3 / 6.3e-4 / 1.1e-3; against the rest pose at the
// last frame 1.1 to 1.4 (0.13 for the directional light). The bound is the project's accuracy target
// for the references at the default settings, 1% relative RMSE.
#include <algorithm>
#include <functional>

#include <glm/gtc/quaternion.hpp>
#include <glm/gtx/quaternion.hpp>

#include "scatter/accuracy_scenes.h"
#include "scene/animation.h"

namespace tavs::test::scatter {
namespace {

constexpr uint32_t kSize = 64;
constexpr double kTolerance = 0.01;  // relative RMSE of the scatter AOV over the whole image
constexpr double kFps = 30.0;
constexpr float kDuration = 0.4f;  // each motion runs over 0.4 s, then holds until 1 s

glm::vec4 xyzw(const glm::quat& q) { return {q.x, q.y, q.z, q.w}; }

// A LINEAR channel from `a` at t = 0 to `b` at kDuration, held until 1 s.
scene::Channel motion(uint32_t node, scene::Path path, glm::vec4 a, glm::vec4 b) {
    return channel(node, path, {0.0f, kDuration, 1.0f}, {a, b, b});
}

void addAnimation(scene::Scene& s, std::vector<scene::Channel> channels) {
    scene::Animation anim;
    anim.channels = std::move(channels);
    anim.duration = 1.0f;
    s.animations.push_back(std::move(anim));
    scene::updateMotionFlags(s);
}

// The share of the motion done at frame k.
float progress(int k) { return std::min(float(double(k) / kFps) / kDuration, 1.0f); }

struct Placement {
    glm::mat4 cameraToWorld;
    glm::vec3 lightPosition, lightDirection;
};

// Renders frames 0..last with one renderer (hybrid) and compares each of `checked` with the reference
// of `expected(k)`; the last checked frame is also compared with the rest pose's reference.
void checkFrames(TestScene s, const std::vector<int>& checked, const std::function<Placement(int)>& expected) {
    finishScene(s.engine);
    TestRenderer run(s.engine, settingsFor(kSize, frame::ScatterMethod::Hybrid, 64, 1024));
    render::Renderer& renderer = run.renderer();
    auto referenceAt = [&](const Placement& p, const Frame& f) {
        TestScene placed = s;
        placed.engine.camera.cameraToWorld = p.cameraToWorld;
        Frame placedFrame = f;
        placedFrame.light.position = p.lightPosition;
        placedFrame.light.direction = p.lightDirection;
        return reference(placed, placedFrame, 1e-6);
    };
    Frame restFrame;
    for (int k = 0; k <= checked.back(); ++k) {
        const bool check = std::find(checked.begin(), checked.end(), k) != checked.end();
        run.frame(uint64_t(k),
                  animationFrame(k, kFps, check ? std::vector{render::Aov::Scatter} : std::vector<render::Aov>{}));
        if (!check) continue;
        Frame f;
        f.width = f.height = kSize;
        f.scatter = renderer.readAov(render::Aov::Scatter, uint64_t(k));
        f.light = renderer.light();
        f.camera = renderer.camera();
        const Placement p = expected(k);
        // The renderer's own camera and light are where the keyframes put them.
        const glm::vec3 eye(p.cameraToWorld[3]);
        EXPECT_LT(glm::length(f.camera.position - eye), 1e-4f) << "frame " << k;
        if (f.light.type == scene::LightType::Spot) {
            EXPECT_LT(glm::length(f.light.position - p.lightPosition), 1e-4f) << "frame " << k;
        }
        EXPECT_LT(glm::length(f.light.direction - p.lightDirection), 1e-4f) << "frame " << k;
        const std::vector<dvec3> ref = referenceAt(p, f);
        const ErrorStats e = compare(f.scatter, ref, nullptr, 0.05);
        std::printf("[%s] frame %d: relRMSE %.4e (peak %.4g)\n", s.name.c_str(), k, e.relRmse, e.peak);
        ASSERT_GT(e.peak, 0.0);
        EXPECT_LE(e.relRmse, kTolerance) << s.name << " frame " << k;
        if (::testing::Test::HasFailure())
            writeFailureImages(s.name + "_" + std::to_string(k), f.scatter, ref, kSize, kSize);
        if (k == 0) restFrame = f;
        if (k == checked.back()) {
            const ErrorStats still = compare(f.scatter, referenceAt(expected(0), restFrame), nullptr, 0.05);
            std::printf("[%s] frame %d vs the rest pose: relRMSE %.4e\n", s.name.c_str(), k, still.relRmse);
            EXPECT_GT(still.relRmse, 10.0 * kTolerance) << "the motion must change the image";
        }
    }
}

// The room with a box under a spot light (SpotRoom without its sphere).
TestScene boxRoom(const std::string& name) {
    TestScene s = spotRoom(name);
    addBox(s, {-0.6f, 2.2f, -0.5f}, {0.2f, 2.6f, 0.3f});
    return s;
}

class AnimatedView : public GpuTest {};

TEST_F(AnimatedView, TranslatingCamera) {
    TestScene s = boxRoom("TranslatingCamera");
    const glm::mat4 rest = s.engine.camera.cameraToWorld;
    const glm::vec3 eye0(rest[3]), shift(-1.5f, 0.3f, -0.4f);
    const uint32_t node = addNode(s.engine, rigidTrs(rest));
    s.engine.camera.node = int(node);
    addAnimation(s.engine, {motion(node, scene::Path::Translation, glm::vec4(eye0, 0), glm::vec4(eye0 + shift, 0))});
    const scene::Light light = s.engine.lights[0];
    checkFrames(s, {0, 5, 11}, [&](int k) {
        glm::mat4 m = rest;
        m[3] = glm::vec4(eye0 + progress(k) * shift, 1.0f);
        return Placement{m, light.position, light.direction};
    });
}

TEST_F(AnimatedView, CameraUnderAnAnimatedAncestor) {
    TestScene s = boxRoom("CameraUnderAnAnimatedAncestor");
    const glm::mat4 rest = s.engine.camera.cameraToWorld;
    // A rig at the room's centre height carries the camera; the rig slides along -x and z.
    const glm::vec3 rig0(0.0f, 1.0f, 0.0f), slide(-1.2f, 0.0f, -0.5f);
    scene::Trs rigPose;
    rigPose.translation = rig0;
    const uint32_t rig = addNode(s.engine, rigPose);
    scene::Trs local = rigidTrs(rest);
    local.translation -= rig0;
    const uint32_t camera = addNode(s.engine, local, int(rig));
    s.engine.camera.node = int(camera);
    addAnimation(s.engine, {motion(rig, scene::Path::Translation, glm::vec4(rig0, 0), glm::vec4(rig0 + slide, 0))});
    ASSERT_TRUE(s.engine.nodes[camera].moving);
    const scene::Light light = s.engine.lights[0];
    checkFrames(s, {0, 6, 11}, [&](int k) {
        glm::mat4 m = rest;
        m[3] = glm::vec4(glm::vec3(rest[3]) + progress(k) * slide, 1.0f);
        return Placement{m, light.position, light.direction};
    });
}

TEST_F(AnimatedView, DriftingSpotLight) {
    TestScene s = boxRoom("DriftingSpotLight");
    const glm::vec3 p0 = s.engine.lights[0].position, drift(1.2f, 0.0f, 0.0f), dir = s.engine.lights[0].direction;
    scene::Trs pose;
    pose.translation = p0;
    pose.rotation = glm::rotation(glm::vec3(0, 0, -1), dir);  // the light shines along its node's -Z
    const uint32_t node = addNode(s.engine, pose);
    s.engine.lights[0].node = int(node);
    addAnimation(s.engine, {motion(node, scene::Path::Translation, glm::vec4(p0, 0), glm::vec4(p0 + drift, 0))});
    const glm::mat4 cam = s.engine.camera.cameraToWorld;
    checkFrames(s, {0, 8, 11}, [&](int k) { return Placement{cam, p0 + progress(k) * drift, dir}; });
}

TEST_F(AnimatedView, RotatingDirectionalLight) {
    TestScene s = accScene(AccScene::DirectionalFloor);
    s.name = "RotatingDirectionalLight";
    const glm::vec3 dir0 = s.engine.lights[0].direction;
    const float turn = 1.2f;  // radians about +Y over the motion
    const glm::quat q0 = glm::rotation(glm::vec3(0, 0, -1), dir0);
    const glm::quat q1 = glm::angleAxis(turn, glm::vec3(0, 1, 0)) * q0;
    scene::Trs pose;
    pose.rotation = q0;
    const uint32_t node = addNode(s.engine, pose);
    s.engine.lights[0].node = int(node);
    addAnimation(s.engine, {motion(node, scene::Path::Rotation, xyzw(q0), xyzw(q1))});
    const glm::mat4 cam = s.engine.camera.cameraToWorld;
    checkFrames(s, {0, 6, 11}, [&](int k) {
        const glm::vec3 dir = glm::angleAxis(progress(k) * turn, glm::vec3(0, 1, 0)) * dir0;
        return Placement{cam, glm::vec3(0.0f), dir};
    });
}

}  // namespace
}  // namespace tavs::test::scatter
