#include "frame/host_shadow_map.h"

#include <algorithm>
#include <cmath>

#include "core/error.h"

namespace tavs::frame {
namespace {

glm::vec3 rowXyz(const glm::mat4& m, int r) { return glm::vec3(m[0][r], m[1][r], m[2][r]); }

// The 3x3 matrix whose rows are rows a, b, c of m (xyz parts).
glm::mat3 rows(const glm::mat4& m, int a, int b, int c) {
    return glm::transpose(glm::mat3(rowXyz(m, a), rowXyz(m, b), rowXyz(m, c)));
}

bool finiteMatrix(const glm::mat3& m) {
    for (int i = 0; i < 3; ++i)
        for (int j = 0; j < 3; ++j)
            if (!std::isfinite(m[i][j])) return false;
    return true;
}

}  // namespace

ShadowProjection analyzeHostShadowProjection(const glm::mat4& m, const LightState& light, uint32_t width,
                                             uint32_t height, const std::string& what) {
    ShadowProjection p;
    const float tol = 1e-3f;
    if (light.type == scene::LightType::Spot) {
        // Clip coordinates of a point L + d: M (L, 1) + M (d, 0). A projection centred on L has
        // M (L, 1) = (0, 0, z, 0), so ndc.xy = (a_x . d, a_y . d) / (a_w . d) with a_r = row r (xyz).
        const glm::vec4 c = m * glm::vec4(light.position, 1.0f);
        const float scale = glm::length(light.position) + 1.0f;
        for (int r : {0, 1, 3}) {
            const float rowScale = glm::length(rowXyz(m, r)) * scale + std::abs(m[3][r]);
            if (!(std::abs(c[r]) <= tol * rowScale))
                throwBadInput(what +
                              ": lightViewProj is not a perspective projection centred on the spot light's position");
        }
        const glm::vec3 aw = rowXyz(m, 3);
        if (!(glm::dot(aw, light.direction) > 0.0f))
            throwBadInput(what + ": lightViewProj looks away from the spot light's direction");
        // On the plane a_w . d = 1 (distance h = 1 / |a_w| from L) one texel is the segment e with
        // (a_x . e, a_y . e, a_w . e) = (2 / width, 0, 0) (or the y analogue); a segment of length |e| at
        // distance >= h subtends at most |e| / h radians.
        const glm::mat3 a = rows(m, 0, 1, 3);
        if (!(std::abs(glm::determinant(a)) > 0.0f)) throwBadInput(what + ": lightViewProj is singular");
        const glm::mat3 inv = glm::inverse(a);
        if (!finiteMatrix(inv)) throwBadInput(what + ": lightViewProj is singular");
        const float h = 1.0f / glm::length(aw);
        p.texel = std::max(2.0f / float(width) * glm::length(inv[0]), 2.0f / float(height) * glm::length(inv[1])) / h;
        const glm::vec3 axis = glm::normalize(aw);
        for (float sx : {-1.0f, 1.0f})
            for (float sy : {-1.0f, 1.0f}) {
                const glm::vec3 d = glm::normalize(inv * glm::vec3(sx, sy, 1.0f));
                p.halfFov = std::max(p.halfFov, std::acos(std::clamp(glm::dot(d, axis), -1.0f, 1.0f)));
            }
        if (!(p.halfFov < glm::radians(89.5f)))
            throwBadInput(what + ": lightViewProj's field of view must be under 179 degrees");
    } else {
        // Orthographic along the light: moving along the light's direction changes neither ndc.xy nor w.
        const glm::vec4 c = m * glm::vec4(light.direction, 0.0f);
        const bool alongLight = std::abs(c.x) <= tol * glm::length(rowXyz(m, 0)) &&
                                std::abs(c.y) <= tol * glm::length(rowXyz(m, 1)) &&
                                glm::length(rowXyz(m, 3)) <= tol * glm::length(rowXyz(m, 0));
        if (!alongLight)
            throwBadInput(what + ": lightViewProj is not an orthographic projection along the directional light");
        if (!(std::abs(c.z) > 0.0f)) throwBadInput(what + ": lightViewProj has no depth along the light's direction");
        const float tw = m[3][3];
        if (!(std::abs(tw) > 0.0f)) throwBadInput(what + ": lightViewProj has w = 0");
        const glm::mat3 a = rows(m, 0, 1, 2);
        if (!(std::abs(glm::determinant(a)) > 0.0f)) throwBadInput(what + ": lightViewProj is singular");
        const glm::mat3 inv = glm::inverse(a);
        if (!finiteMatrix(inv)) throwBadInput(what + ": lightViewProj is singular");
        // One texel across: (a_x . e, a_y . e, a_z . e) = (2 |w| / width, 0, 0); its component across the
        // light's direction is at most |e|.
        p.texel = std::max(2.0f * std::abs(tw) / float(width) * glm::length(inv[0]),
                           2.0f * std::abs(tw) / float(height) * glm::length(inv[1]));
    }
    if (!(p.texel > 0.0f) || !std::isfinite(p.texel))
        throwBadInput(what + ": lightViewProj gives no finite texel size");
    return p;
}

}  // namespace tavs::frame
