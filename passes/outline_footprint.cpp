#include "passes/outline_footprint.h"

#include <algorithm>
#include <cmath>
#include <vector>

#include <glm/gtc/constants.hpp>

namespace tavs::passes {
namespace {

double cross(glm::dvec2 o, glm::dvec2 a, glm::dvec2 b) { return (a.x - o.x) * (b.y - o.y) - (a.y - o.y) * (b.x - o.x); }

// Framebuffer coordinates (pixel i's centre at i + 0.5) of world point p, or nullopt at or behind the eye.
std::optional<glm::dvec2> toPixels(const glm::mat4& clip, glm::vec3 p, glm::dvec2 size) {
    const glm::vec4 q = clip * glm::vec4(p, 1.0f);
    if (!(q.w > 1e-6f) || !std::isfinite(q.x) || !std::isfinite(q.y)) return std::nullopt;
    return (glm::dvec2(q.x, q.y) / double(q.w) * 0.5 + 0.5) * size;
}

}  // namespace

std::vector<glm::dvec2> convexHull2d(std::vector<glm::dvec2> p) {
    std::sort(p.begin(), p.end(), [](glm::dvec2 a, glm::dvec2 b) { return a.x < b.x || (a.x == b.x && a.y < b.y); });
    if (p.size() < 3) return p;
    std::vector<glm::dvec2> h(2 * p.size());
    size_t k = 0;
    for (size_t i = 0; i < p.size(); ++i) {
        while (k >= 2 && cross(h[k - 2], h[k - 1], p[i]) <= 0.0) --k;
        h[k++] = p[i];
    }
    for (size_t i = p.size() - 1, t = k + 1; i-- > 0;) {
        while (k >= t && cross(h[k - 2], h[k - 1], p[i]) <= 0.0) --k;
        h[k++] = p[i];
    }
    h.resize(k - 1);
    return h;
}

std::optional<OutlineFootprint> outlineFootprint(const glm::mat4& cameraClip, const frame::GpuMesh& mesh,
                                                 const glm::mat4& model, uint32_t width, uint32_t height) {
    if (mesh.indexCount / 3 <= kOutlineFootprintTriangles || mesh.outline.empty()) return std::nullopt;
    const glm::dvec2 size(width, height);
    const glm::mat4 clip = cameraClip * model;
    std::vector<glm::dvec2> points;
    points.reserve(mesh.outline.size());
    for (const glm::vec3& p : mesh.outline) {
        const auto q = toPixels(clip, p, size);
        if (!q) return std::nullopt;
        points.push_back(*q);
    }
    // Grown: each hull vertex moved to the corners of the octagon whose inscribed circle has the margin's
    // radius; the hull of those holds every point within the margin of the hull.
    const double corner = kOutlineFootprintMarginPixels / std::cos(glm::pi<double>() / 8.0);
    std::vector<glm::dvec2> grown;
    for (const glm::dvec2& v : convexHull2d(std::move(points)))
        for (int k = 0; k < 8; ++k) {
            const double a = glm::pi<double>() / 4.0 * k;
            grown.push_back(v + corner * glm::dvec2(std::cos(a), std::sin(a)));
        }
    const std::vector<glm::dvec2> hull = convexHull2d(std::move(grown));
    OutlineFootprint f;
    glm::dvec2 mn(1e300), mx(-1e300);
    for (const glm::dvec2& h : hull) {
        f.polygon.push_back(glm::vec2(h / size * 2.0 - 1.0));
        mn = glm::min(mn, h);
        mx = glm::max(mx, h);
    }
    const glm::dvec2 first = glm::max(glm::floor(mn) - 1.0, glm::dvec2(0.0));
    const glm::dvec2 end = glm::min(glm::ceil(mx) + 1.0, size);
    if (first.x < end.x && first.y < end.y)
        f.rect = {{int32_t(first.x), int32_t(first.y)}, {uint32_t(end.x - first.x), uint32_t(end.y - first.y)}};
    return f;
}

}  // namespace tavs::passes
