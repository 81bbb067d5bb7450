// Draws the frame plot (frame_plot.h) with Cairo onto a surface of kFramePlotWidth x kFramePlotHeight.
#pragma once
#include <cairo.h>

#include "tools/profile/frame_plot.h"

namespace tavs::profile {

void drawFramePlot(cairo_t* cr, const RunResult& run, const FramePlotInfo& info);

}  // namespace tavs::profile
