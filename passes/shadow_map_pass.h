// Shadow map: depth of every mesh from the light, with constant + slope-scaled depth bias. Opaque meshes
// draw depth only; alpha-masked meshes draw with an alpha-testing fragment shader after them. A point
// light's map is an atlas of its six cube faces (gpu::kPointFaceColumns x gpu::kPointFaceRows tiles of
// settings.size^2 texels), each face drawn into its tile with its own projection.
//
// A map can also be built in two parts: the static casters' depth into a kept image (addStatic), and per
// frame a copy of it with the movers drawn on top (addOverStatic). The depth test keeps the nearest depth
// whatever the order of the draws, so the two parts give the map of every caster, bit for bit.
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
    // Every caster into a new map (pass `shadow_map`).
    graph::ImageHandle add(graph::FrameGraph& graph, const PassFrame& frame,
                           const frame::ShadowMapSettings& settings) const;
    // The static casters (DrawItem::moving false) into `cache`, a persistent image of the map's extent
    // (pass `shadow_map_static`).
    graph::ImageHandle addStatic(graph::FrameGraph& graph, const PassFrame& frame,
                                 const frame::ShadowMapSettings& settings, graph::ImageHandle cache) const;
    // `cache` copied into `target` (pass `shadow_map_copy`; invalid target: a new map), the movers drawn
    // over it (pass `shadow_map`).
    graph::ImageHandle addOverStatic(graph::FrameGraph& graph, const PassFrame& frame,
                                     const frame::ShadowMapSettings& settings, graph::ImageHandle cache,
                                     graph::ImageHandle target = {}) const;

private:
    // Declares a pass that draws `motion`'s casters into `target` (cleared first, or loaded) and returns it.
    graph::ImageHandle addDraw(graph::FrameGraph& graph, const PassFrame& frame,
                               const frame::ShadowMapSettings& settings, const char* name, graph::ImageHandle target,
                               bool clear, ItemMotion motion) const;

    vk::Pipeline pipeline_;        // opaque casters
    vk::Pipeline maskedPipeline_;  // alpha-masked casters
};

}  // namespace tavs::passes
