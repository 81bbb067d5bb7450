// Combine: beauty = surface + scatter (the two terms of the paper's Eq. 1), linear HDR.
#pragma once
#include "graph/frame_graph.h"
#include "passes/pass_frame.h"

namespace tavs::passes {

class CombinePass {
public:
    explicit CombinePass(const vk::Context& ctx);
    // scatter may be invalid (no medium or no light): beauty = surface.
    graph::ImageHandle add(graph::FrameGraph& graph, const PassFrame& frame, graph::ImageHandle surface,
                           graph::ImageHandle scatter) const;

private:
    vk::Pipeline pipeline_;
};

}  // namespace tavs::passes
