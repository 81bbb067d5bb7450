// One discretization (docs/scattering.md): full, hybrid and the min/max walk evaluate the same per-cell sum.
// Hybrid marches the cells that overlap its widened [front, back] and adds the others in closed form (they
// are lit in the comparison too); the min/max march (docs/scattering.md, "The min/max hierarchy") decides
// whole runs of cells lit or dark through the shadow map's pyramid, every cell getting what sampling it
// would give. So on every accuracy scene every method and march equals full plain to float rounding (1e-4
// of the image's peak), at few and many steps, for tiny, odd and large shadow maps and every PCF radius.
#include <tuple>

#include "scatter/accuracy_scenes.h"

namespace tavs::test::scatter {
namespace {

constexpr uint32_t kSize = 64;
constexpr double kRounding = 1e-4;  // of the peak: fp32 rounding and the fp32 quadrature of lit runs (<= 7e-6)

render::RendererSettings settings(frame::ScatterMethod method, frame::MarchMode march, uint32_t steps,
                                  uint32_t shadowSize = 1024) {
    render::RendererSettings s = settingsFor(kSize, method, steps, shadowSize);
    s.march = march;
    return s;
}

// max |a - b| over the peak of b; the peak must be positive (the scene scatters).
double worstOfPeak(const Frame& a, const Frame& b, const std::string& what) {
    const ImageDiff d = diffAgainst(a.scatter, b.scatter);
    EXPECT_GT(d.peak, 0.0f) << what << ": the scene must scatter light";
    const double worst = d.peak > 0.0f ? double(d.worst) / d.peak : 1.0;
    std::printf("[%s] max %.3e of peak (pixel %zu,%zu)\n", what.c_str(), worst, d.worstPixel % kSize,
                d.worstPixel / kSize);
    return worst;
}

class MinmaxEqualsPlain : public GpuTest, public ::testing::WithParamInterface<AccScene> {};

TEST_P(MinmaxEqualsPlain, ForFullAndHybrid) {
    const TestScene s = accScene(GetParam());
    for (const auto method : {frame::ScatterMethod::Full, frame::ScatterMethod::Hybrid}) {
        const Frame plain = render(s.engine, settings(method, frame::MarchMode::Plain, 64));
        const Frame minmax = render(s.engine, settings(method, frame::MarchMode::Minmax, 64));
        if (method == frame::ScatterMethod::Full)
            EXPECT_FALSE(contains(plain.plan, "shadow_minmax")) << "full's plain march needs no pyramid";
        else
            EXPECT_TRUE(contains(plain.plan, "shadow_minmax")) << "hybrid's slabs start where its depths allow";
        EXPECT_TRUE(contains(minmax.plan, "shadow_minmax")) << "the walk reads this frame's pyramid";
        EXPECT_LE(worstOfPeak(minmax, plain, s.name + " " + methodName(method) + " minmax vs plain"), kRounding);
    }
}

INSTANTIATE_TEST_SUITE_P(Scenes, MinmaxEqualsPlain,
                         ::testing::Values(AccScene::SpotRoom, AccScene::DirectionalFloor, AccScene::CameraInShadow,
                                           AccScene::LightInView, AccScene::OpenRect),
                         [](const ::testing::TestParamInfo<AccScene>& p) { return accSceneName(p.param); });

// Few and many steps (a run is at most the whole ray; at 512 steps most runs are long), and maps from 16
// texels (every footprint near the border, level sizes rounding up) to 4096, with every PCF radius.
class MinmaxAcrossSettings : public GpuTest,
                             public ::testing::WithParamInterface<std::tuple<uint32_t, uint32_t, int>> {};

TEST_P(MinmaxAcrossSettings, FullEqualsPlain) {
    const auto [steps, shadowSize, pcf] = GetParam();
    const TestScene s = accScene(AccScene::SpotRoom);
    render::RendererSettings p = settings(frame::ScatterMethod::Full, frame::MarchMode::Plain, steps, shadowSize);
    p.surface.pcfRadius = pcf;
    render::RendererSettings m = p;
    m.march = frame::MarchMode::Minmax;
    const Frame plain = render(s.engine, p), minmax = render(s.engine, m);
    EXPECT_LE(worstOfPeak(minmax, plain,
                          "SpotRoom full " + std::to_string(steps) + " steps, map " + std::to_string(shadowSize) +
                              ", pcf " + std::to_string(pcf)),
              kRounding);
}

INSTANTIATE_TEST_SUITE_P(Settings, MinmaxAcrossSettings,
                         ::testing::Values(std::tuple{8u, 1024u, 1}, std::tuple{512u, 1024u, 2},
                                           std::tuple{64u, 16u, 0}, std::tuple{64u, 100u, 3},
                                           std::tuple{64u, 4096u, 1}),
                         [](const ::testing::TestParamInfo<std::tuple<uint32_t, uint32_t, int>>& p) {
                             return "steps" + std::to_string(std::get<0>(p.param)) + "_map" +
                                    std::to_string(std::get<1>(p.param)) + "_pcf" +
                                    std::to_string(std::get<2>(p.param));
                         });

// Hybrid (plain and minmax) against full plain, at the same steps: the cells hybrid does not march are the
// ones full finds lit.
class OneDiscretization : public GpuTest, public ::testing::WithParamInterface<std::tuple<AccScene, uint32_t>> {};

TEST_P(OneDiscretization, HybridEqualsFull) {
    const auto [which, steps] = GetParam();
    const TestScene s = accScene(which);
    const Frame full = render(s.engine, settings(frame::ScatterMethod::Full, frame::MarchMode::Plain, steps));
    for (const auto march : {frame::MarchMode::Plain, frame::MarchMode::Minmax}) {
        const Frame hybrid = render(s.engine, settings(frame::ScatterMethod::Hybrid, march, steps));
        EXPECT_TRUE(contains(hybrid.plan, "shadow_volumes")) << "hybrid must be bounded by the volumes";
        EXPECT_LE(worstOfPeak(hybrid, full,
                              s.name + " hybrid " + (march == frame::MarchMode::Minmax ? "minmax" : "plain") +
                                  " vs full plain @" + std::to_string(steps)),
                  kRounding);
    }
}

INSTANTIATE_TEST_SUITE_P(Scenes, OneDiscretization,
                         ::testing::Combine(::testing::Values(AccScene::SpotRoom, AccScene::DirectionalFloor,
                                                              AccScene::CameraInShadow, AccScene::LightInView,
                                                              AccScene::OpenRect),
                                            ::testing::Values(8u, 64u, 256u)),
                         [](const ::testing::TestParamInfo<std::tuple<AccScene, uint32_t>>& p) {
                             return std::string(accSceneName(std::get<0>(p.param))) + "_" +
                                    std::to_string(std::get<1>(p.param));
                         });

// Tiny, odd and large maps with every PCF radius the surface uses: the slabs' width follows the texel.
class OneDiscretizationMaps : public GpuTest, public ::testing::WithParamInterface<std::tuple<uint32_t, int>> {};

TEST_P(OneDiscretizationMaps, HybridEqualsFull) {
    const auto [shadowSize, pcf] = GetParam();
    const TestScene s = accScene(AccScene::SpotRoom);
    render::RendererSettings f = settings(frame::ScatterMethod::Full, frame::MarchMode::Plain, 64, shadowSize);
    f.surface.pcfRadius = pcf;
    render::RendererSettings h = f;
    h.method = frame::ScatterMethod::Hybrid;
    EXPECT_LE(
        worstOfPeak(render(s.engine, h), render(s.engine, f),
                    "SpotRoom hybrid vs full, map " + std::to_string(shadowSize) + ", pcf " + std::to_string(pcf)),
        kRounding);
}

INSTANTIATE_TEST_SUITE_P(Maps, OneDiscretizationMaps,
                         ::testing::Values(std::tuple{16u, 0}, std::tuple{100u, 1}, std::tuple{512u, 2},
                                           std::tuple{4096u, 3}),
                         [](const ::testing::TestParamInfo<std::tuple<uint32_t, int>>& p) {
                             return "map" + std::to_string(std::get<0>(p.param)) + "_pcf" +
                                    std::to_string(std::get<1>(p.param));
                         });

// The slabs are extracted into a buffer (passes/shadow_volume_pass.h) that a scene with more silhouette
// pieces than its capacity overflows: then its overflow record marks every pixel's whole ray, so hybrid
// marches full's cells, in full's order, and equals full bit for bit. With room for every slab it equals
// full to rounding only (its unmarked cells are added in closed form): so the overflow case is the one
// that ran.
TEST_F(GpuTest, SlabBufferOverflowMarchesTheWholeRay) {
    const TestScene s = accScene(AccScene::SpotRoom);
    const Frame full = render(s.engine, settings(frame::ScatterMethod::Full, frame::MarchMode::Plain, 64));
    render::RendererSettings h = settings(frame::ScatterMethod::Hybrid, frame::MarchMode::Plain, 64);
    const Frame roomy = render(s.engine, h);
    EXPECT_TRUE(contains(roomy.timed, "shadow_silhouettes")) << "the extraction is timed as its own pass";
    EXPECT_GT(diffAgainst(roomy.scatter, full.scatter).worst, 0.0f) << "with room, the closed form's rounding shows";
    EXPECT_LE(worstOfPeak(roomy, full, "SpotRoom hybrid, every slab stored"), kRounding);
    for (uint32_t capacity : {1u, 2u}) {
        h.slabCapacity = capacity;
        const Frame overflow = render(s.engine, h);
        EXPECT_EQ(diffAgainst(overflow.scatter, full.scatter).worst, 0.0f)
            << "capacity " << capacity << ": an overflowing slab buffer marks the whole ray";
    }
}

// A caster whose surface the camera's near plane cuts: rays start past its light-facing top, so they enter
// its volume through a near cap that is not in the depth buffer. The caps of such a caster are extracted
// (casters far from the near plane get none); without them these rays would miss the entry, take the
// shadow below the box for lit and differ from full.
TEST_F(GpuTest, NearPlaneCuttingACasterKeepsItsCaps) {
    TestScene s = spotRoom("NearPlaneCut");
    addBox(s, {-0.6f, 2.2f, -0.5f}, {0.2f, 2.6f, 0.3f});
    setCamera(s, {-0.2f, 3.3f, -0.1f}, {-0.25f, 0.0f, -0.05f}, 0.9f);
    s.engine.camera.znear = 1.0f;  // the near plane at y = 2.3: inside the box, below its top at 2.6
    const Frame full = render(s.engine, settings(frame::ScatterMethod::Full, frame::MarchMode::Plain, 64));
    const Frame hybrid = render(s.engine, settings(frame::ScatterMethod::Hybrid, frame::MarchMode::Plain, 64));
    EXPECT_LE(worstOfPeak(hybrid, full, "near plane cutting the box: hybrid vs full"), kRounding);
}

// The pyramid runs as its own timed pass, and only where something can cast: a scene without a caster in
// the light's view has no shadow map to reduce.
TEST_F(GpuTest, PyramidIsTimedAndSkippedWithoutCasters) {
    const TestScene s = accScene(AccScene::SpotRoom);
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
