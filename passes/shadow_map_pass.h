// Shadow map: depth of every mesh from the light, with constant + slope-scaled depth bias. Opaque meshes
// draw depth only; alpha-masked meshes draw with an alpha-testing fragment shader after them.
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
    vk::Pipeline pipeline_;        // opaque casters
    vk::Pipeline maskedPipeline_;  // alpha-masked casters
};

}  // namespace tavs::passes
