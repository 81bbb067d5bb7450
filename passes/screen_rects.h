// Pixel rectangles that bound what a masked draw can touch: the screen rectangle of boxes seen through a
// camera, and a union of rectangles cut into disjoint ones (a draw issued once per rectangle then shades
// each pixel once, which the shadow volumes' additive counts need).
#pragma once
#include <optional>
#include <utility>
#include <vector>

#include <glm/glm.hpp>
#include <vulkan/vulkan.h>

namespace tavs::passes {

// The pixels (of a width x height target) whose centres the boxes' projection through `clip` (world ->
// clip space, the viewport covering the target) can cover, with a pixel to spare each side; nullopt when
// the projection is unbounded (a corner at or behind the camera's plane). An empty extent: off screen.
std::optional<VkRect2D> screenRectOfBoxes(const glm::mat4& clip,
                                          const std::vector<std::pair<glm::vec3, glm::vec3>>& boxes, uint32_t width,
                                          uint32_t height);

// The pixels (as screenRectOfBoxes) that the convex hull of the points' projection can cover.
std::optional<VkRect2D> screenRectOfPoints(const glm::mat4& clip, const std::vector<glm::dvec3>& points, uint32_t width,
                                           uint32_t height);

// The pixels (as screenRectOfBoxes) that the bounded convex region {p : dot(h.xyz, p) + h.w >= 0 for every h
// in halfSpaces} can cover, found from its vertices (every triple of planes, kept where all half-spaces
// hold within rounding); nullopt where no vertex is found or one projects at or behind the camera's plane
// (callers then assume the whole screen). halfSpaces must bound the region (include a box's six).
std::optional<VkRect2D> screenRectOfRegion(const glm::mat4& clip, const std::vector<glm::dvec4>& halfSpaces,
                                           uint32_t width, uint32_t height);

// Whether the box's projection (as screenRectOfBoxes) can cover a pixel of `rect`: false only where its
// rectangle is bounded and disjoint from `rect`.
bool boxMayCoverRect(const glm::mat4& clip, const std::pair<glm::vec3, glm::vec3>& box, const VkRect2D& rect,
                     uint32_t width, uint32_t height);

// The smallest rectangle holding every one of `rects`.
VkRect2D boundingRect(const std::vector<VkRect2D>& rects);

// Disjoint rectangles covering exactly the union of `rects` (empty ones dropped).
std::vector<VkRect2D> disjointUnion(const std::vector<VkRect2D>& rects);

}  // namespace tavs::passes
