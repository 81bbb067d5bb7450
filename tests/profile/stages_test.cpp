// The per-stage summary on made-up timings: stage times are the sums of their passes, a stage absent
// from a frame counts 0 there, shares are over the mean GPU frame, and the temporal decisions are
// counted with their reasons.
#include <gtest/gtest.h>

#include "profile/synthetic_run.h"
#include "tools/profile/stages.h"

namespace tavs::test {
namespace {

TEST(Stages, SumsPassesPerStageAndCountsDecisions) {
    using S = FrameStage;
    profile::RunResult run;
    run.frames.push_back(syntheticFrame(0,
                                        {{"shadow_map", S::Shadow, 1},
                                         {"surface", S::Surface, 2},
                                         {"scatter_hybrid", S::March, 6},
                                         {"combine", S::Combine, 1}},
                                        render::TemporalMode::Full, "no history", std::nullopt));
    run.frames.push_back(syntheticFrame(1,
                                        {{"motion_mask", S::Mask, 1},
                                         {"surface_masked", S::Surface, 1},
                                         {"scatter_masked", S::March, 2},
                                         {"mask_view", S::Mask, 1},
                                         {"combine", S::Combine, 1}},
                                        render::TemporalMode::Masked, "moving objects", 0.25));
    run.frames.push_back(
        syntheticFrame(2, {{"combine", S::Combine, 2}}, render::TemporalMode::Reused, "nothing moved", std::nullopt));

    const profile::StageTimes t1 = profile::stageTimes(run.frames[1].gpu);
    EXPECT_DOUBLE_EQ(t1.ms[stageId(FrameStage::Mask)], 2.0) << "both mask passes";
    EXPECT_DOUBLE_EQ(t1.ms[stageId(FrameStage::Shadow)], 0.0);
    EXPECT_FALSE(t1.ran[stageId(FrameStage::Shadow)]);

    const profile::StageSummary s = profile::summarizeStages(run, true);
    std::vector<std::string> names;
    for (const auto& st : s.stages) names.push_back(st.name);
    EXPECT_EQ(names, (std::vector<std::string>{"shadow", "surface", "mask", "march", "combine"}))
        << "frame order; stages that never ran are left out";
    const auto& march = s.stages[3];
    EXPECT_EQ(march.frames, 2u);
    EXPECT_EQ(march.skipped, 1u);
    EXPECT_DOUBLE_EQ(march.mean, (6.0 + 2.0 + 0.0) / 3.0) << "0 in the frame without it";
    EXPECT_DOUBLE_EQ(march.median, 2.0);
    EXPECT_DOUBLE_EQ(march.share, march.mean / ((10.0 + 6.0 + 2.0) / 3.0));
    double shares = 0.0;
    for (const auto& st : s.stages) shares += st.share;
    EXPECT_NEAR(shares, 1.0, 1e-12) << "these made-up passes fill their frames";

    EXPECT_EQ(s.decisions.frames, 3u);
    EXPECT_EQ(s.decisions.modes.at("full"), 1u);
    EXPECT_EQ(s.decisions.modes.at("masked"), 1u);
    EXPECT_EQ(s.decisions.modes.at("reused"), 1u);
    EXPECT_EQ(s.decisions.reasons.at("reused").at("nothing moved"), 1u);
    EXPECT_EQ(s.decisions.coverage.frames, 1u);
    EXPECT_DOUBLE_EQ(s.decisions.coverage.mean, 0.25);
}

TEST(Stages, AnIdThatNamesNoStageIsKeptApart) {
    vk::FrameTimings t;
    t.passes = {{"odd", graph::kNoStage, 0, 1}, {"combine", stageId(FrameStage::Combine), 1, 3}};
    const profile::StageTimes st = profile::stageTimes(t);
    EXPECT_DOUBLE_EQ(st.unstagedMs, 1.0);
    EXPECT_DOUBLE_EQ(st.ms[stageId(FrameStage::Combine)], 2.0);
    EXPECT_EQ(profile::stageName(graph::kNoStage), "unstaged");
    EXPECT_EQ(profile::stageName(stageId(FrameStage::March)), "march");
}

}  // namespace
}  // namespace tavs::test
