#include "host_support.h"

#include "scene/defaults.h"
#include "scene/gltf_loader.h"
#include "support/gpu_test.h"
#include "vk/command_runner.h"

namespace tavs::test {

host::Device& hostDevice() {
    static std::unique_ptr<host::Device> device = [] {
        host::DeviceOptions o;
        o.validation = true;
        return std::make_unique<host::Device>(o);
    }();
    return *device;
}

const host::Scene& hostScene() {
    static const host::Scene scene = host::loadScene(sourcePath("assets/default_scene.glb"));
    return scene;
}

void HostTest::SetUp() {
    ASSERT_TRUE(hostDevice().validationEnabled());
    errorsAtStart_ = hostDevice().validationErrors();
}

void HostTest::TearDown() {
    EXPECT_EQ(hostDevice().validationErrors(), errorsAtStart_) << "the host's messenger saw validation errors (see stderr)";
}

host::HostOptions hostOptions(uint32_t width, uint32_t height, tavs::Method method) {
    host::HostOptions o;
    o.width = width;
    o.height = height;
    o.framesInFlight = 2;
    o.settings.method = method;
    return o;
}

Reference engineReference(uint32_t width, uint32_t height, frame::ScatterMethod method, int frames) {
    scene::Scene s = scene::loadScene(sourcePath("assets/default_scene.glb"));
    scene::applyDefaults(s);
    // The same settings tavs::Settings' defaults give the API's renderer.
    const tavs::Settings api;
    render::RendererSettings r;
    r.width = width;
    r.height = height;
    r.method = method;
    r.steps = api.steps;
    r.shadow.size = api.shadowMapSize;
    r.shadow.biasConstant = api.shadowBiasConstant;
    r.shadow.biasSlope = api.shadowBiasSlope;
    r.maskDilationTexels = api.maskDilationTexels;
    auto& ctx = gpuContext();
    vk::CommandRunner runner(ctx, 1);
    render::Renderer renderer(ctx, r);
    renderer.setScene(s);
    for (int k = 0; k < frames; ++k) {
        render::FrameRequest req;
        req.time = double(k) / 30.0;
        if (k == frames - 1) req.readback = {render::Aov::Scatter, render::Aov::Depth};
        VkCommandBuffer cmd = runner.begin(uint64_t(k));
        renderer.record(cmd, uint64_t(k), req);
        runner.submit();
        runner.waitIdle();
    }
    return {renderer.readAov(render::Aov::Scatter, uint64_t(frames - 1)), renderer.readAov(render::Aov::Depth, uint64_t(frames - 1))};
}

}  // namespace tavs::test
