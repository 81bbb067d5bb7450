// Shadow map: depth of every mesh from the light, with constant + slope-scaled depth bias.
#pragma once
#include "graph/frame_graph.h"
#include "passes/pass_frame.h"

namespace tavs::passes {

struct ShadowMapSettings {
    uint32_t size = 1024;
    float biasConstant = 1.25f;  // in units of the depth format's minimum resolvable difference
    // PCF radius r reads (r + 1/2) texels along x and y (bilinear 2x2 compare), where a receiving plane's
    // depth changes by up to 2 (r + 1/2) m, m the slope Vulkan's factor scales: 3 m for r = 1, plus margin.
    float biasSlope = 4.0f;
    friend bool operator==(const ShadowMapSettings&, const ShadowMapSettings&) = default;
};

class ShadowMapPass {
public:
    explicit ShadowMapPass(const vk::Context& ctx);
    graph::ImageHandle add(graph::FrameGraph& graph, const PassFrame& frame, const ShadowMapSettings& settings) const;

private:
    vk::Pipeline pipeline_;
};

}  // namespace tavs::passes
