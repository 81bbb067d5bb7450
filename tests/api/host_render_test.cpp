// The example host renders the default scene's scatter through the public API (its own device, depth
// pre-pass and command buffers) and must match what the engine renders for the same scene.
#include <gtest/gtest.h>

#include "host_support.h"

namespace tavs::test {
namespace {

// The default scene's light as a point light at the same place (LightType::Point through the API).
host::Scene pointLitScene() {
    host::Scene s = hostScene();
    s.lights[0].light.type = tavs::LightType::Point;
    return s;
}

void expectMatchesEngine(tavs::Method method, frame::ScatterMethod engineMethod, bool pointLight = false) {
    const uint32_t w = 96, h = 72;
    const int frames = 3;
    host::HostOptions options = hostOptions(w, h, method);
    options.shadow = host::ShadowSource::Tavs;  // tavs's own shadow map, as the engine renders it
    const host::Scene scene = pointLight ? pointLitScene() : hostScene();  // the host keeps a reference
    host::ExampleHost app(hostDevice(), scene, options);
    for (int k = 0; k < frames; ++k) ASSERT_EQ(app.frame(double(k) / 30.0), tavs::Status::Ok);
    const std::vector<float> got = app.readScatter();
    expectScatterMatches(got, engineReference(w, h, engineMethod, frames, pointLight), w, h);
}

class HostRender : public HostTest {};

TEST_F(HostRender, HybridScatterMatchesTheEngine) {
    expectMatchesEngine(tavs::Method::Hybrid, frame::ScatterMethod::Hybrid);
}

TEST_F(HostRender, TemporalScatterMatchesTheEngine) {
    expectMatchesEngine(tavs::Method::Temporal, frame::ScatterMethod::Temporal);
}

TEST_F(HostRender, PointLightMatchesTheEngine) {
    expectMatchesEngine(tavs::Method::Temporal, frame::ScatterMethod::Temporal, /*pointLight*/ true);
}

// A host shadow map cannot stand for a point light's six cube faces: the frame is refused as Unsupported.
TEST_F(HostRender, PointLightRefusesAHostShadowMap) {
    host::HostOptions options = hostOptions(48, 36, tavs::Method::Hybrid);
    options.shadow = host::ShadowSource::Host;
    const host::Scene scene = pointLitScene();
    host::ExampleHost app(hostDevice(), scene, options);
    EXPECT_EQ(app.frame(0.0), tavs::Status::Unsupported);
}

}  // namespace
}  // namespace tavs::test
