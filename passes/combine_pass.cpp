#include "passes/combine_pass.h"

#include "shaders/embedded.h"

namespace tavs::passes {

CombinePass::CombinePass(const vk::Context& ctx) {
    vk::ComputePipelineDesc d;
    d.name = "combine";
    d.comp = shaders::combine_comp();
    d.bindings = {{gpu::kBindingSurfaceImage, VK_DESCRIPTOR_TYPE_STORAGE_IMAGE, VK_SHADER_STAGE_COMPUTE_BIT},
                  {gpu::kBindingScatterImage, VK_DESCRIPTOR_TYPE_STORAGE_IMAGE, VK_SHADER_STAGE_COMPUTE_BIT},
                  {gpu::kBindingOutput, VK_DESCRIPTOR_TYPE_STORAGE_IMAGE, VK_SHADER_STAGE_COMPUTE_BIT}};
    d.pushConstantSize = sizeof(glm::uvec4);
    pipeline_ = vk::Pipeline(ctx, d);
}

graph::ImageHandle CombinePass::add(graph::FrameGraph& graph, const PassFrame& frame, graph::ImageHandle surface,
                                    graph::ImageHandle scatter) const {
    struct Data {
        graph::ImageHandle surface, scatter, beauty;
    };
    const auto& data = graph.addPass<Data>(
        "combine",
        [&](graph::PassBuilder& b, Data& d) {
            b.stage(stageId(FrameStage::Combine));
            d.surface = b.read(surface, graph::Access::ComputeStorageRead);
            if (scatter.valid()) d.scatter = b.read(scatter, graph::Access::ComputeStorageRead);
            d.beauty = b.write(b.createImage("beauty", {kHdrFormat, frame.width, frame.height}),
                               graph::Access::ComputeStorageWrite);
        },
        [this, frame](graph::PassContext& pc, const Data& d) {
            const auto& fn = frame.ctx->fn();
            VkCommandBuffer cmd = pc.cmd();
            fn.vkCmdBindPipeline(cmd, VK_PIPELINE_BIND_POINT_COMPUTE, pipeline_.handle());
            const bool hasScatter = d.scatter.valid();
            vk::DescriptorWriter()
                .storageImage(gpu::kBindingSurfaceImage, pc.image(d.surface).view)
                .storageImage(gpu::kBindingScatterImage, pc.image(hasScatter ? d.scatter : d.surface).view)
                .storageImage(gpu::kBindingOutput, pc.image(d.beauty).view)
                .push(*frame.ctx, cmd, pipeline_);
            glm::uvec4 params(frame.width, frame.height, hasScatter ? 1u : 0u, 0u);
            fn.vkCmdPushConstants(cmd, pipeline_.layout(), VK_SHADER_STAGE_COMPUTE_BIT, 0, sizeof(params), &params);
            fn.vkCmdDispatch(cmd, (frame.width + 7) / 8, (frame.height + 7) / 8, 1);
        });
    return data.beauty;
}

}  // namespace tavs::passes
