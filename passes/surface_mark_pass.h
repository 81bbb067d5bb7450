// The surface mark (`surface_mark`): before the masked surface pass, sets kSurfaceBit at the masked pixels
// whose surface can change through a light's shading (shaders/surface_mark.frag); the motion mask sets it
// at the movers' footprints. The masked surface pass then redraws those pixels only: the others keep their
// surface, distance and depth, which are this frame's.
#pragma once
#include <optional>

#include "graph/frame_graph.h"
#include "passes/pass_frame.h"
#include "passes/shadow_change_region.h"

namespace tavs::passes {

class SurfaceMarkPass {
public:
    SurfaceMarkPass(const vk::Context& ctx, VkFormat stencilFormat);
    // stencil: the mask (the camera's depth/stencil image, every light's bit drawn); keptDistance: the kept
    // distance image; region: where this light's changed texels can shade a surface point (nullopt: anywhere);
    // lightBits: every light's mask bit. bounds: the pixels to consider (nullopt: all).
    graph::ImageHandle add(graph::FrameGraph& graph, const PassFrame& frame, graph::ImageHandle stencil,
                           graph::ImageHandle keptDistance, const std::optional<ShadowChangeRegion>& region,
                           uint32_t lightBits, std::optional<VkRect2D> bounds) const;

private:
    VkFormat stencilFormat_;
    vk::Pipeline pipeline_;
};

}  // namespace tavs::passes
