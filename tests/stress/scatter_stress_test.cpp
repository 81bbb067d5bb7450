// Numerical stress of the scatter AOV: extreme media, light on / near a view ray, camera at the
// light, grazing rays, scaled scenes, extreme phase and intensity, very long rays. Every case: no NaN, no
// Inf, no negative radiance in the scatter and beauty AOVs (OpenImageIO pixel statistics), and an error
// bound against the double reference, an exact limit, or the unscaled scene. 48x48 (49x49 where a pixel
// centre must look exactly at the light), hybrid and full at 64 steps.
#include <OpenImageIO/imagebuf.h>
#include <OpenImageIO/imagebufalgo.h>

#include "scatter/accuracy_scenes.h"

namespace tavs::test::scatter {
namespace {

void expectFiniteNonNegative(const std::vector<float>& img, uint32_t w, uint32_t h, const char* what) {
    OIIO::ImageSpec spec(int(w), int(h), 4, OIIO::TypeDesc::FLOAT);
    OIIO::ImageBuf buf(spec, const_cast<float*>(img.data()));  // wraps, no copy
    const auto stats = OIIO::ImageBufAlgo::computePixelStats(buf);
    for (int c = 0; c < 3; ++c) {
        EXPECT_EQ(stats.nancount[size_t(c)], 0u) << what << " channel " << c << " has NaNs";
        EXPECT_EQ(stats.infcount[size_t(c)], 0u) << what << " channel " << c << " has Infs";
        EXPECT_GE(stats.min[size_t(c)], 0.0f) << what << " channel " << c << " is negative";
    }
}

struct Case {
    std::string name;
    TestScene scene;
    uint32_t size = 48;
    enum class Expect { Reference, Zero } expect = Expect::Reference;
    double rmseTol = 0.0;  // relative RMSE vs the reference
    bool needsSignal = true;
};

// A scene where most pixels see the lit cone: the SpotRoom of the accuracy tests.
TestScene baseScene() { return accScene(AccScene::SpotRoom); }

void setSigma(TestScene& s, float sigmaT) {
    s.engine.medium.sigmaS = glm::vec3(0.8f * sigmaT);
    s.engine.medium.sigmaA = glm::vec3(0.2f * sigmaT);
}

std::vector<Case> cases() {
    std::vector<Case> out;
    // sigma_t per scene unit. sigma_t = 0 (so sigma_s = 0): exactly 0 everywhere. Dense media: the lit
    // cone is >= 1 unit from the camera, so everything underflows (e^-50 per unit) -- compared absolutely.
    for (auto [name, sigma, tol] : std::vector<std::tuple<const char*, float, double>>{{"Sigma0", 0.0f, 0.0},
                                                                                       {"Sigma1em7", 1e-7f, 0.02},
                                                                                       {"Sigma1em3", 1e-3f, 0.02},
                                                                                       {"Sigma1", 1.0f, 0.05},
                                                                                       {"Sigma50", 50.0f, 0.05},
                                                                                       {"Sigma1e3", 1e3f, 0.05}}) {
        Case c{name, baseScene()};
        setSigma(c.scene, sigma);
        c.expect = sigma == 0.0f ? Case::Expect::Zero : Case::Expect::Reference;
        c.rmseTol = tol;
        c.needsSignal = sigma > 0.0f && sigma <= 1.0f;
        out.push_back(std::move(c));
    }
    // Light exactly on the centre pixel's ray (49x49: pixel 24 is the optical axis) and 1e-6 off it: the
    // h -> radius clamp. The camera is in the cone, looking up its axis at the light.
    for (auto [name, offset] :
         std::vector<std::pair<const char*, float>>{{"LightOnRay", 0.0f}, {"LightNearRay1em6", 1e-6f}}) {
        Case c{name, spotRoom(name)};
        const glm::vec3 L(0.0f, 3.5f, 0.0f);
        setSpot(c.scene, L + glm::vec3(offset, 0.0f, 0.0f), {0.0f, -1.0f, 0.0f}, 0.4f, 0.6f, 20.0f);
        setCamera(c.scene, {0.0f, 0.8f, 0.0f}, L, 1.0f);
        c.scene.engine.camera.cameraToWorld = lookAtCameraToWorld({0.0f, 0.8f, 0.0f}, L, {0.0f, 0.0f, -1.0f});
        c.size = 49;
        c.rmseTol = 0.02;
        out.push_back(std::move(c));
    }
    {
        Case c{"CameraAtLight", baseScene()};
        const auto& l = c.scene.engine.lights[0];
        c.scene.engine.camera.cameraToWorld =
            lookAtCameraToWorld(l.position, l.position + l.direction, {0.0f, 0.0f, -1.0f});
        c.rmseTol = 0.02;
        out.push_back(std::move(c));
    }
    {
        // Rays grazing the floor (camera 1e-3 above it, looking along it) and the cone's boundary.
        Case c{"GrazingRays", baseScene()};
        setCamera(c.scene, {2.9f, 1e-3f, 2.9f}, {-3.0f, 1e-3f, -2.0f}, 0.8f);
        c.rmseTol = 0.03;
        out.push_back(std::move(c));
    }
    for (auto [name, g] :
         std::vector<std::pair<const char*, float>>{{"GMinus099", -0.99f}, {"G0", 0.0f}, {"G099", 0.99f}}) {
        Case c{name, accScene(AccScene::LightInView)};
        c.scene.engine.medium.g = g;
        c.rmseTol = 0.02;
        out.push_back(std::move(c));
    }
    for (auto [name, intensity] :
         std::vector<std::pair<const char*, float>>{{"Intensity1em6", 1e-6f}, {"Intensity1e6", 1e6f}}) {
        Case c{name, baseScene()};
        c.scene.engine.lights[0].intensity = intensity;
        c.rmseTol = 0.02;
        out.push_back(std::move(c));
    }
    {
        // Very long rays: an open floor under a spot light, camera far 1e6, the upper half of the view hits
        // nothing (rays run to 1e6 and leave the cone).
        Case c{"LongRaysFar1e6", TestScene{}};
        addFloor(c.scene, -4, 4, -4, 4, 0);
        addBox(c.scene, {-0.4f, 1.5f, -0.4f}, {0.4f, 1.9f, 0.4f});
        setSpot(c.scene, {0.0f, 3.5f, 0.0f}, {0.2f, -1.0f, 0.1f}, 0.3f, 0.7f, 20.0f);
        setMedium(c.scene, glm::vec3(1e-4f), glm::vec3(0.05f), 0.2f);
        setCamera(c.scene, {0.0f, 1.5f, 6.0f}, {0.0f, 1.5f, 0.0f}, 1.0f, 1.0e6f);
        c.rmseTol = 0.03;
        out.push_back(std::move(c));
    }
    for (auto& c : out)
        if (c.scene.name.empty() || c.scene.name != c.name) c.scene.name = c.name;
    for (auto& c : out) finishScene(c.scene.engine);
    return out;
}

class ScatterStress : public GpuTest, public ::testing::WithParamInterface<std::tuple<int, frame::ScatterMethod>> {};

TEST_P(ScatterStress, FiniteNonNegativeAndBounded) {
    static const std::vector<Case> all = cases();
    const auto [index, method] = GetParam();
    const Case& c = all[size_t(index)];
    const Frame f = render(c.scene.engine, settingsFor(c.size, method, 64, 1024));
    expectFiniteNonNegative(f.scatter, f.width, f.height, "scatter");
    expectFiniteNonNegative(f.beauty, f.width, f.height, "beauty");
    if (c.expect == Case::Expect::Zero) {
        for (size_t i = 0; i < f.scatter.size(); ++i)
            if (i % 4 != 3) {
                ASSERT_EQ(f.scatter[i], 0.0f) << "sigma_s = 0 must give exactly 0 (pixel " << i / 4 << ")";
            }
        return;
    }
    const auto r = reference(c.scene, f);
    const ErrorStats e = compare(f.scatter, r, nullptr, 0.05);
    std::printf("[%s/%s] peak ref %.3e gpu %.3e relRMSE %.3e\n", c.name.c_str(), methodName(method), e.peak,
                rgbPeak(f.scatter), e.relRmse);
    if (c.needsSignal) {
        ASSERT_GT(e.peak, 0.0);
    }
    if (e.peak > 1e-30) {
        EXPECT_LE(e.relRmse, c.rmseTol);
        if (e.relRmse > c.rmseTol)
            writeFailureImages(c.name + "_" + methodName(method), f.scatter, r, f.width, f.height);
    } else {
        EXPECT_LE(rgbPeak(f.scatter), 1e-30) << "the reference underflows to ~0 here";
    }
}

std::string stressName(const ::testing::TestParamInfo<std::tuple<int, frame::ScatterMethod>>& p) {
    static const std::vector<Case> all = cases();
    return all[size_t(std::get<0>(p.param))].name + "_" + methodName(std::get<1>(p.param));
}

INSTANTIATE_TEST_SUITE_P(Cases, ScatterStress,
                         ::testing::Combine(::testing::Range(0, 16), ::testing::Values(frame::ScatterMethod::Full,
                                                                                       frame::ScatterMethod::Hybrid)),
                         stressName);

TEST(ScatterStressCases, CountMatchesInstantiation) { EXPECT_EQ(cases().size(), 16u); }

// Scaled scenes: every length x k, sigma x 1/k, intensity x k^2 (1/d^2 and dt scale as 1/k^2 and k):
// the scatter AOV is the same image. Bounded by fp32 and the shadow map (same texels in angle).
class ScaledScene : public GpuTest, public ::testing::WithParamInterface<std::tuple<double, frame::ScatterMethod>> {};

TEST_P(ScaledScene, EqualsUnscaled) {
    const auto [k, method] = GetParam();
    const TestScene base = accScene(AccScene::SpotRoom);
    scene::Scene scaled = base.engine;
    const float kf = float(k);
    for (auto& m : scaled.meshes) {
        for (auto& p : m.positions) p *= kf;
        m.boundsMin *= kf;
        m.boundsMax *= kf;
    }
    scaled.camera.cameraToWorld[3] = glm::vec4(glm::vec3(scaled.camera.cameraToWorld[3]) * kf, 1.0f);
    scaled.camera.znear *= kf;
    scaled.camera.zfar *= kf;
    scaled.lights[0].position *= kf;
    scaled.lights[0].intensity *= kf * kf;
    scaled.medium.sigmaA /= kf;
    scaled.medium.sigmaS /= kf;
    scene::computeBounds(scaled);
    const Frame a = render(base.engine, settingsFor(48, method, 64, 1024));
    const Frame b = render(scaled, settingsFor(48, method, 64, 1024));
    expectFiniteNonNegative(b.scatter, b.width, b.height, "scatter");
    expectFiniteNonNegative(b.beauty, b.width, b.height, "beauty");
    const double rmse = relRmse(b.scatter, a.scatter);
    std::printf("[scale %g/%s] relRMSE vs unscaled %.3e\n", k, methodName(method), rmse);
    EXPECT_LE(rmse, 5e-3);
}

INSTANTIATE_TEST_SUITE_P(Scales, ScaledScene,
                         ::testing::Combine(::testing::Values(1e-3, 1e4),
                                            ::testing::Values(frame::ScatterMethod::Full,
                                                              frame::ScatterMethod::Hybrid)),
                         [](const ::testing::TestParamInfo<std::tuple<double, frame::ScatterMethod>>& p) {
                             return std::string(std::get<0>(p.param) < 1.0 ? "Scale1em3" : "Scale1e4") + "_" +
                                    methodName(std::get<1>(p.param));
                         });

}  // namespace
}  // namespace tavs::test::scatter
