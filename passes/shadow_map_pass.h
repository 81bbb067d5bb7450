// Shadow map: depth of every mesh from the light, with constant + slope-scaled depth bias.
#pragma once
#include "graph/frame_graph.h"
#include "frame/settings.h"
#include "passes/pass_frame.h"

namespace tavs::passes {

class ShadowMapPass {
public:
    explicit ShadowMapPass(const vk::Context& ctx);
    graph::ImageHandle add(graph::FrameGraph& graph, const PassFrame& frame,
                           const frame::ShadowMapSettings& settings) const;

private:
    vk::Pipeline pipeline_;
};

}  // namespace tavs::passes
