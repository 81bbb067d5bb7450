#include "passes/combine_pass.h"

#include "shaders/embedded.h"

namespace tavs::passes {

CombinePass::CombinePass(const vk::Context& ctx, VkFormat maskFormat) : maskFormat_(maskFormat) {
    vk::ComputePipelineDesc d;
    d.name = "combine";
    d.comp = shaders::combine_comp();
    d.bindings = {{gpu::kBindingSurfaceImage, VK_DESCRIPTOR_TYPE_STORAGE_IMAGE, VK_SHADER_STAGE_COMPUTE_BIT},
                  {gpu::kBindingScatterImage, VK_DESCRIPTOR_TYPE_STORAGE_IMAGE, VK_SHADER_STAGE_COMPUTE_BIT},
                  {gpu::kBindingOutput, VK_DESCRIPTOR_TYPE_STORAGE_IMAGE, VK_SHADER_STAGE_COMPUTE_BIT}};
    d.pushConstantSize = sizeof(glm::uvec4);
    pipeline_ = vk::Pipeline(ctx, d);
    if (maskFormat == VK_FORMAT_UNDEFINED) return;
    // Masked: the same sum in a fragment shader behind the stencil test (any light's bit), rejected
    // pixels never run it and keep the beauty they had.
    vk::GraphicsPipelineDesc m = maskedFullscreenDesc("combine_masked", shaders::combine_masked_frag(), maskFormat);
    m.bindings = {{gpu::kBindingSurfaceImage, VK_DESCRIPTOR_TYPE_STORAGE_IMAGE, VK_SHADER_STAGE_FRAGMENT_BIT},
                  {gpu::kBindingScatterImage, VK_DESCRIPTOR_TYPE_STORAGE_IMAGE, VK_SHADER_STAGE_FRAGMENT_BIT}};
    maskedPipeline_ = vk::Pipeline(ctx, m);
}

graph::ImageHandle CombinePass::add(graph::FrameGraph& graph, const PassFrame& frame, graph::ImageHandle surface,
                                    graph::ImageHandle scatter, const CombineTarget& target) const {
    if (target.mask.valid()) return addMasked(graph, frame, surface, scatter, target);
    struct Data {
        graph::ImageHandle surface, scatter, beauty;
    };
    const auto& data = graph.addPass<Data>(
        "combine",
        [&](graph::PassBuilder& b, Data& d) {
            b.stage(stageId(FrameStage::Combine));
            d.surface = b.read(surface, graph::Access::ComputeStorageRead);
            if (scatter.valid()) d.scatter = b.read(scatter, graph::Access::ComputeStorageRead);
            d.beauty = b.write(target.beauty.valid() ? target.beauty
                                                     : b.createImage("beauty", {kHdrFormat, frame.width, frame.height}),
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

graph::ImageHandle CombinePass::addMasked(graph::FrameGraph& graph, const PassFrame& frame, graph::ImageHandle surface,
                                          graph::ImageHandle scatter, const CombineTarget& target) const {
    if (!canMask() || !scatter.valid() || !target.beauty.valid())
        throw Error(ErrorKind::Runtime,
                    "combine pass: a masked combine needs the masked pipeline, scatter and a kept "
                    "beauty image");
    struct Data {
        graph::ImageHandle surface, scatter, mask, beauty;
    };
    const auto& data = graph.addPass<Data>(
        "combine_masked",
        [&](graph::PassBuilder& b, Data& d) {
            b.stage(stageId(FrameStage::Combine));
            d.surface = b.read(surface, graph::Access::FragmentStorageRead);
            d.scatter = b.read(scatter, graph::Access::FragmentStorageRead);
            d.mask = b.read(target.mask, graph::Access::DepthStencilRead);
            // Unmasked pixels keep their beauty, so the earlier contents are read (kept) too.
            d.beauty = b.write(target.beauty, graph::Access::ColorReadWrite);
        },
        [this, frame](graph::PassContext& pc, const Data& d) {
            const auto& fn = frame.ctx->fn();
            VkCommandBuffer cmd = pc.cmd();
            VkRenderingAttachmentInfo color, stencil;
            const VkRenderingInfo ri =
                maskedRendering(frame, color, pc.image(d.beauty).view, stencil, pc.image(d.mask).view, maskFormat_);
            fn.vkCmdBeginRendering(cmd, &ri);
            setViewport(*frame.ctx, cmd, frame.width, frame.height);
            fn.vkCmdBindPipeline(cmd, VK_PIPELINE_BIND_POINT_GRAPHICS, maskedPipeline_.handle());
            vk::DescriptorWriter()
                .storageImage(gpu::kBindingSurfaceImage, pc.image(d.surface).view)
                .storageImage(gpu::kBindingScatterImage, pc.image(d.scatter).view)
                .push(*frame.ctx, cmd, maskedPipeline_);
            fn.vkCmdDraw(cmd, 3, 1, 0, 0);
            fn.vkCmdEndRendering(cmd);
        });
    return data.beauty;
}

}  // namespace tavs::passes
