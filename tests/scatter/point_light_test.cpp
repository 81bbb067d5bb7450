// Point lights (KHR_lights_punctual `point`): the scatter AOV of full and hybrid against the double
// reference (also with a `range`, and a spot light with one), the two methods against each other, and
// the extremes. The GPU looks visibility up in the
// cube face a point falls on (an atlas of six 90-degree maps), with the PCF footprint clamped inside
// the face; the reference uses analytic visibility, so a leak at a face seam, a face drawn with the wrong
// projection or a wrong face choice shows up as a shadow in the wrong place.
#include "scatter/scatter_fixture.h"

namespace tavs::test::scatter {
namespace {

constexpr uint32_t kSize = 64;
constexpr uint32_t kShadow = 512;  // per cube face: the atlas is 1536 x 1024
constexpr double kFloor = 0.05;

enum class PointScene { Room, SeamShadow, CameraNearLight, Range, SpotRange };

const char* pointSceneName(PointScene s) {
    switch (s) {
        case PointScene::Room: return "Room";
        case PointScene::SeamShadow: return "SeamShadow";
        case PointScene::CameraNearLight: return "CameraNearLight";
        case PointScene::Range: return "Range";
        case PointScene::SpotRange: return "SpotRange";
    }
    return "?";
}

// The closed room (6 x 4 x 6) lit by a point light; every occluder lies in several cube faces' views.
TestScene pointScene(PointScene which) {
    TestScene s;
    s.name = std::string("Point") + pointSceneName(which);
    addRoom(s, {-3, 0, -3}, {3, 4, 3});
    setMedium(s, {0.02f, 0.03f, 0.04f}, {0.08f, 0.09f, 0.1f}, 0.2f);
    switch (which) {
        case PointScene::Room:
            setPoint(s, {-0.3f, 3.0f, -0.2f}, 12.0f);
            addBox(s, {-0.6f, 1.8f, -0.5f}, {0.2f, 2.2f, 0.3f});
            addSphere(s, {0.9f, 1.3f, 0.6f}, 0.3f, 96, 192);
            setCamera(s, {2.4f, 1.6f, 2.7f}, {-0.2f, 1.6f, -0.4f}, 1.1f);
            break;
        case PointScene::SeamShadow:
            // The light at (0, 2, 0); the bar's centre lies on the direction (1, -1, 0), the edge between
            // the +X and -Y faces, so its shadow (in the medium and on the floor) crosses that seam, and
            // the box straddles the corner where +X, +Y and +Z meet.
            setPoint(s, {0.0f, 2.0f, 0.0f}, 10.0f);
            addBox(s, {0.55f, 1.3f, -0.6f}, {0.85f, 1.6f, 0.6f});
            addBox(s, {0.45f, 2.35f, 0.35f}, {0.75f, 2.65f, 0.65f});
            setCamera(s, {-1.2f, 1.2f, 2.8f}, {1.4f, 0.9f, -0.2f}, 1.1f);
            break;
        case PointScene::CameraNearLight:
            // The camera 0.35 m from the light, looking past it at an occluder and its shadow.
            setPoint(s, {0.2f, 2.4f, 0.1f}, 8.0f);
            addBox(s, {-0.4f, 1.2f, -0.9f}, {0.3f, 1.5f, -0.3f});
            setCamera(s, {0.45f, 2.55f, 0.3f}, {-0.3f, 0.6f, -1.2f}, 1.2f);
            break;
        case PointScene::Range:
            // Room's light with a 2.5 m range: the window falls to 0 inside the room, the camera stands
            // within the range, and some rays leave it before they end.
            setPoint(s, {-0.3f, 3.0f, -0.2f}, 12.0f);
            s.engine.lights[0].range = 2.5f;
            addBox(s, {-0.6f, 1.8f, -0.5f}, {0.2f, 2.2f, 0.3f});
            addSphere(s, {0.9f, 1.3f, 0.6f}, 0.3f, 96, 192);
            setCamera(s, {1.4f, 1.6f, 1.2f}, {-0.6f, 1.4f, -1.0f}, 1.2f);
            break;
        case PointScene::SpotRange:
            // The same window on a spot light (the same integral, clipped to the cone and the sphere).
            setSpot(s, {-0.3f, 3.0f, -0.2f}, {0.3f, -1.0f, 0.2f}, 0.5f, 0.8f, 12.0f);
            s.engine.lights[0].range = 2.8f;
            addBox(s, {-0.6f, 1.8f, -0.5f}, {0.2f, 2.2f, 0.3f});
            setCamera(s, {1.4f, 1.6f, 1.2f}, {-0.6f, 1.4f, -1.0f}, 1.2f);
            break;
    }
    finishScene(s.engine);
    return s;
}

using Param = std::tuple<PointScene, frame::ScatterMethod>;

class PointLightVsReference : public GpuTest, public ::testing::WithParamInterface<Param> {};

// 1% relative RMSE over the whole image (edge band included), the bound for every light type;
// away from shadow edges the per-pixel error must stay at the march's and the texels' few 1e-3.
TEST_P(PointLightVsReference, WithinOnePercent) {
    const auto [which, method] = GetParam();
    const TestScene s = pointScene(which);
    const Frame f = render(s.engine, settingsFor(kSize, method, 64, kShadow));
    ASSERT_TRUE(f.scatterActive);
    if (which != PointScene::SpotRange) {
        ASSERT_EQ(f.light.type, scene::LightType::Point);
        EXPECT_EQ(f.light.shadowExtent, glm::uvec2(3 * kShadow, 2 * kShadow));
    }
    EXPECT_EQ(f.light.range, s.engine.lights[0].range);
    const std::vector<dvec3> ref = reference(s, f);
    const double delta = 1.5 * texelWidth(f.light, kShadow, occluderReach(s, f.light));
    const std::vector<bool> edge = edgeMask(s, f, ref, delta, 0.05, kFloor);
    const ErrorStats e = compare(f.scatter, ref, &edge, kFloor);
    std::printf("[%s/%s] relRMSE %.4e  maxRelAway %.4e (pixel %zu,%zu)  edge band %zu px: RMS %.3e max %.3e of peak\n",
                s.name.c_str(), methodName(method), e.relRmse, e.maxRelAway, e.worstPixel % kSize, e.worstPixel / kSize,
                e.edgePixels, e.edgeRms, e.edgeMax);
    const size_t wp = e.worstPixel;
    std::printf("    worst pixel: gpu (%.5g %.5g %.5g) ref (%.5g %.5g %.5g) peak %.5g mean %.5g\n", f.scatter[4 * wp],
                f.scatter[4 * wp + 1], f.scatter[4 * wp + 2], ref[wp].x, ref[wp].y, ref[wp].z, e.peak, e.mean);
    ASSERT_GT(e.peak, 0.0);
    EXPECT_LT(e.edgePixels, size_t(kSize) * kSize * 3 / 4);
    EXPECT_LE(e.relRmse, 1e-2);
    // Away from shadow edges: within 2.5e-2 (the march's per-cell error, measured <= 2.3e-2), every pixel.
    const size_t outliers = countAwayFromEdges(f.scatter, ref, edge, 2.5e-2, kFloor * e.mean);
    std::printf("    %zu pixels away from edges over 2.5e-2\n", outliers);
    EXPECT_EQ(outliers, 0u);
    if (which == PointScene::SeamShadow) {
        EXPECT_GT(e.edgePixels, 0u) << "the occluders must cast a visible shadow";
    }
    if (::testing::Test::HasFailure())
        writeFailureImages(s.name + "_" + methodName(method), f.scatter, ref, kSize, kSize);
}

INSTANTIATE_TEST_SUITE_P(
    Scenes, PointLightVsReference,
    ::testing::Combine(::testing::Values(PointScene::Room, PointScene::SeamShadow, PointScene::CameraNearLight,
                                         PointScene::Range, PointScene::SpotRange),
                       ::testing::Values(frame::ScatterMethod::Full, frame::ScatterMethod::Hybrid)),
    [](const ::testing::TestParamInfo<Param>& p) {
        return std::string(pointSceneName(std::get<0>(p.param))) + "_" + methodName(std::get<1>(p.param));
    });

// Hybrid vs full at 512 steps: one discretization, so float rounding (measured <= 1.1e-5 of the peak).
TEST_F(GpuTest, PointLightHybridVsFull) {
    for (PointScene which : {PointScene::Room, PointScene::SeamShadow}) {
        const TestScene s = pointScene(which);
        const Frame full = render(s.engine, settingsFor(kSize, frame::ScatterMethod::Full, 512, kShadow));
        const Frame hybrid = render(s.engine, settingsFor(kSize, frame::ScatterMethod::Hybrid, 512, kShadow));
        EXPECT_TRUE(contains(hybrid.plan, "shadow_volumes")) << s.name;
        const ImageDiff d = diffAgainst(hybrid.scatter, full.scatter);
        const double rmse = relRmse(hybrid.scatter, full.scatter);
        std::printf("[%s] hybrid vs full @512: relRMSE %.3e max %.3e of peak\n", s.name.c_str(), rmse,
                    d.worst / d.peak);
        ASSERT_GT(d.peak, 0.0f);
        EXPECT_LE(d.worst, 1e-4f * d.peak) << s.name;
    }
}

// Extremes: the light inside a closed box, and intensities 1e-6 and 1e6 (linear). Every image stays
// finite and >= 0. With the light enclosed, full marching (shadow map only) must leave the room dark;
// hybrid's shadow volumes cannot bound a light inside a closed mesh (no face of it faces the light, so
// it has no silhouette), which holds for spot lights alike, so only finiteness is asked of it.
TEST_F(GpuTest, PointLightStress) {
    auto finiteNonNegative = [](const std::vector<float>& img) {
        for (float v : img)
            if (!std::isfinite(v) || v < 0.0f) return false;
        return true;
    };
    auto peakOf = [](const std::vector<float>& img) {
        float p = 0.0f;
        for (size_t i = 0; i < img.size(); ++i)
            if (i % 4 != 3) p = std::max(p, img[i]);
        return p;
    };
    const TestScene base = pointScene(PointScene::Room);
    const Frame open = render(base.engine, settingsFor(48, frame::ScatterMethod::Full, 64, 256));
    TestScene inside = base;
    addBox(inside, {-0.5f, 2.8f, -0.4f}, {-0.1f, 3.2f, 0.0f});  // encloses the light at (-0.3, 3.0, -0.2)
    finishScene(inside.engine);
    for (frame::ScatterMethod m : {frame::ScatterMethod::Full, frame::ScatterMethod::Hybrid}) {
        const Frame f = render(inside.engine, settingsFor(48, m, 64, 256));
        EXPECT_TRUE(finiteNonNegative(f.scatter) && finiteNonNegative(f.beauty)) << methodName(m);
        if (m == frame::ScatterMethod::Full) {
            EXPECT_LE(peakOf(f.scatter), 1e-2f * peakOf(open.scatter)) << "light leaks out of the box around it";
        }
    }
    const Frame unit = render(base.engine, settingsFor(48, frame::ScatterMethod::Hybrid, 32, 256));
    for (float intensity : {1e-6f, 1e6f}) {
        TestScene s = base;
        s.engine.lights[0].intensity *= intensity;
        const Frame f = render(s.engine, settingsFor(48, frame::ScatterMethod::Hybrid, 32, 256));
        EXPECT_TRUE(finiteNonNegative(f.scatter) && finiteNonNegative(f.beauty)) << "intensity x" << intensity;
        std::vector<float> scaled = unit.scatter;
        for (float& v : scaled) v *= intensity;
        for (size_t i = 3; i < scaled.size(); i += 4) scaled[i] = 1.0f;
        EXPECT_LE(relRmse(f.scatter, scaled), 1e-5) << "intensity x" << intensity << " must scale linearly";
    }
}

}  // namespace
}  // namespace tavs::test::scatter
