// Shadow volumes (Wyman & Ramsey 2008, hybrid ray marching): the casters' silhouettes, extruded from the
// light in a geometry shader, rasterised from the camera. Per pixel: the nearest and farthest crossing
// in front of the visible surface and the count of volumes entered minus left (shaders/shadow_volume.*).
#pragma once
#include <vector>

#include "graph/frame_graph.h"
#include "passes/pass_frame.h"

namespace tavs::passes {

struct ShadowVolumeOutputs {
    graph::ImageHandle bounds;  // RG32F: (-front, back)
    graph::ImageHandle count;   // R32F: entries - exits before t_hit
};

constexpr VkFormat kVolumeBoundsFormat = VK_FORMAT_R32G32_SFLOAT;
constexpr VkFormat kVolumeCountFormat = VK_FORMAT_R32_SFLOAT;

class ShadowVolumePass {
public:
    // stencilFormat: the motion mask's format (the masked variant tests it).
    ShadowVolumePass(const vk::Context& ctx, VkFormat stencilFormat);
    // casters: indices into frame.scene->items() whose volumes can reach the view. With a valid `mask`
    // (a temporal frame's motion mask, as the masked scatter pass tests it) only the masked pixels are
    // rasterised; the bounds and count of the others are left cleared, and nothing reads them.
    ShadowVolumeOutputs add(graph::FrameGraph& graph, const PassFrame& frame, graph::ImageHandle distance,
                            const std::vector<uint32_t>& casters, graph::ImageHandle mask = {}) const;

private:
    VkFormat stencilFormat_;
    vk::Pipeline pipeline_;
    vk::Pipeline maskedPipeline_;
};

}  // namespace tavs::passes
