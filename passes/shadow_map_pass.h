// Shadow map: depth of every mesh from the light, with constant + slope-scaled depth bias. Opaque meshes
// draw depth only; alpha-masked meshes draw with an alpha-testing fragment shader after them. A point
// light's map is an atlas of its six cube faces (gpu::kPointFaceColumns x gpu::kPointFaceRows tiles of
// settings.size^2 texels), each face drawn into its tile with its own projection.
#pragma once
#include "graph/frame_graph.h"
#include "frame/settings.h"
#include "passes/pass_frame.h"

namespace tavs::passes {

// The image tavs renders for `light`: settings.size^2, or the point light's atlas of six faces.
glm::uvec2 shadowMapExtent(const frame::LightState& light, const frame::ShadowMapSettings& settings);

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
