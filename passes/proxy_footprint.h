// A high-polygon mover's footprint in the motion mask from its mask proxy instead of its own triangles
// (frame::GpuMesh::maskProxy: its convex hull or bounding box). The proxy contains the mesh, but its
// projection touches the mesh's where the mesh touches the proxy, and the rasteriser's vertex snapping
// (1/256 pixel on lavapipe) can then leave a pixel of the mesh's footprint out. So the proxy is drawn
// with its projection scaled about an interior point until it holds the mesh's projection with a margin of
// kProxyFootprintMarginPixels: for a convex region K and an interior point c, (1 + s)(K - c) holds K grown
// by s times the distance from c to K's boundary.
#pragma once
#include <cstddef>
#include <optional>
#include <vector>

#include <glm/glm.hpp>
#include <vulkan/vulkan.h>

#include "frame/gpu_scene.h"

namespace tavs::passes {

// Movers with more triangles than this draw their footprint from their proxy (where proxyFootprint allows).
inline constexpr size_t kProxyFootprintTriangles = frame::GpuScene::kMaskProxyTriangles;
inline constexpr double kProxyFootprintMarginPixels = 2.0;

struct ProxyFootprint {
    glm::vec2 centre{0.0f};  // the point (NDC) the proxy's projection is scaled about
    float scale = 1.0f;      // 1 + s
    VkRect2D rect{};         // the pixels the scaled projection can cover, a pixel to spare each side
};

// The scaling for `mesh` placed by `model`, seen through `cameraClip` (world -> clip) on a width x height
// target; nullopt where the mesh draws its own footprint: too few triangles, no proxy or outline, a part of
// the proxy at or behind the camera's plane, or a projection so thin that the scaling would more than
// double it.
// The convex hull of `points` (Andrew's monotone chain), counter-clockwise, without collinear points.
std::vector<glm::dvec2> convexHull2d(std::vector<glm::dvec2> points);

std::optional<ProxyFootprint> proxyFootprint(const glm::mat4& cameraClip, const frame::GpuMesh& mesh,
                                             const glm::mat4& model, uint32_t width, uint32_t height);

}  // namespace tavs::passes
