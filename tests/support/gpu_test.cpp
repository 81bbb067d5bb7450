#include "support/gpu_test.h"

#include <algorithm>
#include <cstdlib>

#include "scene/defaults.h"
#include "scene/gltf_loader.h"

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

bool inPlan(const render::Renderer& r, const std::string& pass) {
    const auto& p = r.lastPlan().passes;
    return std::any_of(p.begin(), p.end(), [&](const auto& c) { return c.name == pass; });
}

render::FrameRequest animationFrame(int k, double fps, std::vector<render::Aov> readback) {
    render::FrameRequest req;
    req.time = double(k) / fps;
    req.readback = std::move(readback);
    return req;
}

TestRenderer::TestRenderer(const scene::Scene& scene, const render::RendererSettings& settings, uint32_t framesInFlight)
    : runner_(gpuContext(), framesInFlight), renderer_(gpuContext(), settings) {
    renderer_.setScene(scene);
}

void TestRenderer::frame(uint64_t index, const render::FrameRequest& request) {
    VkCommandBuffer cmd = runner_.begin(index);
    renderer_.record(cmd, index, request);
    runner_.submit();
    runner_.waitIdle();
}

RenderResult renderScene(const scene::Scene& scene, const render::RendererSettings& settings, int frames, double fps) {
    TestRenderer run(scene, settings, settings.framesInFlight);
    render::Renderer& renderer = run.renderer();
    RenderResult r;
    r.width = settings.width;
    r.height = settings.height;
    for (int k = 0; k < frames; ++k) {
        std::vector<render::Aov> readback;
        if (k == frames - 1) readback = {render::Aov::Beauty, render::Aov::Surface, render::Aov::Depth};
        run.frame(uint64_t(k), animationFrame(k, fps, std::move(readback)));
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

std::string scatterMethodParamName(const ::testing::TestParamInfo<frame::ScatterMethod>& p) {
    switch (p.param) {
        case frame::ScatterMethod::Full: return "Full";
        case frame::ScatterMethod::Hybrid: return "Hybrid";
        case frame::ScatterMethod::Temporal: return "Temporal";
    }
    return "Unknown";
}

scene::Scene bundledScene(const std::string& relative) {
    scene::Scene s = scene::loadScene(sourcePath(relative));
    scene::applyDefaults(s);
    return s;
}

}  // namespace tavs::test
