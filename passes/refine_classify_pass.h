// Reduced-resolution marching: the refine mask. `lowres_mean` measures the samples' mean, the scale their
// disagreement is judged against (shaders/lowres_mean.comp); `lowres_curvature` measures per sample how far
// its neighbours are from linear; `refine_cells` decides the refine rule once per footprint, a depth edge inside it or samples that curve (shaders/refine_cells.comp); and
// `refine_classify` sets this light's bit (PassFrame::maskBit) of a stencil at the pixels of marked
// footprints (shaders/refine_classify.frag). `march_refine` marches those pixels at full resolution
// through the scatter pass's stencil-masked variant, the machinery of the temporal method's motion mask.
#pragma once
#include "frame/settings.h"
#include "graph/frame_graph.h"
#include "passes/pass_frame.h"

namespace tavs::passes {

struct RefineClassifyInputs {
    graph::ImageHandle lowres;  // the reduced grid's samples
    graph::ImageHandle minmax;  // DistanceMinMaxPass's output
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
    vk::Pipeline curvaturePipeline_;
    vk::Pipeline cellsPipeline_;
};

}  // namespace tavs::passes
