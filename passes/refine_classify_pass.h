// Reduced-resolution marching: the refine mask. `lowres_mean` measures the samples' mean, the scale their
// disagreement is judged against (shaders/lowres_mean.comp); `lowres_curvature` measures per sample how far
// its neighbours are from linear; `refine_cells` decides the refine rule once per footprint, a depth edge
// inside it or samples that curve (shaders/refine_cells.comp); and `refine_classify` sets this light's bit
// (PassFrame::maskBit) of a stencil at the pixels of marked footprints (shaders/refine_classify.frag).
// `march_refine` marches those pixels at full resolution through the scatter pass's stencil-masked variant,
// the machinery of the temporal method's motion mask. The temporal method marks its own subsets
// (RefineMarkInputs; `refine_moved`, `refine_new_cells`: docs/temporal.md, "At a reduced march scale").
#pragma once
#include "frame/settings.h"
#include "graph/frame_graph.h"
#include "passes/pass_frame.h"

namespace tavs::passes {

// Which pixels refine_classify gives this light's bit: those of the marked cells; with previousCells and
// motionMask, the temporal method's marks against its history (`mode`: gpu::kRefineMarkNewCells or
// kRefineMarkUnkept, shaders/refine_history.frag). `clear`: the bit is cleared, not set.
struct RefineMarkInputs {
    graph::ImageHandle cells;  // addCells' output
    graph::ImageHandle previousCells, motionMask;
    uint32_t footprintBits = 0xff;  // with motionMask: the bits that make a moved pixel marched whole
    uint32_t mode = 0;              // with previousCells: gpu::kRefineMark*
    uint32_t scale = 2;
    bool clear = false;
    // The stencil to mark, loaded; invalid: a new, cleared one.
    graph::ImageHandle stencil;
    const char* name = "refine_classify";
};

class RefineClassifyPass {
public:
    RefineClassifyPass(const vk::Context& ctx, VkFormat stencilFormat);
    // The rule once per footprint: the weight of its full-resolution march, > 0 where it is marched again
    // (lowres_mean, lowres_curvature, refine_cells; R32F, 2 n - 1 cells per axis for n samples). lowres: the
    // reduced grid's samples; minmax: DistanceMinMaxPass's output.
    graph::ImageHandle addCells(graph::FrameGraph& graph, const PassFrame& frame, graph::ImageHandle lowres,
                                graph::ImageHandle minmax, uint32_t scale, const frame::RefineRule& rule) const;
    graph::ImageHandle addMarks(graph::FrameGraph& graph, const PassFrame& frame, const RefineMarkInputs& in) const;

private:
    VkFormat stencilFormat_;
    vk::Pipeline pipeline_;
    vk::Pipeline historyPipeline_;  // refine_history.frag
    vk::Pipeline meanPipeline_;
    vk::Pipeline curvaturePipeline_;
    vk::Pipeline cellsPipeline_;
};

}  // namespace tavs::passes
