// Differential re-marching's bound on what the movers changed in a light's shadow map (docs/temporal.md):
// the region of light clip space where a lookup can read a texel the movers covered at either pose (their
// bounds' projection, dilated by the bilinear footprint, behind their nearest depth key). The marcher
// corrects only the cells whose midpoint lies there (shaders/scatter_delta.frag).
#pragma once
#include <optional>
#include <utility>
#include <vector>

#include <glm/glm.hpp>

#include "frame/frame_setup.h"
#include "passes/shadow_minmax_pass.h"

namespace tavs::passes {

struct ShadowChangeRegion {
    glm::vec4 ndc{0.0f, 0.0f, -1.0f, -1.0f};  // x0, y0, x1, y1: bounds on x/w and y/w (x0 > x1: none)
    float nearZ = -3.0e38f;                   // the least depth key (z/w) a mover can have written; -3e38: unbounded
    bool empty() const { return ndc.x > ndc.z || ndc.y > ndc.w; }
    void write(gpu::ScatterPush& push) const;
};

// The region for movers with world bounds `boxes` (every pose; none: an empty region) in the map of a spot
// or directional light (`light`, whose map has `extent` texels); nullopt where it cannot be bounded (a box
// reaching behind a spot light). depthBound: whether stored depths are no nearer the light than the
// geometry (the map's biases are >= 0), which bounds the region behind the movers' nearest depth key.
// extraTexels: further reach of the lookups, in texels (a PCF kernel's radius).
std::optional<ShadowChangeRegion> shadowChangeRegion(const frame::LightState& light, glm::uvec2 extent,
                                                     const std::vector<std::pair<glm::vec3, glm::vec3>>& boxes,
                                                     bool depthBound, float extraTexels = 0.0f);

// The texels of a map of `extent` texels whose centres lie in `region` (with a texel to spare each side),
// nullopt when none does: where movers with those bounds can have written depth.
std::optional<MapTexelRect> regionTexels(const ShadowChangeRegion& region, glm::uvec2 extent);

}  // namespace tavs::passes
