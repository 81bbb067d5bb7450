// "Skip what a scene does not need": each case proves (a) the pass is absent from the compiled
// plan AND from the GPU timing report and (b) the image is unchanged against an exact limit, the
// reference or a full render.
#include "scatter/accuracy_scenes.h"

namespace tavs::test::scatter {
namespace {

const std::vector<std::string> kScatterPasses = {"scatter_full", "scatter_hybrid", "scatter_masked", "shadow_volumes"};

void expectNoScatterPasses(const Frame& f) {
    for (const auto& name : kScatterPasses) {
        EXPECT_FALSE(contains(f.plan, name)) << name << " is in the plan";
        EXPECT_FALSE(contains(f.timed, name)) << name << " is in the timing report";
    }
    EXPECT_TRUE(contains(f.timed, "surface")) << "the timing report must exist (and list the surface pass)";
}

void expectExactlyZero(const std::vector<float>& img) {
    size_t nonZero = 0;
    for (size_t i = 0; i < img.size(); ++i)
        if (i % 4 != 3 && img[i] != 0.0f) ++nonZero;
    EXPECT_EQ(nonZero, 0u) << "scatter AOV must be exactly 0";
}

void expectBeautyEqualsSurface(const Frame& f) {
    size_t diff = 0;
    for (size_t i = 0; i < f.beauty.size(); ++i)
        if (i % 4 != 3 && f.beauty[i] != f.surface[i]) ++diff;
    EXPECT_EQ(diff, 0u) << "beauty must equal the surface AOV bit for bit";
}

class SkipTest : public GpuTest, public ::testing::WithParamInterface<frame::ScatterMethod> {};

// sigma_s = 0 (absorbing medium only): L_scatter = 0 exactly; the surface is unchanged vs the same scene
// with scattering (the surface term does not depend on sigma_s when sigma_t is kept).
TEST_P(SkipTest, NoScatteringMedium) {
    TestScene s = accScene(AccScene::SpotRoom);
    const glm::vec3 sigmaT = s.engine.medium.sigmaT();
    s.engine.medium.sigmaA = sigmaT;
    s.engine.medium.sigmaS = glm::vec3(0.0f);
    const Frame f = render(s.engine, settingsFor(48, GetParam(), 32), 2);
    EXPECT_FALSE(f.scatterActive);
    expectNoScatterPasses(f);
    expectExactlyZero(f.scatter);
    expectBeautyEqualsSurface(f);
    TestScene lit = accScene(AccScene::SpotRoom);  // same sigma_t, with scattering
    const Frame g = render(lit.engine, settingsFor(48, GetParam(), 32), 2);
    EXPECT_EQ(f.surface, g.surface) << "skipping the scatter passes must not change the surface term";
}

// No light (intensity 0): nothing scatters, nothing is shadowed; the shadow map is skipped too.
TEST_P(SkipTest, NoLight) {
    TestScene s = accScene(AccScene::SpotRoom);
    s.engine.lights[0].intensity = 0.0f;
    const Frame f = render(s.engine, settingsFor(48, GetParam(), 32), 2);
    EXPECT_FALSE(f.scatterActive);
    expectNoScatterPasses(f);
    EXPECT_FALSE(contains(f.plan, "shadow_map"));
    EXPECT_FALSE(contains(f.timed, "shadow_map"));
    expectExactlyZero(f.scatter);
    expectBeautyEqualsSurface(f);
}

INSTANTIATE_TEST_SUITE_P(Methods, SkipTest, ::testing::Values(frame::ScatterMethod::Full, frame::ScatterMethod::Hybrid),
                         [](const ::testing::TestParamInfo<frame::ScatterMethod>& p) {
                             return std::string(methodName(p.param));
                         });

// A closed room around the light (no silhouette) and an occluder outside the light's frustum: nothing
// can shadow the medium. Hybrid then runs no shadow_volumes pass, no shadow_map pass and marches nothing:
// every pixel is the closed-form lit integral.
TEST_F(GpuTest, NoOccluderInLightFrustum) {
    TestScene s = spotRoom("NoOccluder");
    addBox(s, {2.2f, 3.0f, 2.2f}, {2.8f, 3.6f, 2.8f});  // ~70 degrees off the spot axis: outside the frustum
    setCamera(s, {2.4f, 1.6f, 2.7f}, {-0.5f, 2.0f, -0.4f}, 1.3f);
    finishScene(s.engine);
    const uint32_t size = 48;
    const Frame hybrid = render(s.engine, settingsFor(size, frame::ScatterMethod::Hybrid, 1), 2);
    ASSERT_TRUE(hybrid.scatterActive);
    for (const char* name : {"shadow_volumes", "shadow_map"}) {
        EXPECT_FALSE(contains(hybrid.plan, name)) << name << " is in the plan";
        EXPECT_FALSE(contains(hybrid.timed, name)) << name << " is in the timing report";
    }
    EXPECT_TRUE(contains(hybrid.timed, "scatter_hybrid"));
    // No marching: 1 and 4096 steps give bit-identical images (any marched step would change the rounding).
    const Frame hybrid4096 = render(s.engine, settingsFor(size, frame::ScatterMethod::Hybrid, 4096), 2);
    EXPECT_EQ(hybrid.scatter, hybrid4096.scatter) << "hybrid marched although no caster can shadow the view";
    // The image is the lit integral: vs the reference (quadrature, <= 7e-6 per ray) and vs full at 512
    // steps (which does use a shadow map, of the room only: texel acne-free since nothing occludes).
    const auto r = reference(s, hybrid);
    const ErrorStats e = compare(hybrid.scatter, r, nullptr, 0.05);
    std::printf("[NoOccluder] hybrid vs reference: relRMSE %.3e maxRel %.3e at (%zu, %zu): gpu %.6g ref %.6g\n",
                e.relRmse, e.maxRelAway, e.worstPixel % size, e.worstPixel / size, hybrid.scatter[4 * e.worstPixel],
                r[e.worstPixel].x);
    // Measured 1.2e-5 / 6.7e-5 (lavapipe; bounds are measured x 2). The view ray is unprojected relative
    // to the eye (cameraRay() in shaders/common/frame.glsl), so its direction is exact to a few fp32 ulps
    // (~1e-7 rad) instead of ~eps |eye| / znear. What remains is fp32 rounding: of that direction, which a
    // ray passing the light at distance h turns into ~t * 1e-7 / h (the lit integral goes like 1/h), and of
    // the lit integral along the ray (<= 7e-6 per ray, tests/math/spot_segment_test.cpp).
    EXPECT_LE(e.relRmse, 2.5e-5);
    EXPECT_LE(e.maxRelAway, 1.4e-4);
    const Frame full = render(s.engine, settingsFor(size, frame::ScatterMethod::Full, 512), 2);
    EXPECT_TRUE(contains(full.timed, "shadow_map")) << "full marches against the shadow map";
    const double vsFull = relRmse(hybrid.scatter, full.scatter);
    std::printf("[NoOccluder] hybrid vs full@512: relRMSE %.3e\n", vsFull);
    EXPECT_LE(vsFull, 1e-3);
    // Pixels whose ray never enters the cone (with a margin of 1e-3 in cos for fp32) are exactly 0.
    const ref::Scene rs = refScene(s, hybrid.light, hybrid.camera);
    const ref::Camera cam = refCamera(s.engine.camera);
    size_t outside = 0, nonZero = 0;
    for (uint32_t y = 0; y < size; ++y)
        for (uint32_t x = 0; x < size; ++x) {
            const ref::Ray ray = cam.pixelRay(int(x), int(y), int(size), int(size));
            const double tHit = ref::hitDistance(rs, ray);
            if (ref::clipToCone(ray, rs.light.position, rs.light.direction, std::max(0.0, rs.light.cosOuter - 1e-3),
                                0.0, tHit))
                continue;
            ++outside;
            const size_t i = 4 * (size_t(y) * size + x);
            if (hybrid.scatter[i] != 0.0f || hybrid.scatter[i + 1] != 0.0f || hybrid.scatter[i + 2] != 0.0f) ++nonZero;
        }
    std::printf("[NoOccluder] %zu pixels never enter the cone\n", outside);
    EXPECT_GT(outside, size_t(size));  // the view is built to have such pixels
    EXPECT_EQ(nonZero, 0u);
}

}  // namespace
}  // namespace tavs::test::scatter
