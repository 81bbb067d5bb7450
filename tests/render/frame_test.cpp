// Frame-level behaviour of render::Renderer on the owned device: per-pass GPU timings, determinism,
// resize, and a scene without light.
#include <algorithm>
#include <set>

#include <gtest/gtest.h>

#include "render/box_scene.h"
#include "support/gpu_test.h"
#include "support/image_diff.h"

namespace tavs::test {
namespace {

render::RendererSettings smallSettings(uint32_t w, uint32_t h) {
    render::RendererSettings r;
    r.width = w;
    r.height = h;
    r.shadow.size = 512;
    return r;
}

class Frame : public GpuTest {};

// Every pass of the compiled plan is timed, in plan order, with begin <= end and a positive
// duration, and the timings carry the number of the frame they measured.
TEST_F(Frame, TimingsCoverEveryPassOfThePlan) {
    auto& ctx = gpuContext();
    for (uint32_t inFlight : {1u, 2u}) {
        auto settings = smallSettings(96, 96);
        settings.framesInFlight = inFlight;
        vk::CommandRunner runner(ctx, inFlight);
        render::Renderer renderer(ctx, settings);
        renderer.setScene(bundledScene("assets/default_scene.glb"));
        const int frames = 4;
        for (int k = 0; k < frames; ++k) {
            // Readback only on some frames: the plan (and so the timed pass list) changes between frames.
            VkCommandBuffer cmd = runner.begin(uint64_t(k));
            renderer.record(
                cmd, uint64_t(k),
                animationFrame(k, 30.0,
                               k % 2 ? std::vector<render::Aov>{render::Aov::Beauty} : std::vector<render::Aov>{}));
            runner.submit();
            if (auto t = renderer.lastTimings()) {
                EXPECT_LE(t->frame, uint64_t(k)) << "timings of a frame not yet recorded";
            }
            if (inFlight == 1) {
                runner.waitIdle();
                auto t = renderer.lastTimings();
                ASSERT_TRUE(t) << "no timings after frame " << k << "'s fence";
                EXPECT_EQ(t->frame, uint64_t(k));
                const auto& plan = renderer.lastPlan().passes;
                ASSERT_EQ(t->passes.size(), plan.size()) << "frame " << k;
                double sum = 0.0;
                for (size_t i = 0; i < plan.size(); ++i) {
                    const auto& p = t->passes[i];
                    EXPECT_EQ(p.name, plan[i].name);
                    EXPECT_GE(p.beginMs, 0.0) << p.name;
                    EXPECT_LE(p.beginMs, p.endMs) << p.name;
                    EXPECT_GT(p.ms(), 0.0)
                        << p.name << ": lavapipe's timestamps are 1 ns CPU ticks, a pass takes longer";
                    EXPECT_LE(p.endMs, t->gpuMs + 1e-9) << p.name;
                    if (i > 0) {
                        EXPECT_GE(p.beginMs, t->passes[i - 1].endMs) << p.name << " overlaps the pass before it";
                    }
                    sum += p.ms();
                }
                EXPECT_LE(sum, t->gpuMs + 1e-9);
                EXPECT_GT(t->gpuMs, 0.0);
            }
        }
        runner.waitIdle();
        auto t = renderer.lastTimings();
        ASSERT_TRUE(t);
        EXPECT_EQ(t->frame, uint64_t(frames - 1)) << "frames in flight " << inFlight;
    }
}

// Two renders of the same animated scene, each from a fresh renderer, are bit-identical.
TEST_F(Frame, RendersAreDeterministic) {
    const auto scene = bundledScene("assets/default_scene.glb");
    const auto settings = smallSettings(96, 80);
    const RenderResult a = renderScene(scene, settings, 3);
    const RenderResult b = renderScene(scene, settings, 3);
    EXPECT_TRUE(sameBits(a.beauty, b.beauty));
    EXPECT_TRUE(sameBits(a.surface, b.surface));
    EXPECT_TRUE(sameBits(a.depth, b.depth));
    EXPECT_EQ(a.passes, b.passes);
}

// After resize() the renderer produces frames at the new size, equal to a renderer created at it.
TEST_F(Frame, ResizeRendersAtTheNewSize) {
    const auto scene = bundledScene("assets/default_scene.glb");
    TestRenderer run(scene, smallSettings(64, 64));
    render::Renderer& renderer = run.renderer();
    const std::vector<render::Aov> all = {render::Aov::Beauty, render::Aov::Surface, render::Aov::Depth};
    run.frame(0, animationFrame(0, 30.0, all));
    EXPECT_EQ(renderer.readAov(render::Aov::Beauty, 0).size(), size_t(64 * 64 * 4));

    for (auto [w, h] : {std::pair{120u, 72u}, std::pair{40u, 90u}}) {
        renderer.resize(w, h);
        run.frame(1, animationFrame(1, 30.0, all));
        const RenderResult fresh = renderScene(scene, smallSettings(w, h), 2);
        EXPECT_TRUE(sameBits(renderer.readAov(render::Aov::Beauty, 1), fresh.beauty)) << w << "x" << h;
        EXPECT_TRUE(sameBits(renderer.readAov(render::Aov::Surface, 1), fresh.surface)) << w << "x" << h;
        EXPECT_TRUE(sameBits(renderer.readAov(render::Aov::Depth, 1), fresh.depth)) << w << "x" << h;
    }
    EXPECT_THROW(renderer.resize(0, 10), Error);
}

// Light intensity 0: no shadow-map pass, and the surface is the ambient term only,
// albedo * ambient * exp(-sigma_t t_hit), against the double-precision reference (tolerance as in
// surface_reference_test.cpp: fp32 evaluation at an interpolated position, ~1e-6 measured).
TEST_F(Frame, NoLightMeansNoShadowPassAndAmbientOnly) {
    const Built b = buildScene(scene::LightType::Spot, 0.0f);
    auto settings = smallSettings(64, 64);
    settings.surface.ambient = {0.05f, 0.04f, 0.03f};
    const RenderResult r = renderScene(b.scene, settings);
    const std::set<std::string> passes(r.passes.begin(), r.passes.end());
    EXPECT_FALSE(passes.count("shadow_map")) << "the shadow map pass ran without a light";
    EXPECT_TRUE(passes.count("surface"));

    const auto ref = analytic::Scene::from(b.scene, b.boxes, settings.surface.ambient);
    size_t hits = 0;
    for (int y = 0; y < 64; ++y)
        for (int x = 0; x < 64; ++x) {
            glm::dvec3 o, d;
            analytic::cameraRay(b.scene.camera, x, y, 64, 64, o, d);
            const auto h = ref.trace(o, d);
            const size_t i = size_t(y * 64 + x);
            // Without a light the surface is the same across a face's edges; skip only silhouettes.
            if (!h) continue;
            bool interior = true;
            for (int dy = -1; dy <= 1 && interior; ++dy)
                for (int dx = -1; dx <= 1 && interior; ++dx) {
                    glm::dvec3 o2, d2;
                    analytic::cameraRay(b.scene.camera, std::clamp(x + dx, 0, 63), std::clamp(y + dy, 0, 63), 64, 64,
                                        o2, d2);
                    const auto h2 = ref.trace(o2, d2);
                    interior = h2 && h2->box == h->box;
                }
            if (!interior) continue;
            ++hits;
            const glm::dvec3 e = glm::dvec3(b.boxes[size_t(h->box)].albedo) * glm::dvec3(settings.surface.ambient) *
                                 glm::exp(-ref.sigmaT * h->t);
            for (int c = 0; c < 3; ++c) {
                EXPECT_NEAR(r.surface[4 * i + size_t(c)], e[c], 1e-4 * e[c] + 1e-7)
                    << "(" << x << "," << y << ") channel " << c;
                // No light, so no scattered light either: beauty is the surface term.
                EXPECT_EQ(r.beauty[4 * i + size_t(c)], r.surface[4 * i + size_t(c)]);
            }
        }
    EXPECT_GT(hits, size_t(64 * 64 / 2));
}

}  // namespace
}  // namespace tavs::test
