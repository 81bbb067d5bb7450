#include "tools/profile/frame_plot.h"

#include "io/image_io.h"
#include "tools/profile/frame_plot_draw.h"
#include "tools/profile/plot_surface.h"

namespace tavs::profile {

Rgb8 stageColour(FrameStage s) {
    switch (s) {
        case FrameStage::Upload: return {127, 127, 127};
        case FrameStage::Shadow: return {31, 119, 180};
        case FrameStage::Surface: return {44, 160, 44};
        case FrameStage::Volumes: return {148, 103, 189};
        case FrameStage::Mask: return {255, 127, 14};
        case FrameStage::March: return {214, 39, 40};
        case FrameStage::Combine: return {23, 190, 207};
        case FrameStage::Readback: return {188, 189, 34};
        case FrameStage::Count: break;
    }
    return {0, 0, 0};
}

std::string renderFramePlot(const RunResult& run, const FramePlotInfo& info, PlotFormat format) {
    return renderCairo(kFramePlotWidth, kFramePlotHeight, format, [&](cairo_t* cr) { drawFramePlot(cr, run, info); });
}

void writeFramePlot(const std::string& path, const RunResult& run, const FramePlotInfo& info) {
    io::writeTextAtomic(path, renderFramePlot(run, info, plotFormatOf(path, "--plot")));
}

}  // namespace tavs::profile
