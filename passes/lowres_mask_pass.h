// The temporal method at a reduced march scale (`lowres_mask`): the motion mask carried to the reduced
// grid, a stencil of lowresExtent() texels in which sample b has light i's bit where the motion mask has it
// at b's sample pixel (shaders/lowres_mask.frag). march_lowres then re-marches exactly the samples whose
// pixel's value may have changed, through the scatter pass's stencil-masked variant.
#pragma once
#include "graph/frame_graph.h"
#include "passes/pass_frame.h"

namespace tavs::passes {

class LowresMaskPass {
public:
    LowresMaskPass(const vk::Context& ctx, VkFormat stencilFormat);
    // motionMask: the full-resolution mask (stencilFormat, sampled through its stencil aspect); bits: the
    // lights' bits to carry.
    graph::ImageHandle add(graph::FrameGraph& graph, const PassFrame& frame, graph::ImageHandle motionMask,
                           uint32_t scale, uint32_t bits) const;

private:
    VkFormat stencilFormat_;
    vk::Pipeline pipeline_;
};

}  // namespace tavs::passes
