// A high-polygon mover's footprint in the motion mask from its outline (frame::GpuMesh::outline: points whose
// convex hull holds the mesh) instead of its own triangles, which it would take at two poses and cost more
// than the rest of the mask. The projection of the outline's convex hull is the convex hull of the projected
// points (every point in front of the camera), and it holds the mesh's projection; it touches it where the
// mesh touches the hull, and the rasteriser's vertex snapping (1/256 pixel on lavapipe) could then leave a
// pixel of the mesh's coverage out. So the polygon drawn is that hull grown by kOutlineFootprintMarginPixels:
// the Minkowski sum with the octagon around the disk of that radius.
#pragma once
#include <cstddef>
#include <optional>
#include <vector>

#include <glm/glm.hpp>
#include <vulkan/vulkan.h>

#include "frame/gpu_scene.h"

namespace tavs::passes {

// Movers with more triangles than this draw their footprint as their outline's polygon (where
// outlineFootprint allows).
inline constexpr size_t kOutlineFootprintTriangles = frame::GpuScene::kMaskProxyTriangles;
inline constexpr double kOutlineFootprintMarginPixels = 2.0;

struct OutlineFootprint {
    // Normalised device coordinates; convex, counter-clockwise in framebuffer coordinates (y down).
    std::vector<glm::vec2> polygon;
    VkRect2D rect{};  // the pixels the polygon can cover, a pixel to spare each side ({} where it is off screen)
};

// The convex hull of `points` (Andrew's monotone chain), counter-clockwise, without collinear points.
std::vector<glm::dvec2> convexHull2d(std::vector<glm::dvec2> points);

// The footprint polygon of `mesh` placed by `model`, seen through `cameraClip` (world -> clip) on a width x
// height target; nullopt where the mesh draws its own footprint: too few triangles, no outline, or a point
// of the outline at or behind the camera's plane.
std::optional<OutlineFootprint> outlineFootprint(const glm::mat4& cameraClip, const frame::GpuMesh& mesh,
                                                 const glm::mat4& model, uint32_t width, uint32_t height);

}  // namespace tavs::passes
