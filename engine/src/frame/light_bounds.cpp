#include "frame/light_bounds.h"

#include <algorithm>
#include <limits>

#include "frame/casters.h"

namespace tavs::frame {

void LightBounds::fitAnimation(const scene::Scene& scene) {
    min_ = glm::vec3(std::numeric_limits<float>::max());
    max_ = glm::vec3(-std::numeric_limits<float>::max());
    float duration = 0.0f;
    for (const auto& a : scene.animations) duration = std::max(duration, a.duration);
    const int samples = duration > 0.0f ? 64 : 1;
    const auto items = scene::drawItems(scene);
    for (int s = 0; s < samples; ++s) {
        auto world = scene.worldTransforms(samples > 1 ? duration * double(s) / double(samples - 1) : 0.0);
        for (const auto& it : items) {
            if (s > 0 && !it.moving) continue;
            const auto& m = scene.meshes[it.mesh];
            if (m.positions.empty()) continue;
            expandByTransformedBox(min_, max_, world[it.node], m.boundsMin, m.boundsMax);
        }
    }
    if (min_.x > max_.x) {
        min_ = glm::vec3(-1.0f);
        max_ = glm::vec3(1.0f);
    }
}

void LightBounds::growToContain(const scene::Scene& scene, const std::vector<scene::DrawItem>& items,
                                const std::vector<glm::mat4>& world) {
    glm::vec3 mn(std::numeric_limits<float>::max()), mx(-std::numeric_limits<float>::max());
    for (const auto& it : items) {
        const auto& mesh = scene.meshes[it.mesh];
        if (mesh.positions.empty()) continue;
        expandByTransformedBox(mn, mx, world[it.node], mesh.boundsMin, mesh.boundsMax);
    }
    if (mn.x > mx.x) return;
    const bool inside = glm::all(glm::greaterThanEqual(mn, min_)) && glm::all(glm::lessThanEqual(mx, max_));
    if (inside && grown_) return;
    const glm::vec3 nmn = grown_ ? glm::min(mn, min_) : mn;
    const glm::vec3 nmx = grown_ ? glm::max(mx, max_) : mx;
    grown_ = true;
    const glm::vec3 pad = 0.125f * (nmx - nmn) + 1e-3f;
    min_ = nmn - pad;
    max_ = nmx + pad;
}

}  // namespace tavs::frame
