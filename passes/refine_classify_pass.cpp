#include "passes/refine_classify_pass.h"

#include "shaders/embedded.h"

namespace tavs::passes {
namespace {

// The mean of the reduced grid's samples, a 1 x 1 image (shaders/lowres_mean.comp).
graph::ImageHandle addMeanPass(graph::FrameGraph& graph, const PassFrame& frame, const vk::Pipeline& pipeline,
                               graph::ImageHandle lowres) {
    struct Data {
        graph::ImageHandle lowres, mean;
    };
    const auto& data = graph.addPass<Data>(
        frame.passName("lowres_mean"),
        [&](graph::PassBuilder& b, Data& d) {
            b.stage(stageId(FrameStage::March));
            d.lowres = b.read(lowres, graph::Access::ComputeSampled);
            d.mean = b.write(b.createImage(frame.passName("lowres_mean"), {kHdrFormat, 1, 1}),
                             graph::Access::ComputeStorageWrite);
        },
        [frame, &pipeline](graph::PassContext& pc, const Data& d) {
            const auto& fn = frame.ctx->fn();
            VkCommandBuffer cmd = pc.cmd();
            fn.vkCmdBindPipeline(cmd, VK_PIPELINE_BIND_POINT_COMPUTE, pipeline.handle());
            vk::DescriptorWriter()
                .sampled(gpu::kBindingLowresScatter, pc.image(d.lowres).view, frame.samplers->nearestClamp.handle())
                .storageImage(gpu::kBindingOutput, pc.image(d.mean).view)
                .push(*frame.ctx, cmd, pipeline);
            fn.vkCmdDispatch(cmd, 1, 1, 1);
        });
    return data.mean;
}

}  // namespace

RefineClassifyPass::RefineClassifyPass(const vk::Context& ctx, VkFormat stencilFormat) : stencilFormat_(stencilFormat) {
    vk::GraphicsPipelineDesc d;
    d.name = "refine_classify";
    d.vert = shaders::fullscreen_vert();
    d.frag = shaders::refine_classify_frag();
    d.bindings = {
        {gpu::kBindingSceneDepth, VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER, VK_SHADER_STAGE_FRAGMENT_BIT},
        {gpu::kBindingLowresScatter, VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER, VK_SHADER_STAGE_FRAGMENT_BIT},
        {gpu::kBindingDistanceMinMax, VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER, VK_SHADER_STAGE_FRAGMENT_BIT},
        {gpu::kBindingLowresMean, VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER, VK_SHADER_STAGE_FRAGMENT_BIT}};
    d.pushConstantSize = sizeof(gpu::LowresPush);
    d.pushConstantStages = VK_SHADER_STAGE_FRAGMENT_BIT;
    d.stencilTest = true;
    d.stencilFront = d.stencilBack = stencilMarkLight();
    d.dynamicStencilMasks = true;
    d.stencilFormat = stencilFormat;
    if (graph::aspectOf(stencilFormat) & VK_IMAGE_ASPECT_DEPTH_BIT) d.depthFormat = stencilFormat;
    pipeline_ = vk::Pipeline(ctx, d);
    vk::ComputePipelineDesc m;
    m.name = "lowres_mean";
    m.comp = shaders::lowres_mean_comp();
    m.bindings = {{gpu::kBindingLowresScatter, VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER, VK_SHADER_STAGE_COMPUTE_BIT},
                  {gpu::kBindingOutput, VK_DESCRIPTOR_TYPE_STORAGE_IMAGE, VK_SHADER_STAGE_COMPUTE_BIT}};
    meanPipeline_ = vk::Pipeline(ctx, m);
}

graph::ImageHandle RefineClassifyPass::add(graph::FrameGraph& graph, const PassFrame& frame,
                                           const RefineClassifyInputs& in) const {
    struct Data {
        graph::ImageHandle lowres, distance, minmax, mean, stencil;
    };
    const bool accumulate = in.accumulate.valid();
    const graph::ImageHandle mean = addMeanPass(graph, frame, meanPipeline_, in.lowres);
    const auto& data = graph.addPass<Data>(
        frame.passName("refine_classify"),
        [&](graph::PassBuilder& b, Data& d) {
            b.stage(stageId(FrameStage::March));
            d.lowres = b.read(in.lowres, graph::Access::FragmentSampled);
            d.distance = b.read(in.distance, graph::Access::FragmentSampled);
            d.minmax = b.read(in.minmax, graph::Access::FragmentSampled);
            d.mean = b.read(mean, graph::Access::FragmentSampled);
            graph::ImageHandle stencil =
                accumulate ? in.accumulate : b.createImage("refine_mask", {stencilFormat_, frame.width, frame.height});
            d.stencil =
                b.write(stencil, accumulate ? graph::Access::DepthStencilReadWrite : graph::Access::DepthStencilWrite);
        },
        [this, frame, in, accumulate](graph::PassContext& pc, const Data& d) {
            const auto& fn = frame.ctx->fn();
            VkCommandBuffer cmd = pc.cmd();
            VkRenderingAttachmentInfo att[2];
            beginMaskMarking(frame, cmd, pc.image(d.stencil).view, stencilFormat_, accumulate, accumulate, att);
            fn.vkCmdBindPipeline(cmd, VK_PIPELINE_BIND_POINT_GRAPHICS, pipeline_.handle());
            VkSampler nearest = frame.samplers->nearestClamp.handle();
            vk::DescriptorWriter()
                .sampled(gpu::kBindingSceneDepth, pc.image(d.distance).view, nearest)
                .sampled(gpu::kBindingLowresScatter, pc.image(d.lowres).view, nearest)
                .sampled(gpu::kBindingDistanceMinMax, pc.image(d.minmax).view, nearest)
                .sampled(gpu::kBindingLowresMean, pc.image(d.mean).view, nearest)
                .push(*frame.ctx, cmd, pipeline_);
            const gpu::LowresPush push = lowresPush(frame, in.scale, in.rule);
            fn.vkCmdPushConstants(cmd, pipeline_.layout(), VK_SHADER_STAGE_FRAGMENT_BIT, 0, sizeof(push), &push);
            fn.vkCmdDraw(cmd, 3, 1, 0, 0);
            fn.vkCmdEndRendering(cmd);
        });
    return data.stencil;
}

}  // namespace tavs::passes
