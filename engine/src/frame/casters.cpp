#include "frame/casters.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>

namespace tavs::frame {
namespace {

// Segment p + s d, s in [0, 1], against triangle (a, b, c), Moller-Trumbore with a small inflation.
bool segmentHitsTriangle(glm::dvec3 p, glm::dvec3 d, glm::dvec3 a, glm::dvec3 b, glm::dvec3 c) {
    const double eps = 1e-6;
    glm::dvec3 e1 = b - a, e2 = c - a;
    glm::dvec3 pv = glm::cross(d, e2);
    double det = glm::dot(e1, pv);
    if (std::abs(det) < 1e-300) return false;
    double inv = 1.0 / det;
    glm::dvec3 tv = p - a;
    double u = glm::dot(tv, pv) * inv;
    if (u < -eps || u > 1.0 + eps) return false;
    glm::dvec3 qv = glm::cross(tv, e1);
    double v = glm::dot(d, qv) * inv;
    if (v < -eps || u + v > 1.0 + eps) return false;
    double s = glm::dot(e2, qv) * inv;
    return s >= -eps && s <= 1.0 + eps;
}

}  // namespace

std::array<glm::vec3, 8> boxCorners(glm::vec3 lo, glm::vec3 hi) {
    std::array<glm::vec3, 8> c;
    for (int i = 0; i < 8; ++i) c[i] = {(i & 1) ? hi.x : lo.x, (i & 2) ? hi.y : lo.y, (i & 4) ? hi.z : lo.z};
    return c;
}

void expandByTransformedBox(glm::vec3& mn, glm::vec3& mx, const glm::mat4& m, glm::vec3 a, glm::vec3 b) {
    for (const glm::vec3& c : boxCorners(a, b)) {
        glm::vec3 w = glm::vec3(m * glm::vec4(c, 1.0f));
        mn = glm::min(mn, w);
        mx = glm::max(mx, w);
    }
}

std::pair<glm::vec3, glm::vec3> transformedBox(const glm::mat4& m, glm::vec3 a, glm::vec3 b) {
    glm::vec3 mn(std::numeric_limits<float>::max()), mx(-std::numeric_limits<float>::max());
    expandByTransformedBox(mn, mx, m, a, b);
    return {mn, mx};
}

bool segmentMayHitBox(glm::vec3 p, glm::vec3 d, glm::vec3 mn, glm::vec3 mx) {
    float t0 = 0.0f, t1 = 1.0f;
    for (int i = 0; i < 3; ++i) {
        if (std::abs(d[i]) < 1e-30f) {
            if (p[i] < mn[i] || p[i] > mx[i]) return false;
            continue;
        }
        float a = (mn[i] - p[i]) / d[i], b = (mx[i] - p[i]) / d[i];
        t0 = std::max(t0, std::min(a, b));
        t1 = std::min(t1, std::max(a, b));
        if (t1 < t0) return false;
    }
    return true;
}

bool boxMayIntersectFrustum(const glm::mat4& m, glm::vec3 mn, glm::vec3 mx) {
    // Gribb-Hartmann planes of clip space -w <= x, y <= w, 0 <= z <= w.
    const glm::vec4 r0(m[0][0], m[1][0], m[2][0], m[3][0]);
    const glm::vec4 r1(m[0][1], m[1][1], m[2][1], m[3][1]);
    const glm::vec4 r2(m[0][2], m[1][2], m[2][2], m[3][2]);
    const glm::vec4 r3(m[0][3], m[1][3], m[2][3], m[3][3]);
    const std::array<glm::vec4, 6> planes = {r3 + r0, r3 - r0, r3 + r1, r3 - r1, r2, r3 - r2};
    for (const auto& pl : planes) {
        // The box corner farthest along the plane normal.
        glm::vec3 c(pl.x >= 0 ? mx.x : mn.x, pl.y >= 0 ? mx.y : mn.y, pl.z >= 0 ? mx.z : mn.z);
        if (glm::dot(glm::vec3(pl), c) + pl.w < 0.0f) return false;
    }
    return true;
}

namespace {

// Whether the box's bounding sphere comes within the spot cone widened by `reach` radians (conservative:
// a small angular margin covers the float rounding of the test itself).
bool sphereMayMeetCone(const LightState& light, glm::vec3 mn, glm::vec3 mx, float reach) {
    const glm::vec3 v = 0.5f * (mn + mx) - light.position;
    const float r = 0.5f * glm::length(mx - mn), d = glm::length(v);
    if (d <= r * 1.001f + 1e-6f) return true;  // the light is inside (or at) the sphere
    const float outer = std::acos(glm::clamp(light.cosOuter, -1.0f, 1.0f));
    const float toAxis = std::acos(glm::clamp(glm::dot(v, light.direction) / d, -1.0f, 1.0f));
    return toAxis - std::asin(glm::min(r / d, 1.0f)) <= outer + reach + 1e-3f;
}

}  // namespace

bool boxMayCast(const LightState& light, glm::vec3 mn, glm::vec3 mx, float reach) {
    if (light.type == scene::LightType::Point) {
        // The cube faces see every direction out to the far plane.
        const glm::vec3 nearest = glm::clamp(light.position, mn, mx);
        return glm::length(nearest - light.position) <= light.zfar;
    }
    if (!boxMayIntersectFrustum(light.viewProj, mn, mx)) return false;
    if (light.type != scene::LightType::Spot || light.cosOuter < 0.0f) return true;
    return sphereMayMeetCone(light, mn, mx, std::max(reach, kConeReachTexels * light.shadowTexel));
}

CasterAnalysis analyzeCasters(const scene::Scene& scene, const std::vector<scene::DrawItem>& items,
                              const std::vector<glm::mat4>& world, const LightState& light, glm::vec3 cameraPos,
                              float rayLength) {
    CasterAnalysis out;
    const bool directional = light.type == scene::LightType::Directional;
    const glm::dvec3 segStart(cameraPos);
    const glm::dvec3 segDir =
        directional ? glm::dvec3(-light.direction) * double(rayLength) : glm::dvec3(light.position) - segStart;
    for (uint32_t i = 0; i < items.size(); ++i) {
        const auto& mesh = scene.meshes[items[i].mesh];
        if (mesh.indices.empty()) continue;
        const glm::mat4& m = world[items[i].node];
        const auto [mn, mx] = transformedBox(m, mesh.boundsMin, mesh.boundsMax);
        if (!boxMayCast(light, mn, mx)) continue;
        // Per triangle (world space): facing the light, and whether the camera segment crosses it.
        const glm::vec3 pad = 1e-4f * (mx - mn) + 1e-6f;
        const bool testCamera = segmentMayHitBox(glm::vec3(segStart), glm::vec3(segDir), mn - pad, mx + pad);
        bool allFacing = true;
        uint32_t crossings = 0;
        const size_t triangles = mesh.indices.size() / 3;
        for (size_t t = 0; t < triangles; ++t) {
            glm::dvec3 a(m * glm::vec4(mesh.positions[mesh.indices[3 * t]], 1.0f));
            glm::dvec3 b(m * glm::vec4(mesh.positions[mesh.indices[3 * t + 1]], 1.0f));
            glm::dvec3 c(m * glm::vec4(mesh.positions[mesh.indices[3 * t + 2]], 1.0f));
            glm::dvec3 n = glm::cross(b - a, c - a);
            glm::dvec3 toLight = directional ? -glm::dvec3(light.direction) : glm::dvec3(light.position) - a;
            const bool facing = glm::dot(n, toLight) > 0.0;
            if (!facing) allFacing = false;
            if (!testCamera && !allFacing) break;  // classification is all we still need
            if (testCamera && (facing || !mesh.closed) && segmentHitsTriangle(segStart, segDir, a, b, c)) ++crossings;
        }
        if (mesh.closed && allFacing) continue;  // no silhouette: its volume is empty
        out.casters.push_back(i);
        out.cameraVolumeCount += crossings;
    }
    return out;
}

}  // namespace tavs::frame
