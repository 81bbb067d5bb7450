// The plots' drawing pen over Cairo: colours, markers, lines, boxes and text in user units. Shared by
// the sweep plot (plot_draw.cpp) and the frame plot (frame_plot_draw.cpp).
#pragma once
#include <algorithm>
#include <cmath>
#include <numbers>
#include <string>

#include <cairo.h>

namespace tavs::profile {

struct Color {
    double r, g, b;
};
constexpr Color rgb(int r, int g, int b) { return {r / 255.0, g / 255.0, b / 255.0}; }

inline constexpr Color kPenText = rgb(20, 20, 20);

enum class Marker { Circle, Square, Triangle, Diamond, Ring };
enum class Anchor { Left, Centre, Right };

// The plot's pen: lines, markers and text in plot coordinates.
class Pen {
public:
    explicit Pen(cairo_t* cr) : cr_(cr) {}

    void line(double x0, double y0, double x1, double y1, Color c, double width, bool dashed = false) {
        // A thin axis-parallel line on a pixel centre stays one pixel wide instead of two half-grey ones.
        if (x0 == x1) x0 = x1 = snap(x0);
        if (y0 == y1) y0 = y1 = snap(y0);
        const double dash[] = {6, 4};
        cairo_set_dash(cr_, dash, dashed ? 2 : 0, 0);
        cairo_set_source_rgb(cr_, c.r, c.g, c.b);
        cairo_set_line_width(cr_, width);
        cairo_move_to(cr_, x0, y0);
        cairo_line_to(cr_, x1, y1);
        cairo_stroke(cr_);
        cairo_set_dash(cr_, nullptr, 0, 0);
    }

    void marker(double x, double y, Marker m, Color c, double r) {
        cairo_set_source_rgb(cr_, c.r, c.g, c.b);
        switch (m) {
            case Marker::Circle:
            case Marker::Ring: cairo_arc(cr_, x, y, r, 0, 2 * std::numbers::pi); break;
            case Marker::Square: cairo_rectangle(cr_, x - r, y - r, 2 * r, 2 * r); break;
            case Marker::Triangle:  // apex up; the centroid near (x, y)
                cairo_move_to(cr_, x, y - 1.2 * r);
                cairo_line_to(cr_, x + 1.1 * r, y + 0.8 * r);
                cairo_line_to(cr_, x - 1.1 * r, y + 0.8 * r);
                cairo_close_path(cr_);
                break;
            case Marker::Diamond:
                cairo_move_to(cr_, x, y - 1.3 * r);
                cairo_line_to(cr_, x + 1.3 * r, y);
                cairo_line_to(cr_, x, y + 1.3 * r);
                cairo_line_to(cr_, x - 1.3 * r, y);
                cairo_close_path(cr_);
                break;
        }
        if (m == Marker::Ring) {
            cairo_set_line_width(cr_, 1.5);
            cairo_stroke(cr_);
        } else {
            cairo_fill(cr_);
        }
    }

    // (x, y) is the anchor point at the text's vertical middle; vertical text reads bottom to top.
    void text(double x, double y, const std::string& s, Anchor anchor, double size, bool bold = false,
              bool vertical = false, Color colour = kPenText) {
        cairo_save(cr_);
        cairo_select_font_face(cr_, "sans-serif", CAIRO_FONT_SLANT_NORMAL,
                               bold ? CAIRO_FONT_WEIGHT_BOLD : CAIRO_FONT_WEIGHT_NORMAL);
        cairo_set_font_size(cr_, size);
        cairo_text_extents_t te;
        cairo_text_extents(cr_, s.c_str(), &te);
        cairo_font_extents_t fe;
        cairo_font_extents(cr_, &fe);
        cairo_translate(cr_, x, y);
        if (vertical) cairo_rotate(cr_, -std::numbers::pi / 2);
        const double dx = anchor == Anchor::Left ? 0.0 : anchor == Anchor::Centre ? -te.x_advance / 2 : -te.x_advance;
        // Font (not per-string) extents: labels side by side share one baseline.
        cairo_move_to(cr_, dx, (fe.ascent - fe.descent) / 2);
        cairo_set_source_rgb(cr_, colour.r, colour.g, colour.b);
        cairo_show_text(cr_, s.c_str());
        cairo_new_path(cr_);  // show_text leaves a current point, which the next arc would join with a line
        cairo_restore(cr_);
    }

    // A filled axis-parallel rectangle on whole pixels, so that its colour stays exact in a PNG.
    void box(double x0, double y0, double x1, double y1, Color c) {
        const double l = std::round(std::min(x0, x1)), r = std::round(std::max(x0, x1));
        const double t = std::round(std::min(y0, y1)), b = std::round(std::max(y0, y1));
        if (r <= l || b <= t) return;
        cairo_set_source_rgb(cr_, c.r, c.g, c.b);
        cairo_rectangle(cr_, l, t, r - l, b - t);
        cairo_fill(cr_);
    }

private:
    static double snap(double v) { return std::floor(v) + 0.5; }
    cairo_t* cr_;
};

}  // namespace tavs::profile
