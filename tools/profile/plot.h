// The sweep's plot, frame time (x, log) against relative RMSE (y, log), one curve per method, Pareto
// front marked. Drawn once with Cairo (plot_draw.cpp) onto an image surface for PNG or an SVG surface
// (plot_file.cpp), so both files show the same plot, text set in a real font.
#pragma once
#include <string>
#include <utility>
#include <vector>

namespace tavs::profile {

struct PlotSeries {
    std::string label;
    std::vector<std::pair<double, double>>
        points;  // (x, y); non-positive values cannot go on a log axis and are left out
};

struct PlotData {
    std::string title, xLabel, yLabel;
    std::vector<PlotSeries> series;
    std::vector<std::pair<double, double>> front;  // Pareto-optimal points, any order
};

enum class PlotFormat { Png, Svg };

constexpr int kPlotWidth = 860, kPlotHeight = 520;  // PNG pixels; SVG px

// The format a path's extension names (.png or .svg, any case); BadInput naming `option` otherwise.
PlotFormat plotFormatOf(const std::string& path, const char* option);
// BadInput naming `option` unless the path's extension names `expected`.
void requirePlotFormat(const std::string& path, PlotFormat expected, const char* option);
// The file's bytes.
std::string renderPlot(const PlotData& data, PlotFormat format);
// PNG or SVG by the extension, written atomically. Throws tavs::Error.
void writePlot(const std::string& path, const PlotData& data);

}  // namespace tavs::profile
