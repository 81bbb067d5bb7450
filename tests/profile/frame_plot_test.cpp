// tavs-profile --plot on made-up frames: the PNG decodes (OpenImageIO, not Cairo) at the plot's size
// with one bar per frame (runs of columns holding a stage colour), the decision marked under the bars,
// and the coverage line; the SVG is a complete document.
#include <gtest/gtest.h>

#include <cmath>

#include "io/image_io.h"
#include "profile/synthetic_run.h"
#include "profile/tool_runner.h"
#include "tools/profile/frame_plot.h"

namespace tavs::test {
namespace {

profile::RunResult cyclingRun(size_t frames) {
    profile::RunResult run;
    for (size_t k = 0; k < frames; ++k) run.frames.push_back(cyclingTemporalFrame(5 + k));
    return run;
}

struct Png {
    io::ImageRgba image;
    int at(int x, int y, int c) const {
        return int(std::lround(image.pixels[(size_t(y) * image.width + size_t(x)) * 4 + size_t(c)] * 255.0f));
    }
    bool is(int x, int y, int r, int g, int b) const {
        return at(x, y, 0) == r && at(x, y, 1) == g && at(x, y, 2) == b;
    }
    bool isStage(int x, int y) const {
        for (uint8_t s = 0; s < kFrameStageCount; ++s) {
            const auto c = profile::stageColour(FrameStage(s));
            if (is(x, y, c.r, c.g, c.b)) return true;
        }
        return false;
    }
};

Png pngOf(const profile::RunResult& run, bool temporal) {
    const auto path = freshDir() / "run.png";
    profile::writeFramePlot(path.string(), run, {"test run", temporal});
    return {io::readImage(path.string())};
}

// Runs of adjacent columns in the bar area that hold a stage colour somewhere.
size_t barsIn(const Png& png) {
    size_t bars = 0;
    bool inBar = false;
    for (int x = profile::kFramePlotLeft; x < profile::kFramePlotRight; ++x) {
        bool bar = false;
        for (int y = profile::kFramePlotTop; y < profile::kFramePlotBottom && !bar; ++y) bar = png.isStage(x, y);
        bars += bar && !inBar;
        inBar = bar;
    }
    return bars;
}

TEST(FramePlot, PngHasOneBarPerFrameAndTheDecisions) {
    for (size_t frames : {1u, 7u, 30u, 120u}) {
        SCOPED_TRACE(std::to_string(frames) + " frames");
        const Png png = pngOf(cyclingRun(frames), true);
        ASSERT_EQ(png.image.width, uint32_t(profile::kFramePlotWidth));
        ASSERT_EQ(png.image.height, uint32_t(profile::kFramePlotHeight));
        EXPECT_EQ(barsIn(png), frames);
    }
    // 30 frames: every bar's stages are drawn in their colours; the reused frames' marks sit under the bars.
    const Png png = pngOf(cyclingRun(30), true);
    for (FrameStage s : {FrameStage::Shadow, FrameStage::Surface, FrameStage::Volumes, FrameStage::Mask,
                         FrameStage::March, FrameStage::Combine}) {
        const auto c = profile::stageColour(s);
        size_t n = 0;
        for (int y = profile::kFramePlotTop; y < profile::kFramePlotBottom; ++y)
            for (int x = profile::kFramePlotLeft; x < profile::kFramePlotRight; ++x) n += png.is(x, y, c.r, c.g, c.b);
        EXPECT_GT(n, 20u) << frameStageName(s);
    }
    size_t reusedMarks = 0, coverage = 0;
    for (int x = profile::kFramePlotLeft; x < profile::kFramePlotRight; ++x) {
        reusedMarks += png.is(x, profile::kFramePlotBottom + 12, 152, 223, 138);
        for (int y = profile::kFramePlotTop; y < profile::kFramePlotBottom; ++y) coverage += png.is(x, y, 0, 0, 0);
    }
    EXPECT_GE(reusedMarks, 10u * 2u) << "ten reused frames, each marked at least two pixels wide";
    EXPECT_GT(coverage, 50u) << "the coverage line and its markers";
}

TEST(FramePlot, WithoutTheTemporalMethodThereIsNoCoverageAxis) {
    const Png png = pngOf(cyclingRun(6), false);
    EXPECT_EQ(barsIn(png), 6u);
    size_t marks = 0;
    for (int x = profile::kFramePlotLeft; x < profile::kFramePlotRight; ++x)
        marks += png.is(x, profile::kFramePlotBottom + 12, 152, 223, 138);
    EXPECT_EQ(marks, 0u);
}

TEST(FramePlot, SvgIsACompleteDocument) {
    const std::string svg = profile::renderFramePlot(cyclingRun(9), {"test run", true}, profile::PlotFormat::Svg);
    EXPECT_EQ(svg.rfind("<?xml", 0), 0u);
    EXPECT_NE(svg.find("<svg"), std::string::npos);
    EXPECT_NE(svg.find("width=\"960px\""), std::string::npos) << svg.substr(0, 300);
    const auto end = svg.find_last_not_of(" \n");
    ASSERT_NE(end, std::string::npos);
    EXPECT_EQ(svg.substr(end - 5, 6), "</svg>");
}

}  // namespace
}  // namespace tavs::test
