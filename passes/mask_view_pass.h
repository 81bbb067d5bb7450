// Mask view (host integration, diagnostics): an R8 image that is 1 where the temporal method marched the
// pixel this frame and 0 where it reused the history, for a host (tavs-view) to display. Masked frames
// copy the stencil mask (a full-screen draw with the stencil test), full frames are all 1, reused all 0.
#pragma once
#include "graph/frame_graph.h"
#include "passes/pass_frame.h"

namespace tavs::passes {

constexpr VkFormat kMaskViewFormat = VK_FORMAT_R8_UNORM;

class MaskViewPass {
public:
    MaskViewPass(const vk::Context& ctx, VkFormat stencilFormat);
    // stencil invalid: no mask this frame, the image is filled with `fill` (0 or 1).
    graph::ImageHandle add(graph::FrameGraph& graph, const PassFrame& frame, graph::ImageHandle target,
                           graph::ImageHandle stencil, float fill) const;

private:
    VkFormat stencilFormat_;
    vk::Pipeline pipeline_;
};

}  // namespace tavs::passes
