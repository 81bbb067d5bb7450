// The scatter AOV of the full and hybrid methods against the double-precision reference integrator
// (tests/support/reference_integrator.h: analytic visibility, adaptive Gauss-Kronrod), on five analytic
// scenes. Per case:
//   * relative RMSE over the whole image (edge band included);
//   * max relative error |gpu - ref| / max(ref, 5% of the image mean) on pixels AWAY from shadow edges:
//     a pixel is in the edge band when the reference with every occluder grown by delta differs by more
//     than 5% from the one with every occluder shrunk by delta, delta = 1.5 shadow-map texels at the
//     occluder's far side (the mask is dilated by one pixel).
// What bounds the error:
//   * the per-cell error: each cell adds the EXACT unshadowed integral of the cell times V at its
//     midpoint, so a cell is only wrong when a shadow boundary falls inside it, by at most that cell's
//     share of the ray integral (~1/steps of the lit part of the ray per boundary crossing). Hybrid
//     evaluates the same cells (those it does not march are lit in both).
//   * the shadow-map texel error: V is one bilinear comparison tap, so a boundary moves by up to ~1
//     texel (plus the depth bias along the light ray), i.e. a few 1e-3 scene units here; away from edges
//     that is a relative error of ~(texel / lit length of the ray), in the edge band it is O(1) of the
//     local contribution (measured in ShadowMapTexelErrorAtEdges below).
//   * the fp32 quadrature of the lit pieces: <= 7e-6 (tests/math/spot_segment_test.cpp), negligible.
#include <map>
#include <memory>

#include "scatter/accuracy_scenes.h"

namespace tavs::test::scatter {
namespace {

constexpr uint32_t kSize = 64;
constexpr uint32_t kShadow = 1024;
constexpr double kFloor = 0.05;  // relative errors are taken against max(ref, 5% of the image mean)

struct RefData {
    std::vector<dvec3> image;
    std::vector<bool> edge;
    double delta = 0.0;
};

// The reference and its edge mask, computed once per scene (the Full and Hybrid cases share them).
const RefData& referenceFor(AccScene which, const TestScene& s, const Frame& f) {
    static std::map<AccScene, std::unique_ptr<RefData>> cache;
    auto& slot = cache[which];
    if (!slot) {
        slot = std::make_unique<RefData>();
        slot->image = reference(s, f);
        slot->delta = 1.5 * texelWidth(f.light, kShadow, occluderReach(s, f.light));
        slot->edge = edgeMask(s, f, slot->image, slot->delta, 0.05, kFloor);
    }
    return *slot;
}

struct Tolerance {
    double rmse, maxAway;
};

// Tolerances per scene at 64 steps and a 1024^2 shadow map: the measured error x 2, rounded up to 2
// significant digits (measured on lavapipe: llvmpipe, LLVM 15.0.6, Mesa 22.3.6, LP_NUM_THREADS=2; identical
// over repeated runs). Full and hybrid evaluate the same cells (docs/scattering.md, "One discretization"),
// so one tolerance holds for both. Measured relRMSE / maxRelAway:
//   SpotRoom          full 2.5882e-3 / 5.8139e-5   hybrid 2.5881e-3 / 8.3515e-5
//   DirectionalFloor  full 9.5505e-4 / 5.7850e-3   hybrid 9.5505e-4 / 5.7851e-3
//   CameraInShadow    full 6.3285e-2 / 0           hybrid 6.3285e-2 / 0
//   LightInView       full 1.9011e-3 / 2.2202e-5   hybrid 1.8999e-3 / 1.2847e-5
//   OpenRect          full 2.9297e-3 / 3.5498e-2   hybrid 2.9296e-3 / 3.5497e-2
// CameraInShadow: the camera is in the box's shadow and the lit part of each ray is the thin ring between
// the box's shadow cone (29 deg) and the spot's outer cone (34 deg). 64 cells over the whole cone span put
// only a few into it, so the error is the cells' (~1/steps). Its pixels away from the edge band see no lit
// medium: 0, so their tolerance is 0. SpotRoom's worst pixel away from edges, (27, 0), is a ray passing
// close to the light, whose integral goes like 1/h and so magnifies the fp32 rounding of the ray; its
// relRMSE is the edge band's. OpenRect's worst pixel is the per-cell error of its march.
Tolerance toleranceFor(AccScene s) {
    switch (s) {
        case AccScene::SpotRoom: return {5.2e-3, 1.7e-4};
        case AccScene::DirectionalFloor: return {2.0e-3, 1.2e-2};
        case AccScene::CameraInShadow: return {0.13, 0.0};
        case AccScene::LightInView: return {3.9e-3, 4.5e-5};
        case AccScene::OpenRect: return {5.9e-3, 7.2e-2};
    }
    return {0.0, 0.0};
}

using Param = std::tuple<AccScene, frame::ScatterMethod>;

class ScatterVsReference : public GpuTest, public ::testing::WithParamInterface<Param> {};

TEST_P(ScatterVsReference, WithinToleranceAwayFromShadowEdges) {
    const auto [which, method] = GetParam();
    const TestScene s = accScene(which);
    const Frame f = render(s.engine, settingsFor(kSize, method, 64, kShadow));
    ASSERT_TRUE(f.scatterActive);
    const RefData& r = referenceFor(which, s, f);
    const ErrorStats e = compare(f.scatter, r.image, &r.edge, kFloor);
    std::printf(
        "[%s/%s] relRMSE %.4e  maxRelAway %.4e (pixel %zu,%zu)  edge band %zu px (delta %.2e): RMS %.3e max %.3e of "
        "peak\n",
        s.name.c_str(), methodName(method), e.relRmse, e.maxRelAway, e.worstPixel % kSize, e.worstPixel / kSize,
        e.edgePixels, r.delta, e.edgeRms, e.edgeMax);
    ASSERT_GT(e.peak, 0.0) << "the scene must scatter light";
    EXPECT_LT(e.edgePixels, size_t(kSize) * kSize * 3 / 4) << "the edge band must leave a quarter of the image to test";
    const Tolerance tol = toleranceFor(which);
    EXPECT_LE(e.relRmse, tol.rmse);
    EXPECT_LE(e.maxRelAway, tol.maxAway);
    const size_t wp = e.worstPixel;
    std::printf("    worst pixel: gpu (%.5g %.5g %.5g) ref (%.5g %.5g %.5g) edge=%d\n", f.scatter[4 * wp],
                f.scatter[4 * wp + 1], f.scatter[4 * wp + 2], r.image[wp].x, r.image[wp].y, r.image[wp].z,
                int(r.edge[wp]));
    if (::testing::Test::HasFailure())
        writeFailureImages(s.name + "_" + methodName(method), f.scatter, r.image, kSize, kSize);
    if (which == AccScene::CameraInShadow) {
        // The scene is built so that the camera starts in the box's shadow volume.
        TestRenderer run(s.engine, settingsFor(kSize, method, 64, kShadow));
        run.frame(0, {});
        EXPECT_EQ(run.renderer().casters().cameraVolumeCount, 1u);
    }
}

std::string paramName(const ::testing::TestParamInfo<Param>& info) {
    return std::string(accSceneName(std::get<0>(info.param))) + "_" + methodName(std::get<1>(info.param));
}

INSTANTIATE_TEST_SUITE_P(
    Scenes, ScatterVsReference,
    ::testing::Combine(::testing::Values(AccScene::SpotRoom, AccScene::DirectionalFloor, AccScene::CameraInShadow,
                                         AccScene::LightInView, AccScene::OpenRect),
                       ::testing::Values(frame::ScatterMethod::Full, frame::ScatterMethod::Hybrid)),
    paramName);

// One discretization: hybrid evaluates full's cells, marching those that overlap its widened [front, back]
// and adding the others in closed form, which the slabs make lit in the shadow-map comparison too. So at
// 512 steps (and at every step count, march_equivalence_test.cpp) the two agree to float rounding and the
// quadrature of the lit runs (<= 7e-6 relative).
class HybridVsFull : public GpuTest, public ::testing::WithParamInterface<AccScene> {};

TEST_P(HybridVsFull, AgreeAt512Steps) {
    const TestScene s = accScene(GetParam());
    const Frame full = render(s.engine, settingsFor(kSize, frame::ScatterMethod::Full, 512, kShadow));
    const Frame hybrid = render(s.engine, settingsFor(kSize, frame::ScatterMethod::Hybrid, 512, kShadow));
    const double rmse = relRmse(hybrid.scatter, full.scatter);
    const ImageDiff d = diffAgainst(hybrid.scatter, full.scatter);
    const double worst = double(d.worst) / d.peak;
    std::printf("[%s] hybrid vs full @512: relRMSE %.3e, max %.3e of peak\n", s.name.c_str(), rmse, worst);
    // Measured: max <= 2.2e-5 of peak (CameraInShadow).
    EXPECT_LE(worst, 1e-4);
}

INSTANTIATE_TEST_SUITE_P(Scenes, HybridVsFull,
                         ::testing::Values(AccScene::SpotRoom, AccScene::DirectionalFloor, AccScene::CameraInShadow,
                                           AccScene::LightInView, AccScene::OpenRect),
                         [](const ::testing::TestParamInfo<AccScene>& p) {
                             return std::string(accSceneName(p.param));
                         });

// The shadow-map texel error at shadow edges: hybrid at 512 steps (marching error far below the texel
// error) vs the reference, in the edge band, for shadow maps of 512, 1024 and 2048 texels. The error
// must shrink as the texels do; the measured values are in docs/scattering.md.
TEST_F(GpuTest, ShadowMapTexelErrorAtEdges) {
    const TestScene s = accScene(AccScene::SpotRoom);
    std::vector<double> rms;
    std::vector<dvec3> refImage;
    std::vector<bool> edge;
    for (uint32_t size : {512u, 1024u, 2048u}) {
        const Frame f = render(s.engine, settingsFor(kSize, frame::ScatterMethod::Hybrid, 512, size));
        if (refImage.empty()) {
            refImage = reference(s, f);
            // The band of the coarsest map (2 texels of 512), so all three sizes are measured on the same pixels.
            edge = edgeMask(s, f, refImage, 2.0 * texelWidth(f.light, 512, occluderReach(s, f.light)), 0.03, kFloor);
        }
        const ErrorStats e = compare(f.scatter, refImage, &edge, kFloor);
        std::printf(
            "[texel error] shadow map %u: edge band %zu px: RMS %.3e max %.3e of peak; relRMSE(all) %.3e, maxRelAway "
            "%.3e\n",
            size, e.edgePixels, e.edgeRms, e.edgeMax, e.relRmse, e.maxRelAway);
        EXPECT_LE(e.edgeMax, 0.02);
        rms.push_back(e.edgeRms);
    }
    EXPECT_LT(rms.back(), rms.front()) << "the edge error must shrink with the texel size (512 -> 2048)";
}

}  // namespace
}  // namespace tavs::test::scatter
