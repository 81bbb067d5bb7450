#include "passes/scatter_pass.h"

#include "shaders/embedded.h"

namespace tavs::passes {

ScatterPass::ScatterPass(const vk::Context& ctx, VkFormat stencilFormat, bool withMinmax, bool withMasked,
                         bool withDelta)
    : ctx_(&ctx),
      stencilFormat_(stencilFormat),
      withMinmax_(withMinmax),
      withMasked_(withMasked),
      withDelta_(withMasked && withDelta) {
    vk::GraphicsPipelineDesc& d = unmaskedDesc_;
    d.name = "scatter";
    d.vert = shaders::fullscreen_vert();
    d.frag = shaders::scatter_frag();
    d.colorFormats = {kHdrFormat};
    d.bindings = {{gpu::kBindingFrame, VK_DESCRIPTOR_TYPE_UNIFORM_BUFFER, VK_SHADER_STAGE_FRAGMENT_BIT},
                  {gpu::kBindingShadowMap, VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER, VK_SHADER_STAGE_FRAGMENT_BIT},
                  {gpu::kBindingSceneDepth, VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER, VK_SHADER_STAGE_FRAGMENT_BIT},
                  {gpu::kBindingVolumeBounds, VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER, VK_SHADER_STAGE_FRAGMENT_BIT},
                  {gpu::kBindingVolumeCount, VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER, VK_SHADER_STAGE_FRAGMENT_BIT},
                  {gpu::kBindingPyramid, VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER, VK_SHADER_STAGE_FRAGMENT_BIT}};
    d.pushConstantSize = sizeof(gpu::ScatterPush);
    d.pushConstantStages = VK_SHADER_STAGE_FRAGMENT_BIT;
    // Masked variant: stencil EQUAL 1, no writes; the shader declares early_fragment_tests, so rejected
    // pixels never run it.
    vk::GraphicsPipelineDesc& m = maskedDesc_;
    m = d;
    m.name = "scatter_masked";
    m.stencilTest = true;
    m.stencilFront = m.stencilBack = stencilLightTest();  // this light's bit of the mask
    m.dynamicStencilMasks = true;
    m.stencilFormat = stencilFormat;
    if (graph::aspectOf(stencilFormat) & VK_IMAGE_ASPECT_DEPTH_BIT) m.depthFormat = stencilFormat;
    // Differential re-marching: the correction is added to the kept value (RGB; the kept alpha stays).
    vk::GraphicsPipelineDesc& delta = deltaDesc_;
    delta = m;
    delta.name = "scatter_delta";
    delta.frag = shaders::scatter_delta_frag();
    delta.bindings = {
        {gpu::kBindingFrame, VK_DESCRIPTOR_TYPE_UNIFORM_BUFFER, VK_SHADER_STAGE_FRAGMENT_BIT},
        {gpu::kBindingShadowMap, VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER, VK_SHADER_STAGE_FRAGMENT_BIT},
        {gpu::kBindingSceneDepth, VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER, VK_SHADER_STAGE_FRAGMENT_BIT},
        {gpu::kBindingPreviousShadowMap, VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER, VK_SHADER_STAGE_FRAGMENT_BIT}};
    delta.blend = {additiveBlend()};
}

const vk::Pipeline& ScatterPass::pipeline(Variant variant, uint32_t march, uint32_t kind) const {
    const bool built = variant == Variant::Delta    ? withDelta_
                       : variant == Variant::Masked ? withMasked_ && (march == gpu::kMarchPlain || withMinmax_)
                                                    : march == gpu::kMarchPlain || withMinmax_;
    if (!built)
        throwUnsupported(std::string("scatter pass: no ") +
                         (variant == Variant::Delta    ? "differential"
                          : variant == Variant::Masked ? (march == gpu::kMarchMinmax ? "masked minmax" : "masked plain")
                          : march == gpu::kMarchMinmax ? "minmax"
                                                       : "plain") +
                         " variant was built for this renderer");
    vk::Pipeline& p = variant == Variant::Delta    ? deltaPipeline_[kind]
                      : variant == Variant::Masked ? maskedPipeline_[march][kind]
                                                   : pipeline_[march][kind];
    if (p.handle()) return p;
    vk::GraphicsPipelineDesc d = variant == Variant::Delta    ? deltaDesc_
                                 : variant == Variant::Masked ? maskedDesc_
                                                              : unmaskedDesc_;
    // Constant 0: the march (not the delta shader's); 1: the light's kind (common/scatter_ray.glsl).
    d.fragConstants = {variant == Variant::Delta ? 0u : march, kind};
    if (variant != Variant::Delta && march == gpu::kMarchMinmax) d.name += "_minmax";
    d.name += lightKindSuffix(kind);
    p = vk::Pipeline(*ctx_, d);
    return p;
}

graph::ImageHandle ScatterPass::add(graph::FrameGraph& graph, const PassFrame& frame, const ScatterInputs& in) const {
    struct Data {
        graph::ImageHandle shadowMap, distance, bounds, count, pyramid, mask, scatter;
    };
    const bool volumes = in.method != frame::ScatterMethod::Full && in.volumes.bounds.valid();
    const bool masked = in.mask.valid();
    const bool keep = masked && in.target.valid();
    const bool split = masked && in.splitByFootprint;
    const bool delta = split && in.previousShadowMap.valid();
    const bool pyramid = in.pyramid.valid();
    const uint32_t march = pyramid ? gpu::kMarchMinmax : gpu::kMarchPlain;
    const uint32_t kind = lightKindOf(frame);
    // Built (or found) now, while the graph is built: a variant the renderer lacks fails before recording.
    const vk::Pipeline* scatterPipeline = &pipeline(masked ? Variant::Masked : Variant::Unmasked, march, kind);
    const vk::Pipeline* deltaPipeline = delta ? &pipeline(Variant::Delta, gpu::kMarchPlain, kind) : nullptr;
    const char* name = in.name                                   ? in.name
                       : in.method == frame::ScatterMethod::Full ? "scatter_full"
                       : masked                                  ? "scatter_masked"
                                                                 : "scatter_hybrid";
    const glm::uvec2 extent = lowresExtent(frame.width, frame.height, in.pixelScale);
    const auto& data = graph.addPass<Data>(
        frame.passName(name),
        [&](graph::PassBuilder& b, Data& d) {
            b.stage(stageId(FrameStage::March));
            d.shadowMap = b.read(in.shadowMap, graph::Access::FragmentSampled);
            d.distance = b.read(in.distance, graph::Access::FragmentSampled);
            if (volumes) {
                d.bounds = b.read(in.volumes.bounds, graph::Access::FragmentSampled);
                d.count = b.read(in.volumes.count, graph::Access::FragmentSampled);
            }
            if (pyramid) d.pyramid = b.read(in.pyramid, graph::Access::FragmentSampled);
            if (masked) d.mask = b.read(in.mask, graph::Access::DepthStencilRead);
            graph::ImageHandle target =
                in.target.valid() ? in.target
                                  : b.createImage(frame.passName(in.pixelScale > 1 ? "scatter_lowres" : "scatter"),
                                                  {kHdrFormat, extent.x, extent.y});
            // Masked into a given image: unshaded pixels keep its contents (the history), so they are read
            // too. Masked into a new one: only the shaded pixels are meant to be read.
            d.scatter = b.write(target, keep ? graph::Access::ColorReadWrite : graph::Access::ColorWrite);
        },
        [this, frame, in, volumes, masked, keep, split, pyramid, scatterPipeline, extent](graph::PassContext& pc,
                                                                                          const Data& d) {
            const vk::Pipeline& pipeline = *scatterPipeline;
            const auto& fn = frame.ctx->fn();
            VkCommandBuffer cmd = pc.cmd();
            VkRenderingAttachmentInfo color{VK_STRUCTURE_TYPE_RENDERING_ATTACHMENT_INFO};
            color.imageView = pc.image(d.scatter).view;
            color.imageLayout = VK_IMAGE_LAYOUT_COLOR_ATTACHMENT_OPTIMAL;
            // Unmasked: every pixel is written. Masked: the rest is the history, loaded.
            color.loadOp = keep ? VK_ATTACHMENT_LOAD_OP_LOAD : VK_ATTACHMENT_LOAD_OP_DONT_CARE;
            color.storeOp = VK_ATTACHMENT_STORE_OP_STORE;
            VkRenderingInfo ri{VK_STRUCTURE_TYPE_RENDERING_INFO};
            ri.renderArea = {{0, 0}, {extent.x, extent.y}};
            ri.layerCount = 1;
            ri.colorAttachmentCount = 1;
            ri.pColorAttachments = &color;
            VkRenderingAttachmentInfo stencil{};
            if (masked) attachMaskStencil(ri, stencil, pc.image(d.mask).view, stencilFormat_);
            fn.vkCmdBeginRendering(cmd, &ri);
            setViewport(*frame.ctx, cmd, extent.x, extent.y);
            fn.vkCmdBindPipeline(cmd, VK_PIPELINE_BIND_POINT_GRAPHICS, pipeline.handle());
            // With differential re-marching this draw marches the pixels whose ray may have changed.
            PassFrame whole = frame;
            if (split) whole.maskAlso = kFootprintBit;
            if (masked) setStencilLightTest(whole, cmd);
            VkSampler nearest = frame.samplers->nearestClamp.handle();
            // Without volumes the shader never reads the volume bindings; the distance image keeps them valid.
            VkImageView boundsView = volumes ? pc.image(d.bounds).view : pc.image(d.distance).view;
            VkImageView countView = volumes ? pc.image(d.count).view : pc.image(d.distance).view;
            VkImageView pyramidView = pyramid ? pc.image(d.pyramid).view : pc.image(d.distance).view;
            vk::DescriptorWriter()
                .uniform(gpu::kBindingFrame, frame.uniforms, frame.uniformOffset, sizeof(gpu::FrameUniforms))
                .sampled(gpu::kBindingShadowMap, pc.image(d.shadowMap).view, frame.shadowSampler())
                .sampled(gpu::kBindingSceneDepth, pc.image(d.distance).view, nearest)
                .sampled(gpu::kBindingVolumeBounds, boundsView, nearest)
                .sampled(gpu::kBindingVolumeCount, countView, nearest)
                .sampled(gpu::kBindingPyramid, pyramidView, nearest)
                .push(*frame.ctx, cmd, pipeline);
            // Two methods: full marching, or hybrid (also what the temporal method marches).
            gpu::ScatterPush push{};
            push.method = in.method == frame::ScatterMethod::Full ? gpu::kScatterFull : gpu::kScatterBounded;
            push.steps = in.steps;
            push.hasVolumes = volumes ? 1u : 0u;
            push.cameraVolumeCount = in.cameraVolumeCount;
            push.pixelScale = in.pixelScale;
            fn.vkCmdPushConstants(cmd, pipeline.layout(), VK_SHADER_STAGE_FRAGMENT_BIT, 0, sizeof(push), &push);
            if (masked && in.coverage) in.coverage->begin(cmd);
            drawPerFootprintRect(whole, cmd, [&] { fn.vkCmdDraw(cmd, 3, 1, 0, 0); });
            if (masked && in.coverage) in.coverage->end(cmd);
            fn.vkCmdEndRendering(cmd);
        });
    return delta ? addDelta(graph, frame, in, data.scatter, *deltaPipeline) : data.scatter;
}

graph::ImageHandle ScatterPass::addDelta(graph::FrameGraph& graph, const PassFrame& frame, const ScatterInputs& in,
                                         graph::ImageHandle target, const vk::Pipeline& deltaPipeline) const {
    struct Data {
        graph::ImageHandle shadowMap, previous, distance, mask, scatter;
    };
    const glm::uvec2 extent = lowresExtent(frame.width, frame.height, in.pixelScale);
    const auto& data = graph.addPass<Data>(
        frame.passName(in.deltaName),
        [&](graph::PassBuilder& b, Data& d) {
            b.stage(stageId(FrameStage::March));
            d.shadowMap = b.read(in.shadowMap, graph::Access::FragmentSampled);
            d.previous = b.read(in.previousShadowMap, graph::Access::FragmentSampled);
            d.distance = b.read(in.distance, graph::Access::FragmentSampled);
            d.mask = b.read(in.mask, graph::Access::DepthStencilRead);
            d.scatter = b.write(target, graph::Access::ColorReadWrite);  // added to the kept values
        },
        [this, frame, in, extent, delta = &deltaPipeline](graph::PassContext& pc, const Data& d) {
            const vk::Pipeline& variant = *delta;
            const auto& fn = frame.ctx->fn();
            VkCommandBuffer cmd = pc.cmd();
            VkRenderingAttachmentInfo color, stencil;
            PassFrame area = frame;  // the marched grid: the reduced one at a march scale above 1
            area.width = extent.x;
            area.height = extent.y;
            const VkRenderingInfo ri =
                maskedRendering(area, color, pc.image(d.scatter).view, stencil, pc.image(d.mask).view, stencilFormat_);
            fn.vkCmdBeginRendering(cmd, &ri);
            setViewport(*frame.ctx, cmd, extent.x, extent.y);
            fn.vkCmdBindPipeline(cmd, VK_PIPELINE_BIND_POINT_GRAPHICS, variant.handle());
            PassFrame kept = frame;  // the light's masked pixels outside the footprints
            kept.maskClear = kFootprintBit;
            setStencilLightTest(kept, cmd);
            vk::DescriptorWriter()
                .uniform(gpu::kBindingFrame, frame.uniforms, frame.uniformOffset, sizeof(gpu::FrameUniforms))
                .sampled(gpu::kBindingShadowMap, pc.image(d.shadowMap).view, frame.shadowSampler())
                .sampled(gpu::kBindingSceneDepth, pc.image(d.distance).view, frame.samplers->nearestClamp.handle())
                .sampled(gpu::kBindingPreviousShadowMap, pc.image(d.previous).view, frame.shadowSampler())
                .push(*frame.ctx, cmd, variant);
            gpu::ScatterPush push{};
            push.method = gpu::kScatterBounded;
            push.steps = in.steps;
            push.cameraVolumeCount = in.cameraVolumeCount;
            push.pixelScale = in.pixelScale;
            in.region.write(push);
            fn.vkCmdPushConstants(cmd, variant.layout(), VK_SHADER_STAGE_FRAGMENT_BIT, 0, sizeof(push), &push);
            // The mask's coverage counts these pixels too: they are the mask's as much as the ones marched whole.
            if (in.coverage) in.coverage->begin(cmd);
            fn.vkCmdDraw(cmd, 3, 1, 0, 0);
            if (in.coverage) in.coverage->end(cmd);
            fn.vkCmdEndRendering(cmd);
        });
    return data.scatter;
}

}  // namespace tavs::passes
