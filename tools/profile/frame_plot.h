// `tavs-profile --plot`: a picture of the run. One stacked bar per measured frame (its GPU time per
// stage, in the stages' fixed colours), the temporal decision marked under each bar, and the mask
// coverage of masked frames as a line on a second y axis. PNG or SVG by the file's extension.
#pragma once
#include <cstdint>
#include <string>

#include "core/frame_stage.h"
#include "tools/profile/plot.h"
#include "tools/profile/run.h"

namespace tavs::profile {

constexpr int kFramePlotWidth = 960, kFramePlotHeight = 540;  // PNG pixels; SVG px
// The bar area: bars stand on y = kFramePlotBottom, between x = kFramePlotLeft and kFramePlotRight.
constexpr int kFramePlotLeft = 80, kFramePlotRight = kFramePlotWidth - 250, kFramePlotTop = 50,
              kFramePlotBottom = kFramePlotHeight - 90;

struct Rgb8 {
    uint8_t r, g, b;
};
Rgb8 stageColour(FrameStage s);  // fixed per stage, so plots of different runs read alike

struct FramePlotInfo {
    std::string title;
    bool temporal = false;  // mark the decisions and draw the mask coverage
};

std::string renderFramePlot(const RunResult& run, const FramePlotInfo& info, PlotFormat format);
// Written atomically; the format follows the extension (.png or .svg). Throws tavs::Error.
void writeFramePlot(const std::string& path, const RunResult& run, const FramePlotInfo& info);

}  // namespace tavs::profile
