// The plot as a file: a Cairo image surface encoded as PNG, or a Cairo SVG surface, both streamed into
// memory and then written atomically (io::writeTextAtomic writes bytes unchanged).
#include <algorithm>
#include <cctype>
#include <filesystem>
#include <memory>

#include <cairo-svg.h>
#include <cairo.h>

#include "core/error.h"
#include "io/image_io.h"
#include "tools/profile/plot_draw.h"
#include "tools/profile/plot_surface.h"

namespace tavs::profile {
namespace {

struct SurfaceDeleter {
    void operator()(cairo_surface_t* s) const { cairo_surface_destroy(s); }
};
struct ContextDeleter {
    void operator()(cairo_t* cr) const { cairo_destroy(cr); }
};
using Surface = std::unique_ptr<cairo_surface_t, SurfaceDeleter>;
using Context = std::unique_ptr<cairo_t, ContextDeleter>;

cairo_status_t appendBytes(void* closure, const unsigned char* data, unsigned int length) {
    static_cast<std::string*>(closure)->append(reinterpret_cast<const char*>(data), length);
    return CAIRO_STATUS_SUCCESS;
}

void check(cairo_status_t status, const char* what) {
    if (status != CAIRO_STATUS_SUCCESS)
        throwRuntime(std::string("plot: ") + what + ": " + cairo_status_to_string(status));
}

void draw(cairo_surface_t* surface, const std::function<void(cairo_t*)>& drawing) {
    check(cairo_surface_status(surface), "cannot create the surface");
    const Context cr(cairo_create(surface));
    drawing(cr.get());
    check(cairo_status(cr.get()), "drawing failed");
}

}  // namespace

PlotFormat plotFormatOf(const std::string& path, const char* option) {
    std::string ext = std::filesystem::path(path).extension().string();
    std::transform(ext.begin(), ext.end(), ext.begin(), [](unsigned char c) { return char(std::tolower(c)); });
    if (ext == ".png") return PlotFormat::Png;
    if (ext == ".svg") return PlotFormat::Svg;
    throwBadInput(std::string(option) + ": expected a .png or .svg file, got '" + path + "'");
}

void requirePlotFormat(const std::string& path, PlotFormat expected, const char* option) {
    if (plotFormatOf(path, option) != expected)
        throwBadInput(std::string(option) + ": expected a " + (expected == PlotFormat::Png ? ".png" : ".svg") +
                      " file, got '" + path + "'");
}

std::string renderCairo(int width, int height, PlotFormat format, const std::function<void(cairo_t*)>& drawing) {
    std::string bytes;
    if (format == PlotFormat::Png) {
        const Surface surface(cairo_image_surface_create(CAIRO_FORMAT_RGB24, width, height));
        draw(surface.get(), drawing);
        check(cairo_surface_write_to_png_stream(surface.get(), appendBytes, &bytes), "cannot encode the PNG");
    } else {
        const Surface surface(cairo_svg_surface_create_for_stream(appendBytes, &bytes, width, height));
        cairo_svg_surface_set_document_unit(surface.get(), CAIRO_SVG_UNIT_PX);
        draw(surface.get(), drawing);
        cairo_surface_finish(surface.get());  // the SVG is streamed out here
        check(cairo_surface_status(surface.get()), "cannot write the SVG");
    }
    return bytes;
}

std::string renderPlot(const PlotData& data, PlotFormat format) {
    return renderCairo(kPlotWidth, kPlotHeight, format, [&](cairo_t* cr) { drawPlot(cr, data); });
}

void writePlot(const std::string& path, const PlotData& data) {
    io::writeTextAtomic(path, renderPlot(data, plotFormatOf(path, "plot")));
}

}  // namespace tavs::profile
