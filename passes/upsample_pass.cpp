#include "passes/upsample_pass.h"

#include "shaders/embedded.h"

namespace tavs::passes {

UpsamplePass::UpsamplePass(const vk::Context& ctx) {
    vk::ComputePipelineDesc d;
    d.name = "upsample";
    d.comp = shaders::upsample_comp();
    d.bindings = {
        {gpu::kBindingSceneDepth, VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER, VK_SHADER_STAGE_COMPUTE_BIT},
        {gpu::kBindingLowresScatter, VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER, VK_SHADER_STAGE_COMPUTE_BIT},
        {gpu::kBindingUpsampleRefineCells, VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER, VK_SHADER_STAGE_COMPUTE_BIT},
        {gpu::kBindingRefinedScatter, VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER, VK_SHADER_STAGE_COMPUTE_BIT},
        {gpu::kBindingOutput, VK_DESCRIPTOR_TYPE_STORAGE_IMAGE, VK_SHADER_STAGE_COMPUTE_BIT}};
    d.pushConstantSize = sizeof(gpu::LowresPush);
    pipeline_ = vk::Pipeline(ctx, d);
}

graph::ImageHandle UpsamplePass::add(graph::FrameGraph& graph, const PassFrame& frame, graph::ImageHandle lowres,
                                     graph::ImageHandle distance, graph::ImageHandle cells, graph::ImageHandle refined,
                                     uint32_t scale, const frame::RefineRule& rule, graph::ImageHandle target) const {
    struct Data {
        graph::ImageHandle lowres, distance, cells, refined, scatter;
    };
    const auto& data = graph.addPass<Data>(
        frame.passName("upsample"),
        [&](graph::PassBuilder& b, Data& d) {
            b.stage(stageId(FrameStage::March));
            d.lowres = b.read(lowres, graph::Access::ComputeSampled);
            d.distance = b.read(distance, graph::Access::ComputeSampled);
            d.cells = b.read(cells, graph::Access::ComputeSampled);
            d.refined = b.read(refined, graph::Access::ComputeSampled);
            graph::ImageHandle out =
                target.valid() ? target
                               : b.createImage(frame.passName("scatter"), {kHdrFormat, frame.width, frame.height});
            d.scatter = b.write(out, graph::Access::ComputeStorageWrite);
        },
        [this, frame, scale, rule](graph::PassContext& pc, const Data& d) {
            const auto& fn = frame.ctx->fn();
            VkCommandBuffer cmd = pc.cmd();
            fn.vkCmdBindPipeline(cmd, VK_PIPELINE_BIND_POINT_COMPUTE, pipeline_.handle());
            VkSampler nearest = frame.samplers->nearestClamp.handle();
            vk::DescriptorWriter()
                .sampled(gpu::kBindingSceneDepth, pc.image(d.distance).view, nearest)
                .sampled(gpu::kBindingLowresScatter, pc.image(d.lowres).view, nearest)
                .sampled(gpu::kBindingUpsampleRefineCells, pc.image(d.cells).view, nearest)
                .sampled(gpu::kBindingRefinedScatter, pc.image(d.refined).view, nearest)
                .storageImage(gpu::kBindingOutput, pc.image(d.scatter).view)
                .push(*frame.ctx, cmd, pipeline_);
            const gpu::LowresPush push = lowresPush(frame, scale, rule);
            fn.vkCmdPushConstants(cmd, pipeline_.layout(), VK_SHADER_STAGE_COMPUTE_BIT, 0, sizeof(push), &push);
            fn.vkCmdDispatch(cmd, (frame.width + 7) / 8, (frame.height + 7) / 8, 1);
        });
    return data.scatter;
}

}  // namespace tavs::passes
