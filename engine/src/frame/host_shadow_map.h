// A shadow map the host engine rendered itself (tavs::ShadowMapInput): the checks that it was rendered
// from the light tavs integrates, and the quantities of its projection the temporal mask needs in place
// of the ones tavs derives for its own map (texel size for the slab width, the widest off-axis angle for
// where slabs may start; see docs/temporal.md, "Why the mask is conservative").
#pragma once
#include <string>

#include <glm/glm.hpp>

#include "graph/frame_graph.h"
#include "frame/frame_setup.h"

namespace tavs::frame {

struct HostShadowMap {
    graph::PhysicalImage image;  // view: depth aspect
    graph::ImageState state;     // as it arrives
    graph::ImageState final;     // as it must be left (layout UNDEFINED: leave it sampled)
    glm::mat4 viewProj{1.0f};    // world -> the map's clip space
    bool reversedZ = false;
};

struct ShadowProjection {
    float texel = 0.0f;    // spot: the largest angle one texel subtends (radians); directional: its width
    float halfFov = 0.0f;  // spot: the largest angle between the projection axis and a ray in the map
};

// Throws BadInput (naming `what`) unless `m` projects from the light: for a spot light the centre of
// projection is the light's position and the light's direction lies in front of it; for a directional
// light it is orthographic along the light's direction. Returns the projection's texel size for a
// width x height map.
ShadowProjection analyzeHostShadowProjection(const glm::mat4& m, const LightState& light, uint32_t width,
                                             uint32_t height, const std::string& what);

}  // namespace tavs::frame
