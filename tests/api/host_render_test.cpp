// The example host renders the default scene's scatter through the public API (its own device, depth
// pre-pass and command buffers) and must match what the engine renders for the same scene.
#include <algorithm>
#include <cmath>
#include <cstdio>

#include <gtest/gtest.h>

#include "host_support.h"
#include "support/gpu_test.h"
#include "support/image_diff.h"

namespace tavs::test {
namespace {

// A silhouette pixel: the engine's distance varies by more than 2% over its 3x3 neighbourhood. There the
// host's rasterised depth and tavs's own surface pass may disagree on which surface the pixel sees.
bool nearEdge(const std::vector<float>& dist, uint32_t w, uint32_t h, uint32_t x, uint32_t y) {
    const float d = dist[(size_t(y) * w + x) * 4];
    for (int dy = -1; dy <= 1; ++dy)
        for (int dx = -1; dx <= 1; ++dx) {
            const int nx = int(x) + dx, ny = int(y) + dy;
            if (nx < 0 || ny < 0 || nx >= int(w) || ny >= int(h)) return true;
            if (std::abs(dist[(size_t(ny) * w + size_t(nx)) * 4] - d) > 0.02f * d) return true;
        }
    return false;
}

// The default scene's light as a point light at the same place (LightType::Point through the API).
host::Scene pointLitScene() {
    host::Scene s = hostScene();
    s.light.type = tavs::LightType::Point;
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
    const Reference ref = engineReference(w, h, engineMethod, frames, pointLight);
    ASSERT_EQ(got.size(), ref.scatter.size());
    const float peak = rgbPeak(ref.scatter);
    ASSERT_GT(peak, 0.0f);
    double worst = 0.0;
    size_t compared = 0, bad = 0;
    for (uint32_t y = 0; y < h; ++y)
        for (uint32_t x = 0; x < w; ++x) {
            if (nearEdge(ref.distance, w, h, x, y)) continue;
            ++compared;
            for (int c = 0; c < 3; ++c) {
                const size_t i = (size_t(y) * w + x) * 4 + size_t(c);
                ASSERT_TRUE(std::isfinite(got[i]));
                const double e = std::abs(double(got[i]) - double(ref.scatter[i])) / double(peak);
                worst = std::max(worst, e);
                // Bounded by the depth-buffer round trip (D32F depth -> distance, ~1e-5 relative at these
                // ranges) feeding the closed-form integral and the shadow-volume interval ends.
                if (e > 5e-4) ++bad;  // measured worst: 5.7e-5 at 96x72
            }
        }
    std::printf("host vs engine scatter: %zu interior pixels, worst |diff| / peak = %.3g, %zu over 5e-4\n", compared,
                worst, bad);
    EXPECT_GT(compared, size_t(w) * h / 2) << "too many pixels excluded as edges";
    EXPECT_EQ(bad, 0u) << "worst |diff| / peak = " << worst;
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
