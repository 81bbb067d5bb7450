// A Cairo drawing as a file's bytes: drawn onto an image surface encoded as PNG, or onto an SVG surface,
// both width x height user units (PNG pixels, SVG px). Used by the sweep plot and the frame plot.
#pragma once
#include <functional>
#include <string>

#include <cairo.h>

#include "tools/profile/plot.h"

namespace tavs::profile {

// Throws tavs::Error (Runtime) when Cairo fails.
std::string renderCairo(int width, int height, PlotFormat format, const std::function<void(cairo_t*)>& draw);

}  // namespace tavs::profile
