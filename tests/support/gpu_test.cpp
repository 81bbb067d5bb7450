#include "support/gpu_test.h"

#include <cstdlib>

namespace tavs::test {
namespace {
uint32_t g_seenErrors = 0;
}

vk::Context& gpuContext() {
    static std::unique_ptr<vk::Context> ctx = [] {
        vk::HeadlessOptions o;
        o.validation = vk::HeadlessOptions::defaultValidation();
        return vk::Context::createHeadless(o);
    }();
    return *ctx;
}

void expectNoNewValidationErrors() {
    auto& ctx = gpuContext();
    uint32_t now = ctx.validationErrorCount();
    EXPECT_EQ(now, g_seenErrors) << "Vulkan validation errors were reported during this test (see stderr)";
    g_seenErrors = now;
}

void GpuTest::SetUp() {
    auto& ctx = gpuContext();
    if (std::getenv("TAVS_VALIDATION") && std::string(std::getenv("TAVS_VALIDATION")) != "0") {
        ASSERT_TRUE(ctx.validationEnabled()) << "validation was requested but the layer is not active";
    }
    g_seenErrors = ctx.validationErrorCount();
}

void GpuTest::TearDown() { expectNoNewValidationErrors(); }

RenderResult renderScene(const scene::Scene& scene, const render::RendererSettings& settings, int frames, double fps) {
    auto& ctx = gpuContext();
    vk::CommandRunner runner(ctx, settings.framesInFlight);
    render::Renderer renderer(ctx, settings);
    renderer.setScene(scene);
    RenderResult r;
    r.width = settings.width;
    r.height = settings.height;
    for (int k = 0; k < frames; ++k) {
        render::FrameRequest req;
        req.time = double(k) / fps;
        if (k == frames - 1) req.readback = {render::Aov::Beauty, render::Aov::Surface, render::Aov::Depth};
        VkCommandBuffer cmd = runner.begin(uint64_t(k));
        renderer.record(cmd, uint64_t(k), req);
        runner.submit();
        runner.waitIdle();
    }
    const uint64_t last = uint64_t(frames - 1);
    r.beauty = renderer.readAov(render::Aov::Beauty, last);
    r.surface = renderer.readAov(render::Aov::Surface, last);
    r.depth = renderer.readAov(render::Aov::Depth, last);
    for (const auto& p : renderer.lastPlan().passes) r.passes.push_back(p.name);
    return r;
}

std::string sourcePath(const std::string& relative) {
    const char* env = std::getenv("TAVS_SOURCE_DIR");
    std::string root = env ? env : TAVS_TEST_SOURCE_DIR;
    return root + "/" + relative;
}

}  // namespace tavs::test
