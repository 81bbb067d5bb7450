// A moving caster's region of the motion mask as one convex polytope (docs/temporal.md, "Mask pyramids").
// The mask must hold every medium point whose shadow-map lookup can read a texel the caster covers: the
// caster's shadow volume and the slabs around its silhouette quads (shaders/motion_mask.geom). For a
// convex caster (a mask proxy, or a mesh that is convex) those lie in the cone from the light over its
// points' projection, grown by the slabs' reach, beyond the slabs' start: a pyramid to infinity whose few
// faces cost the rasteriser far less than five quads per silhouette edge.
#pragma once
#include <optional>
#include <vector>

#include <glm/glm.hpp>

#include "frame/frame_setup.h"

namespace tavs::passes {

struct MaskPyramid {
    // The near cap's corners (world, w = 1) in order around it, and for each the direction its side edge
    // runs to infinity (w = 0).
    std::vector<glm::vec4> nearCorners, farCorners;
    // The polytope in the light's coordinates: a point x is inside when its depth (spot: along the light's
    // axis from the light; directional: past its plane) is at least capDepth and its projection (spot:
    // lateral / depth; directional: lateral) lies in `polygon` (counter-clockwise).
    glm::vec3 origin{0.0f}, axisX{1.0f, 0.0f, 0.0f}, axisY{0.0f, 1.0f, 0.0f}, axisZ{0.0f, 0.0f, 1.0f};
    bool perspective = true;
    float capDepth = 0.0f;
    std::vector<glm::dvec2> polygon;
    // Whether x lies inside the pyramid grown by `pad` (a fraction of its size: of capDepth in depth, and
    // in the projection of 1 / depth units for a spot light, of the polygon's extent for a directional one).
    bool contains(glm::vec3 x, double pad) const;
};

// The pyramid for a caster whose convex hull is that of `points` (world; its mask geometry's vertices),
// for `light` (spot or directional), slabs of half-width `halfWidth` (common/silhouette.glsl's delta: an
// angle for a spot light, a distance for a directional one) starting at `start` (passes::slabStart).
// nullopt where it is not bounded this way: a point light, a point at or behind a spot light's plane or
// more than 80 degrees off its axis, or no points.
std::optional<MaskPyramid> maskPyramid(const frame::LightState& light, const std::vector<glm::vec3>& points,
                                       float halfWidth, float start);

}  // namespace tavs::passes
