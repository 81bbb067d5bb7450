// An alpha-masked caster against the double-precision reference: a horizontal grille (one quad whose
// base-colour texture's alpha is a stripe pattern, alphaMode MASK) between the spot light and the
// medium casts a pattern of shafts. The reference sees the same grille as its opaque bars, separate
// analytic rectangles, so it is independent of the GPU's texture sampling and alpha test. The shadow
// volumes bound the whole quad (conservative); the shadow map's alpha test decides which cells are lit.
// The same grille drawn opaque must differ from the reference by far more than the tolerance: the test
// fails if the alpha test is lost in the shadow map or in the surface pass.
#include "scatter/accuracy_scenes.h"

namespace tavs::test::scatter {
namespace {

constexpr uint32_t kSize = 64;
constexpr uint32_t kShadow = 1024;
constexpr double kFloor = 0.05;
constexpr int kStripes = 7;  // 4 bars, 3 gaps
constexpr float kX0 = -0.9f, kX1 = 0.6f, kZ0 = -0.8f, kZ1 = 0.5f, kY = 2.5f;

TestScene grilleScene(bool masked) {
    TestScene s = spotRoom(masked ? "MaskedGrille" : "OpaqueGrille");
    scene::Mesh m = grilleMesh(s.engine, "grille", kX0, kX1, kZ0, kZ1, kY, kStripes);
    if (!masked) m.alphaMode = scene::AlphaMode::Opaque;
    addMesh(s.engine, std::move(m));
    const double w = double(kX1 - kX0) / kStripes;
    for (int bar = 0; bar < kStripes; bar += 2) {
        ref::Rect r;
        r.center = dvec3(kX0 + (bar + 0.5) * w, kY, 0.5 * (kZ0 + kZ1));
        r.halfU = dvec3(0.5 * w, 0, 0);
        r.halfV = dvec3(0, 0, 0.5 * (kZ1 - kZ0));
        r.twoSided = true;
        s.ref.rects.push_back(r);
    }
    finishScene(s.engine);
    return s;
}

struct Tolerance {
    double rmse, maxAway;
};

// Measured on lavapipe (llvmpipe, LLVM 15.0.6, Mesa 22.3.6), x 2 rounded up. relRMSE / maxRelAway:
//   full 4.4468e-3 / 1.1759e-2   hybrid 4.4199e-3 / 1.5117e-2
// The grille's eight bar edges put 60% of the pixels in the edge band, where the shadow map's texel
// quantisation of each edge decides; the RMS is theirs. Both methods' worst pixel away from the band
// is (6, 58), a ray grazing the band. The opaque grille is at 0.24.
Tolerance toleranceFor(frame::ScatterMethod m) {
    return m == frame::ScatterMethod::Full ? Tolerance{9.0e-3, 2.4e-2} : Tolerance{8.9e-3, 3.1e-2};
}

class MaskedCaster : public GpuTest, public ::testing::WithParamInterface<frame::ScatterMethod> {};

TEST_P(MaskedCaster, GrilleShaftsMatchTheReference) {
    const frame::ScatterMethod method = GetParam();
    const TestScene s = grilleScene(true);
    const Frame f = render(s.engine, settingsFor(kSize, method, 64, kShadow));
    ASSERT_TRUE(f.scatterActive);
    const std::vector<dvec3> ref = reference(s, f);
    double reach = 0.0;
    for (const auto& r : s.ref.rects)
        reach = std::max(reach, glm::length(r.center - dvec3(f.light.position)) + glm::length(r.halfU + r.halfV));
    const double delta = 1.5 * texelWidth(f.light, kShadow, reach);
    const std::vector<bool> edge = edgeMask(s, f, ref, delta, 0.05, kFloor);
    const ErrorStats e = compare(f.scatter, ref, &edge, kFloor);
    std::printf("[MaskedGrille/%s] relRMSE %.4e  maxRelAway %.4e (pixel %zu,%zu)  edge band %zu px\n",
                methodName(method), e.relRmse, e.maxRelAway, e.worstPixel % kSize, e.worstPixel / kSize, e.edgePixels);
    ASSERT_GT(e.peak, 0.0);
    EXPECT_LT(e.edgePixels, size_t(kSize) * kSize * 3 / 4);
    const Tolerance tol = toleranceFor(method);
    EXPECT_LE(e.relRmse, tol.rmse);
    EXPECT_LE(e.maxRelAway, tol.maxAway);
    if (::testing::Test::HasFailure())
        writeFailureImages(std::string("MaskedGrille_") + methodName(method), f.scatter, ref, kSize, kSize);

    // The opaque grille (the same quad without the alpha test) is far from this reference.
    const Frame solid = render(grilleScene(false).engine, settingsFor(kSize, method, 64, kShadow));
    const ErrorStats es = compare(solid.scatter, ref, nullptr, kFloor);
    std::printf("    opaque grille vs the masked reference: relRMSE %.4e\n", es.relRmse);
    EXPECT_GT(es.relRmse, 10.0 * tol.rmse);
}

INSTANTIATE_TEST_SUITE_P(Methods, MaskedCaster,
                         ::testing::Values(frame::ScatterMethod::Full, frame::ScatterMethod::Hybrid),
                         [](const ::testing::TestParamInfo<frame::ScatterMethod>& p) {
                             return std::string(methodName(p.param));
                         });

}  // namespace
}  // namespace tavs::test::scatter
