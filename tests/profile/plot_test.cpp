// tavs-profile's sweep plot: the PNG decodes (OpenImageIO, not Cairo) at the plot's size with every
// series' colour and legible text in it, the SVG is a complete document with every series and label
// drawn, and the format follows the file's extension.
#include <gtest/gtest.h>

#include <cmath>

#include "core/error.h"
#include "io/image_io.h"
#include "profile/tool_runner.h"
#include "tools/profile/plot.h"

namespace tavs::test {
namespace {

using profile::PlotData;
using profile::PlotFormat;

// The palette's first three colours (plot_draw.cpp), in 8-bit sRGB.
constexpr int kSeriesColors[3][3] = {{31, 119, 180}, {214, 39, 40}, {44, 160, 44}};

PlotData samplePlot(const std::string& prefix = "series ") {
    PlotData d;
    d.title = "frame time against error";
    d.xLabel = "frame time (ms)";
    d.yLabel = "relative RMSE";
    for (int s = 0; s < 3; ++s) {
        profile::PlotSeries series{prefix.empty() ? "" : prefix + char('A' + s), {}};
        for (int k = 0; k < 4; ++k) series.points.push_back({(s + 1) * std::pow(2.0, k), 0.1 / std::pow(2.0, k + s)});
        d.series.push_back(series);
    }
    d.front = {{1.0, 0.1}, {2.0, 0.02}, {8.0, 0.002}};
    return d;
}

struct Pixels {
    io::ImageRgba image;
    int at(uint32_t x, uint32_t y, int c) const {
        return int(std::lround(image.pixels[(size_t(y) * image.width + x) * 4 + c] * 255.0f));
    }
    // Pixels in [x0, x1) x [y0, y1) within `tol` of (r, g, b) in every channel.
    size_t count(uint32_t x0, uint32_t y0, uint32_t x1, uint32_t y1, int r, int g, int b, int tol) const {
        size_t n = 0;
        for (uint32_t y = y0; y < y1; ++y)
            for (uint32_t x = x0; x < x1; ++x)
                n += std::abs(at(x, y, 0) - r) <= tol && std::abs(at(x, y, 1) - g) <= tol &&
                     std::abs(at(x, y, 2) - b) <= tol;
        return n;
    }
};

Pixels pngOf(const PlotData& data, const std::string& name) {
    const auto path = freshDir(name) / (name + ".png");
    profile::writePlot(path.string(), data);
    return {io::readImage(path.string())};
}

size_t occurrences(const std::string& text, const std::string& what) {
    size_t n = 0;
    for (size_t at = text.find(what); at != std::string::npos; at = text.find(what, at + 1)) ++n;
    return n;
}

TEST(ProfilePlot, PngHasThePlotSizeEverySeriesAndText) {
    const Pixels png = pngOf(samplePlot(), "labelled");
    ASSERT_EQ(png.image.width, uint32_t(profile::kPlotWidth));
    ASSERT_EQ(png.image.height, uint32_t(profile::kPlotHeight));
    const uint32_t w = png.image.width, h = png.image.height;
    EXPECT_GT(png.count(0, 0, w, h, 255, 255, 255, 0), size_t(w) * h / 2) << "the background is white";
    for (const auto& c : kSeriesColors)
        EXPECT_GT(png.count(0, 0, w, h, c[0], c[1], c[2], 8), 50u) << c[0] << "," << c[1] << "," << c[2];
    // Dark text: the title across the top, the tick labels under the x axis.
    EXPECT_GT(png.count(200, 5, 660, 40, 20, 20, 20, 60), 100u);
    EXPECT_GT(png.count(60, 455, 680, 475, 20, 20, 20, 60), 50u);

    // The legend's labels: the same plot without them has far less dark ink right of the plot area.
    const Pixels bare = pngOf(samplePlot(""), "unlabelled");
    const size_t withLabels = png.count(712, 50, w, 140, 20, 20, 20, 60),
                 without = bare.count(712, 50, w, 140, 20, 20, 20, 60);
    EXPECT_GT(withLabels, without + 100) << withLabels << " vs " << without;
}

TEST(ProfilePlot, SvgIsACompleteDocumentWithEverySeriesAndLabel) {
    const PlotData data = samplePlot();
    const std::string svg = profile::renderPlot(data, PlotFormat::Svg);
    ASSERT_EQ(svg.rfind("<?xml", 0), 0u) << svg.substr(0, 80);
    EXPECT_NE(svg.find("<svg"), std::string::npos);
    EXPECT_NE(svg.find("width=\"860px\""), std::string::npos) << svg.substr(0, 300);
    EXPECT_NE(svg.find("height=\"520px\""), std::string::npos) << svg.substr(0, 300);
    EXPECT_NE(svg.find("</svg>"), std::string::npos) << "the document is cut short";
    // Cairo sets text as glyph outlines placed by <use>: at least one per visible character of the
    // title, the axis labels, the series labels and "Pareto front".
    size_t chars = 0;
    for (const std::string& s : {data.title, data.xLabel, data.yLabel, std::string("Pareto front")})
        chars += s.size() - occurrences(s, " ");
    for (const auto& s : data.series) chars += s.label.size() - occurrences(s.label, " ");
    EXPECT_GE(occurrences(svg, "<use xlink:href=\"#glyph"), chars);
    EXPECT_LT(profile::renderPlot(samplePlot(""), PlotFormat::Svg).size(), svg.size())
        << "the series labels are not drawn";
}

TEST(ProfilePlot, FormatFollowsTheExtension) {
    EXPECT_EQ(profile::plotFormatOf("out/a.png", "--png"), PlotFormat::Png);
    EXPECT_EQ(profile::plotFormatOf("out/a.SVG", "--svg"), PlotFormat::Svg);
    try {
        profile::plotFormatOf("out/a.jpg", "--png");
        ADD_FAILURE() << "a .jpg plot was accepted";
    } catch (const Error& e) {
        EXPECT_EQ(e.kind(), ErrorKind::BadInput);
        EXPECT_NE(std::string(e.what()).find("--png"), std::string::npos) << e.what();
    }
    EXPECT_THROW(profile::requirePlotFormat("a.svg", PlotFormat::Png, "--png"), Error);

    const auto dir = freshDir();
    profile::writePlot((dir / "p.svg").string(), samplePlot());
    profile::writePlot((dir / "p.png").string(), samplePlot());
    EXPECT_EQ(readFile(dir / "p.svg").rfind("<?xml", 0), 0u);
    EXPECT_EQ(readFile(dir / "p.png").rfind("\x89PNG", 0), 0u);
}

}  // namespace
}  // namespace tavs::test
