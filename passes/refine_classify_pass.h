// Reduced-resolution marching (`refine_classify`): sets this light's bit (PassFrame::maskBit) of a stencil
// where the upsample cannot be trusted, a depth edge inside the pixel's footprint or samples that disagree
// (shaders/refine_classify.frag), after `lowres_mean` has measured the samples' mean, the scale their
// disagreement is judged against (shaders/lowres_mean.comp). `march_refine` marches those pixels at full resolution through the
// scatter pass's stencil-masked variant, the machinery of the temporal method's motion mask.
#pragma once
#include "frame/settings.h"
#include "graph/frame_graph.h"
#include "passes/pass_frame.h"

namespace tavs::passes {

struct RefineClassifyInputs {
    graph::ImageHandle lowres;    // the reduced grid's samples
    graph::ImageHandle distance;  // full-resolution camera distance
    graph::ImageHandle minmax;    // DistanceMinMaxPass's output
    uint32_t scale = 2;
    frame::RefineRule rule;
    // Another light's refine stencil to add this light's bit to; invalid: a new, cleared one.
    graph::ImageHandle accumulate;
};

class RefineClassifyPass {
public:
    RefineClassifyPass(const vk::Context& ctx, VkFormat stencilFormat);
    graph::ImageHandle add(graph::FrameGraph& graph, const PassFrame& frame, const RefineClassifyInputs& in) const;

private:
    VkFormat stencilFormat_;
    vk::Pipeline pipeline_;
    vk::Pipeline meanPipeline_;
};

}  // namespace tavs::passes
