// Fills in what a scene file left out, so any valid glTF renders something sensible.
#pragma once
#include "scene/scene.h"

namespace tavs::scene {

// Scene::boundsMin/Max = world AABB of every drawn mesh at t = 0. With nothing to draw the bounds are
// the unit cube [-0.5, 0.5]^3 (never NaN or inverted). Throws BadInput if the transformed bounds are
// not finite (a transform that overflows float).
void computeBounds(Scene& scene);

// computeBounds(), then:
//  - no camera from the file: looks at the bounds centre from the front (+Z) and above, yfov 0.8,
//    distance framing the bounding sphere, near/far bracketing it;
//  - a camera from the file with zfar <= 0 (glTF infinite projection): far plane from the bounds, as
//    seen from every position an animated camera takes;
//  - no light: a spot light above the centre aimed straight down, cone covering the bounding sphere,
//    intensity = distance^2 so the illuminance at the centre is 1;
//  - no medium: thin fog with optical depth sigma_t * diagonal = 0.3, sigma_a = 0.1 sigma_s, g = 0.
void applyDefaults(Scene& scene);

}  // namespace tavs::scene
