// Several VolumetricPass objects on one VkDevice and queue (split screen, a reflection view): two passes
// with different scenes, methods, resolutions and settings, over 100 interleaved frames, recorded into
// different command buffers and into the same one. At checkpoints each pass's scatter image equals the
// one it gives when it runs alone on the device, and validation (synchronization validation included)
// stays clean on the host's device.
#include <cmath>
#include <cstdio>
#include <cstring>
#include <string>
#include <vector>

#include <glm/gtc/type_ptr.hpp>
#include <gtest/gtest.h>

#include "api/host_support.h"
#include "host_renderer.h"
#include "support/gpu_test.h"

namespace tavs::test {
namespace {

constexpr int kFrames = 100;
constexpr int kCheckEvery = 33;  // frames 0, 33, 66, 99

struct PassConfig {
    const char* scene;
    tavs::Method method;
    uint32_t width, height, steps, shadowMapSize;
    double fps;  // animation time t = k / fps
};
const PassConfig kA{"assets/default_scene.glb", tavs::Method::Temporal, 64, 48, 32, 256, 30.0};
const PassConfig kB{"assets/box_room.glb", tavs::Method::Hybrid, 40, 30, 48, 512, 24.0};

const host::Scene& sceneOf(const PassConfig& c) {
    static const host::Scene a = host::loadScene(sourcePath(kA.scene));
    static const host::Scene b = host::loadScene(sourcePath(kB.scene));
    return std::strcmp(c.scene, kA.scene) == 0 ? a : b;
}

host::HostOptions optionsOf(const PassConfig& c) {
    host::HostOptions o = hostOptions(c.width, c.height, c.method);
    o.settings.steps = c.steps;
    o.settings.shadowMapSize = c.shadowMapSize;
    o.shadow = host::ShadowSource::Tavs;
    return o;
}

bool checkpoint(int k) { return k % kCheckEvery == 0; }

using Checkpoints = std::vector<std::vector<float>>;

Checkpoints alone(const PassConfig& c) {
    host::ExampleHost app(hostDevice(), sceneOf(c), optionsOf(c));
    Checkpoints out;
    for (int k = 0; k < kFrames; ++k) {
        EXPECT_EQ(app.frame(double(k) / c.fps), tavs::Status::Ok);
        if (checkpoint(k)) out.push_back(app.readScatter());
    }
    return out;
}

// Equal within float rounding: the same shaders on the same inputs (lavapipe is deterministic, so in
// practice bit-identical; the bound allows a driver that is not).
void expectSame(const std::vector<float>& got, const std::vector<float>& want, const char* what, int k) {
    ASSERT_EQ(got.size(), want.size());
    float peak = 0.0f, worst = 0.0f;
    for (size_t i = 0; i < want.size(); ++i) {
        peak = std::max(peak, std::fabs(want[i]));
        worst = std::max(worst, std::fabs(got[i] - want[i]));
    }
    ASSERT_GT(peak, 0.0f) << what << " frame " << k << " scatters nothing";
    if (worst > 0.0f) std::printf("%s frame %d: max |diff| %g of peak %g\n", what, k, worst, peak);
    EXPECT_LE(worst, 1e-6f * peak) << what << " frame " << k << ": max |diff| " << worst << " (peak " << peak << ")";
}

class MultiPass : public HostTest {};

TEST_F(MultiPass, InterleavedInDifferentCommandBuffersEqualsEachAlone) {
    const Checkpoints refA = alone(kA), refB = alone(kB);
    host::ExampleHost a(hostDevice(), sceneOf(kA), optionsOf(kA));
    host::ExampleHost b(hostDevice(), sceneOf(kB), optionsOf(kB));
    size_t c = 0;
    for (int k = 0; k < kFrames; ++k) {
        ASSERT_EQ(a.frame(double(k) / kA.fps), tavs::Status::Ok);
        ASSERT_EQ(b.frame(double(k) / kB.fps), tavs::Status::Ok);
        if (!checkpoint(k)) continue;
        expectSame(a.readScatter(), refA[c], "pass A", k);
        expectSame(b.readScatter(), refB[c], "pass B", k);
        ++c;
    }
}

// Pass B is recorded into pass A's command buffer, after A (its own depth pre-pass, then tavs), through
// the host's after-tavs hook.
TEST_F(MultiPass, RecordedIntoOneCommandBufferEqualsEachAlone) {
    const Checkpoints refA = alone(kA), refB = alone(kB);
    host::Device& device = hostDevice();
    host::ExampleHost a(device, sceneOf(kA), optionsOf(kA));
    host::ExampleHost b(device, sceneOf(kB), optionsOf(kB));  // B's pass, meshes and depth image; never submits
    host::DepthPrepass prepassB(device);
    VkImageLayout depthLayoutB = VK_IMAGE_LAYOUT_UNDEFINED;
    tavs::FrameOutputs outB;
    tavs::Status statusB = tavs::Status::Ok;
    int k = 0;
    host::FrameHooks hooks;
    hooks.afterTavs = [&](VkCommandBuffer cmd, const tavs::FrameOutputs&) {
        tavs::FrameInputs in = b.inputs(double(k) / kB.fps);
        const host::Image& depth = b.depth();
        host::imageBarrier(
            cmd, depth.image, VK_IMAGE_ASPECT_DEPTH_BIT, depthLayoutB, VK_IMAGE_LAYOUT_DEPTH_ATTACHMENT_OPTIMAL,
            VK_PIPELINE_STAGE_2_EARLY_FRAGMENT_TESTS_BIT | VK_PIPELINE_STAGE_2_LATE_FRAGMENT_TESTS_BIT |
                VK_PIPELINE_STAGE_2_FRAGMENT_SHADER_BIT | VK_PIPELINE_STAGE_2_COMPUTE_SHADER_BIT,
            VK_ACCESS_2_DEPTH_STENCIL_ATTACHMENT_WRITE_BIT,
            VK_PIPELINE_STAGE_2_EARLY_FRAGMENT_TESTS_BIT | VK_PIPELINE_STAGE_2_LATE_FRAGMENT_TESTS_BIT,
            VK_ACCESS_2_DEPTH_STENCIL_ATTACHMENT_READ_BIT | VK_ACCESS_2_DEPTH_STENCIL_ATTACHMENT_WRITE_BIT);
        const glm::mat4 viewProj = glm::make_mat4(in.camera.projection) * glm::make_mat4(in.camera.view);
        prepassB.record(cmd, depth, sceneOf(kB), b.meshes(), b.world(), viewProj);
        in.depth.image = depth.image;
        in.depth.view = depth.view;
        in.depth.format = host::kDepthFormat;
        in.depth.layout = VK_IMAGE_LAYOUT_DEPTH_ATTACHMENT_OPTIMAL;
        in.depth.stages = VK_PIPELINE_STAGE_2_EARLY_FRAGMENT_TESTS_BIT | VK_PIPELINE_STAGE_2_LATE_FRAGMENT_TESTS_BIT;
        in.depth.access =
            VK_ACCESS_2_DEPTH_STENCIL_ATTACHMENT_READ_BIT | VK_ACCESS_2_DEPTH_STENCIL_ATTACHMENT_WRITE_BIT;
        statusB = b.pass().record(cmd, in, &outB);
        if (statusB == tavs::Status::Ok) depthLayoutB = outB.depthLayout;
    };
    size_t c = 0;
    for (k = 0; k < kFrames; ++k) {
        ASSERT_EQ(a.frame(a.inputs(double(k) / kA.fps), nullptr, &hooks), tavs::Status::Ok);
        ASSERT_EQ(statusB, tavs::Status::Ok) << "frame " << k;
        if (!checkpoint(k)) continue;
        expectSame(a.readScatter(), refA[c], "pass A", k);
        expectSame(host::readRgba32f(device, outB.scatterImage, kB.width, kB.height, outB.scatterLayout,
                                     VK_PIPELINE_STAGE_2_FRAGMENT_SHADER_BIT | VK_PIPELINE_STAGE_2_COMPUTE_SHADER_BIT,
                                     VK_ACCESS_2_SHADER_SAMPLED_READ_BIT),
                   refB[c], "pass B", k);
        ++c;
    }
}

}  // namespace
}  // namespace tavs::test
