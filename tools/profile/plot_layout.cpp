#include "tools/profile/plot.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>

namespace tavs::profile {
namespace {

constexpr int kWidth = 860, kHeight = 520;
constexpr double kLeft = 90, kRight = kWidth - 200, kTop = 50, kBottom = kHeight - 70;

constexpr Rgba kPalette[] = {{31, 119, 180}, {214, 39, 40}, {44, 160, 44}, {148, 103, 189}, {255, 127, 14}, {23, 190, 207}};
constexpr MarkerShape kShapes[] = {MarkerShape::Circle, MarkerShape::Square, MarkerShape::Triangle, MarkerShape::Diamond};

struct LogAxis {
    double lo = 0, hi = 1;  // log10 range drawn
    std::vector<double> ticks;  // values
};

bool plottable(double v) { return v > 0.0 && std::isfinite(v); }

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
    if (e >= -2 && e <= 3) std::snprintf(buf, sizeof buf, "%g", v);
    else std::snprintf(buf, sizeof buf, "%ge%d", std::round(v / std::pow(10.0, e)), e);
    return buf;
}

Prim line(double x0, double y0, double x1, double y1, Rgba c, double w, bool dashed = false) {
    Prim p;
    p.kind = Prim::Kind::Line;
    p.x0 = x0, p.y0 = y0, p.x1 = x1, p.y1 = y1, p.color = c, p.width = w, p.dashed = dashed;
    return p;
}

Prim text(double x, double y, std::string s, int anchor, int scale = 2, bool vertical = false) {
    Prim p;
    p.kind = Prim::Kind::Text;
    p.x0 = x, p.y0 = y, p.text = std::move(s), p.anchor = anchor, p.scale = scale, p.vertical = vertical;
    p.color = {20, 20, 20};
    return p;
}

Prim marker(double x, double y, MarkerShape shape, Rgba c, double r) {
    Prim p;
    p.kind = Prim::Kind::Marker;
    p.x0 = x, p.y0 = y, p.marker = shape, p.color = c, p.width = r;
    return p;
}

}  // namespace

Canvas layoutPlot(const PlotData& data) {
    Canvas c;
    c.width = kWidth;
    c.height = kHeight;
    double xmin = std::numeric_limits<double>::max(), xmax = 0, ymin = std::numeric_limits<double>::max(), ymax = 0;
    for (const auto& s : data.series)
        for (auto [x, y] : s.points)
            if (plottable(x) && plottable(y)) {
                xmin = std::min(xmin, x), xmax = std::max(xmax, x);
                ymin = std::min(ymin, y), ymax = std::max(ymax, y);
            }
    const LogAxis ax = makeAxis(xmin, xmax), ay = makeAxis(ymin, ymax);
    auto px = [&](double x) { return kLeft + (std::log10(x) - ax.lo) / (ax.hi - ax.lo) * (kRight - kLeft); };
    auto py = [&](double y) { return kBottom - (std::log10(y) - ay.lo) / (ay.hi - ay.lo) * (kBottom - kTop); };

    const Rgba grid{225, 225, 225}, axis{40, 40, 40};
    for (double t : ax.ticks) {
        c.prims.push_back(line(px(t), kTop, px(t), kBottom, grid, 1));
        c.prims.push_back(line(px(t), kBottom, px(t), kBottom + 5, axis, 1));
        c.prims.push_back(text(px(t), kBottom + 16, tickLabel(t), 1));
    }
    for (double t : ay.ticks) {
        c.prims.push_back(line(kLeft, py(t), kRight, py(t), grid, 1));
        c.prims.push_back(line(kLeft - 5, py(t), kLeft, py(t), axis, 1));
        c.prims.push_back(text(kLeft - 8, py(t), tickLabel(t), 2));
    }
    c.prims.push_back(line(kLeft, kBottom, kRight, kBottom, axis, 1.5));
    c.prims.push_back(line(kLeft, kTop, kLeft, kBottom, axis, 1.5));
    c.prims.push_back(text((kLeft + kRight) / 2, kBottom + 44, data.xLabel, 1));
    c.prims.push_back(text(22, (kTop + kBottom) / 2, data.yLabel, 1, 2, true));
    c.prims.push_back(text(kWidth / 2.0, 22, data.title, 1));

    // Pareto front: dashed staircase under the curves, ringed points on top.
    auto front = data.front;
    std::erase_if(front, [](auto p) { return !plottable(p.first) || !plottable(p.second); });
    std::sort(front.begin(), front.end());
    const Rgba frontColor{90, 90, 90};
    for (size_t i = 1; i < front.size(); ++i) {
        c.prims.push_back(line(px(front[i - 1].first), py(front[i - 1].second), px(front[i].first), py(front[i - 1].second), frontColor, 1.5, true));
        c.prims.push_back(line(px(front[i].first), py(front[i - 1].second), px(front[i].first), py(front[i].second), frontColor, 1.5, true));
    }
    double legendY = kTop + 10;
    for (size_t i = 0; i < data.series.size(); ++i) {
        const auto& s = data.series[i];
        const Rgba col = kPalette[i % std::size(kPalette)];
        const MarkerShape shape = kShapes[i % std::size(kShapes)];
        std::vector<std::pair<double, double>> pts;
        for (auto p : s.points)
            if (plottable(p.first) && plottable(p.second)) pts.push_back(p);
        for (size_t k = 1; k < pts.size(); ++k)
            c.prims.push_back(line(px(pts[k - 1].first), py(pts[k - 1].second), px(pts[k].first), py(pts[k].second), col, 2));
        for (auto p : pts) c.prims.push_back(marker(px(p.first), py(p.second), shape, col, 4.5));
        c.prims.push_back(line(kRight + 20, legendY, kRight + 44, legendY, col, 2));
        c.prims.push_back(marker(kRight + 32, legendY, shape, col, 4.5));
        c.prims.push_back(text(kRight + 52, legendY, s.label, 0));
        legendY += 24;
    }
    for (auto p : front) c.prims.push_back(marker(px(p.first), py(p.second), MarkerShape::Ring, {0, 0, 0}, 8));
    c.prims.push_back(line(kRight + 20, legendY, kRight + 44, legendY, frontColor, 1.5, true));
    c.prims.push_back(marker(kRight + 32, legendY, MarkerShape::Ring, {0, 0, 0}, 8));
    c.prims.push_back(text(kRight + 52, legendY, "Pareto front", 0));
    return c;
}

}  // namespace tavs::profile
