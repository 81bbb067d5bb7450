// Combine: beauty = surface + scatter (the two terms of the paper's Eq. 1), linear HDR. The temporal
// method's masked frames add them only where the motion mask is set (`combine_masked`, stencil-tested
// into the kept beauty image): outside it, surface and scatter are the last frame's, and so is the sum.
#pragma once
#include "graph/frame_graph.h"
#include "passes/pass_frame.h"

namespace tavs::passes {

// Where a combine writes: into `beauty` (a kept image; invalid: a new one), and with `mask` (the motion
// mask, of the format the pass was built for) only at the pixels where some light's bit is set.
struct CombineTarget {
    graph::ImageHandle beauty;
    graph::ImageHandle mask;
};

class CombinePass {
public:
    // maskFormat: a stencil format for the masked variant (VK_FORMAT_UNDEFINED: none).
    CombinePass(const vk::Context& ctx, VkFormat maskFormat);
    bool canMask() const { return maskedPipeline_.handle() != VK_NULL_HANDLE; }
    // scatter may be invalid (no medium or no light): beauty = surface (a masked combine needs scatter).
    graph::ImageHandle add(graph::FrameGraph& graph, const PassFrame& frame, graph::ImageHandle surface,
                           graph::ImageHandle scatter, const CombineTarget& target = {}) const;

private:
    graph::ImageHandle addMasked(graph::FrameGraph& graph, const PassFrame& frame, graph::ImageHandle surface,
                                 graph::ImageHandle scatter, const CombineTarget& target) const;
    vk::Pipeline pipeline_;
    vk::Pipeline maskedPipeline_;
    VkFormat maskFormat_;
};

}  // namespace tavs::passes
