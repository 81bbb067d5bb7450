// Shared set-up for tests that render on lavapipe: one headless context per test binary with the
// validation layer (synchronization validation included) and a messenger counting errors. Every test
// checks at its end that no validation error was reported while it ran.
#pragma once
#include <memory>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "render/renderer.h"
#include "scene/scene.h"
#include "vk/command_runner.h"
#include "vk/context.h"

namespace tavs::test {

// The process-wide context (created on first use; validation on unless TAVS_VALIDATION=0).
vk::Context& gpuContext();

// Fails the current test if validation errors were reported since the last call.
void expectNoNewValidationErrors();

// A test fixture that checks validation after every test.
class GpuTest : public ::testing::Test {
protected:
    void SetUp() override;
    void TearDown() override;
};

struct RenderResult {
    std::vector<float> beauty, surface, depth;  // RGBA float per pixel, row 0 at the top
    uint32_t width = 0, height = 0;
    std::vector<std::string> passes;  // names of passes that ran in the last frame
};

// Whether a pass of this name is in the renderer's last frame graph (after culling).
bool inPlan(const render::Renderer& r, const std::string& pass);

// The request for frame k of an animation played at `fps`: t = k / fps, the previous frame's time before it.
render::FrameRequest animationFrame(int k, double fps, std::vector<render::Aov> readback = {});

// A renderer on the test context showing `scene`, with the command runner that renders its frames.
class TestRenderer {
public:
    TestRenderer(const scene::Scene& scene, const render::RendererSettings& settings, uint32_t framesInFlight = 1);
    // Records frame `index` with `request`, submits it and waits until the device has finished it.
    void frame(uint64_t index, const render::FrameRequest& request);
    render::Renderer& renderer() { return renderer_; }

private:
    vk::CommandRunner runner_;
    render::Renderer renderer_;
};

// Renders `frames` frames of `scene` (t = k / fps) and reads back the last frame's AOVs.
RenderResult renderScene(const scene::Scene& scene, const render::RendererSettings& settings, int frames = 1,
                         double fps = 30.0);

// Path of a file under the source tree (TAVS_SOURCE_DIR from ctest's environment, or the compile-time one).
std::string sourcePath(const std::string& relative);

// A scene bundled with the sources (path relative to the source tree), loaded with the engine's defaults.
scene::Scene bundledScene(const std::string& relative);

// The three scatter methods as a test parameter, and their names in the test's name ("Full", ...).
inline auto allScatterMethods() {
    return ::testing::Values(frame::ScatterMethod::Full, frame::ScatterMethod::Hybrid, frame::ScatterMethod::Temporal);
}
std::string scatterMethodParamName(const ::testing::TestParamInfo<frame::ScatterMethod>& p);

}  // namespace tavs::test
