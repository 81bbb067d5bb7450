#include "tools/profile/plot_draw.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <numbers>

#include "tools/profile/plot_pen.h"

namespace tavs::profile {
namespace {

constexpr double kLeft = 90, kRight = kPlotWidth - 200, kTop = 50, kBottom = kPlotHeight - 70;
constexpr double kLegendX = kRight + 20;

constexpr Color kPalette[] = {rgb(31, 119, 180),  rgb(214, 39, 40),  rgb(44, 160, 44),
                              rgb(148, 103, 189), rgb(255, 127, 14), rgb(23, 190, 207)};
constexpr Color kGrid = rgb(225, 225, 225), kAxis = rgb(40, 40, 40), kFront = rgb(90, 90, 90), kRing = rgb(0, 0, 0);

constexpr Marker kMarkers[] = {Marker::Circle, Marker::Square, Marker::Triangle, Marker::Diamond};
constexpr double kMarkerRadius = 4.5, kRingRadius = 8;

struct LogAxis {
    double lo = 0, hi = 1;      // log10 range drawn
    std::vector<double> ticks;  // values
};

bool plottable(double v) { return v > 0.0 && std::isfinite(v); }
bool plottable(std::pair<double, double> p) { return plottable(p.first) && plottable(p.second); }

LogAxis makeAxis(double mn, double mx) {
    LogAxis a;
    if (!(mn <= mx)) mn = 1.0, mx = 10.0;
    a.lo = std::floor(std::log10(mn));
    a.hi = std::ceil(std::log10(mx));
    if (a.hi <= a.lo) a.hi = a.lo + 1;
    const bool fine = a.hi - a.lo <= 2;  // few decades: 1-2-5 ticks, else decades only
    for (int e = int(a.lo); e <= int(a.hi); ++e)
        for (double m : {1.0, 2.0, 5.0}) {
            if (m != 1.0 && !fine) continue;
            const double v = m * std::pow(10.0, e);
            if (std::log10(v) <= a.hi + 1e-9) a.ticks.push_back(v);
        }
    return a;
}

std::string tickLabel(double v) {
    const int e = int(std::floor(std::log10(v) + 1e-9));
    char buf[32];
    if (e >= -2 && e <= 3)
        std::snprintf(buf, sizeof buf, "%g", v);
    else
        std::snprintf(buf, sizeof buf, "%ge%d", std::round(v / std::pow(10.0, e)), e);
    return buf;
}

}  // namespace

void drawPlot(cairo_t* cr, const PlotData& data) {
    Pen pen(cr);
    cairo_set_source_rgb(cr, 1, 1, 1);
    cairo_paint(cr);
    cairo_set_line_cap(cr, CAIRO_LINE_CAP_BUTT);
    cairo_set_line_join(cr, CAIRO_LINE_JOIN_ROUND);

    double xmin = std::numeric_limits<double>::max(), xmax = 0, ymin = std::numeric_limits<double>::max(), ymax = 0;
    for (const auto& s : data.series)
        for (auto p : s.points)
            if (plottable(p)) {
                xmin = std::min(xmin, p.first), xmax = std::max(xmax, p.first);
                ymin = std::min(ymin, p.second), ymax = std::max(ymax, p.second);
            }
    const LogAxis ax = makeAxis(xmin, xmax), ay = makeAxis(ymin, ymax);
    auto px = [&](double x) { return kLeft + (std::log10(x) - ax.lo) / (ax.hi - ax.lo) * (kRight - kLeft); };
    auto py = [&](double y) { return kBottom - (std::log10(y) - ay.lo) / (ay.hi - ay.lo) * (kBottom - kTop); };

    constexpr double kTickFont = 12, kLabelFont = 14, kLegendFont = 13, kTitleFont = 15;
    for (double t : ax.ticks) {
        pen.line(px(t), kTop, px(t), kBottom, kGrid, 1);
        pen.line(px(t), kBottom, px(t), kBottom + 5, kAxis, 1);
        pen.text(px(t), kBottom + 16, tickLabel(t), Anchor::Centre, kTickFont);
    }
    for (double t : ay.ticks) {
        pen.line(kLeft, py(t), kRight, py(t), kGrid, 1);
        pen.line(kLeft - 5, py(t), kLeft, py(t), kAxis, 1);
        pen.text(kLeft - 8, py(t), tickLabel(t), Anchor::Right, kTickFont);
    }
    pen.line(kLeft, kBottom, kRight, kBottom, kAxis, 1.5);
    pen.line(kLeft, kTop, kLeft, kBottom, kAxis, 1.5);
    pen.text((kLeft + kRight) / 2, kBottom + 44, data.xLabel, Anchor::Centre, kLabelFont);
    pen.text(22, (kTop + kBottom) / 2, data.yLabel, Anchor::Centre, kLabelFont, false, true);
    pen.text(kPlotWidth / 2.0, 22, data.title, Anchor::Centre, kTitleFont, true);

    // Pareto front: dashed staircase under the curves, ringed points on top.
    auto front = data.front;
    std::erase_if(front, [](auto p) { return !plottable(p); });
    std::sort(front.begin(), front.end());
    for (size_t i = 1; i < front.size(); ++i) {
        const double x0 = px(front[i - 1].first), y0 = py(front[i - 1].second), x1 = px(front[i].first),
                     y1 = py(front[i].second);
        pen.line(x0, y0, x1, y0, kFront, 1.5, true);
        pen.line(x1, y0, x1, y1, kFront, 1.5, true);
    }
    double legendY = kTop + 10;
    for (size_t i = 0; i < data.series.size(); ++i) {
        const auto& s = data.series[i];
        const Color col = kPalette[i % std::size(kPalette)];
        const Marker shape = kMarkers[i % std::size(kMarkers)];
        std::vector<std::pair<double, double>> pts;
        for (auto p : s.points)
            if (plottable(p)) pts.push_back(p);
        for (size_t k = 1; k < pts.size(); ++k)
            pen.line(px(pts[k - 1].first), py(pts[k - 1].second), px(pts[k].first), py(pts[k].second), col, 2);
        for (auto p : pts) pen.marker(px(p.first), py(p.second), shape, col, kMarkerRadius);
        pen.line(kLegendX, legendY, kLegendX + 24, legendY, col, 2);
        pen.marker(kLegendX + 12, legendY, shape, col, kMarkerRadius);
        pen.text(kLegendX + 32, legendY, s.label, Anchor::Left, kLegendFont);
        legendY += 24;
    }
    for (auto p : front) pen.marker(px(p.first), py(p.second), Marker::Ring, kRing, kRingRadius);
    pen.line(kLegendX, legendY, kLegendX + 24, legendY, kFront, 1.5, true);
    pen.marker(kLegendX + 12, legendY, Marker::Ring, kRing, kRingRadius);
    pen.text(kLegendX + 32, legendY, "Pareto front", Anchor::Left, kLegendFont);
}

}  // namespace tavs::profile
