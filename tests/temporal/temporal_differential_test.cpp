// Differential re-marching (TemporalSettings::differential, docs/temporal.md): a masked pixel outside the
// movers' footprints keeps its ray and is corrected by seg * (V_new - V_old) over the cells whose lookup
// can have changed. Every frame must still equal the per-frame hybrid result to within 1e-4 of the peak,
// also after hundreds of corrections in a row, and the corrections must actually run (the plan has
// `scatter_delta`), so these tests fail if the correction is wrong or skipped.
#include <algorithm>
#include <cstdio>

#include <gtest/gtest.h>

#include "support/gpu_test.h"
#include "temporal/temporal_scenes.h"
#include "temporal/temporal_sequence.h"

namespace tavs::test {
namespace {

render::TemporalSettings differential(uint32_t deltaRefresh = render::TemporalSettings{}.deltaRefresh) {
    render::TemporalSettings t;
    t.differential = true;
    t.deltaRefresh = deltaRefresh;
    return t;
}

bool ran(const std::vector<std::string>& plan, const std::string& prefix) {
    return std::any_of(plan.begin(), plan.end(), [&](const std::string& p) { return p.rfind(prefix, 0) == 0; });
}

class TemporalDifferential : public ::testing::TestWithParam<Motion> {};

// Every frame equals hybrid (scatter within 1e-4 of the peak, surface and distance bit for bit), and most
// masked frames correct pixels differentially.
TEST_P(TemporalDifferential, EqualsHybridEveryFrame) {
    const scene::Scene scene = temporalScene(GetParam());
    const int frames = 32;
    const uint32_t size = 96;
    const Sequence hybrid = renderSequence(scene, frame::ScatterMethod::Hybrid, frames, size, 24, 512);
    const Sequence temporal = renderSequence(scene, frame::ScatterMethod::Temporal, frames, size, 24, 512, 1,
                                             frame::MarchMode::Plain, differential());
    int masked = 0, corrected = 0;
    float worst = 0.0f;
    for (int k = 0; k < frames; ++k) {
        const ImageDiff d = diffAgainst(temporal.scatter[size_t(k)], hybrid.scatter[size_t(k)]);
        ASSERT_GT(d.peak, 0.0f);
        worst = std::max(worst, d.worst / d.peak);
        EXPECT_LE(d.worst, 1e-4f * d.peak)
            << "frame " << k << " (" << temporal.decisions[size_t(k)].reason << "): pixel " << d.worstPixel;
        EXPECT_EQ(temporal.surface[size_t(k)], hybrid.surface[size_t(k)]) << "frame " << k;
        EXPECT_EQ(temporal.distance[size_t(k)], hybrid.distance[size_t(k)]) << "frame " << k;
        masked += temporal.decisions[size_t(k)].mode == render::TemporalMode::Masked;
        corrected += ran(temporal.plans[size_t(k)], "scatter_delta");
    }
    EXPECT_GE(masked, frames / 2);
    EXPECT_GE(corrected, masked / 2) << "most masked frames must correct pixels differentially";
    std::printf("[ differential ] %s: %d masked frames, %d corrected, worst %.2g of the peak\n", motionName(GetParam()),
                masked, corrected, double(worst));
}

INSTANTIATE_TEST_SUITE_P(Motions, TemporalDifferential,
                         ::testing::Values(Motion::Translation, Motion::Rotation, Motion::Several, Motion::Open,
                                           Motion::EnterLeaveLight, Motion::HighPoly, Motion::HullProxy,
                                           Motion::MaskedGrille, Motion::BigOccluder),
                         [](const ::testing::TestParamInfo<Motion>& param) {
                             return std::string(motionName(param.param));
                         });

// The diagnostics mode behind `tavs-bench-temporal --mask-everything`: every masked frame's mask holds
// every pixel (so the masked passes run on hybrid's pixels), and the frames still equal hybrid.
TEST(TemporalMaskEverything, EveryPixelIsMaskedAndTheFramesEqualHybrid) {
    const scene::Scene scene = temporalScene(Motion::Translation);
    render::TemporalSettings t;
    t.maskEverything = true;
    t.differential = false;
    t.maskThreshold = 2.0f;  // a full mask is still used
    const int frames = 6;
    const Sequence hybrid = renderSequence(scene, frame::ScatterMethod::Hybrid, frames, 48, 16, 256);
    const Sequence temporal =
        renderSequence(scene, frame::ScatterMethod::Temporal, frames, 48, 16, 256, 1, frame::MarchMode::Plain, t);
    int masked = 0;
    for (int k = 0; k < frames; ++k) {
        const ImageDiff d = diffAgainst(temporal.scatter[size_t(k)], hybrid.scatter[size_t(k)]);
        EXPECT_LE(d.worst, 1e-4f * d.peak) << "frame " << k;
        if (temporal.decisions[size_t(k)].mode != render::TemporalMode::Masked) continue;
        ++masked;
        const auto& mask = temporal.mask[size_t(k)];
        size_t unmarked = 0;
        for (size_t i = 0; i < mask.size(); i += 4) unmarked += mask[i] == 0.0f;
        EXPECT_EQ(unmarked, 0u) << "frame " << k << ": pixels left out of the mask";
        EXPECT_TRUE(ran(temporal.plans[size_t(k)], "scatter_masked")) << "frame " << k;
    }
    EXPECT_EQ(masked, frames - 1);
}

// A point light is marched whole (its cube faces clamp their taps per face): no scatter_delta, still exact.
TEST(TemporalDifferentialPoint, PointLightsAreMarchedWhole) {
    scene::Scene scene = temporalScene(Motion::Translation);
    scene.lights[0].type = scene::LightType::Point;
    const Sequence hybrid = renderSequence(scene, frame::ScatterMethod::Hybrid, 8, 64, 16, 256);
    const Sequence temporal = renderSequence(scene, frame::ScatterMethod::Temporal, 8, 64, 16, 256, 1,
                                             frame::MarchMode::Plain, differential());
    for (size_t k = 0; k < hybrid.scatter.size(); ++k) {
        const ImageDiff d = diffAgainst(temporal.scatter[k], hybrid.scatter[k]);
        EXPECT_LE(d.worst, 1e-4f * d.peak) << "frame " << k;
        EXPECT_FALSE(ran(temporal.plans[k], "scatter_delta")) << "frame " << k;
    }
}

// 600 frames of corrections with no refresh at all (no periodic full frame, no refresh band): the float
// drift of the kept values stays within 1e-4 of the peak. Then the same with refresh bands,
// which bound every pixel's run of corrections to deltaRefresh - 1 (docs/temporal.md).
void expectDriftBounded(uint32_t deltaRefresh) {
    const scene::Scene scene = temporalScene(Motion::Translation);
    const uint32_t size = 48;
    render::RendererSettings settings;
    settings.width = settings.height = size;
    settings.steps = 16;
    settings.shadow.size = 256;
    settings.method = frame::ScatterMethod::Hybrid;
    TestRenderer hybrid(scene, settings);
    settings.method = frame::ScatterMethod::Temporal;
    settings.temporal = differential(deltaRefresh);
    TestRenderer temporal(scene, settings);
    const int frames = 600;
    int corrected = 0;
    float worst = 0.0f;
    for (int k = 0; k < frames; ++k) {
        const bool check = k % 20 == 19 || k == frames - 1;
        const std::vector<render::Aov> aovs =
            check ? std::vector<render::Aov>{render::Aov::Scatter} : std::vector<render::Aov>{};
        temporal.frame(uint64_t(k), animationFrame(k, 30.0, aovs));
        for (const auto& p : temporal.renderer().lastPlan().passes) corrected += p.name == "scatter_delta";
        if (!check) continue;
        hybrid.frame(uint64_t(k), animationFrame(k, 30.0, aovs));
        const ImageDiff d = diffAgainst(temporal.renderer().readAov(render::Aov::Scatter, uint64_t(k)),
                                        hybrid.renderer().readAov(render::Aov::Scatter, uint64_t(k)));
        ASSERT_GT(d.peak, 0.0f);
        worst = std::max(worst, d.worst / d.peak);
        EXPECT_LE(d.worst, 1e-4f * d.peak) << "frame " << k;
    }
    EXPECT_GT(corrected, frames / 2) << "the frames must correct pixels differentially";
    std::printf("[ differential ] %d frames, refresh bands %u: %d correcting frames, worst %.2g of the peak\n", frames,
                deltaRefresh, corrected, double(worst));
}

TEST(TemporalDifferentialDrift, SixHundredFramesWithoutRefreshStayExact) { expectDriftBounded(0); }
TEST(TemporalDifferentialDrift, SixHundredFramesWithRefreshBandsStayExact) { expectDriftBounded(8); }

}  // namespace
}  // namespace tavs::test
