// Scatter sum: the in-scatter of a scene with several lights, the sum of each light's scatter image (every
// light has its own shadow map, volumes and march, and the temporal method keeps one history per light).
#pragma once
#include <vector>

#include "graph/frame_graph.h"
#include "passes/pass_frame.h"

namespace tavs::passes {

class ScatterSumPass {
public:
    explicit ScatterSumPass(const vk::Context& ctx);
    // lights: 1..gpu::kMaxLights scatter images (kHdrFormat, the frame's size); returns their sum, in
    // `target` when it is valid (an image of the same format and size), else in a new image.
    graph::ImageHandle add(graph::FrameGraph& graph, const PassFrame& frame,
                           const std::vector<graph::ImageHandle>& lights, graph::ImageHandle target = {}) const;

private:
    vk::Pipeline pipeline_;
};

}  // namespace tavs::passes
