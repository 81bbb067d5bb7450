// Where a caster's slabs start (common/silhouette.glsl): the slabs around its silhouette quads bound the
// medium points whose bilinear shadow-map comparison can read a texel the caster covers. Both the motion
// mask and the shadow-volume bounds draw them; the GPU gets the start as float bits in DrawPush::flags.y.
#pragma once
#include <cstdint>

#include <glm/glm.hpp>

#include "frame/frame_setup.h"

namespace tavs::passes {

// No texel the object (bounds bmin..bmax in model space, placed by `model`) covers stores a depth nearer
// the light than this: a distance from a spot or point light, or past a directional light's plane.
float slabStart(const frame::LightState& light, const glm::mat4& model, glm::vec3 bmin, glm::vec3 bmax);

// The bits of f, for a uint push constant.
uint32_t floatBits(float f);

}  // namespace tavs::passes
