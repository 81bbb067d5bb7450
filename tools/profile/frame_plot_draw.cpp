#include "tools/profile/frame_plot_draw.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <vector>

#include "tools/profile/plot_pen.h"
#include "tools/profile/stages.h"

namespace tavs::profile {
namespace {

constexpr double kLeft = kFramePlotLeft, kRight = kFramePlotRight, kTop = kFramePlotTop, kBottom = kFramePlotBottom;
constexpr double kLegendX = kRight + 70;
constexpr Color kGrid = rgb(225, 225, 225), kAxis = rgb(40, 40, 40), kCoverage = rgb(0, 0, 0);
constexpr double kTickFont = 12, kLabelFont = 14, kLegendFont = 13, kTitleFont = 15;

Color colourOf(Rgb8 c) { return rgb(c.r, c.g, c.b); }

Color decisionColour(render::TemporalMode m) {
    switch (m) {
        case render::TemporalMode::Full: return rgb(60, 60, 60);
        case render::TemporalMode::Masked: return rgb(140, 86, 75);
        case render::TemporalMode::Reused: return rgb(152, 223, 138);
    }
    return kAxis;
}

// 1, 2 or 5 times a power of ten, at least v.
double niceStep(double v) {
    const double p = std::pow(10.0, std::floor(std::log10(v)));
    for (double m : {1.0, 2.0, 5.0, 10.0})
        if (m * p >= v * (1 - 1e-9)) return m * p;
    return 10 * p;
}

std::string label(double v) {
    char buf[32];
    std::snprintf(buf, sizeof buf, "%g", v);
    return buf;
}

void legendBox(Pen& pen, double y, Color c, const std::string& text) {
    pen.box(kLegendX, y - 6, kLegendX + 14, y + 6, c);
    pen.text(kLegendX + 22, y, text, Anchor::Left, kLegendFont);
}

}  // namespace

void drawFramePlot(cairo_t* cr, const RunResult& run, const FramePlotInfo& info) {
    Pen pen(cr);
    cairo_set_source_rgb(cr, 1, 1, 1);
    cairo_paint(cr);
    cairo_set_line_cap(cr, CAIRO_LINE_CAP_BUTT);

    const size_t n = run.frames.size();
    std::vector<StageTimes> times;
    std::array<bool, kFrameStageCount> present{};
    double maxMs = 0.0;
    for (const auto& f : run.frames) {
        times.push_back(stageTimes(f.gpu));
        double sum = 0.0;
        for (uint8_t s = 0; s < kFrameStageCount; ++s) {
            sum += times.back().ms[s];
            present[s] = present[s] || times.back().ran[s];
        }
        maxMs = std::max(maxMs, sum);
    }
    const double step = niceStep(std::max(maxMs, 1e-3) / 5.0);
    const double top = step * std::ceil(std::max(maxMs, 1e-3) / step);
    auto py = [&](double ms) { return kBottom - ms / top * (kBottom - kTop); };

    for (double t = 0; t <= top * (1 + 1e-9); t += step) {
        pen.line(kLeft, py(t), kRight, py(t), kGrid, 1);
        pen.line(kLeft - 5, py(t), kLeft, py(t), kAxis, 1);
        pen.text(kLeft - 8, py(t), label(t), Anchor::Right, kTickFont);
    }
    pen.text(22, (kTop + kBottom) / 2, "GPU time per frame (ms)", Anchor::Centre, kLabelFont, false, true);
    pen.text((kLeft + kRight) / 2, kBottom + 62, "frame", Anchor::Centre, kLabelFont);
    pen.text(kFramePlotWidth / 2.0, 22, info.title, Anchor::Centre, kTitleFont, true);

    // Bars on whole pixels with at least a pixel between neighbours, so that each one stays countable.
    const double slot = (kRight - kLeft) / double(std::max<size_t>(n, 1));
    const double gap = slot >= 4 ? std::max(1.0, std::round(0.15 * slot)) : 0.0;
    const size_t labelEvery = std::max<size_t>(1, size_t(std::ceil(40.0 / slot)));
    for (size_t i = 0; i < n; ++i) {
        const auto& f = run.frames[i];
        const double x0 = std::round(kLeft + double(i) * slot) + gap,
                     x1 = std::round(kLeft + double(i + 1) * slot) - gap;
        double cum = 0.0;
        if (f.timed)
            for (uint8_t s = 0; s < kFrameStageCount; ++s) {
                if (!times[i].ran[s]) continue;
                double y0 = std::round(py(cum)), y1 = std::round(py(cum + times[i].ms[s]));
                cum += times[i].ms[s];
                if (y1 >= y0 && y0 == kBottom) y1 = y0 - 1;  // a frame's bar is at least one pixel tall
                pen.box(x0, y1, std::max(x1, x0 + 1), y0, colourOf(stageColour(FrameStage(s))));
            }
        if (info.temporal) {
            const double size = std::min(10.0, std::max(2.0, x1 - x0));
            const double cx = std::round((x0 + x1) / 2);
            pen.box(cx - size / 2, kBottom + 8, cx + size / 2, kBottom + 8 + size, decisionColour(f.temporal.mode));
        }
        if (i % labelEvery == 0) {
            pen.line((x0 + x1) / 2, kBottom + 22, (x0 + x1) / 2, kBottom + 26, kAxis, 1);
            pen.text((x0 + x1) / 2, kBottom + 36, std::to_string(f.frame), Anchor::Centre, kTickFont);
        }
    }
    pen.line(kLeft, kBottom, kRight, kBottom, kAxis, 1.5);
    pen.line(kLeft, kTop, kLeft, kBottom, kAxis, 1.5);

    double legendY = kTop + 10;
    pen.text(kLegendX, legendY, "stages", Anchor::Left, kLegendFont, true);
    legendY += 22;
    for (int s = kFrameStageCount - 1; s >= 0; --s) {  // top to bottom, as stacked
        if (!present[s]) continue;
        legendBox(pen, legendY, colourOf(stageColour(FrameStage(s))), std::string(frameStageName(FrameStage(s))));
        legendY += 20;
    }
    if (!info.temporal) return;

    // Mask coverage of the masked frames, 0-100% on the right axis; consecutive masked frames joined.
    auto pc = [&](double c) { return kBottom - c * (kBottom - kTop); };
    pen.line(kRight, kTop, kRight, kBottom, kAxis, 1.5);
    for (int p = 0; p <= 100; p += 25) {
        pen.line(kRight, pc(p / 100.0), kRight + 5, pc(p / 100.0), kAxis, 1);
        pen.text(kRight + 8, pc(p / 100.0), std::to_string(p), Anchor::Left, kTickFont);
    }
    pen.text(kRight + 48, (kTop + kBottom) / 2, "mask coverage (%)", Anchor::Centre, kLabelFont, false, true);
    for (size_t i = 0; i < n; ++i) {
        const auto& c = run.frames[i].maskCoverage;
        if (!c) continue;
        const double x = kLeft + (double(i) + 0.5) * slot;
        if (i > 0 && run.frames[i - 1].maskCoverage)
            pen.line(x - slot, pc(*run.frames[i - 1].maskCoverage), x, pc(*c), kCoverage, 1.5);
        pen.marker(x, pc(*c), Marker::Circle, kCoverage, 3);
    }
    legendY += 12;
    pen.line(kLegendX, legendY, kLegendX + 14, legendY, kCoverage, 1.5);
    pen.marker(kLegendX + 7, legendY, Marker::Circle, kCoverage, 3);
    pen.text(kLegendX + 22, legendY, "mask coverage", Anchor::Left, kLegendFont);
    legendY += 32;
    pen.text(kLegendX, legendY, "decision (under bars)", Anchor::Left, kLegendFont, true);
    legendY += 22;
    for (auto m : {render::TemporalMode::Full, render::TemporalMode::Masked, render::TemporalMode::Reused}) {
        legendBox(pen, legendY, decisionColour(m), render::temporalModeName(m));
        legendY += 20;
    }
}

}  // namespace tavs::profile
