// The profiler's frame loop in-process: every pass of every frame's plan is timed, durations are sane,
// and the passes fit inside the GPU frame. Structure only: no assertion on how long anything takes.
#include <algorithm>
#include <cmath>

#include <gtest/gtest.h>

#include "support/gpu_test.h"
#include "support/image_diff.h"
#include "tools/common/cli_options.h"
#include "tools/profile/run.h"
#include "tools/profile/stages.h"
#include "tools/profile/stats.h"

namespace tavs::test {
namespace {

class FrameLoopTest : public GpuTest {};

profile::RunResult runSmall(const std::string& method, int frames, int warmup) {
    tools::SceneOptions so;
    so.size = "64x64";
    so.shadowMapSize = 256;
    so.method = method;
    so.steps = 16;
    profile::RunConfig c;
    c.settings = tools::rendererSettings(so);
    c.frames = frames;
    c.warmup = warmup;
    const scene::Scene scene = tools::loadSceneWithOverrides(so, "tavs-profile");
    return profile::runFrames(gpuContext(), scene, c, {}, nullptr);
}

TEST_F(FrameLoopTest, EveryPlannedPassIsTimedInEveryFrame) {
    for (const std::string method : {"full", "hybrid", "temporal"}) {
        SCOPED_TRACE(method);
        const auto run = runSmall(method, 5, 2);
        ASSERT_EQ(run.frames.size(), 5u);
        EXPECT_FALSE(run.interrupted);
        for (size_t i = 0; i < run.frames.size(); ++i) {
            const auto& f = run.frames[i];
            SCOPED_TRACE("frame " + std::to_string(f.frame));
            EXPECT_EQ(f.frame, 2 + i) << "warm-up frames are not kept; measured frames are consecutive";
            ASSERT_TRUE(f.timed);
            EXPECT_EQ(f.gpu.frame, f.frame);
            ASSERT_FALSE(f.plan.empty());
            ASSERT_EQ(f.gpu.passes.size(), f.plan.size())
                << "a planned pass is missing from the timings, or vice versa";
            double sum = 0.0, lastEnd = 0.0;
            for (size_t p = 0; p < f.plan.size(); ++p) {
                const auto& t = f.gpu.passes[p];
                EXPECT_EQ(t.name, f.plan[p]) << "timings in plan order";
                EXPECT_LE(t.beginMs, t.endMs);
                EXPECT_GT(t.ms(), 0.0);
                EXPECT_GE(t.beginMs, lastEnd - profile::kAttributionEpsilonMs)
                    << "passes on one queue run one after another here";
                lastEnd = t.endMs;
                sum += t.ms();
                EXPECT_TRUE(frameStageFromId(t.stage).has_value()) << t.name << " has no stage";
            }
            // The stages partition the passes: their per-frame times add up to the pass sum.
            const profile::StageTimes st = profile::stageTimes(f.gpu);
            double stageSum = 0.0;
            for (double ms : st.ms) stageSum += ms;
            EXPECT_EQ(st.unstagedMs, 0.0);
            EXPECT_NEAR(stageSum, sum, 1e-9 * sum);
            EXPECT_GT(f.gpu.gpuMs, 0.0);
            EXPECT_LE(sum, f.gpu.gpuMs * (1.0 + 1e-9) + profile::kAttributionEpsilonMs)
                << "passes must fit in the GPU frame";
            EXPECT_GT(f.recordMs, 0.0);
            EXPECT_GT(f.cpuMs(), 0.0);
        }
        const auto s = profile::summarize(run, method == "temporal");
        EXPECT_EQ(s.frames, 5u);
        double shares = 0.0;
        for (const auto& st : s.stages.stages) shares += st.share;
        EXPECT_NEAR(shares, s.attribution.passSum.mean / s.passes[s.passes.size() - 2].mean, 1e-6)
            << "the stages' shares add up to the mean pass sum over the mean GPU frame";
        EXPECT_EQ(s.stages.temporal, method == "temporal");
        if (method == "temporal") {
            size_t decided = 0;
            for (const auto& [mode, n] : s.stages.decisions.modes) decided += n;
            EXPECT_EQ(decided, 5u);
            for (const auto& f : run.frames)
                EXPECT_EQ(f.maskCoverage.has_value(), f.temporal.mode == render::TemporalMode::Masked)
                    << "frame " << f.frame << " (" << f.temporal.reason << ")";
        }
        EXPECT_EQ(s.attribution.untimedFrames, 0u);
        EXPECT_FALSE(s.attribution.overlap);
        EXPECT_GE(s.attribution.gpuGap.min, -profile::kAttributionEpsilonMs);
        EXPECT_GT(s.attribution.coverage, 0.0);
        EXPECT_LE(s.attribution.coverage, 1.0 + 1e-9);
        ASSERT_GE(s.passes.size(), 3u);
        EXPECT_EQ(s.passes[s.passes.size() - 2].name, "frame (GPU)");
        EXPECT_EQ(s.passes.back().name, "frame (CPU)");
    }
}

// Two frames in flight with the temporal method's persistent images (scatter, surface, distance, the
// depth/stencil mask) under synchronization validation, and its result equal to hybrid's.
TEST_F(FrameLoopTest, TemporalInFlightEqualsHybrid) {
    std::vector<float> last[2];
    size_t masked = 0;
    for (int m = 0; m < 2; ++m) {
        tools::SceneOptions so;
        so.size = "64x64";
        so.shadowMapSize = 256;
        so.method = m == 0 ? "hybrid" : "temporal";
        so.steps = 16;
        profile::RunConfig c;
        c.settings = tools::rendererSettings(so);
        c.frames = 8;
        c.warmup = 1;
        c.readback = {render::Aov::Beauty};
        const scene::Scene scene = tools::loadSceneWithOverrides(so, "tavs-profile");
        const auto run = profile::runFrames(
            gpuContext(), scene, c,
            [&](uint64_t, render::Aov, std::vector<float>&& rgba) { last[m] = std::move(rgba); }, nullptr);
        ASSERT_EQ(run.frames.size(), 8u);
        if (m == 1)
            for (const auto& f : run.frames)
                masked += std::find(f.plan.begin(), f.plan.end(), "surface_masked") != f.plan.end();
    }
    EXPECT_GE(masked, 6u) << "the default scene's animation should give masked frames";
    ASSERT_EQ(last[0].size(), last[1].size());
    ASSERT_FALSE(last[0].empty());
    const ImageDiff d = diffAgainst(last[1], last[0]);
    EXPECT_LE(d.worst, 1e-4f * d.peak) << "beauty of the last frame, temporal vs hybrid";
}

TEST_F(FrameLoopTest, ComparedFramesAreTheLastAndEveryKth) {
    profile::RunConfig c;
    c.frames = 6;
    c.warmup = 2;
    c.readback = {render::Aov::Scatter};
    EXPECT_FALSE(profile::isComparedFrame(c, 1));
    EXPECT_FALSE(profile::isComparedFrame(c, 4));
    EXPECT_TRUE(profile::isComparedFrame(c, 7));
    c.readbackEvery = 3;
    EXPECT_TRUE(profile::isComparedFrame(c, 4));
    EXPECT_FALSE(profile::isComparedFrame(c, 5));
    EXPECT_TRUE(profile::isComparedFrame(c, 7));
}

}  // namespace
}  // namespace tavs::test
