#include "passes/caster_slab.h"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <limits>

#include "frame/casters.h"

namespace tavs::passes {

// Spot: light-space depth z >= r cos(fov/2) for every point in the frustum,
// and the object's radial distance is at least that of its bounding sphere's nearest point. Point: a
// cube face's depth is the major-axis coordinate, z >= r / sqrt(3) (the face's corner ray). Directional:
// the nearest box corner's distance past the light's plane.
float slabStart(const frame::LightState& light, const glm::mat4& model, glm::vec3 bmin, glm::vec3 bmax) {
    if (light.type == scene::LightType::Directional) {
        float d = std::numeric_limits<float>::max();
        for (const glm::vec3& p : frame::boxCorners(bmin, bmax)) {
            d = std::min(d, glm::dot(glm::vec3(model * glm::vec4(p, 1.0f)) - light.planePoint, light.direction));
        }
        return d;
    }
    glm::vec3 c = glm::vec3(model * glm::vec4(0.5f * (bmin + bmax), 1.0f));
    float radius = 0.0f;
    for (const glm::vec3& p : frame::boxCorners(bmin, bmax))
        radius = std::max(radius, glm::length(glm::vec3(model * glm::vec4(p, 1.0f)) - c));
    float nearest = std::max(glm::length(c - light.position) - radius, 0.0f);
    const float cosWidest = light.type == scene::LightType::Point ? 0.57735027f : std::cos(0.5f * light.fov);
    return std::max(nearest * cosWidest, 0.5f * light.znear);
}

uint32_t floatBits(float f) {
    uint32_t u;
    std::memcpy(&u, &f, sizeof u);
    return u;
}

}  // namespace tavs::passes
