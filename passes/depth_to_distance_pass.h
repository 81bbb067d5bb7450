// Host integration: converts the host's depth buffer into the distance image the scatter passes use
// (shaders/depth_to_distance.comp). Replaces the surface pass when tavs runs inside a host engine.
#pragma once
#include "graph/frame_graph.h"
#include "passes/pass_frame.h"

namespace tavs::passes {

class DepthToDistancePass {
public:
    explicit DepthToDistancePass(const vk::Context& ctx);
    graph::ImageHandle add(graph::FrameGraph& graph, const PassFrame& frame, graph::ImageHandle hostDepth,
                           float clearDepth) const;

private:
    vk::Pipeline pipeline_;
};

}  // namespace tavs::passes
