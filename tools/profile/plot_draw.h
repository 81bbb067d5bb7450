// Draws the sweep plot with Cairo onto any surface of kPlotWidth x kPlotHeight user units.
#pragma once
#include <cairo.h>

#include "tools/profile/plot.h"

namespace tavs::profile {

void drawPlot(cairo_t* cr, const PlotData& data);

}  // namespace tavs::profile
