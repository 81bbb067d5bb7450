// The example host renders the default scene's scatter through the public API (its own device, depth
// pre-pass and command buffers) and must match what the engine renders for the same scene.
#include <cmath>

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

// Settings::marchScale on the host path (the host's depth, tavs's output image): the same chain as the tool
// path, within the scale's error target of the same host at scale 1, and not the scale-1 image itself.
TEST_F(HostRender, MarchScaleStaysNearScaleOne) {
    const uint32_t w = 96, h = 72;
    const host::Scene scene = hostScene();
    std::vector<float> images[2];
    for (int i = 0; i < 2; ++i) {
        host::HostOptions options = hostOptions(w, h, tavs::Method::Hybrid);
        options.settings.marchScale = i == 0 ? 1 : 2;
        host::ExampleHost app(hostDevice(), scene, options);
        for (int k = 0; k < 2; ++k) ASSERT_EQ(app.frame(double(k) / 30.0), tavs::Status::Ok);
        images[i] = app.readScatter();
    }
    ASSERT_EQ(images[0].size(), images[1].size());
    double num = 0.0, den = 0.0;
    for (size_t i = 0; i < images[0].size(); ++i) {
        if (i % 4 == 3) continue;
        const double d = double(images[1][i]) - images[0][i];
        num += d * d;
        den += double(images[0][i]) * images[0][i];
    }
    ASSERT_GT(den, 0.0);
    EXPECT_GT(num, 0.0) << "scale 2 interpolates some pixels";
    EXPECT_LE(std::sqrt(num / den), 5e-3);
}

// The temporal method at Settings::marchScale 2 on the host path: every frame equals hybrid at the same
// scale within 1e-4 of the peak, and masked frames carry the mask to the reduced grid (lowres_mask runs).
TEST_F(HostRender, TemporalAtMarchScaleEqualsHybridAtIt) {
    const host::Scene scene = hostScene();
    std::vector<std::vector<float>> images[2];
    bool reducedMask = false;
    for (int i = 0; i < 2; ++i) {
        host::HostOptions options = hostOptions(96, 72, i == 0 ? tavs::Method::Hybrid : tavs::Method::Temporal);
        options.settings.marchScale = 2;
        host::ExampleHost app(hostDevice(), scene, options);
        for (int k = 0; k < 6; ++k) {
            ASSERT_EQ(app.frame(double(k) / 30.0), tavs::Status::Ok);
            images[i].push_back(app.readScatter());
            uint32_t count = 0;
            ASSERT_EQ(app.pass().lastTimings(nullptr, 0, &count), tavs::Status::Ok);
            std::vector<tavs::PassTiming> t(count);
            ASSERT_EQ(app.pass().lastTimings(t.data(), count, &count), tavs::Status::Ok);
            for (const auto& p : t) reducedMask = reducedMask || (i == 1 && std::string(p.name) == "lowres_mask");
        }
    }
    EXPECT_TRUE(reducedMask) << "the host's moving instances must make masked frames";
    for (size_t k = 0; k < images[0].size(); ++k) {
        ASSERT_EQ(images[0][k].size(), images[1][k].size());
        float peak = 0.0f, worst = 0.0f;
        for (size_t i = 0; i < images[0][k].size(); ++i) {
            if (i % 4 == 3) continue;
            peak = std::max(peak, images[0][k][i]);
            worst = std::max(worst, std::abs(images[1][k][i] - images[0][k][i]));
        }
        ASSERT_GT(peak, 0.0f) << "frame " << k;
        EXPECT_LE(worst, 1e-4f * peak) << "frame " << k;
    }
}

// Settings::differential on the host path: masked frames correct pixels (scatter_delta runs) and the image
// equals marching them whole to within 1e-4 of the peak; off, no pixel is corrected.
TEST_F(HostRender, DifferentialReMarchingEqualsMarchingWhole) {
    const host::Scene scene = hostScene();
    std::vector<float> images[2];
    bool corrected[2] = {false, false};
    for (int i = 0; i < 2; ++i) {
        host::HostOptions options = hostOptions(96, 72, tavs::Method::Temporal);
        options.settings.differential = i == 1;
        options.shadow = host::ShadowSource::Tavs;  // a host map is not kept, so it is never corrected
        host::ExampleHost app(hostDevice(), scene, options);
        for (int k = 0; k < 6; ++k) {
            ASSERT_EQ(app.frame(double(k) / 30.0), tavs::Status::Ok);
            app.readScatter();  // the frame's timings are complete
            uint32_t count = 0;
            ASSERT_EQ(app.pass().lastTimings(nullptr, 0, &count), tavs::Status::Ok);
            std::vector<tavs::PassTiming> t(count);
            ASSERT_EQ(app.pass().lastTimings(t.data(), count, &count), tavs::Status::Ok);
            for (const auto& p : t) corrected[i] = corrected[i] || std::string(p.name) == "scatter_delta";
        }
        images[i] = app.readScatter();
    }
    EXPECT_FALSE(corrected[0]);
    EXPECT_TRUE(corrected[1]) << "the host's moving instances must make masked frames that correct pixels";
    ASSERT_EQ(images[0].size(), images[1].size());
    float peak = 0.0f, worst = 0.0f;
    for (size_t i = 0; i < images[0].size(); ++i) {
        if (i % 4 == 3) continue;
        peak = std::max(peak, images[0][i]);
        worst = std::max(worst, std::abs(images[1][i] - images[0][i]));
    }
    ASSERT_GT(peak, 0.0f);
    EXPECT_LE(worst, 1e-4f * peak);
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
