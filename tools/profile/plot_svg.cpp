#include <cstdio>

#include "io/image_io.h"
#include "tools/profile/plot.h"

namespace tavs::profile {
namespace {

std::string color(Rgba c) {
    char buf[16];
    std::snprintf(buf, sizeof buf, "#%02x%02x%02x", c.r, c.g, c.b);
    return buf;
}

std::string num(double v) {
    char buf[32];
    std::snprintf(buf, sizeof buf, "%.2f", v);
    return buf;
}

std::string escape(const std::string& s) {
    std::string out;
    for (char ch : s) {
        if (ch == '&') out += "&amp;";
        else if (ch == '<') out += "&lt;";
        else if (ch == '>') out += "&gt;";
        else if (ch == '"') out += "&quot;";
        else out += ch;
    }
    return out;
}

}  // namespace

std::string renderSvg(const Canvas& c) {
    std::string s = "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"" + std::to_string(c.width) +
                    "\" height=\"" + std::to_string(c.height) + "\" viewBox=\"0 0 " + std::to_string(c.width) + " " +
                    std::to_string(c.height) + "\">\n<rect width=\"100%\" height=\"100%\" fill=\"#ffffff\"/>\n";
    for (const auto& p : c.prims) {
        const std::string col = color(p.color);
        switch (p.kind) {
            case Prim::Kind::Line:
                s += "<line x1=\"" + num(p.x0) + "\" y1=\"" + num(p.y0) + "\" x2=\"" + num(p.x1) + "\" y2=\"" + num(p.y1) + "\" stroke=\"" + col +
                     "\" stroke-width=\"" + num(p.width) + "\"" + (p.dashed ? " stroke-dasharray=\"6 4\"" : "") + "/>\n";
                break;
            case Prim::Kind::Marker: {
                const double r = p.width;
                if (p.marker == MarkerShape::Circle)
                    s += "<circle cx=\"" + num(p.x0) + "\" cy=\"" + num(p.y0) + "\" r=\"" + num(r) + "\" fill=\"" + col + "\"/>\n";
                else if (p.marker == MarkerShape::Ring)
                    s += "<circle cx=\"" + num(p.x0) + "\" cy=\"" + num(p.y0) + "\" r=\"" + num(r) + "\" fill=\"none\" stroke=\"" + col +
                         "\" stroke-width=\"1.5\"/>\n";
                else if (p.marker == MarkerShape::Square)
                    s += "<rect x=\"" + num(p.x0 - r) + "\" y=\"" + num(p.y0 - r) + "\" width=\"" + num(2 * r) + "\" height=\"" + num(2 * r) +
                         "\" fill=\"" + col + "\"/>\n";
                else if (p.marker == MarkerShape::Triangle)
                    s += "<polygon points=\"" + num(p.x0) + "," + num(p.y0 - r * 1.2) + " " + num(p.x0 - r * 1.1) + "," + num(p.y0 + r * 0.8) + " " +
                         num(p.x0 + r * 1.1) + "," + num(p.y0 + r * 0.8) + "\" fill=\"" + col + "\"/>\n";
                else
                    s += "<polygon points=\"" + num(p.x0) + "," + num(p.y0 - r * 1.3) + " " + num(p.x0 + r * 1.3) + "," + num(p.y0) + " " +
                         num(p.x0) + "," + num(p.y0 + r * 1.3) + " " + num(p.x0 - r * 1.3) + "," + num(p.y0) + "\" fill=\"" + col + "\"/>\n";
                break;
            }
            case Prim::Kind::Text: {
                // Monospace at 10 px per scale unit: about the PNG font's 6-pixel advance per scale unit.
                const char* anchor = p.anchor == 0 ? "start" : p.anchor == 1 ? "middle" : "end";
                std::string pos = "x=\"" + num(p.x0) + "\" y=\"" + num(p.y0) + "\"";
                std::string rot = p.vertical ? " transform=\"rotate(-90 " + num(p.x0) + " " + num(p.y0) + ")\"" : "";
                s += "<text " + pos + rot + " font-family=\"monospace\" font-size=\"" + std::to_string(10 * p.scale) +
                     "\" dominant-baseline=\"central\" text-anchor=\"" + anchor + "\" fill=\"" + col + "\">" + escape(p.text) + "</text>\n";
                break;
            }
        }
    }
    return s + "</svg>\n";
}

void writeSvg(const std::string& path, const Canvas& c) { io::writeTextAtomic(path, renderSvg(c)); }

}  // namespace tavs::profile
