// The world bounds the light's shadow-map projection is fitted to (frame_setup.h, lightState). They
// must not change from frame to frame, or every frame would invalidate the temporal history: for a
// scene file they hold every position a mover takes over the whole animation; for host instances they
// only grow, by a quarter more than needed each time.
#pragma once
#include <vector>

#include <glm/glm.hpp>

#include "scene/scene.h"

namespace tavs::frame {

class LightBounds {
public:
    // Bounds over the scene's whole animation (64 samples of the movers; static items at time 0).
    void fitAnimation(const scene::Scene& scene);
    // Host instances: grows the bounds to contain `items` at `world`; a no-op when they already do.
    void growToContain(const scene::Scene& scene, const std::vector<scene::DrawItem>& items,
                       const std::vector<glm::mat4>& world);
    // The host's instance list changed: the next growToContain starts afresh.
    void forget() { grown_ = false; }
    glm::vec3 min() const { return min_; }
    glm::vec3 max() const { return max_; }
    // How far a ray can run through the scene (camera or light rays): twice the bounds' diagonal.
    float reach() const { return 2.0f * glm::length(max_ - min_); }

private:
    glm::vec3 min_{0.0f}, max_{0.0f};
    bool grown_ = false;
};

}  // namespace tavs::frame
