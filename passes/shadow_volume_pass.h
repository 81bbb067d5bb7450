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
    explicit ShadowVolumePass(const vk::Context& ctx);
    // casters: indices into frame.scene->items() whose volumes can reach the view.
    ShadowVolumeOutputs add(graph::FrameGraph& graph, const PassFrame& frame, graph::ImageHandle distance,
                            const std::vector<uint32_t>& casters) const;

private:
    vk::Pipeline pipeline_;
};

}  // namespace tavs::passes
