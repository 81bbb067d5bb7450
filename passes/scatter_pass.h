// The in-scatter pass (the `scatter` AOV): a full-screen triangle whose fragment shader marches the view
// ray against the shadow map (`full`) or, with shadow-volume bounds, integrates the lit parts exactly and
// marches only between the front-most and back-most volume polygons (`hybrid`); `minmax` visits the marched
// cells in runs the shadow map's min/max pyramid decides. See shaders/scatter.frag.
#pragma once
#include "graph/frame_graph.h"
#include "frame/settings.h"
#include "passes/light_kind_pipelines.h"
#include "passes/pass_frame.h"
#include "passes/shadow_change_region.h"
#include "passes/shadow_volume_pass.h"
#include "vk/occlusion_counter.h"

namespace tavs::passes {

struct ScatterInputs {
    graph::ImageHandle shadowMap;
    graph::ImageHandle distance;
    ShadowVolumeOutputs volumes;  // hybrid with casters; invalid handles when no caster can shadow the view
    // The camera's depth image where tavs drew the surfaces (invalid on the host path): the shadow volumes
    // test it, so that nothing behind the visible surface is shaded.
    graph::ImageHandle cameraDepth;
    graph::ImageHandle pyramid;  // the shadow map's min/max pyramid (march minmax); invalid: plain
    frame::ScatterMethod method = frame::ScatterMethod::Hybrid;
    uint32_t steps = 64;
    uint32_t cameraVolumeCount = 0;  // shadow volumes the camera starts in
    // Temporal: write into this (persistent) image instead of a new one; with `mask`, only pixels whose
    // stencil is 1 are shaded (early stencil test) and the rest keep their contents (in a new image: are
    // undefined).
    graph::ImageHandle target;
    graph::ImageHandle mask;
    vk::OcclusionCounter* coverage = nullptr;  // counts the shaded pixels of a masked pass
    // Differential re-marching (masked only; docs/temporal.md): with splitByFootprint only the masked
    // pixels with kFootprintBit are marched whole; with `previousShadowMap` too (the map the target's
    // values were marched with) a second pass, `scatter_delta`, corrects the others by the cells inside
    // `region` whose lookups differ (shaders/scatter_delta.frag); without it nothing they read changed.
    bool splitByFootprint = false;
    graph::ImageHandle previousShadowMap;
    ShadowChangeRegion region;
    // Reduced-resolution marching: > 1 marches one sample pixel per pixelScale x pixelScale block into an
    // image of lowresExtent() texels (common/lowres.glsl); 1 marches every pixel.
    uint32_t pixelScale = 1;
    const char* name = nullptr;  // the pass's name (before the light tag); null: scatter_full / _hybrid / _masked
    const char* deltaName = "scatter_delta";  // the differential correction's
};

class ScatterPass {
public:
    // withMinmax: also the minmax variants (add() uses them for inputs with a pyramid).
    // withMasked: also the stencil-masked variants (add() uses them for inputs with a mask). Each variant is
    // a whole compile of the shader, the dearest part of creating a renderer, so a renderer has only the
    // ones its method can use, and builds each the first time a frame needs it (per light kind).
    // withDelta (with withMasked): also the differential variant (ScatterInputs::previousShadowMap).
    ScatterPass(const vk::Context& ctx, VkFormat stencilFormat, bool withMinmax, bool withMasked,
                bool withDelta = false);
    graph::ImageHandle add(graph::FrameGraph& graph, const PassFrame& frame, const ScatterInputs& in) const;

private:
    graph::ImageHandle addDelta(graph::FrameGraph& graph, const PassFrame& frame, const ScatterInputs& in,
                                graph::ImageHandle target, const vk::Pipeline& deltaPipeline) const;
    // The variant for `kind` (gpu::kLightSpot, kLightDirectional, kLightPoint), built on first use; throws
    // ErrorKind::Unsupported for one the renderer was not created with.
    enum class Variant : uint32_t { Unmasked, Masked, Delta };
    const vk::Pipeline& pipeline(Variant variant, uint32_t march, uint32_t kind) const;

    const vk::Context* ctx_;
    VkFormat stencilFormat_;
    bool withMinmax_, withMasked_, withDelta_;
    vk::GraphicsPipelineDesc unmaskedDesc_, maskedDesc_, deltaDesc_;
    // [march][light kind]: plain or minmax, and the light's kind, specialised so a variant carries neither
    // the walk it does not take nor the other lights' integrals (on a SIMD rasteriser a shader's size and
    // branches cost even where they are not taken).
    mutable vk::Pipeline pipeline_[2][kLightKinds];        // every pixel
    mutable vk::Pipeline maskedPipeline_[2][kLightKinds];  // stencil == 1 only
    mutable vk::Pipeline deltaPipeline_[kLightKinds];  // masked, shaders/scatter_delta.frag, added to the kept values
};

}  // namespace tavs::passes
