#include "passes/bounds_proxy.h"

#include <algorithm>
#include <cmath>

#include "frame/casters.h"

namespace tavs::passes {
namespace {

// The cap sits this much (shadow-map depth) nearer than the mesh's least depth: the GPU's transform of
// the same points rounds differently.
constexpr float kCapMargin = 1.0e-5f;

struct Projected {
    glm::vec2 lo{3.0e38f}, hi{-3.0e38f};
    float zmin = 3.0e38f, zmax = -3.0e38f;
    bool bounded = true;  // every point in front of the light's plane
    void add(const glm::mat4& lightClip, glm::vec3 world) {
        const glm::vec4 c = lightClip * glm::vec4(world, 1.0f);
        if (!(c.w > 0.0f) || !std::isfinite(c.x) || !std::isfinite(c.y) || !std::isfinite(c.z)) {
            bounded = false;
            return;
        }
        const glm::vec3 ndc = glm::vec3(c) / c.w;
        lo = glm::min(lo, glm::vec2(ndc));
        hi = glm::max(hi, glm::vec2(ndc));
        zmin = std::min(zmin, ndc.z);
        zmax = std::max(zmax, ndc.z);
    }
};

}  // namespace

std::optional<float> proxyCapDepth(const frame::LightState& light, const frame::GpuMesh& mesh, const glm::mat4& model,
                                   const frame::CameraState* camera, float nearReach) {
    if (!mesh.maskProxy || mesh.outline.empty() || !camera || !std::isfinite(nearReach)) return std::nullopt;
    if (light.type == scene::LightType::Point || light.shadowReversedZ) return std::nullopt;
    // The least depth of the mesh: at a point of its outline, whose hull holds it (depth is a ratio of
    // linear functions, so its least value over a convex hull is at a vertex).
    Projected outline;
    for (const glm::vec3& p : mesh.outline) outline.add(light.viewProj, glm::vec3(model * glm::vec4(p, 1.0f)));
    const float capDepth = outline.zmin - kCapMargin;
    if (!outline.bounded || !(capDepth > 0.0f)) return std::nullopt;
    // The prism's place in the map: within the proxy's projection, within that of its bounds' corners.
    Projected proxy;
    for (const glm::vec3& p : frame::boxCorners(mesh.maskProxy->boundsMin, mesh.maskProxy->boundsMax))
        proxy.add(light.viewProj, glm::vec3(model * glm::vec4(p, 1.0f)));
    if (!proxy.bounded) return std::nullopt;
    // Every camera ray starts within nearReach of the eye: the cube around it, a margin for rounding.
    const float reach = 1.01f * nearReach + 1e-4f * std::max(1.0f, glm::length(camera->position));
    Projected eye;
    for (const glm::vec3& p : frame::boxCorners(camera->position - reach, camera->position + reach))
        eye.add(light.viewProj, p);
    if (!eye.bounded) return std::nullopt;
    const glm::vec2 pad = 1e-3f * (proxy.hi - proxy.lo) + 1e-5f;
    const bool overlaps2d =
        glm::all(glm::lessThanEqual(eye.lo, proxy.hi + pad)) && glm::all(glm::greaterThanEqual(eye.hi, proxy.lo - pad));
    if (overlaps2d && eye.zmax >= capDepth) return std::nullopt;
    return capDepth;
}

}  // namespace tavs::passes
