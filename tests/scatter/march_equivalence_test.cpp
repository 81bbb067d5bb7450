// One discretization for every method (docs/scattering.md, "One discretization"): full, hybrid and the
// min/max walk evaluate the same per-cell sum, so on every accuracy scene they agree to float rounding
// (1e-4 of the image's peak), at every step count, shadow-map size and PCF radius.
#include <tuple>

#include "scatter/accuracy_scenes.h"

namespace tavs::test::scatter {
namespace {

constexpr uint32_t kSize = 64;
constexpr double kRounding = 1e-4;  // of the peak: fp32 rounding and the fp32 quadrature of lit runs (<= 7e-6)

const char* marchName(frame::MarchMode m) { return m == frame::MarchMode::Minmax ? "Minmax" : "Plain"; }

render::RendererSettings settings(frame::ScatterMethod method, frame::MarchMode march, uint32_t steps,
                                  uint32_t shadowSize = 1024) {
    render::RendererSettings s = settingsFor(kSize, method, steps, shadowSize);
    s.march = march;
    return s;
}

// max |a - b| over the peak of b; the peak must be positive (the scene scatters).
double worstOfPeak(const Frame& a, const Frame& b, const char* what) {
    const ImageDiff d = diffAgainst(a.scatter, b.scatter);
    EXPECT_GT(d.peak, 0.0f) << what << ": the scene must scatter light";
    const double worst = d.peak > 0.0f ? double(d.worst) / d.peak : 1.0;
    std::printf("[%s] max %.3e of peak (pixel %zu,%zu)\n", what, worst, d.worstPixel % kSize, d.worstPixel / kSize);
    return worst;
}

const auto kScenes = ::testing::Values(AccScene::SpotRoom, AccScene::DirectionalFloor, AccScene::CameraInShadow,
                                       AccScene::LightInView, AccScene::OpenRect);

// Per scene at 64 steps: full plain is the per-cell sum itself; full minmax, hybrid plain and hybrid minmax
// must all equal it.
class OneDiscretization : public GpuTest, public ::testing::WithParamInterface<AccScene> {};

TEST_P(OneDiscretization, EveryMethodAndMarchEqualsFullPlain) {
    const TestScene s = accScene(GetParam());
    const Frame reference = render(s.engine, settings(frame::ScatterMethod::Full, frame::MarchMode::Plain, 64));
    EXPECT_FALSE(contains(reference.plan, "shadow_minmax")) << "full plain needs no pyramid";
    for (const auto method : {frame::ScatterMethod::Full, frame::ScatterMethod::Hybrid})
        for (const auto march : {frame::MarchMode::Plain, frame::MarchMode::Minmax}) {
            if (method == frame::ScatterMethod::Full && march == frame::MarchMode::Plain) continue;
            const Frame f = render(s.engine, settings(method, march, 64));
            if (method == frame::ScatterMethod::Hybrid) {
                EXPECT_TRUE(contains(f.plan, "shadow_volumes")) << "hybrid must be bounded by the volumes";
                EXPECT_TRUE(contains(f.plan, "shadow_minmax")) << "hybrid checks its unmarched cells with it";
            }
            if (march == frame::MarchMode::Minmax) EXPECT_TRUE(contains(f.plan, "shadow_minmax"));
            const std::string what = s.name + " " + methodName(method) + "/" + marchName(march) + " vs Full/Plain";
            EXPECT_LE(worstOfPeak(f, reference, what.c_str()), kRounding);
        }
}

INSTANTIATE_TEST_SUITE_P(Scenes, OneDiscretization, kScenes,
                         [](const ::testing::TestParamInfo<AccScene>& p) { return accSceneName(p.param); });

// The grid, not a step length, is what every method shares: the same holds at few and at many cells.
class OneDiscretizationSteps : public GpuTest, public ::testing::WithParamInterface<std::tuple<AccScene, uint32_t>> {};

TEST_P(OneDiscretizationSteps, HybridMinmaxEqualsFullPlain) {
    const auto [which, steps] = GetParam();
    const TestScene s = accScene(which);
    const Frame full = render(s.engine, settings(frame::ScatterMethod::Full, frame::MarchMode::Plain, steps));
    const Frame hybrid = render(s.engine, settings(frame::ScatterMethod::Hybrid, frame::MarchMode::Minmax, steps));
    const std::string what = s.name + " hybrid/minmax vs full/plain @" + std::to_string(steps);
    EXPECT_LE(worstOfPeak(hybrid, full, what.c_str()), kRounding);
}

INSTANTIATE_TEST_SUITE_P(Steps, OneDiscretizationSteps,
                         ::testing::Combine(::testing::Values(AccScene::SpotRoom, AccScene::CameraInShadow),
                                            ::testing::Values(8u, 256u)),
                         [](const ::testing::TestParamInfo<std::tuple<AccScene, uint32_t>>& p) {
                             return std::string(accSceneName(std::get<0>(p.param))) + "_" +
                                    std::to_string(std::get<1>(p.param));
                         });

// Odd, tiny and large maps (the pyramid's level sizes round up; a 16-texel map makes every footprint touch
// the border), and every PCF radius the surface uses.
class MinmaxAcrossMaps : public GpuTest, public ::testing::WithParamInterface<std::tuple<uint32_t, int>> {};

TEST_P(MinmaxAcrossMaps, EqualsPlain) {
    const auto [shadowSize, pcf] = GetParam();
    const TestScene s = accScene(AccScene::SpotRoom);
    render::RendererSettings p = settings(frame::ScatterMethod::Full, frame::MarchMode::Plain, 64, shadowSize);
    p.surface.pcfRadius = pcf;
    render::RendererSettings m = p;
    m.march = frame::MarchMode::Minmax;
    const Frame plain = render(s.engine, p), minmax = render(s.engine, m);
    const std::string what = "SpotRoom shadow " + std::to_string(shadowSize) + " pcf " + std::to_string(pcf);
    EXPECT_LE(worstOfPeak(minmax, plain, what.c_str()), kRounding);
    // Hybrid against full on the same map: the pyramid shows hybrid's unmarched cells lit exactly.
    render::RendererSettings h = m;
    h.method = frame::ScatterMethod::Hybrid;
    const Frame hybrid = render(s.engine, h);
    EXPECT_LE(worstOfPeak(hybrid, plain, (what + " hybrid").c_str()), kRounding);
}

INSTANTIATE_TEST_SUITE_P(Maps, MinmaxAcrossMaps,
                         ::testing::Values(std::tuple{16u, 1}, std::tuple{100u, 0}, std::tuple{4096u, 3}),
                         [](const ::testing::TestParamInfo<std::tuple<uint32_t, int>>& p) {
                             return "map" + std::to_string(std::get<0>(p.param)) + "_pcf" +
                                    std::to_string(std::get<1>(p.param));
                         });

// The pyramid only runs where something reads it: full marching plain needs none, and a scene without a
// caster in the light's view has no shadow map to reduce.
TEST_F(GpuTest, PyramidOnlyWhereTheMarchReadsIt) {
    const TestScene s = accScene(AccScene::SpotRoom);
    const Frame plain = render(s.engine, settings(frame::ScatterMethod::Full, frame::MarchMode::Plain, 64));
    EXPECT_FALSE(contains(plain.plan, "shadow_minmax"));
    const Frame minmax = render(s.engine, settings(frame::ScatterMethod::Full, frame::MarchMode::Minmax, 64), 2);
    EXPECT_TRUE(contains(minmax.timed, "shadow_minmax")) << "timed as its own pass";

    TestScene empty = accScene(AccScene::SpotRoom);
    empty.engine.meshes.clear();
    empty.engine.nodes.clear();
    empty.engine.roots.clear();
    const Frame none = render(empty.engine, settings(frame::ScatterMethod::Hybrid, frame::MarchMode::Minmax, 64));
    ASSERT_TRUE(none.scatterActive);
    EXPECT_FALSE(contains(none.plan, "shadow_minmax"));
}

}  // namespace
}  // namespace tavs::test::scatter
