// Shadow volumes (Wyman & Ramsey 2008, hybrid ray marching): the casters' silhouettes, extruded from the
// light in a geometry shader, rasterised from the camera. Per pixel: the nearest and farthest crossing
// in front of the visible surface and the count of volumes entered minus left (shaders/shadow_volume.*).
// The bounds are widened by the slabs around the silhouette quads (shaders/shadow_volume_slab.*), so that
// every point outside [front, back] is lit in the shadow-map comparison too, not only geometrically.
#pragma once
#include <vector>

#include "graph/frame_graph.h"
#include "passes/pass_frame.h"

namespace tavs::passes {

struct ShadowVolumeOutputs {
    graph::ImageHandle bounds;  // RG32F: (-front, back)
    graph::ImageHandle count;   // R32F: entries - exits before t_hit
};

// An edge longer than this many shadow-map texels gets its slab cut into pieces
// (shaders/common/shadow_volume_slab_gs.glsl's kPieceTexels).
constexpr float kSlabPieceTexels = 64.0f;

constexpr VkFormat kVolumeBoundsFormat = VK_FORMAT_R32G32_SFLOAT;
constexpr VkFormat kVolumeCountFormat = VK_FORMAT_R32_SFLOAT;

class ShadowVolumePass {
public:
    // stencilFormat: the motion mask's format (the masked variant tests it).
    ShadowVolumePass(const vk::Context& ctx, VkFormat stencilFormat);
    // casters: indices into frame.scene->items() whose volumes can reach the view. `shadowMap` and its
    // min/max `pyramid` place where the slabs start (passes/shadow_minmax_pass.h). With a valid `mask`
    // (a temporal frame's motion mask, as the masked scatter pass tests it) only the masked pixels are
    // rasterised; the bounds and count of the others are left cleared, and nothing reads them.
    ShadowVolumeOutputs add(graph::FrameGraph& graph, const PassFrame& frame, graph::ImageHandle distance,
                            const std::vector<uint32_t>& casters, graph::ImageHandle shadowMap,
                            graph::ImageHandle pyramid, graph::ImageHandle mask = {}) const;

private:
    VkFormat stencilFormat_;
    vk::Pipeline pipeline_;
    vk::Pipeline maskedPipeline_;
    vk::Pipeline slabPipeline_, slabPiecesPipeline_;
    vk::Pipeline maskedSlabPipeline_, maskedSlabPiecesPipeline_;
};

}  // namespace tavs::passes
