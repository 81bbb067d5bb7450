#include "passes/shadow_change_region.h"

#include <algorithm>
#include <cmath>

#include "frame/casters.h"

namespace tavs::passes {
namespace {

// A lookup at texel coordinate s reads texels floor(s) and floor(s) + 1 per axis, so it reads a texel
// whose centre the movers cover only from within one texel of the covered centres; 1.5 leaves room for
// the sampler's sub-texel rounding and the clip's arithmetic.
constexpr float kReachTexels = 1.5f;
// The least depth key, lowered by this much (relative), stays below the rasterised depth's rounding.
constexpr float kDepthMargin = 1.0e-5f;

}  // namespace

void ShadowChangeRegion::write(gpu::ScatterPush& push) const {
    push.changeX0 = ndc.x;
    push.changeY0 = ndc.y;
    push.changeX1 = ndc.z;
    push.changeY1 = ndc.w;
    push.changeNearZ = nearZ;
}

std::optional<ShadowChangeRegion> shadowChangeRegion(const frame::LightState& light, glm::uvec2 extent,
                                                     const std::vector<std::pair<glm::vec3, glm::vec3>>& boxes,
                                                     bool depthBound, float extraTexels) {
    ShadowChangeRegion r;
    if (boxes.empty()) return r;
    glm::vec2 lo(3.0e38f), hi(-3.0e38f);
    float zmin = 3.0e38f;
    // The projection maps the box to a region whose x/w, y/w and z/w extremes lie at corners (each is a
    // ratio of linear functions, monotonic along every edge while w > 0).
    for (const auto& [mn, mx] : boxes)
        for (const glm::vec3& p : frame::boxCorners(mn, mx)) {
            const glm::vec4 clip = light.viewProj * glm::vec4(p, 1.0f);
            // A corner at or behind a spot light's plane: the box's projection is unbounded.
            if (!(clip.w > 1e-6f) || !std::isfinite(clip.x) || !std::isfinite(clip.y) || !std::isfinite(clip.z))
                return std::nullopt;
            const glm::vec3 ndc = glm::vec3(clip) / clip.w;
            lo = glm::min(lo, glm::vec2(ndc));
            hi = glm::max(hi, glm::vec2(ndc));
            zmin = std::min(zmin, ndc.z);
        }
    const glm::vec2 reach =
        2.0f * (kReachTexels + extraTexels) / glm::vec2(glm::max(extent, glm::uvec2(1)));  // a texel: 2 / size
    lo -= reach;
    hi += reach;
    r.ndc = {lo.x, lo.y, hi.x, hi.y};
    r.nearZ = depthBound ? zmin - kDepthMargin * std::max(1.0f, std::abs(zmin)) : -3.0e38f;
    return r;
}

std::optional<MapTexelRect> regionTexels(const ShadowChangeRegion& region, glm::uvec2 extent) {
    if (region.empty() || extent.x == 0 || extent.y == 0) return std::nullopt;
    // uv = ndc * 0.5 + 0.5 (common/frame.glsl), texel i's centre at uv (i + 0.5) / size.
    const glm::vec2 size(extent);
    const glm::vec2 lo = (glm::vec2(region.ndc.x, region.ndc.y) * 0.5f + 0.5f) * size - 0.5f;
    const glm::vec2 hi = (glm::vec2(region.ndc.z, region.ndc.w) * 0.5f + 0.5f) * size - 0.5f;
    const glm::vec2 first = glm::max(glm::floor(lo) - 1.0f, glm::vec2(0.0f));
    const glm::vec2 last = glm::min(glm::ceil(hi) + 1.0f, size - 1.0f);
    if (!(first.x <= last.x && first.y <= last.y)) return std::nullopt;  // outside the map (or NaN)
    return MapTexelRect{glm::uvec2(first), glm::uvec2(last)};
}

}  // namespace tavs::passes
