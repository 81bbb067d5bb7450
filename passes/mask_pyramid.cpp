#include "passes/mask_pyramid.h"

#include <algorithm>
#include <cmath>

#include "passes/outline_footprint.h"

namespace tavs::passes {
namespace {

constexpr double kMaxOffAxis = 1.3962634015954636;  // 80 degrees: beyond, the tangent plane stretches too much
constexpr double kMargin = 1.01;                    // on every reach, for the float arithmetic of the slabs

// Where the lines n0 . x = c0 and n1 . x = c1 meet (n0, n1 not parallel).
glm::dvec2 meet(glm::dvec2 n0, double c0, glm::dvec2 n1, double c1) {
    const double det = n0.x * n1.y - n0.y * n1.x;
    return {(c0 * n1.y - c1 * n0.y) / det, (n0.x * c1 - n1.x * c0) / det};
}

// The convex polygon `hull` (counter-clockwise) with every edge moved out by d: it holds every point within
// d of the hull. A vertex is the meeting of its two edges' moved lines, or where the turn is so sharp that
// this would run far out, two vertices on the line tangent to the disk of radius d about it.
std::vector<glm::dvec2> grown(const std::vector<glm::dvec2>& hull, double d) {
    const size_t n = hull.size();
    if (n <= 2) {  // a point or a segment: the hull of squares of half-side d about its ends
        std::vector<glm::dvec2> squares;
        for (const glm::dvec2& p : hull)
            for (const glm::dvec2 c : {glm::dvec2(-d, -d), glm::dvec2(d, -d), glm::dvec2(d, d), glm::dvec2(-d, d)})
                squares.push_back(p + c);
        return convexHull2d(std::move(squares));
    }
    std::vector<glm::dvec2> normal(n);
    for (size_t i = 0; i < n; ++i) {
        const glm::dvec2 e = glm::normalize(hull[(i + 1) % n] - hull[i]);
        normal[i] = {e.y, -e.x};  // outward for a counter-clockwise polygon
    }
    std::vector<glm::dvec2> out;
    for (size_t i = 0; i < n; ++i) {
        const glm::dvec2 p = hull[i], a = normal[(i + n - 1) % n], b = normal[i];
        const double ca = glm::dot(a, p) + d, cb = glm::dot(b, p) + d;
        if (1.0 + glm::dot(a, b) > 0.5) {  // turn below 120 degrees: the mitre is at most 2 d out
            out.push_back(meet(a, ca, b, cb));
            continue;
        }
        const glm::dvec2 m = glm::normalize(a + b);
        const double cm = glm::dot(m, p) + d;
        out.push_back(meet(a, ca, m, cm));
        out.push_back(meet(m, cm, b, cb));
    }
    return out;
}

}  // namespace

bool MaskPyramid::contains(glm::vec3 x, double pad) const {
    const glm::dvec3 v = glm::dvec3(x) - glm::dvec3(origin);
    const double depth = glm::dot(v, glm::dvec3(axisZ));
    if (depth < capDepth * (1.0 - pad)) return false;
    glm::dvec2 q(glm::dot(v, glm::dvec3(axisX)), glm::dot(v, glm::dvec3(axisY)));
    if (perspective) q /= depth;
    glm::dvec2 lo = polygon[0], hi = polygon[0];
    for (const glm::dvec2& p : polygon) {
        lo = glm::min(lo, p);
        hi = glm::max(hi, p);
    }
    const double grow = pad * (perspective ? 1.0 : std::max(hi.x - lo.x, hi.y - lo.y));
    for (size_t i = 0; i < polygon.size(); ++i) {
        const glm::dvec2 a = polygon[i], b = polygon[(i + 1) % polygon.size()];
        const glm::dvec2 e = glm::normalize(b - a);
        if (glm::dot(q - a, glm::dvec2(e.y, -e.x)) > grow) return false;
    }
    return true;
}

std::optional<MaskPyramid> maskPyramid(const frame::LightState& light, const std::vector<glm::vec3>& points,
                                       float halfWidth, float start) {
    if (points.empty() || light.type == scene::LightType::Point) return std::nullopt;
    MaskPyramid p;
    p.perspective = light.type == scene::LightType::Spot;
    const glm::dvec3 z = glm::normalize(glm::dvec3(light.direction));
    const glm::dvec3 helper = std::abs(z.y) < 0.9 ? glm::dvec3(0.0, 1.0, 0.0) : glm::dvec3(1.0, 0.0, 0.0);
    const glm::dvec3 x = glm::normalize(glm::cross(helper, z)), y = glm::cross(z, x);
    const glm::dvec3 origin = p.perspective ? glm::dvec3(light.position) : glm::dvec3(light.planePoint);
    p.origin = glm::vec3(origin);
    p.axisX = glm::vec3(x);
    p.axisY = glm::vec3(y);
    p.axisZ = glm::vec3(z);
    // The points in the light's coordinates: their projection, and the least depth among them.
    std::vector<glm::dvec2> projected;
    double minDepth = 1e300, maxRadius = 0.0;
    for (const glm::vec3& w : points) {
        const glm::dvec3 v = glm::dvec3(w) - origin;
        const double depth = glm::dot(v, z);
        glm::dvec2 q(glm::dot(v, x), glm::dot(v, y));
        if (p.perspective) {
            if (!(depth > 1e-6 * glm::length(v)) || std::atan2(glm::length(q), depth) > kMaxOffAxis)
                return std::nullopt;
            q /= depth;
        }
        if (!std::isfinite(q.x) || !std::isfinite(q.y) || !std::isfinite(depth)) return std::nullopt;
        projected.push_back(q);
        minDepth = std::min(minDepth, depth);
        maxRadius = std::max(maxRadius, glm::length(q));
    }
    const std::vector<glm::dvec2> hull = convexHull2d(projected);
    if (hull.empty()) return std::nullopt;
    // A slab corner lies halfWidth * sqrt(2) from its silhouette vertex, perpendicular to the vertex's ray
    // (common/silhouette.glsl, slabCorners): for a spot light at an angle alpha = atan(halfWidth sqrt(2)),
    // which moves a projection at most alpha / cos^2 of the largest angle from the axis it reaches; for a
    // directional light that distance itself.
    double reach;
    if (p.perspective) {
        const double alpha = std::atan(double(halfWidth) * std::sqrt(2.0)) * kMargin;
        const double widest = std::atan(maxRadius) + alpha;
        if (widest > kMaxOffAxis) return std::nullopt;
        reach = alpha / (std::cos(widest) * std::cos(widest)) * kMargin + 1e-7 * (1.0 + maxRadius);
    } else {
        glm::dvec2 lo = hull[0], hi = hull[0];
        for (const glm::dvec2& q : hull) {
            lo = glm::min(lo, q);
            hi = glm::max(hi, q);
        }
        reach = double(halfWidth) * std::sqrt(2.0) * kMargin + 1e-6 * (1.0 + glm::length(hi - lo));
    }
    p.polygon = grown(hull, reach);
    // The cap: no slab corner and no point of the caster is nearer. A slab's near corners lie at distance
    // `start` from a spot light along rays inside the pyramid, so at depth start * cos(angle from the axis)
    // or more; the slab lies beyond them (depth is linear and grows along every ray), and the caster's
    // shadow lies beyond its points.
    double widest = 0.0;
    for (const glm::dvec2& q : p.polygon) widest = std::max(widest, glm::length(q));
    const double capDepth = p.perspective ? std::min(double(start) / std::sqrt(1.0 + widest * widest), minDepth)
                                          : std::min(double(start), minDepth);
    p.capDepth = float(capDepth - 1e-5 * std::max(1.0, std::abs(capDepth)));
    if (p.perspective && !(p.capDepth > 0.0f)) return std::nullopt;
    for (const glm::dvec2& q : p.polygon) {
        const glm::dvec3 lateral = q.x * x + q.y * y;
        const glm::dvec3 dir = p.perspective ? lateral + z : z;
        const glm::dvec3 corner =
            p.perspective ? origin + dir * double(p.capDepth) : origin + lateral + z * double(p.capDepth);
        p.nearCorners.emplace_back(glm::vec3(corner), 1.0f);
        p.farCorners.emplace_back(glm::vec3(dir), 0.0f);
    }
    return p;
}

}  // namespace tavs::passes
