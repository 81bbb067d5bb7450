#include "passes/screen_rects.h"

#include <algorithm>
#include <cmath>
#include <cstdint>

#include "frame/casters.h"

namespace tavs::passes {
namespace {

bool isEmpty(const VkRect2D& r) { return r.extent.width == 0 || r.extent.height == 0; }

// Whether two rectangles share a pixel.
bool overlaps(const VkRect2D& a, const VkRect2D& b) {
    const int64_t ax0 = a.offset.x, ay0 = a.offset.y, ax1 = ax0 + a.extent.width, ay1 = ay0 + a.extent.height;
    const int64_t bx0 = b.offset.x, by0 = b.offset.y, bx1 = bx0 + b.extent.width, by1 = by0 + b.extent.height;
    return !isEmpty(a) && !isEmpty(b) && bx1 > ax0 && bx0 < ax1 && by1 > ay0 && by0 < ay1;
}

// a minus b: at most four rectangles (the rows above and below b, then the columns left and right of it).
void subtract(const VkRect2D& a, const VkRect2D& b, std::vector<VkRect2D>& out) {
    if (!overlaps(a, b)) {
        out.push_back(a);
        return;
    }
    const int64_t ax0 = a.offset.x, ay0 = a.offset.y, ax1 = ax0 + a.extent.width, ay1 = ay0 + a.extent.height;
    const int64_t bx0 = b.offset.x, by0 = b.offset.y, bx1 = bx0 + b.extent.width, by1 = by0 + b.extent.height;
    auto add = [&](int64_t x0, int64_t y0, int64_t x1, int64_t y1) {
        if (x1 > x0 && y1 > y0) out.push_back({{int32_t(x0), int32_t(y0)}, {uint32_t(x1 - x0), uint32_t(y1 - y0)}});
    };
    const int64_t my0 = std::max(ay0, by0), my1 = std::min(ay1, by1);
    add(ax0, ay0, ax1, my0);                 // above b
    add(ax0, my1, ax1, ay1);                 // below b
    add(ax0, my0, std::max(ax0, bx0), my1);  // left of b
    add(std::min(ax1, bx1), my0, ax1, my1);  // right of b
}

// The pixels whose centres the convex hull of `points` can cover through `clip`, a pixel to spare each side;
// nullopt where a point lies at or behind the camera's plane (the projection is then unbounded).
std::optional<VkRect2D> rectOfPoints(const glm::mat4& clip, const std::vector<glm::dvec3>& points, uint32_t width,
                                     uint32_t height) {
    if (points.empty()) return VkRect2D{};
    glm::vec2 lo(3.0e38f), hi(-3.0e38f);
    for (const glm::dvec3& p : points) {
        const glm::vec4 q = clip * glm::vec4(glm::vec3(p), 1.0f);
        if (!(q.w > 1e-6f) || !std::isfinite(q.x) || !std::isfinite(q.y)) return std::nullopt;
        const glm::vec2 ndc = glm::vec2(q) / q.w;
        lo = glm::min(lo, ndc);
        hi = glm::max(hi, ndc);
    }
    // Framebuffer coordinate (ndc * 0.5 + 0.5) * size; pixel i's centre is at i + 0.5.
    const glm::vec2 size{float(width), float(height)};
    const glm::vec2 first = glm::max(glm::floor((lo * 0.5f + 0.5f) * size) - 1.0f, glm::vec2(0.0f));
    const glm::vec2 end = glm::min(glm::ceil((hi * 0.5f + 0.5f) * size) + 1.0f, size);
    if (!(first.x < end.x && first.y < end.y)) return VkRect2D{};
    return VkRect2D{{int32_t(first.x), int32_t(first.y)}, {uint32_t(end.x - first.x), uint32_t(end.y - first.y)}};
}

}  // namespace

std::optional<VkRect2D> screenRectOfBoxes(const glm::mat4& clip,
                                          const std::vector<std::pair<glm::vec3, glm::vec3>>& boxes, uint32_t width,
                                          uint32_t height) {
    std::vector<glm::dvec3> corners;
    // x/w and y/w are ratios of linear functions, monotonic along every edge while w > 0: the extremes of
    // a box's projection lie at its corners, and every point of the box projects inside them.
    for (const auto& [mn, mx] : boxes)
        for (const glm::vec3& c : frame::boxCorners(mn, mx)) corners.emplace_back(c);
    return rectOfPoints(clip, corners, width, height);
}

std::optional<VkRect2D> screenRectOfPoints(const glm::mat4& clip, const std::vector<glm::dvec3>& points, uint32_t width,
                                           uint32_t height) {
    return rectOfPoints(clip, points, width, height);
}

std::optional<VkRect2D> screenRectOfRegion(const glm::mat4& clip, const std::vector<glm::dvec4>& halfSpaces,
                                           uint32_t width, uint32_t height) {
    std::vector<glm::dvec3> vertices;
    const size_t n = halfSpaces.size();
    for (size_t i = 0; i < n; ++i)
        for (size_t j = i + 1; j < n; ++j)
            for (size_t k = j + 1; k < n; ++k) {
                const glm::dvec3 a(halfSpaces[i]), b(halfSpaces[j]), c(halfSpaces[k]);
                const glm::dvec3 bc = glm::cross(b, c);
                const double det = glm::dot(a, bc);
                const double scale = glm::length(a) * glm::length(b) * glm::length(c);
                if (!(std::abs(det) > 1e-9 * scale)) continue;  // parallel planes: no single point
                // The point on all three planes (Cramer's rule in vector form).
                const glm::dvec3 p =
                    (-halfSpaces[i].w * bc - halfSpaces[j].w * glm::cross(c, a) - halfSpaces[k].w * glm::cross(a, b)) /
                    det;
                bool inside = true;
                for (const glm::dvec4& h : halfSpaces) {
                    const double tolerance = 1e-7 * (glm::length(glm::dvec3(h)) * glm::length(p) + std::abs(h.w));
                    if (glm::dot(glm::dvec3(h), p) + h.w < -tolerance) {
                        inside = false;
                        break;
                    }
                }
                if (inside) vertices.push_back(p);
            }
    if (vertices.empty()) return std::nullopt;
    return rectOfPoints(clip, vertices, width, height);
}

bool boxMayCoverRect(const glm::mat4& clip, const std::pair<glm::vec3, glm::vec3>& box, const VkRect2D& rect,
                     uint32_t width, uint32_t height) {
    const std::optional<VkRect2D> r = screenRectOfBoxes(clip, {box}, width, height);
    return !r || overlaps(*r, rect);
}

VkRect2D boundingRect(const std::vector<VkRect2D>& rects) {
    int64_t x0 = INT64_MAX, y0 = INT64_MAX, x1 = INT64_MIN, y1 = INT64_MIN;
    for (const VkRect2D& r : rects) {
        if (isEmpty(r)) continue;
        x0 = std::min<int64_t>(x0, r.offset.x);
        y0 = std::min<int64_t>(y0, r.offset.y);
        x1 = std::max<int64_t>(x1, int64_t(r.offset.x) + r.extent.width);
        y1 = std::max<int64_t>(y1, int64_t(r.offset.y) + r.extent.height);
    }
    if (x1 <= x0 || y1 <= y0) return VkRect2D{};
    return {{int32_t(x0), int32_t(y0)}, {uint32_t(x1 - x0), uint32_t(y1 - y0)}};
}

std::vector<VkRect2D> disjointUnion(const std::vector<VkRect2D>& rects) {
    std::vector<VkRect2D> out;
    for (const VkRect2D& r : rects) {
        if (isEmpty(r)) continue;
        // The part of r that no earlier rectangle covers.
        std::vector<VkRect2D> pieces{r};
        for (const VkRect2D& kept : out) {
            std::vector<VkRect2D> next;
            for (const VkRect2D& p : pieces) subtract(p, kept, next);
            pieces = std::move(next);
        }
        out.insert(out.end(), pieces.begin(), pieces.end());
    }
    return out;
}

}  // namespace tavs::passes
