// The temporal method at a reduced march scale (docs/temporal.md, "At a reduced march scale"): every frame
// equals the per-frame hybrid result at the same scale within 1e-4 of the peak (surface and distance bit for
// bit), while masked frames re-march or correct only the samples the mask holds on the reduced grid and, at
// full resolution, the refined pixels that moved or whose cells are new.
#include <algorithm>
#include <cstdio>
#include <string>

#include <gtest/gtest.h>

#include "support/gpu_test.h"
#include "temporal/temporal_scenes.h"
#include "temporal/temporal_sequence.h"

namespace tavs::test {
namespace {

bool ran(const std::vector<std::string>& plan, const std::string& name) {
    return std::find(plan.begin(), plan.end(), name) != plan.end();
}

// size 94: the reduced grid's last block is partial at scale 4 (its sample pixel clamped to the edge).
void expectTemporalEqualsPerFrame(const scene::Scene& scene, uint32_t scale, const std::string& name,
                                  const std::string& tag = "") {
    const int frames = 16;
    const uint32_t size = 94;
    const Sequence hybrid = renderSequence(scene, frame::ScatterMethod::Hybrid, frames, size, 24, 512, 1,
                                           frame::MarchMode::Plain, {}, scale);
    const Sequence temporal = renderSequence(scene, frame::ScatterMethod::Temporal, frames, size, 24, 512, 1,
                                             frame::MarchMode::Plain, {}, scale);
    int masked = 0, corrected = 0;
    float worst = 0.0f;
    for (int k = 0; k < frames; ++k) {
        const ImageDiff d = diffAgainst(temporal.scatter[size_t(k)], hybrid.scatter[size_t(k)]);
        ASSERT_GT(d.peak, 0.0f) << "frame " << k;
        worst = std::max(worst, d.worst / d.peak);
        EXPECT_LE(d.worst, 1e-4f * d.peak)
            << name << ", frame " << k << " (" << temporal.decisions[size_t(k)].reason << "): pixel ("
            << d.worstPixel % size << ", " << d.worstPixel / size << ") differs by " << d.worst << ", peak " << d.peak;
        EXPECT_EQ(temporal.surface[size_t(k)], hybrid.surface[size_t(k)]) << name << ", frame " << k;
        EXPECT_EQ(temporal.distance[size_t(k)], hybrid.distance[size_t(k)]) << name << ", frame " << k;
        if (temporal.decisions[size_t(k)].mode != render::TemporalMode::Masked) continue;
        ++masked;
        const auto& plan = temporal.plans[size_t(k)];
        EXPECT_TRUE(ran(plan, "lowres_mask")) << name << ", frame " << k;
        EXPECT_TRUE(ran(plan, "march_lowres" + tag)) << name << ", frame " << k;
        EXPECT_TRUE(ran(plan, "refine_moved" + tag)) << name << ", frame " << k;
        EXPECT_TRUE(ran(plan, "refine_new_cells" + tag)) << name << ", frame " << k;
        EXPECT_TRUE(ran(plan, "march_refine_new" + tag)) << name << ", frame " << k;
        corrected += ran(plan, "march_lowres_delta" + tag);
    }
    EXPECT_GT(masked, frames / 2) << name << ": most frames should be masked frames";
    // Differential re-marching: the samples outside the footprints are corrected on most masked frames.
    EXPECT_GT(corrected, masked / 2) << name << ": masked frames should correct samples";
    std::printf("[ temporal ] %s at scale %u: %d masked frames (%d corrected), worst %.2g of the peak\n", name.c_str(),
                scale, masked, corrected, double(worst));
}

struct Case {
    Motion motion;
    uint32_t scale;
};

class TemporalLowres : public GpuTest, public ::testing::WithParamInterface<Case> {};

TEST_P(TemporalLowres, EqualsPerFrameAtTheSameScaleEveryFrame) {
    expectTemporalEqualsPerFrame(temporalScene(GetParam().motion), GetParam().scale, motionName(GetParam().motion));
}

INSTANTIATE_TEST_SUITE_P(Motions, TemporalLowres,
                         ::testing::Values(Case{Motion::Translation, 2}, Case{Motion::Translation, 4},
                                           Case{Motion::Several, 2}, Case{Motion::Fast, 4},
                                           Case{Motion::BigOccluder, 2}, Case{Motion::MaskedGrille, 4}),
                         [](const ::testing::TestParamInfo<Case>& param) {
                             return std::string(motionName(param.param.motion)) + "_scale" +
                                    std::to_string(param.param.scale);
                         });

// Two spot lights and a point light, one moving occluder: each light keeps its own samples, cells and
// refined values, the reduced mask carries every light's bit.
TEST_F(GpuTest, TemporalLowresWithSeveralLights) {
    expectTemporalEqualsPerFrame(threeLightScene(), 2, "ThreeLights", "[light 0]");
}

}  // namespace
}  // namespace tavs::test
