#include "passes/distance_minmax_pass.h"

#include "shaders/embedded.h"

namespace tavs::passes {

DistanceMinMaxPass::DistanceMinMaxPass(const vk::Context& ctx) {
    vk::ComputePipelineDesc d;
    d.name = "distance_minmax";
    d.comp = shaders::distance_minmax_comp();
    d.bindings = {{gpu::kBindingSceneDepth, VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER, VK_SHADER_STAGE_COMPUTE_BIT},
                  {gpu::kBindingOutput, VK_DESCRIPTOR_TYPE_STORAGE_IMAGE, VK_SHADER_STAGE_COMPUTE_BIT}};
    d.pushConstantSize = sizeof(gpu::LowresPush);
    pipeline_ = vk::Pipeline(ctx, d);
}

graph::ImageHandle DistanceMinMaxPass::add(graph::FrameGraph& graph, const PassFrame& frame,
                                           graph::ImageHandle distance, uint32_t scale) const {
    struct Data {
        graph::ImageHandle distance, minmax;
    };
    const glm::uvec2 low = lowresExtent(frame.width, frame.height, scale);
    const auto& data = graph.addPass<Data>(
        "distance_minmax",
        [&](graph::PassBuilder& b, Data& d) {
            b.stage(stageId(FrameStage::March));
            d.distance = b.read(distance, graph::Access::ComputeSampled);
            d.minmax = b.write(b.createImage("distance_minmax", {VK_FORMAT_R32G32_SFLOAT, low.x, low.y}),
                               graph::Access::ComputeStorageWrite);
        },
        [this, frame, scale, low](graph::PassContext& pc, const Data& d) {
            const auto& fn = frame.ctx->fn();
            VkCommandBuffer cmd = pc.cmd();
            fn.vkCmdBindPipeline(cmd, VK_PIPELINE_BIND_POINT_COMPUTE, pipeline_.handle());
            vk::DescriptorWriter()
                .sampled(gpu::kBindingSceneDepth, pc.image(d.distance).view, frame.samplers->nearestClamp.handle())
                .storageImage(gpu::kBindingOutput, pc.image(d.minmax).view)
                .push(*frame.ctx, cmd, pipeline_);
            const gpu::LowresPush push = lowresPush(frame, scale);
            fn.vkCmdPushConstants(cmd, pipeline_.layout(), VK_SHADER_STAGE_COMPUTE_BIT, 0, sizeof(push), &push);
            fn.vkCmdDispatch(cmd, (low.x + 7) / 8, (low.y + 7) / 8, 1);
        });
    return data.minmax;
}

}  // namespace tavs::passes
