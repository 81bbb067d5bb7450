// Keyframe sampling (glTF 2.0 spec 3.11 "Animations" and appendix C "Interpolation") and the motion
// bookkeeping behind Scene::worldTransforms / hasMotion / drawItems (declared in scene.h).
#pragma once
#include "scene/scene.h"

namespace tavs::scene {

// Value of a channel at time t (seconds in the animation's own timeline). Before the first key the
// first value holds, after the last key the last. Rotations come back as normalized (x, y, z, w);
// translation/scale in xyz with w = 0.
glm::vec4 sampleChannel(const Channel& channel, float t);

// Local matrix T * R * S (glTF order, spec 3.5.3).
glm::mat4 trsMatrix(const Trs& trs);

// Sets Node::animated from the animation channels and Node::moving (animated or below an animated
// node). The loader calls it; scenes built in code call it after filling animations.
void updateMotionFlags(Scene& scene);

}  // namespace tavs::scene
