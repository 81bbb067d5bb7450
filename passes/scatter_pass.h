// The in-scatter pass (the `scatter` AOV): a full-screen triangle whose fragment shader marches the view
// ray against the shadow map (`full`) or, with shadow-volume bounds, integrates the lit parts exactly and
// marches only between the front-most and back-most volume polygons (`hybrid`). See shaders/scatter.frag.
#pragma once
#include "graph/frame_graph.h"
#include "passes/pass_frame.h"
#include "passes/shadow_volume_pass.h"

namespace tavs::passes {

enum class ScatterMethod : uint32_t { Full = 0, Hybrid = 1 };

struct ScatterInputs {
    graph::ImageHandle shadowMap;
    graph::ImageHandle distance;
    ShadowVolumeOutputs volumes;  // hybrid with casters; invalid handles when no caster can shadow the view
    ScatterMethod method = ScatterMethod::Hybrid;
    uint32_t steps = 64;
    uint32_t cameraVolumeCount = 0;  // shadow volumes the camera starts in
};

class ScatterPass {
public:
    explicit ScatterPass(const vk::Context& ctx);
    graph::ImageHandle add(graph::FrameGraph& graph, const PassFrame& frame, const ScatterInputs& in) const;

private:
    vk::Pipeline pipeline_;
};

}  // namespace tavs::passes
