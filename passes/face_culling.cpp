#include "passes/face_culling.h"

#include <cmath>

#include "frame/casters.h"

namespace tavs::passes {
namespace {

glm::vec2 ndc(const glm::mat4& m, glm::vec3 p) {
    const glm::vec4 c = m * glm::vec4(p, 1.0f);
    return glm::vec2(c) / c.w;
}

bool inside(glm::vec3 p, glm::vec3 lo, glm::vec3 hi) {
    return glm::all(glm::greaterThanEqual(p, lo)) && glm::all(glm::lessThanEqual(p, hi));
}

}  // namespace

DrawView cameraDrawView(const frame::CameraState& camera) {
    DrawView view{camera.proj * camera.view, camera.position};
    // A small triangle at the middle of the view volume, wound counter-clockwise seen from the eye.
    const glm::mat4 clipToWorld = glm::inverse(view.worldToClip);
    const glm::vec4 mid = clipToWorld * glm::vec4(0.0f, 0.0f, 0.5f, 1.0f);
    const glm::vec4 side = clipToWorld * glm::vec4(0.5f, 0.0f, 0.5f, 1.0f);
    const glm::vec3 p = glm::vec3(mid) / mid.w;
    const float size = 0.1f * glm::length(glm::vec3(side) / side.w - p);
    const glm::vec3 toEye = glm::normalize(view.eye - p);
    const glm::vec3 axis = std::abs(toEye.x) < 0.9f ? glm::vec3(1.0f, 0.0f, 0.0f) : glm::vec3(0.0f, 1.0f, 0.0f);
    const glm::vec3 u = glm::normalize(glm::cross(axis, toEye));
    const glm::vec3 v = glm::cross(toEye, u);  // u x v = toEye: counter-clockwise seen from the eye
    const glm::vec2 a = ndc(view.worldToClip, p), b = ndc(view.worldToClip, p + size * u),
                    c = ndc(view.worldToClip, p + size * v);
    const float shoelace = (b.x - a.x) * (c.y - a.y) - (b.y - a.y) * (c.x - a.x);
    // Vulkan's polygon area is minus the shoelace sum of framebuffer coordinates, which grow with NDC
    // (positive viewport extents); a triangle of positive area is counter-clockwise.
    view.facing = shoelace > 0.0f ? VK_FRONT_FACE_CLOCKWISE : VK_FRONT_FACE_COUNTER_CLOCKWISE;
    return view;
}

FaceCulling hiddenFaceCulling(const frame::GpuMesh& mesh, const glm::mat4& model, const DrawView& view) {
    if (!mesh.outward || mesh.masked()) return {};
    auto [lo, hi] = frame::transformedBox(model, mesh.boundsMin, mesh.boundsMax);
    // Grown by a little so a viewer on the bounds, after the rounding of the transform, counts as inside.
    const glm::vec3 margin = 1e-4f * (hi - lo) + 1e-6f * glm::max(glm::abs(lo), glm::abs(hi));
    lo -= margin;
    hi += margin;
    if (inside(view.eye, lo, hi)) return {};
    VkFrontFace front = view.facing;
    if (glm::determinant(glm::mat3(model)) < 0.0f)
        front = front == VK_FRONT_FACE_CLOCKWISE ? VK_FRONT_FACE_COUNTER_CLOCKWISE : VK_FRONT_FACE_CLOCKWISE;
    return {VK_CULL_MODE_BACK_BIT, front};
}

}  // namespace tavs::passes
