// The in-scatter pass (the `scatter` AOV): a full-screen triangle whose fragment shader integrates the view
// ray on one grid of cells, sampling the shadow map in every cell (`full`) or only in the cells between the
// front-most and back-most shadow-volume polygons (`hybrid`), the rest shown lit through the min/max pyramid.
// See shaders/scatter.frag.
#pragma once
#include "graph/frame_graph.h"
#include "frame/settings.h"
#include "passes/pass_frame.h"
#include "passes/shadow_volume_pass.h"
#include "vk/occlusion_counter.h"

namespace tavs::passes {

struct ScatterInputs {
    graph::ImageHandle shadowMap;
    graph::ImageHandle distance;
    ShadowVolumeOutputs volumes;  // hybrid with casters; invalid handles when no caster can shadow the view
    graph::ImageHandle pyramid;   // the shadow map's min/max pyramid; invalid when nothing casts
    frame::ScatterMethod method = frame::ScatterMethod::Hybrid;
    frame::MarchMode march = frame::MarchMode::Minmax;
    uint32_t steps = 64;
    uint32_t cameraVolumeCount = 0;  // shadow volumes the camera starts in
    // Temporal: write into this (persistent) image instead of a new one; with `mask`, only pixels whose
    // stencil is 1 are shaded (early stencil test) and the rest keep their contents.
    graph::ImageHandle target;
    graph::ImageHandle mask;
    vk::OcclusionCounter* coverage = nullptr;  // counts the shaded pixels of a masked pass
};

class ScatterPass {
public:
    ScatterPass(const vk::Context& ctx, VkFormat stencilFormat);
    graph::ImageHandle add(graph::FrameGraph& graph, const PassFrame& frame, const ScatterInputs& in) const;

private:
    VkFormat stencilFormat_;
    vk::Pipeline pipeline_;        // every pixel
    vk::Pipeline maskedPipeline_;  // stencil == 1 only
};

}  // namespace tavs::passes
