// Several lights: the scatter AOV of two and three lights of mixed types against the double reference
// (the in-scatter is linear in the lights, so the truth is the sum of each light's reference), and the
// scatter and surface AOVs of several lights against the sum of each light rendered alone.
#include "scatter/scatter_fixture.h"

namespace tavs::test::scatter {
namespace {

constexpr uint32_t kSize = 64;
constexpr uint32_t kShadow = 512;
constexpr double kFloor = 0.05;

// An open floor with a box and a sphere, seen from above (every ray stays inside the directional light's
// shadow box, as in the single-light DirectionalFloor scene); a spot, a point and a directional light.
TestScene mixedScene(size_t lights) {
    TestScene s;
    s.name = std::to_string(lights) + "Lights";
    addFloor(s, -8, 8, -8, 8, 0);
    addBox(s, {-0.6f, 0.8f, -0.6f}, {0.6f, 1.6f, 0.6f});
    addSphere(s, {1.3f, 1.0f, -0.9f}, 0.35f, 96, 192);
    setMedium(s, {0.02f, 0.02f, 0.02f}, {0.05f, 0.06f, 0.07f}, 0.3f);
    setCamera(s, {0.0f, 4.0f, 3.0f}, {0.0f, 0.0f, 0.0f}, 0.9f);
    setSpot(s, {0.4f, 3.2f, 0.3f}, {-0.1f, -1.0f, -0.05f}, 0.4f, 0.7f, 14.0f, 0);
    setPoint(s, {-1.4f, 2.4f, 1.1f}, 6.0f, 1);
    s.engine.lights[1].color = {0.6f, 0.8f, 1.0f};
    if (lights > 2) setDirectional(s, {0.3f, -1.0f, 0.2f}, 1.5f, 2);
    finishScene(s.engine);
    return s;
}

// The frame as light i alone saw it (for the single-light reference and edge-mask helpers).
Frame lightFrame(const Frame& f, size_t i) {
    Frame one = f;
    one.light = f.lights[i];
    return one;
}

using Param = std::tuple<size_t, frame::ScatterMethod>;

class MultiLightVsReference : public GpuTest, public ::testing::WithParamInterface<Param> {};

// The single lights' bound: 1% relative RMSE over the whole image; away from every light's shadow edges
// each pixel within 2.5e-2 but for the few outliers each light's volumes may add (point_light_test.cpp).
TEST_P(MultiLightVsReference, SumOfTheLightsWithinOnePercent) {
    const auto [count, method] = GetParam();
    const TestScene s = mixedScene(count);
    const Frame f = render(s.engine, settingsFor(kSize, method, 64, kShadow));
    ASSERT_TRUE(f.scatterActive);
    ASSERT_EQ(f.lights.size(), count);
    // Every light has its own passes, named for it, and the scatter AOV is their sum.
    for (size_t i = 0; i < count; ++i) {
        const std::string tag = "[light " + std::to_string(i) + "]";
        EXPECT_TRUE(contains(f.plan, "shadow_map" + tag)) << tag;
        EXPECT_TRUE(contains(
            f.plan, std::string(method == frame::ScatterMethod::Full ? "scatter_full" : "scatter_hybrid") + tag))
            << tag;
    }
    EXPECT_TRUE(contains(f.plan, "scatter_sum"));
    std::vector<dvec3> ref(size_t(kSize) * kSize, dvec3(0.0));
    std::vector<bool> edge(ref.size(), false);
    for (size_t i = 0; i < count; ++i) {
        const Frame one = lightFrame(f, i);
        const std::vector<dvec3> r = reference(s, one);
        const double delta = 1.5 * texelWidth(one.light, kShadow, occluderReach(s, one.light));
        const std::vector<bool> e = edgeMask(s, one, r, delta, 0.05, kFloor);
        for (size_t p = 0; p < ref.size(); ++p) {
            ref[p] += r[p];
            edge[p] = edge[p] || e[p];
        }
    }
    const ErrorStats e = compare(f.scatter, ref, &edge, kFloor);
    std::printf("[%s/%s] relRMSE %.4e  maxRelAway %.4e  edge band %zu px: RMS %.3e max %.3e of peak\n", s.name.c_str(),
                methodName(method), e.relRmse, e.maxRelAway, e.edgePixels, e.edgeRms, e.edgeMax);
    ASSERT_GT(e.peak, 0.0);
    EXPECT_LT(e.edgePixels, size_t(kSize) * kSize * 3 / 4);
    EXPECT_LE(e.relRmse, 1e-2);
    const size_t kOutliers = 4 * count;
    const size_t outliers = countAwayFromEdges(f.scatter, ref, edge, 2.5e-2, kFloor * e.mean);
    std::printf("    %zu pixels away from edges over 2.5e-2\n", outliers);
    EXPECT_LE(outliers, kOutliers);
    if (::testing::Test::HasFailure())
        writeFailureImages(s.name + "_" + methodName(method), f.scatter, ref, kSize, kSize);
}

INSTANTIATE_TEST_SUITE_P(Scenes, MultiLightVsReference,
                         ::testing::Combine(::testing::Values(size_t(2), size_t(3)),
                                            ::testing::Values(frame::ScatterMethod::Full,
                                                              frame::ScatterMethod::Hybrid)),
                         [](const ::testing::TestParamInfo<Param>& p) {
                             return std::to_string(std::get<0>(p.param)) + "Lights_" + methodName(std::get<1>(p.param));
                         });

// Each light's passes see exactly what they see when the light is alone (its own uniform slice, shadow
// map, volumes and march), so the AOVs of all lights are the sums of the lights alone up to the float
// rounding of the sum (the ambient term is off: it is added once, not per light).
TEST_F(GpuTest, LightsSumToEachLightAlone) {
    const TestScene s = mixedScene(3);
    render::RendererSettings settings = settingsFor(kSize, frame::ScatterMethod::Hybrid, 64, kShadow);
    settings.surface.ambient = glm::vec3(0.0f);
    const Frame all = render(s.engine, settings);
    std::vector<Frame> alone;
    for (size_t i = 0; i < s.engine.lights.size(); ++i) {
        scene::Scene one = s.engine;
        one.lights = {s.engine.lights[i]};
        alone.push_back(render(one, settings));
        EXPECT_TRUE(contains(alone.back().plan, "scatter_hybrid")) << "one light keeps the plain pass names";
        EXPECT_FALSE(contains(alone.back().plan, "scatter_sum"));
    }
    for (const bool surface : {false, true}) {
        const std::vector<float>& got = surface ? all.surface : all.scatter;
        float peak = 0.0f, worst = 0.0f;
        for (size_t p = 0; p < got.size(); ++p) {
            if (p % 4 == 3) continue;
            float sum = 0.0f;
            for (const Frame& a : alone) {
                const float v = (surface ? a.surface : a.scatter)[p];
                sum += v;
            }
            peak = std::max(peak, sum);
            worst = std::max(worst, std::abs(got[p] - sum));
        }
        ASSERT_GT(peak, 0.0f);
        // Each light contributes somewhere (none is dropped), and the sums agree to rounding.
        for (const Frame& a : alone) {
            const std::vector<float>& img = surface ? a.surface : a.scatter;
            float m = 0.0f;
            for (size_t p = 0; p < img.size(); ++p)
                if (p % 4 != 3) m = std::max(m, img[p]);
            EXPECT_GT(m, 1e-3f * peak) << (surface ? "surface" : "scatter");
        }
        EXPECT_LE(worst, 1e-6f * peak) << (surface ? "surface" : "scatter") << ": worst " << worst << " of " << peak;
    }
}

}  // namespace
}  // namespace tavs::test::scatter
