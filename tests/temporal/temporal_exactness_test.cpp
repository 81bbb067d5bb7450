// The temporal method's central claim: with refresh 0 (never a forced full frame), every frame equals
// the per-frame hybrid result to within 1e-4 of the image's peak at every pixel, because the motion
// mask is conservative. Each case also checks the mask directly (every pixel whose hybrid value changed
// between two frames is masked) and reports the mask's over-estimate (masked / changed pixels). The
// surface and distance AOVs, which the temporal method also keeps and redraws under the mask, must equal
// hybrid's exactly.
#include <algorithm>
#include <cmath>
#include <cstdio>

#include <gtest/gtest.h>

#include "support/gpu_test.h"
#include "scene/convex_hull.h"
#include "temporal/temporal_scenes.h"
#include "temporal/temporal_sequence.h"

namespace tavs::test {
namespace {

// Every frame of `scene` rendered by temporal equals hybrid's (scatter within 1e-4 of the peak, surface
// and distance bit for bit), and no pixel whose hybrid value changed is outside the mask.
void expectTemporalEqualsHybrid(const scene::Scene& scene, const std::string& name) {
    const int frames = 32;
    const uint32_t size = 96;
    const Sequence hybrid =
        renderSequence(scene, frame::ScatterMethod::Hybrid, frames, size, /*steps*/ 24, /*shadowMap*/ 512);
    const Sequence temporal =
        renderSequence(scene, frame::ScatterMethod::Temporal, frames, size, /*steps*/ 24, /*shadowMap*/ 512);
    size_t maskedTotal = 0, changedTotal = 0, maskedFrames = 0, deltaFrames = 0;
    float worstRelative = 0.0f;
    for (int k = 0; k < frames; ++k) {
        const auto& h = hybrid.scatter[size_t(k)];
        const auto& t = temporal.scatter[size_t(k)];
        const ImageDiff d = diffAgainst(t, h);
        worstRelative = std::max(worstRelative, d.worst / d.peak);
        const auto& plan = temporal.plans[size_t(k)];
        deltaFrames += std::any_of(plan.begin(), plan.end(),
                                   [](const std::string& p) { return p.rfind("scatter_delta", 0) == 0; });
        ASSERT_GT(d.peak, 0.0f) << "frame " << k << ": the scene must scatter light";
        EXPECT_LE(d.worst, 1e-4f * d.peak)
            << "frame " << k << " (" << temporal.decisions[size_t(k)].reason << "): pixel (" << d.worstPixel % size
            << ", " << d.worstPixel / size << ") differs by " << d.worst << ", peak " << d.peak;
        // The surface pass is redrawn under the same mask (persistent surface and distance images): the
        // surface term and the ray lengths must equal hybrid's bit for bit.
        size_t surfaceDiffs = 0, distanceDiffs = 0;
        for (size_t i = 0; i < h.size(); ++i) {
            surfaceDiffs += temporal.surface[size_t(k)][i] != hybrid.surface[size_t(k)][i];
            distanceDiffs += temporal.distance[size_t(k)][i] != hybrid.distance[size_t(k)][i];
        }
        EXPECT_EQ(surfaceDiffs, 0u) << "frame " << k << ": surface values differ from hybrid's";
        EXPECT_EQ(distanceDiffs, 0u) << "frame " << k << ": ray distances differ from hybrid's";
        if (k == 0) {
            EXPECT_EQ(temporal.decisions[0].mode, render::TemporalMode::Full);
            continue;
        }
        // Conservativeness, directly: a pixel whose hybrid value changed must be in the mask.
        if (temporal.decisions[size_t(k)].mode != render::TemporalMode::Masked) continue;
        ++maskedFrames;
        const auto& prev = hybrid.scatter[size_t(k - 1)];
        const auto& mask = temporal.mask[size_t(k)];
        size_t missed = 0;
        for (size_t p = 0; p < size_t(size) * size; ++p) {
            bool changed = false;
            for (int c = 0; c < 3; ++c) changed = changed || std::abs(h[4 * p + c] - prev[4 * p + c]) > 1e-6f * d.peak;
            const bool masked = mask[4 * p] > 0.5f;
            changedTotal += changed;
            maskedTotal += masked;
            missed += changed && !masked;
        }
        EXPECT_EQ(missed, 0u) << "frame " << k << ": pixels changed outside the mask";
    }
    // Most frames must exercise the mask (frames over the coverage threshold march everything instead).
    EXPECT_GT(maskedFrames, size_t(frames / 2)) << "most frames should be masked frames";
    const double over = changedTotal ? double(maskedTotal) / double(changedTotal) : 0.0;
    std::printf(
        "[ temporal ] %s: %zu masked frames (%zu corrected differentially), mask covers %.1f%% of pixels, changed "
        "%.1f%%, over-estimate %.2fx, worst %.2g of the peak\n",
        name.c_str(), maskedFrames, deltaFrames, 100.0 * double(maskedTotal) / double(maskedFrames * size * size),
        100.0 * double(changedTotal) / double(maskedFrames * size * size), over, double(worstRelative));
    ::testing::Test::RecordProperty("mask_over_estimate", std::to_string(over));
}

// Several lights (two spots and a point light), only an occluder moves: every light keeps its own history
// and re-marches the union of the lights' masks; every frame equals hybrid, surface and distance exactly.
TEST_F(GpuTest, TemporalEqualsHybridWithSeveralLightsAndAMovingOccluder) {
    expectTemporalEqualsHybrid(threeLightScene(), "ThreeLights");
}

// Two spot lights, one mover above the camera's view inside light 0's cone only: its shadow from light 0
// falls into view, light 1 neither sees it nor sees it move. Masked frames march light 0 alone (light 1
// re-marches nothing and keeps its history), and every frame equals hybrid.
TEST_F(GpuTest, ALightThatDoesNotSeeTheMoverReMarchesNothing) {
    scene::Scene s;
    addMesh(s, roomMesh({-3, 0, -3}, {3, 4, 3}));
    const uint32_t box = addMovingMesh(
        s, boxMesh("mover", {-0.1f, -0.1f, -0.1f}, {0.1f, 0.1f, 0.1f}, {0.6f, 0.5f, 0.4f}), {0.0f, 3.0f, 0.0f});
    scene::Animation anim;
    anim.channels.push_back(channel(box, scene::Path::Translation, {0.0f, 0.5f, 1.0f},
                                    {{-0.3f, 3.0f, 0.0f, 0}, {0.3f, 3.0f, 0.0f, 0}, {-0.3f, 3.0f, 0.0f, 0}}));
    anim.duration = 1.0f;
    s.animations.push_back(anim);
    scene::updateMotionFlags(s);
    s.camera.cameraToWorld = lookAtCameraToWorld({0.0f, 2.0f, 2.8f}, {0.0f, 0.0f, 0.5f});
    s.camera.yfov = 0.8f;
    s.camera.znear = 0.05f;
    s.camera.zfar = 30.0f;
    scene::Light above;
    above.position = {0.0f, 3.9f, 0.0f};
    above.direction = {0.0f, -1.0f, 0.0f};
    above.innerConeAngle = 0.5f;
    above.outerConeAngle = 0.7f;
    above.intensity = 20.0f;
    scene::Light corner = above;
    corner.position = {2.5f, 3.9f, 2.5f};
    corner.innerConeAngle = 0.2f;
    corner.outerConeAngle = 0.3f;
    corner.intensity = 15.0f;
    s.lights = {above, corner};
    s.medium.sigmaA = glm::vec3(0.02f);
    s.medium.sigmaS = glm::vec3(0.08f);
    finishScene(s);
    const int frames = 8;
    const Sequence hybrid = renderSequence(s, frame::ScatterMethod::Hybrid, frames, 64, 24, 512);
    const Sequence temporal = renderSequence(s, frame::ScatterMethod::Temporal, frames, 64, 24, 512);
    size_t masked = 0;
    for (int k = 0; k < frames; ++k) {
        const ImageDiff d = diffAgainst(temporal.scatter[size_t(k)], hybrid.scatter[size_t(k)]);
        ASSERT_GT(d.peak, 0.0f);
        EXPECT_LE(d.worst, 1e-4f * d.peak) << "frame " << k << " (" << temporal.decisions[size_t(k)].reason << ")";
        // The mover's shadow really changes the image.
        if (k > 0) {
            EXPECT_GT(diffAgainst(hybrid.scatter[size_t(k)], hybrid.scatter[size_t(k - 1)]).worst, 1e-3f * d.peak);
        }
        if (temporal.decisions[size_t(k)].mode != render::TemporalMode::Masked) continue;
        ++masked;
        const auto& plan = temporal.plans[size_t(k)];
        auto ran = [&](const std::string& name) { return std::find(plan.begin(), plan.end(), name) != plan.end(); };
        EXPECT_TRUE(ran("scatter_masked[light 0]")) << "frame " << k;
        EXPECT_TRUE(ran("motion_mask[light 0]")) << "frame " << k;
        EXPECT_FALSE(ran("scatter_masked[light 1]")) << "frame " << k;
        EXPECT_FALSE(ran("shadow_volumes[light 1]")) << "frame " << k;
        EXPECT_FALSE(ran("motion_mask[light 1]")) << "frame " << k;
    }
    EXPECT_EQ(masked, size_t(frames - 1)) << "every frame after the first is masked";
}

class TemporalExactness : public GpuTest, public ::testing::WithParamInterface<Motion> {};

TEST_P(TemporalExactness, EqualsHybridEveryFrameWithRefreshZero) {
    expectTemporalEqualsHybrid(temporalScene(GetParam()), motionName(GetParam()));
}

// The same scenes lit by a point light below the ceiling: the mask's slabs are sized from a cube
// face's texel angle. The Fast box crosses two face seams (from the -X face's view through -Y into
// +X's), so its shadow and slabs span faces.
class TemporalPointLight : public GpuTest, public ::testing::WithParamInterface<Motion> {};

TEST_P(TemporalPointLight, EqualsHybridEveryFrameWithRefreshZero) {
    scene::Scene scene = temporalScene(GetParam());
    scene.lights[0].type = scene::LightType::Point;
    scene.lights[0].position = {-0.3f, 3.6f, -0.2f};
    scene.lights[0].intensity = 12.0f;
    expectTemporalEqualsHybrid(scene, std::string("point/") + motionName(GetParam()));
}

INSTANTIATE_TEST_SUITE_P(Motions, TemporalPointLight,
                         ::testing::Values(Motion::Translation, Motion::Rotation, Motion::Several, Motion::Open,
                                           Motion::Fast),
                         [](const ::testing::TestParamInfo<Motion>& param) {
                             return std::string(motionName(param.param));
                         });

// The HullProxy mover is drawn in the mask as its convex hull (the policy of GpuScene).
TEST(TemporalHullProxy, TheCrossIsMaskedThroughItsHull) {
    const scene::Mesh cross = crossMesh(0.35f, 0.06f, 10);
    const size_t triangles = cross.indices.size() / 3;
    ASSERT_TRUE(cross.closed);
    ASSERT_GT(triangles, frame::GpuScene::kMaskHullTriangles);
    const auto hull = scene::convexHull(cross.positions);
    ASSERT_TRUE(hull);
    EXPECT_LE(hull->indices.size() / 3 * 4, triangles);
    EXPECT_LE(hull->indices.size() / 3, frame::GpuScene::kMaskHullMaxTriangles);
    std::printf("[ temporal ] cross: %zu triangles, hull %zu\n", triangles, hull->indices.size() / 3);
}

// The HighPoly sphere's hull has as many triangles as the sphere: its lattice hull stands in for it.
TEST(TemporalHullProxy, TheDenseSphereIsMaskedThroughItsLatticeHull) {
    const scene::Mesh sphere = sphereMesh("dense", 0.3f, 100, 160);
    const size_t triangles = sphere.indices.size() / 3;
    ASSERT_GT(triangles, frame::GpuScene::kMaskProxyTriangles);
    const auto hull = scene::convexHull(sphere.positions);
    ASSERT_TRUE(hull);
    EXPECT_GT(hull->indices.size() / 3, frame::GpuScene::kMaskHullMaxTriangles);
    const auto lattice = scene::latticeHull(hull->positions, frame::GpuScene::kLatticeHullCells);
    ASSERT_TRUE(lattice);
    EXPECT_LE(lattice->indices.size() / 3 * 4, triangles);
    EXPECT_LE(lattice->indices.size() / 3, frame::GpuScene::kMaskHullMaxTriangles);
    std::printf("[ temporal ] dense sphere: %zu triangles, hull %zu, lattice hull %zu\n", triangles,
                hull->indices.size() / 3, lattice->indices.size() / 3);
}

// A wider surface PCF kernel reads texels further from the point; the mask's slabs widen with it
// (Renderer::maskDilation), so the masked surface pass stays exact.
// The camera sits by the light looking along it: view rays run nearly parallel to the light's, so a
// floor pixel just outside a moving shadow is masked only if the slabs are wide enough for the kernel.
TEST(TemporalSurfacePcf, WideKernelsStayExact) {
    scene::Scene scene = temporalScene(Motion::Translation);
    scene.camera.cameraToWorld =
        lookAtCameraToWorld(scene.lights[0].position + glm::vec3(0.05f, -0.05f, 0.0f),
                            scene.lights[0].position + scene.lights[0].direction, {0.0f, 0.0f, -1.0f});
    for (int pcf : {0, 3}) {
        const Sequence hybrid = renderSequence(scene, frame::ScatterMethod::Hybrid, 12, 64, 16, 256, pcf);
        const Sequence temporal = renderSequence(scene, frame::ScatterMethod::Temporal, 12, 64, 16, 256, pcf);
        int masked = 0;
        for (size_t k = 0; k < hybrid.surface.size(); ++k) {
            EXPECT_EQ(temporal.surface[k], hybrid.surface[k]) << "PCF radius " << pcf << ", frame " << k;
            EXPECT_EQ(temporal.distance[k], hybrid.distance[k]) << "PCF radius " << pcf << ", frame " << k;
            const ImageDiff d = diffAgainst(temporal.scatter[k], hybrid.scatter[k]);
            EXPECT_LE(d.worst, 1e-4f * d.peak) << "scatter, PCF radius " << pcf << ", frame " << k;
            masked += temporal.decisions[k].mode == render::TemporalMode::Masked;
        }
        EXPECT_GE(masked, 6) << "PCF radius " << pcf;
    }
}

// The min/max march under the temporal method: the masked pixels are walked through this frame's pyramid,
// the rest kept, and every frame still equals per-frame hybrid with the plain march; at march scale 2 too
// (the masked samples and refined pixels walked, docs/temporal.md "At a reduced march scale").
TEST_F(GpuTest, TemporalMinmaxEqualsHybridPlain) {
    const scene::Scene scene = temporalScene(Motion::Several);
    const int frames = 12;
    for (uint32_t scale : {1u, 2u}) {
        const uint32_t size = scale == 1 ? 96 : 94;
        const Sequence hybrid = renderSequence(scene, frame::ScatterMethod::Hybrid, frames, size, 24, 512, 1,
                                               frame::MarchMode::Plain, {}, scale);
        const Sequence temporal = renderSequence(scene, frame::ScatterMethod::Temporal, frames, size, 24, 512, 1,
                                                 frame::MarchMode::Minmax, {}, scale);
        int masked = 0;
        for (int k = 0; k < frames; ++k) {
            const ImageDiff d = diffAgainst(temporal.scatter[size_t(k)], hybrid.scatter[size_t(k)]);
            ASSERT_GT(d.peak, 0.0f);
            EXPECT_LE(d.worst, 1e-4f * d.peak)
                << "scale " << scale << ", frame " << k << " (" << temporal.decisions[size_t(k)].reason << ")";
            masked += temporal.decisions[size_t(k)].mode == render::TemporalMode::Masked;
        }
        EXPECT_GE(masked, frames / 2) << "scale " << scale << ": the sequence must exercise masked frames";
    }
}

INSTANTIATE_TEST_SUITE_P(Motions, TemporalExactness,
                         ::testing::Values(Motion::Translation, Motion::Rotation, Motion::Scaling, Motion::Fast,
                                           Motion::Several, Motion::Open, Motion::EnterLeaveLight, Motion::HighPoly,
                                           Motion::HullProxy, Motion::MaskedGrille, Motion::BigOccluder,
                                           Motion::HighPolySheet),
                         [](const ::testing::TestParamInfo<Motion>& param) {
                             return std::string(motionName(param.param));
                         });

}  // namespace
}  // namespace tavs::test
