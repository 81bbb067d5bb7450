// Which draw items can cast a shadow the camera can see, and how many shadow volumes the camera starts
// in: CPU-side decisions that let a frame skip the shadow-volume and marching work a scene does not need,
// and make the hybrid bounds exact when the camera sits inside a shadow.
#pragma once
#include <array>
#include <utility>
#include <vector>

#include <glm/glm.hpp>

#include "frame/frame_setup.h"
#include "scene/scene.h"

namespace tavs::frame {

struct CasterAnalysis {
    std::vector<uint32_t> casters;   // indices into the draw items
    uint32_t cameraVolumeCount = 0;  // shadow volumes (as the geometry shader builds them) containing the camera
};

// An item casts unless (a) its world bounds miss the light's frustum (light rays inside the cone or
// box never meet it) or (b) it is a closed mesh whose every triangle faces the light (its geometry-shader
// volume has no silhouette, e.g. a closed room around the light). The camera count follows the geometry
// shader's rules (closed meshes: light-facing triangles, open meshes: all) with a slightly inflated
// triangle test, so it can over-count (more marching) but never under-count.
CasterAnalysis analyzeCasters(const scene::Scene& scene, const std::vector<scene::DrawItem>& items,
                              const std::vector<glm::mat4>& world, const LightState& light, glm::vec3 cameraPos,
                              float rayLength);

// The eight corners of the box [lo, hi]; corner c takes hi on axis k where bit k of c is set.
std::array<glm::vec3, 8> boxCorners(glm::vec3 lo, glm::vec3 hi);
// Grows [mn, mx] to contain the box [a, b] transformed by m (its eight corners).
void expandByTransformedBox(glm::vec3& mn, glm::vec3& mx, const glm::mat4& m, glm::vec3 a, glm::vec3 b);
// The box [a, b] transformed by m, as (min, max) world bounds.
std::pair<glm::vec3, glm::vec3> transformedBox(const glm::mat4& m, glm::vec3 a, glm::vec3 b);

// Whether the segment p + s d, s in [0, 1], meets the box [mn, mx] (slab test).
bool segmentMayHitBox(glm::vec3 p, glm::vec3 d, glm::vec3 mn, glm::vec3 mx);

// Whether a world-space box may intersect the frustum of clip matrix m (Vulkan depth 0..1).
bool boxMayIntersectFrustum(const glm::mat4& m, glm::vec3 mn, glm::vec3 mx);

// How far beyond a spot light's cone (in shadow-map texels) a lookup for a point inside the cone can
// read: the scatter pass's one bilinear tap reaches sqrt(2) texels, plus a margin for rounding. Geometry
// farther outside the cone shadows no point the light reaches, so it casts nothing that matters.
constexpr float kConeReachTexels = 1.5f;

// Whether geometry inside a world-space box can stand in the way of a light ray the shadow map sees and
// that reaches a point the light lights: the one rule for which items cast (analyzeCasters) and which
// movers can change a shadow. For a spot light the box must also come within `reach` (radians; at least
// kConeReachTexels texels) of its cone: the spot window is 0 outside the cone, so a shadow there changes
// neither the surface nor the scatter.
bool boxMayCast(const LightState& light, glm::vec3 mn, glm::vec3 mx, float reach = 0.0f);

}  // namespace tavs::frame
