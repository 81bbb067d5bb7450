// Rasterises the plot's display list into RGBA8 (coverage-antialiased lines and markers, the bitmap
// font for text) and writes it as PNG through OpenImageIO, atomically.
#include <algorithm>
#include <cmath>
#include <filesystem>

#include <OpenImageIO/imageio.h>

#include "core/error.h"
#include "tools/profile/font.h"
#include "tools/profile/plot.h"

namespace tavs::profile {
namespace {

class Raster {
public:
    Raster(int w, int h) : w_(w), h_(h), px_(size_t(w) * h * 4, 255) {}
    std::vector<uint8_t> take() { return std::move(px_); }

    void blend(int x, int y, Rgba c, double coverage) {
        if (x < 0 || y < 0 || x >= w_ || y >= h_ || coverage <= 0.0) return;
        const double a = std::min(1.0, coverage) * c.a / 255.0;
        uint8_t* p = &px_[(size_t(y) * w_ + x) * 4];
        p[0] = uint8_t(std::lround(p[0] + (c.r - p[0]) * a));
        p[1] = uint8_t(std::lround(p[1] + (c.g - p[1]) * a));
        p[2] = uint8_t(std::lround(p[2] + (c.b - p[2]) * a));
    }

    // Coverage from the distance of each pixel centre to the segment; dashes by arc length.
    void line(const Prim& p) {
        const double dx = p.x1 - p.x0, dy = p.y1 - p.y0, len2 = dx * dx + dy * dy, len = std::sqrt(len2), hw = p.width / 2;
        const int x0 = int(std::floor(std::min(p.x0, p.x1) - hw - 1)), x1 = int(std::ceil(std::max(p.x0, p.x1) + hw + 1));
        const int y0 = int(std::floor(std::min(p.y0, p.y1) - hw - 1)), y1 = int(std::ceil(std::max(p.y0, p.y1) + hw + 1));
        for (int y = y0; y <= y1; ++y)
            for (int x = x0; x <= x1; ++x) {
                const double cx = x + 0.5, cy = y + 0.5;
                double t = len2 > 0 ? ((cx - p.x0) * dx + (cy - p.y0) * dy) / len2 : 0.0;
                t = std::clamp(t, 0.0, 1.0);
                if (p.dashed && std::fmod(t * len, 10.0) > 6.0) continue;
                const double d = std::hypot(cx - (p.x0 + t * dx), cy - (p.y0 + t * dy));
                blend(x, y, p.color, hw + 0.5 - d);
            }
    }

    void marker(const Prim& p) {
        const double r = p.width;
        const int ext = int(std::ceil(r * 1.4)) + 2;
        for (int y = int(p.y0) - ext; y <= int(p.y0) + ext; ++y)
            for (int x = int(p.x0) - ext; x <= int(p.x0) + ext; ++x) {
                // 4x4 supersampling: simple, and exact enough for 10-pixel shapes.
                int hits = 0;
                for (int sy = 0; sy < 4; ++sy)
                    for (int sx = 0; sx < 4; ++sx) hits += inside(p.marker, x + (sx + 0.5) / 4 - p.x0, y + (sy + 0.5) / 4 - p.y0, r);
                blend(x, y, p.color, hits / 16.0);
            }
    }

    void text(const Prim& p) {
        const int s = std::max(1, p.scale);
        const double width = double(p.text.size()) * kGlyphAdvance * s - s;
        const double start = p.anchor == 0 ? 0.0 : p.anchor == 1 ? -width / 2 : -width;
        for (size_t i = 0; i < p.text.size(); ++i) {
            const uint8_t* rows = glyphRows(p.text[i]);
            for (int gy = 0; gy < kGlyphHeight; ++gy)
                for (int gx = 0; gx < kGlyphWidth; ++gx) {
                    if (!(rows[gy] & (0x10 >> gx))) continue;
                    // Offsets along the text (u) and down the glyph (v), then rotated for vertical text.
                    const double u = start + double(i) * kGlyphAdvance * s + gx * s, v = gy * s - kGlyphHeight * s / 2.0;
                    for (int py = 0; py < s; ++py)
                        for (int pxl = 0; pxl < s; ++pxl) {
                            const double uu = u + pxl, vv = v + py;
                            const double x = p.vertical ? p.x0 + vv : p.x0 + uu, y = p.vertical ? p.y0 - uu : p.y0 + vv;
                            blend(int(std::floor(x)), int(std::floor(y)), p.color, 1.0);
                        }
                }
        }
    }

private:
    static bool inside(MarkerShape m, double x, double y, double r) {
        switch (m) {
            case MarkerShape::Circle: return x * x + y * y <= r * r;
            case MarkerShape::Ring: {
                const double d = std::sqrt(x * x + y * y);
                return d >= r - 0.75 && d <= r + 0.75;
            }
            case MarkerShape::Square: return std::abs(x) <= r && std::abs(y) <= r;
            case MarkerShape::Diamond: return std::abs(x) + std::abs(y) <= r * 1.3;
            case MarkerShape::Triangle: {
                // Apex up at -1.2r, base at +0.8r, half-width 1.1r at the base.
                if (y < -1.2 * r || y > 0.8 * r) return false;
                return std::abs(x) <= 1.1 * r * (y + 1.2 * r) / (2.0 * r);
            }
        }
        return false;
    }

    int w_, h_;
    std::vector<uint8_t> px_;
};

}  // namespace

std::vector<uint8_t> rasterize(const Canvas& c) {
    Raster r(c.width, c.height);
    for (const auto& p : c.prims) {
        if (p.kind == Prim::Kind::Line) r.line(p);
        else if (p.kind == Prim::Kind::Marker) r.marker(p);
        else r.text(p);
    }
    return r.take();
}

void writePng(const std::string& path, const Canvas& c) {
    namespace fs = std::filesystem;
    const std::vector<uint8_t> px = rasterize(c);
    const fs::path p(path);
    // Temp name keeps the extension last: OIIO picks the writer from it.
    // (Appended piecewise: GCC 12's -Wrestrict misfires on "literal" + std::string&&.)
    std::string name = ".";
    name += p.stem().string();
    name += ".tmp";
    name += p.extension().string();
    const std::string tmp = (p.parent_path() / name).string();
    auto out = OIIO::ImageOutput::create(path);
    if (!out) throwRuntime("cannot write " + path + ": " + OIIO::geterror());
    OIIO::ImageSpec spec(c.width, c.height, 4, OIIO::TypeDesc::UINT8);
    if (!out->open(tmp, spec) || !out->write_image(OIIO::TypeDesc::UINT8, px.data()) || !out->close()) {
        std::error_code ec;
        fs::remove(tmp, ec);
        throwRuntime("cannot write " + path + ": " + out->geterror());
    }
    std::error_code ec;
    fs::rename(tmp, path, ec);
    if (ec) {
        fs::remove(tmp, ec);
        throwRuntime("cannot move " + tmp + " to " + path + ": " + ec.message());
    }
}

}  // namespace tavs::profile
