// Scatter sum: the in-scatter of a scene with several lights, the sum of each light's scatter image (every
// light has its own shadow map, volumes and march, and the temporal method keeps one history per light).
#pragma once
#include <vector>

#include "graph/frame_graph.h"
#include "passes/pass_frame.h"

namespace tavs::passes {

class ScatterSumPass {
public:
    // maskFormat: a stencil format for the masked variant (VK_FORMAT_UNDEFINED: none).
    ScatterSumPass(const vk::Context& ctx, VkFormat maskFormat);
    bool canMask() const { return maskedPipeline_.handle() != VK_NULL_HANDLE; }
    // lights: 1..gpu::kMaxLights scatter images (kHdrFormat, the frame's size); returns their sum, in
    // `target` when it is valid (an image of the same format and size), else in a new image. With `mask`
    // (the motion mask, of the pass's mask format; target required) only the pixels where some light's bit
    // is set are summed (`scatter_sum_masked`); the others keep target's contents.
    graph::ImageHandle add(graph::FrameGraph& graph, const PassFrame& frame,
                           const std::vector<graph::ImageHandle>& lights, graph::ImageHandle target = {},
                           graph::ImageHandle mask = {}) const;

private:
    graph::ImageHandle addMasked(graph::FrameGraph& graph, const PassFrame& frame,
                                 const std::vector<graph::ImageHandle>& lights, graph::ImageHandle target,
                                 graph::ImageHandle mask) const;
    vk::Pipeline pipeline_;
    vk::Pipeline maskedPipeline_;
    VkFormat maskFormat_;
};

}  // namespace tavs::passes
