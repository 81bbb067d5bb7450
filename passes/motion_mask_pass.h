// Motion mask (Lin et al. 2013, Sec. 3): the moving objects and their dilated shadow-volume slabs,
// rasterised at the pose the history was computed with and at the current pose, depth test off, into a
// stencil attachment: the light's bit (PassFrame::maskBit) set where that light's value may change; the
// mask of several lights is their union, one bit each. shaders/motion_mask.geom states why the mask is conservative.
// Movers with a mask proxy (frame::GpuMesh::maskProxy: the convex hull of a large mesh, or the bounding
// box of a very large one) cast their slabs from the proxy, which contains them; a convex one's slabs are
// drawn as one pyramid that holds them (passes/mask_pyramid.h). Every mover's footprint (the pixels whose
// surface may change) is drawn from its own triangles.
#pragma once
#include <optional>
#include <vector>

#include <glm/glm.hpp>

#include "graph/frame_graph.h"
#include "passes/mask_pyramid.h"
#include "passes/pass_frame.h"

namespace tavs::passes {

// What the motion mask adds for differential re-marching (kFootprintBit, docs/temporal.md): the movers'
// footprints at both poses (where a pixel's ray may change) also into that bit, and on a correcting frame
// (`rows`) the band of `rowsCount` rows from `rowsFirst` (this frame's refresh band, marched whole and so
// marked in the light's bit too; it may be empty).
struct MaskDeltaMarks {
    bool footprints = false;
    bool surface = false;  // the footprints also into kSurfaceBit (passes/surface_mark_pass.h)
    bool rows = false;
    uint32_t rowsFirst = 0, rowsCount = 0;
};

class MotionMaskPass {
public:
    MotionMaskPass(const vk::Context& ctx, VkFormat stencilFormat);
    // movers: draw-item indices; poses: the node transforms of each pose to rasterise (e.g. history, now).
    // keepDepth: the stencil is that of the camera's persistent depth/stencil image (the masked surface
    // pass), whose depth aspect is kept; otherwise the image holds only the mask. accumulate: the stencil
    // already holds another light's mask and this light's is added to it (the mask of several lights is
    // their union); otherwise it is cleared first.
    // footprintOnly (empty, or one flag per mover): draw that mover's footprint but no slabs, for a mover
    // that casts nothing this light's values can see (frame::boxMayCast false at both poses).
    // pyramids (empty, or one per pose and mover: [pose * movers.size() + mover]): where one is given, the
    // mover's slabs at that pose are drawn as that pyramid, which holds them (passes/mask_pyramid.h).
    graph::ImageHandle add(graph::FrameGraph& graph, const PassFrame& frame, graph::ImageHandle stencil,
                           const std::vector<uint32_t>& movers, std::vector<const std::vector<glm::mat4>*> poses,
                           bool keepDepth = false, bool accumulate = false, const std::vector<bool>& footprintOnly = {},
                           const MaskDeltaMarks& delta = {},
                           const std::vector<std::optional<MaskPyramid>>& pyramids = {}) const;
    VkFormat stencilFormat() const { return stencilFormat_; }

private:
    VkFormat stencilFormat_;
    vk::Pipeline pipeline_;
    vk::Pipeline footprintPipeline_;  // the movers' own triangles: their footprints
    vk::Pipeline rowsPipeline_;       // the refresh band (shaders/motion_mask_rows.vert)
    // Quads given by their corners (shaders/motion_mask_quad.vert): a convex mover's pyramid, and a
    // high-polygon mover's outline polygon (passes/outline_footprint.h).
    vk::Pipeline quadPipeline_;
};

}  // namespace tavs::passes
