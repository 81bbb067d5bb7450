#include "host_support.h"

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
    EXPECT_EQ(hostDevice().validationErrors(), errorsAtStart_)
        << "the host's messenger saw validation errors (see stderr)";
}

host::HostOptions hostOptions(uint32_t width, uint32_t height, tavs::Method method) {
    host::HostOptions o;
    o.width = width;
    o.height = height;
    o.framesInFlight = 2;
    o.settings.method = method;
    return o;
}

Reference engineReference(uint32_t width, uint32_t height, frame::ScatterMethod method, int frames, bool pointLight) {
    scene::Scene s = bundledScene("assets/default_scene.glb");
    if (pointLight) s.lights[0].type = scene::LightType::Point;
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
    TestRenderer run(s, r);
    for (int k = 0; k < frames; ++k) {
        std::vector<render::Aov> readback;
        if (k == frames - 1) readback = {render::Aov::Scatter, render::Aov::Depth};
        run.frame(uint64_t(k), animationFrame(k, 30.0, std::move(readback)));
    }
    const uint64_t last = uint64_t(frames - 1);
    return {run.renderer().readAov(render::Aov::Scatter, last), run.renderer().readAov(render::Aov::Depth, last)};
}

}  // namespace tavs::test
