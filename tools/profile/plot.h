// The sweep's plot, frame time (x, log) against relative RMSE (y, log), one curve per method, Pareto
// front marked. Laid out once into a display list of primitives that two back ends draw: SVG text
// (plot_svg.cpp) and an RGBA raster written as PNG (plot_png.cpp), so both show the same plot.
#pragma once
#include <cstdint>
#include <string>
#include <utility>
#include <vector>

namespace tavs::profile {

struct PlotSeries {
    std::string label;
    std::vector<std::pair<double, double>> points;  // (x, y); non-positive values cannot go on a log axis and are left out
};

struct PlotData {
    std::string title, xLabel, yLabel;
    std::vector<PlotSeries> series;
    std::vector<std::pair<double, double>> front;   // Pareto-optimal points, any order
};

struct Rgba {
    uint8_t r = 0, g = 0, b = 0, a = 255;
};

enum class MarkerShape { Circle, Square, Triangle, Diamond, Ring };

struct Prim {
    enum class Kind { Line, Marker, Text } kind = Kind::Line;
    double x0 = 0, y0 = 0, x1 = 0, y1 = 0;  // line ends; marker centre / text anchor in (x0, y0)
    Rgba color;
    double width = 1.0;   // line width; marker radius
    bool dashed = false;
    MarkerShape marker = MarkerShape::Circle;
    std::string text;
    int anchor = 0;       // text: 0 left, 1 centre, 2 right of x0; y0 is the text's vertical middle
    bool vertical = false;  // text rotated 90 degrees counter-clockwise
    int scale = 2;        // text: pixels per font pixel (cap height 7 * scale)
};

struct Canvas {
    int width = 0, height = 0;
    std::vector<Prim> prims;
};

Canvas layoutPlot(const PlotData& data);
std::string renderSvg(const Canvas& c);
std::vector<uint8_t> rasterize(const Canvas& c);  // width * height * 4, row 0 at the top
void writeSvg(const std::string& path, const Canvas& c);
void writePng(const std::string& path, const Canvas& c);

}  // namespace tavs::profile
