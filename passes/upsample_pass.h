// Reduced-resolution marching (`upsample`): the full-resolution in-scatter from the reduced grid's samples,
// bilinear where the pixel's 2 x 2 samples share its depth and nearest-in-depth elsewhere
// (shaders/upsample.comp). `march_refine` then overwrites the pixels the refine rule marks, or, on the temporal
// method's frames, the upsample leaves them to it.
#pragma once
#include "frame/settings.h"
#include "graph/frame_graph.h"
#include "passes/pass_frame.h"

namespace tavs::passes {

class UpsamplePass {
public:
    explicit UpsamplePass(const vk::Context& ctx);
    // lowres: the samples (lowresExtent texels); target: the image to write (invalid: a new one);
    // skipCells (RefineClassifyPass::addCells): the pixels of its marked cells are left as they were.
    graph::ImageHandle add(graph::FrameGraph& graph, const PassFrame& frame, graph::ImageHandle lowres,
                           graph::ImageHandle distance, uint32_t scale, const frame::RefineRule& rule,
                           graph::ImageHandle target, graph::ImageHandle skipCells = {}) const;

private:
    vk::Pipeline pipeline_;
};

}  // namespace tavs::passes
