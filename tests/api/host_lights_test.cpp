// Several lights through the public API (FrameInputs::light, then additionalLights): spot, point and
// directional mixed, with their ranges, match the engine's render of the same scene; the temporal method
// stays exact with two lights and a moving occluder (light 0 with the host's shadow map, light 1 with
// tavs's); bad light inputs are refused with the field named; and a host built against the 0.4 header
// (one light, no range) gets the image the 0.5 path gives for the same inputs.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "host_support.h"
#include "support/gpu_test.h"
#include "support/image_diff.h"

namespace tavs::test {
namespace {

constexpr uint32_t kW = 96, kH = 72;
constexpr int kFrames = 3;

// The default scene without its ceiling (so a directional light reaches in), its own spot light first,
// then for two a point light and for three a directional one, as the host and as the engine have it.
struct TwinScene {
    host::Scene host;
    scene::Scene engine;
};

TwinScene mixedLights(size_t count, float spotRange = 0.0f, float pointRange = 0.0f) {
    TwinScene t{withoutCeiling(hostScene()), bundledScene("assets/default_scene.glb")};
    removeCeiling(t.engine);
    t.host.lights[0].light.range = spotRange;
    t.engine.lights[0].range = spotRange;
    if (count > 1) {
        PlacedLight point;
        point.type = tavs::LightType::Point;
        point.position = {-1.4f, 2.4f, 1.1f};
        point.color = {0.6f, 0.8f, 1.0f};
        point.intensity = 3.0f;
        point.range = pointRange;
        addLight(t.host, t.engine, point);
    }
    if (count > 2) {
        PlacedLight sun;
        sun.type = tavs::LightType::Directional;
        sun.direction = {0.3f, -1.0f, 0.2f};  // from the bounds markers' corners, away from the room
        sun.intensity = 4.0f;
        addLight(t.host, t.engine, sun);
    }
    matchHostLightBounds(t.host, t.engine);
    return t;
}

std::vector<std::string> passNames(host::ExampleHost& app) {
    uint32_t count = 0;
    EXPECT_EQ(app.pass().lastTimings(nullptr, 0, &count), tavs::Status::Ok);
    std::vector<tavs::PassTiming> t(count);
    EXPECT_EQ(app.pass().lastTimings(t.data(), count, &count), tavs::Status::Ok);
    std::vector<std::string> names;
    for (uint32_t i = 0; i < count; ++i) names.push_back(t[i].name);
    return names;
}

bool has(const std::vector<std::string>& names, const std::string& name) {
    for (const auto& n : names)
        if (n == name) return true;
    return false;
}

// The comparisons' tolerance (expectScatterMatches) with a margin: a change larger than this would fail them.
constexpr float kDetectable = 4.0f * 5e-4f;

// The host's scatter at frame kFrames - 1 (tavs's own shadow maps for every light).
std::vector<float> hostScatter(const host::Scene& scene, tavs::Method method, std::vector<std::string>* passes) {
    host::HostOptions o = hostOptions(kW, kH, method);
    o.shadow = host::ShadowSource::Tavs;
    host::ExampleHost app(hostDevice(), scene, o);
    for (int k = 0; k < kFrames; ++k) EXPECT_EQ(app.frame(double(k) / 30.0), tavs::Status::Ok);
    std::vector<float> out = app.readScatter();
    if (passes) *passes = passNames(app);
    return out;
}

void expectMatchesEngine(size_t lights, tavs::Method method, frame::ScatterMethod engineMethod) {
    const TwinScene t = mixedLights(lights);
    ASSERT_EQ(t.host.lights.size(), lights);
    std::vector<std::string> passes;
    const std::vector<float> got = hostScatter(t.host, method, &passes);
    // Every light has its own passes and the published image is their sum (the newest timed frame may be
    // an earlier one than the last, which has the same passes for hybrid).
    if (method == tavs::Method::Hybrid) {
        for (size_t i = 0; i < lights; ++i)
            EXPECT_TRUE(has(passes, "scatter_hybrid[light " + std::to_string(i) + "]")) << "light " << i;
        EXPECT_TRUE(has(passes, "scatter_sum"));
    }
    expectScatterMatches(got, engineReference(t.engine, kW, kH, engineMethod, kFrames), kW, kH);
    // The last light changes the image by more than the tolerance (a dropped light would fail above).
    const ImageDiff withoutLast = diffAgainst(hostScatter(mixedLights(lights - 1).host, method, nullptr), got);
    std::printf("without light %zu: max |diff| / peak %.3g\n", lights - 1,
                double(withoutLast.worst / withoutLast.peak));
    EXPECT_GT(withoutLast.worst, kDetectable * withoutLast.peak);
}

class HostLights : public HostTest {};

TEST_F(HostLights, SpotAndPointMatchTheEngine) {
    expectMatchesEngine(2, tavs::Method::Hybrid, frame::ScatterMethod::Hybrid);
}

TEST_F(HostLights, SpotPointAndDirectionalMatchTheEngine) {
    expectMatchesEngine(3, tavs::Method::Hybrid, frame::ScatterMethod::Hybrid);
}

TEST_F(HostLights, SpotPointAndDirectionalMatchTheEngineTemporal) {
    expectMatchesEngine(3, tavs::Method::Temporal, frame::ScatterMethod::Temporal);
}

// Light::range through the API is the engine's range: the same image as the engine's with the ranges,
// which differ from the image without them by more than the comparison's tolerance (so a dropped range
// would fail it).
TEST_F(HostLights, RangeMatchesTheEngine) {
    const TwinScene t = mixedLights(2, /*spotRange*/ 5.0f, /*pointRange*/ 2.5f);
    const std::vector<float> got = hostScatter(t.host, tavs::Method::Hybrid, nullptr);
    expectScatterMatches(got, engineReference(t.engine, kW, kH, frame::ScatterMethod::Hybrid, kFrames), kW, kH);
    const std::vector<float> unranged = hostScatter(mixedLights(2).host, tavs::Method::Hybrid, nullptr);
    const ImageDiff d = diffAgainst(got, unranged);
    std::printf("range vs no range: max |diff| / peak %.3g\n", double(d.worst / d.peak));
    EXPECT_GT(d.worst, kDetectable * d.peak) << "the ranges should dim the medium far from the lights";
}

// Temporal equals hybrid frame by frame with two lights while the occluder moves: light 0 with the host's
// own shadow map, light 1 (a point light) with tavs's.
TEST_F(HostLights, TemporalEqualsHybridWithTwoLights) {
    const TwinScene t = mixedLights(2);
    const int frames = 10;
    auto run = [&](tavs::Method method, std::vector<std::string>* modes) {
        host::HostOptions o = hostOptions(kW, kH, method);
        o.shadow = host::ShadowSource::Host;
        host::ExampleHost app(hostDevice(), t.host, o);
        return hostFrames(app, frames, modes);
    };
    std::vector<std::string> modes;
    const auto temporal = run(tavs::Method::Temporal, &modes);
    const auto hybrid = run(tavs::Method::Hybrid, nullptr);
    int masked = 0;
    float worst = 0.0f;
    for (int k = 0; k < frames; ++k) {
        const ImageDiff d = diffAgainst(temporal[size_t(k)], hybrid[size_t(k)]);
        ASSERT_GT(d.peak, 0.0f);
        worst = std::max(worst, d.worst / d.peak);
        EXPECT_LE(d.worst, 1e-4f * d.peak) << "frame " << k << " (" << modes[size_t(k)] << ")";
        masked += modes[size_t(k)] == "masked";
    }
    std::printf("two lights: temporal vs hybrid, %d masked frames of %d, worst max |diff| / peak %.3g\n", masked,
                frames, double(worst));
    EXPECT_GE(masked, frames / 2) << "the temporal method should mask most frames of the default animation";
}

// Each bad light input: InvalidArgument, nothing recorded, and a log line naming the field.
TEST_F(HostLights, BadLightsAreRefusedWithTheFieldNamed) {
    const TwinScene t = mixedLights(2);
    host::HostOptions o = hostOptions(32, 24, tavs::Method::Temporal);
    o.settings.shadowMapSize = 256;  // eight lights' maps (seven of them point lights' six faces) stay small
    host::ExampleHost app(hostDevice(), t.host, o);
    auto expectRefused = [&](const tavs::FrameInputs& in, const std::string& field) {
        ::testing::internal::CaptureStderr();
        const tavs::Status s = app.frame(in);
        const std::string log = ::testing::internal::GetCapturedStderr();
        EXPECT_EQ(s, tavs::Status::InvalidArgument) << field;
        EXPECT_NE(log.find(field), std::string::npos) << "the log should name " << field << ":\n" << log;
    };
    const tavs::FrameInputs good = app.inputs(0.0);
    ASSERT_EQ(good.additionalLightCount, 1u);
    std::vector<tavs::Light> eight(8, good.additionalLights[0]);
    tavs::FrameInputs nine = good;
    nine.additionalLights = eight.data();
    nine.additionalLightCount = 8;
    expectRefused(nine, "additionalLightCount");
    tavs::FrameInputs null = good;
    null.additionalLights = nullptr;
    expectRefused(null, "additionalLights is null");
    tavs::FrameInputs negative = good;
    negative.light.range = -1.0f;
    expectRefused(negative, "light.range");
    tavs::Light nanRange = good.additionalLights[0];
    nanRange.range = std::nanf("");
    tavs::FrameInputs nan = good;
    nan.additionalLights = &nanRange;
    expectRefused(nan, "additionalLights[0].range");
    tavs::Light badType = good.additionalLights[0];
    badType.type = tavs::LightType(7);
    tavs::FrameInputs type = good;
    type.additionalLights = &badType;
    expectRefused(type, "additionalLights[0].type");
    // Nothing was recorded by the failed calls; eight lights in all are fine.
    tavs::FrameInputs full = good;
    full.additionalLights = eight.data();
    full.additionalLightCount = 7;
    ASSERT_EQ(app.frame(full), tavs::Status::Ok);
    EXPECT_GT(rgbPeak(app.readScatter()), 0.0f);
}

// A host built against the 0.4 header passes the 0.4 FrameInputs (its Light has no range, nothing follows
// `reset`): the library reads that layout and renders what the 0.5 path renders for the same frame.
TEST_F(HostLights, AnOlderHeaderPassesTheOlderFrameInputs) {
    for (tavs::Method method : {tavs::Method::Hybrid, tavs::Method::Temporal}) {
        SCOPED_TRACE("method " + std::to_string(int(method)));
        const host::HostOptions now = hostOptions(kW, kH, method);
        host::ExampleHost current(hostDevice(), hostScene(), now);
        host::ExampleHost older(hostDevice(), hostScene(), olderHeaderOptions(now, TAVS_MAKE_VERSION(0, 4, 0)));
        for (int k = 0; k < kFrames; ++k) {
            ASSERT_EQ(current.frame(double(k) / 30.0), tavs::Status::Ok);
            ASSERT_EQ(older.frame(double(k) / 30.0), tavs::Status::Ok);
            const std::vector<float> a = older.readScatter(), b = current.readScatter();
            ASSERT_GT(rgbPeak(b), 0.0f);
            EXPECT_TRUE(sameBits(a, b)) << "frame " << k << ": max |diff| " << diffAgainst(a, b).worst;
        }
    }
}

}  // namespace
}  // namespace tavs::test
