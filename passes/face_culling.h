// Back-face culling where it cannot change the image. A closed mesh wound counter-clockwise seen from
// outside (frame::GpuMesh::outward), seen from a camera outside its bounds, is entered before it is left
// along every view ray: the first surface a ray meets is a front face, so the back faces only ever lose the
// depth test and drawing them is wasted raster work (half the triangles of a closed mesh). The surface pass
// draws such meshes with their back faces culled; everything else (open, inverted or alpha-masked meshes, a
// camera inside the bounds) draws both. The surface pass clamps depth, so the near plane cuts nothing open.
//
// The shadow map draws every face: with the slope-scaled depth bias, the biased depth of a front face seen
// at a grazing angle can lie beyond the back face behind it, and beyond a floor the mesh stands on; where
// every face is drawn the back face's depth is kept there and the contact stays in shadow, where only the
// front faces are drawn the light leaks under the mesh (on the default scene the floor under the bunny's
// rim took direct light).
#pragma once
#include <vulkan/vulkan.h>

#include <glm/glm.hpp>

#include "frame/frame_setup.h"
#include "frame/gpu_scene.h"

namespace tavs::passes {

// Where a draw looks from: its world -> clip matrix (Vulkan depth 0..1) and the eye.
struct DrawView {
    glm::mat4 worldToClip{1.0f};
    glm::vec3 eye{0.0f};
    // The winding, in Vulkan's framebuffer terms, of triangles that wind counter-clockwise seen from the eye.
    VkFrontFace facing = VK_FRONT_FACE_COUNTER_CLOCKWISE;
};

// The camera's view and its facing winding, found by projecting one triangle that faces the eye.
DrawView cameraDrawView(const frame::CameraState& camera);

struct FaceCulling {
    VkCullModeFlags mode = VK_CULL_MODE_NONE;
    VkFrontFace front = VK_FRONT_FACE_COUNTER_CLOCKWISE;
    friend bool operator==(const FaceCulling&, const FaceCulling&) = default;
};

// How to draw `mesh` at `model` through `view`: its back faces culled when that cannot change what is
// visible (the header's conditions), else nothing culled. A mirroring model (negative determinant) swaps
// the winding its front faces have.
FaceCulling hiddenFaceCulling(const frame::GpuMesh& mesh, const glm::mat4& model, const DrawView& view);

}  // namespace tavs::passes
