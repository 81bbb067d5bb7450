#include "passes/depth_to_distance_pass.h"

#include "shaders/embedded.h"

namespace tavs::passes {

DepthToDistancePass::DepthToDistancePass(const vk::Context& ctx) {
    vk::ComputePipelineDesc d;
    d.name = "depth_to_distance";
    d.comp = shaders::depth_to_distance_comp();
    d.bindings = {{gpu::kBindingFrame, VK_DESCRIPTOR_TYPE_UNIFORM_BUFFER, VK_SHADER_STAGE_COMPUTE_BIT},
                  {gpu::kBindingSceneDepth, VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER, VK_SHADER_STAGE_COMPUTE_BIT},
                  {gpu::kBindingOutput, VK_DESCRIPTOR_TYPE_STORAGE_IMAGE, VK_SHADER_STAGE_COMPUTE_BIT}};
    d.pushConstantSize = sizeof(glm::vec4);
    pipeline_ = vk::Pipeline(ctx, d);
}

graph::ImageHandle DepthToDistancePass::add(graph::FrameGraph& graph, const PassFrame& frame,
                                            graph::ImageHandle hostDepth, float clearDepth) const {
    struct Data {
        graph::ImageHandle depth, distance;
    };
    const auto& data = graph.addPass<Data>(
        "depth_to_distance",
        [&](graph::PassBuilder& b, Data& d) {
            b.stage(stageId(FrameStage::Surface));
            d.depth = b.read(hostDepth, graph::Access::ComputeSampled);
            d.distance = b.write(b.createImage("distance", {kDistanceFormat, frame.width, frame.height}),
                                 graph::Access::ComputeStorageWrite);
        },
        [this, frame, clearDepth](graph::PassContext& pc, const Data& d) {
            const auto& fn = frame.ctx->fn();
            VkCommandBuffer cmd = pc.cmd();
            fn.vkCmdBindPipeline(cmd, VK_PIPELINE_BIND_POINT_COMPUTE, pipeline_.handle());
            const auto& depth = pc.image(d.depth);
            vk::DescriptorWriter()
                .uniform(gpu::kBindingFrame, frame.uniforms, frame.uniformOffset, sizeof(gpu::FrameUniforms))
                .sampled(gpu::kBindingSceneDepth, aspectView(depth, VK_IMAGE_ASPECT_DEPTH_BIT),
                         frame.samplers->nearestClamp.handle())
                .storageImage(gpu::kBindingOutput, pc.image(d.distance).view)
                .push(*frame.ctx, cmd, pipeline_);
            glm::vec4 params(clearDepth, 0.0f, 0.0f, 0.0f);
            fn.vkCmdPushConstants(cmd, pipeline_.layout(), VK_SHADER_STAGE_COMPUTE_BIT, 0, sizeof(params), &params);
            fn.vkCmdDispatch(cmd, (frame.width + 7) / 8, (frame.height + 7) / 8, 1);
        });
    return data.distance;
}

}  // namespace tavs::passes
