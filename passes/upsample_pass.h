// Reduced-resolution marching (`upsample`): the full-resolution in-scatter from the reduced grid's samples,
// bilinear where the pixel's 2 x 2 samples share its depth and nearest-in-depth elsewhere, blended with the
// refined pixels' march by the refine cells' weights (shaders/upsample.comp). It runs after march_refine.
#pragma once
#include "frame/settings.h"
#include "graph/frame_graph.h"
#include "passes/pass_frame.h"

namespace tavs::passes {

class UpsamplePass {
public:
    explicit UpsamplePass(const vk::Context& ctx);
    // lowres: the samples (lowresExtent texels); cells: RefineClassifyPass::addCells' weights; refined: the
    // march of the pixels of cells with a weight (read nowhere else); target: the image to write (invalid: a
    // new one).
    graph::ImageHandle add(graph::FrameGraph& graph, const PassFrame& frame, graph::ImageHandle lowres,
                           graph::ImageHandle distance, graph::ImageHandle cells, graph::ImageHandle refined,
                           uint32_t scale, const frame::RefineRule& rule, graph::ImageHandle target) const;

private:
    vk::Pipeline pipeline_;
};

}  // namespace tavs::passes
