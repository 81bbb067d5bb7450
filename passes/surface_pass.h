// Surface pass: every mesh shaded by the light through the shadow map, attenuated towards the camera
// (the first term of the paper's Eq. 1), into a linear HDR target; also the camera's depth buffer and
// the distance from the camera to the hit (t_hit of the scatter integral; camera far where nothing is hit).
#pragma once
#include "graph/frame_graph.h"
#include "passes/pass_frame.h"

namespace tavs::passes {

struct SurfaceOutputs {
    graph::ImageHandle radiance;  // kHdrFormat
    graph::ImageHandle distance;  // kDistanceFormat
    graph::ImageHandle depth;     // kDepthFormat
};

class SurfacePass {
public:
    explicit SurfacePass(const vk::Context& ctx);
    // Without a light the renderer passes a 1x1 placeholder depth image the shader never samples.
    SurfaceOutputs add(graph::FrameGraph& graph, const PassFrame& frame, graph::ImageHandle shadowMap) const;

private:
    vk::Pipeline pipeline_;
};

}  // namespace tavs::passes
