// Reduced-resolution marching (`distance_minmax`): per scale x scale block of the camera distance, its
// minimum and maximum, which the refine rule reads to find the blocks that straddle a depth edge.
#pragma once
#include "graph/frame_graph.h"
#include "passes/pass_frame.h"

namespace tavs::passes {

class DistanceMinMaxPass {
public:
    explicit DistanceMinMaxPass(const vk::Context& ctx);
    // An RG32F image of lowresExtent(frame.width, frame.height, scale) texels: (min, max) distance per block.
    graph::ImageHandle add(graph::FrameGraph& graph, const PassFrame& frame, graph::ImageHandle distance,
                           uint32_t scale) const;

private:
    vk::Pipeline pipeline_;
};

}  // namespace tavs::passes
