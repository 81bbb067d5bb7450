// The temporal method's beauty image (surface + scatter), and with several lights their scatter sum, are
// kept across frames: a masked frame sums again only the motion mask's pixels (`combine_masked`,
// `scatter_sum_masked`), a reused frame not at all. On every frame each pixel must still be the sum of that
// frame's surface and scatter AOVs (computed here on the CPU); the scatter sum's own exactness is
// checked against hybrid by TemporalEqualsHybridWithSeveralLightsAndAMovingOccluder.
#include <cfloat>
#include <cmath>

#include <gtest/gtest.h>

#include "support/gpu_test.h"
#include "temporal/temporal_scenes.h"

namespace tavs::test {
namespace {

// Pixels where beauty differs from fl(surface + scatter); a difference below the smallest normal float
// is a flushed denormal, not a wrong sum.
size_t wrongSums(const std::vector<float>& beauty, const std::vector<float>& surface,
                 const std::vector<float>& scatter) {
    size_t wrong = 0;
    for (size_t p = 0; p < beauty.size() / 4; ++p)
        for (size_t c = 0; c < 3; ++c) {
            const size_t i = 4 * p + c;
            float want = surface[i] + scatter[i];
            if (!std::isfinite(want)) want = 0.0f;
            if (!(std::fabs(beauty[i] - want) <= FLT_MIN)) {
                ++wrong;
                break;
            }
        }
    return wrong;
}

struct CombineCase {
    Motion motion;
    bool twoLights;
};
void PrintTo(const CombineCase& c, std::ostream* os) { *os << motionName(c.motion) << (c.twoLights ? "+2" : ""); }

class TemporalCombine : public GpuTest, public ::testing::WithParamInterface<CombineCase> {};

TEST_P(TemporalCombine, MaskedFramesSumOnlyMaskedPixelsAndStayExact) {
    render::RendererSettings s;
    s.width = s.height = 64;
    s.method = frame::ScatterMethod::Temporal;
    s.steps = 16;
    s.shadow.size = 256;
    scene::Scene scene = temporalScene(GetParam().motion);
    if (GetParam().twoLights) {
        scene::Light second = scene.lights[0];
        second.position += glm::vec3(0.8f, 0.0f, 0.3f);
        second.color = {0.6f, 0.8f, 1.0f};
        scene.lights.push_back(second);
    }
    TestRenderer run(scene, s);
    render::Renderer& r = run.renderer();
    const std::vector<render::Aov> aovs = {render::Aov::Beauty, render::Aov::Surface, render::Aov::Scatter};
    std::vector<float> last;
    for (int k = 0; k < 7; ++k) {
        // Frame 4 repeats frame 3's time: nothing moved, the history (beauty included) is reused.
        const int t = k <= 3 ? k : k - 1;
        run.frame(uint64_t(k), animationFrame(t, 30.0, aovs));
        const auto beauty = r.readAov(render::Aov::Beauty, uint64_t(k));
        EXPECT_EQ(wrongSums(beauty, r.readAov(render::Aov::Surface, uint64_t(k)),
                            r.readAov(render::Aov::Scatter, uint64_t(k))),
                  0u)
            << "frame " << k;
        const render::TemporalMode mode = r.lastTemporal().mode;
        if (k == 0) {
            EXPECT_EQ(mode, render::TemporalMode::Full);
        } else if (k == 4) {
            EXPECT_EQ(mode, render::TemporalMode::Reused);
            EXPECT_EQ(beauty, last) << "a reused frame's beauty is the kept one, bit for bit";
        } else {
            EXPECT_EQ(mode, render::TemporalMode::Masked) << "frame " << k;
        }
        EXPECT_EQ(inPlan(r, "combine"), mode == render::TemporalMode::Full) << "frame " << k;
        EXPECT_EQ(inPlan(r, "combine_masked"), mode == render::TemporalMode::Masked) << "frame " << k;
        EXPECT_EQ(inPlan(r, "scatter_sum"), GetParam().twoLights && mode == render::TemporalMode::Full)
            << "frame " << k;
        EXPECT_EQ(inPlan(r, "scatter_sum_masked"), GetParam().twoLights && mode == render::TemporalMode::Masked)
            << "frame " << k;
        last = beauty;
    }
}

INSTANTIATE_TEST_SUITE_P(Motions, TemporalCombine,
                         ::testing::Values(CombineCase{Motion::Translation, false}, CombineCase{Motion::Several, false},
                                           CombineCase{Motion::Several, true}),
                         [](const ::testing::TestParamInfo<CombineCase>& p) {
                             return std::string(motionName(p.param.motion)) + (p.param.twoLights ? "TwoLights" : "");
                         });

}  // namespace
}  // namespace tavs::test
