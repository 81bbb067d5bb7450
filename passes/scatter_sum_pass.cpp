#include "passes/scatter_sum_pass.h"

#include "core/error.h"
#include "shaders/embedded.h"

namespace tavs::passes {

namespace {

// The light images' bindings: those past the count are never read; the first image keeps them valid.
void bindLights(vk::DescriptorWriter& w, graph::PassContext& pc, const std::vector<graph::ImageHandle>& lights) {
    for (uint32_t i = 0; i < gpu::kMaxLights; ++i)
        w.storageImage(gpu::kBindingLightScatter + i, pc.image(i < lights.size() ? lights[i] : lights[0]).view);
}

}  // namespace

ScatterSumPass::ScatterSumPass(const vk::Context& ctx, VkFormat maskFormat) : maskFormat_(maskFormat) {
    vk::ComputePipelineDesc d;
    d.name = "scatter_sum";
    d.comp = shaders::scatter_sum_comp();
    for (uint32_t i = 0; i < gpu::kMaxLights; ++i)
        d.bindings.push_back(
            {gpu::kBindingLightScatter + i, VK_DESCRIPTOR_TYPE_STORAGE_IMAGE, VK_SHADER_STAGE_COMPUTE_BIT});
    d.bindings.push_back({gpu::kBindingOutput, VK_DESCRIPTOR_TYPE_STORAGE_IMAGE, VK_SHADER_STAGE_COMPUTE_BIT});
    d.pushConstantSize = sizeof(glm::uvec4);
    pipeline_ = vk::Pipeline(ctx, d);
    if (maskFormat == VK_FORMAT_UNDEFINED) return;
    // Masked: the same sum in a fragment shader behind the stencil test (any light's bit).
    vk::GraphicsPipelineDesc m =
        maskedFullscreenDesc("scatter_sum_masked", shaders::scatter_sum_masked_frag(), maskFormat);
    for (uint32_t i = 0; i < gpu::kMaxLights; ++i)
        m.bindings.push_back(
            {gpu::kBindingLightScatter + i, VK_DESCRIPTOR_TYPE_STORAGE_IMAGE, VK_SHADER_STAGE_FRAGMENT_BIT});
    m.pushConstantSize = sizeof(glm::uvec4);
    m.pushConstantStages = VK_SHADER_STAGE_FRAGMENT_BIT;
    maskedPipeline_ = vk::Pipeline(ctx, m);
}

graph::ImageHandle ScatterSumPass::add(graph::FrameGraph& graph, const PassFrame& frame,
                                       const std::vector<graph::ImageHandle>& lights, graph::ImageHandle target,
                                       graph::ImageHandle mask) const {
    if (lights.empty() || lights.size() > gpu::kMaxLights)
        throw Error(ErrorKind::Runtime, "scatter sum: expected 1.." + std::to_string(gpu::kMaxLights) + " images");
    if (mask.valid()) return addMasked(graph, frame, lights, target, mask);
    struct Data {
        std::vector<graph::ImageHandle> lights;
        graph::ImageHandle sum;
    };
    const auto& data = graph.addPass<Data>(
        "scatter_sum",
        [&](graph::PassBuilder& b, Data& d) {
            b.stage(stageId(FrameStage::March));
            for (graph::ImageHandle h : lights) d.lights.push_back(b.read(h, graph::Access::ComputeStorageRead));
            d.sum = b.write(target.valid() ? target : b.createImage("scatter", {kHdrFormat, frame.width, frame.height}),
                            graph::Access::ComputeStorageWrite);
        },
        [this, frame](graph::PassContext& pc, const Data& d) {
            const auto& fn = frame.ctx->fn();
            VkCommandBuffer cmd = pc.cmd();
            fn.vkCmdBindPipeline(cmd, VK_PIPELINE_BIND_POINT_COMPUTE, pipeline_.handle());
            vk::DescriptorWriter w;
            bindLights(w, pc, d.lights);
            w.storageImage(gpu::kBindingOutput, pc.image(d.sum).view);
            w.push(*frame.ctx, cmd, pipeline_);
            glm::uvec4 params(uint32_t(d.lights.size()), frame.width, frame.height, 0u);
            fn.vkCmdPushConstants(cmd, pipeline_.layout(), VK_SHADER_STAGE_COMPUTE_BIT, 0, sizeof(params), &params);
            fn.vkCmdDispatch(cmd, (frame.width + 7) / 8, (frame.height + 7) / 8, 1);
        });
    return data.sum;
}

graph::ImageHandle ScatterSumPass::addMasked(graph::FrameGraph& graph, const PassFrame& frame,
                                             const std::vector<graph::ImageHandle>& lights, graph::ImageHandle target,
                                             graph::ImageHandle mask) const {
    if (!canMask() || !target.valid())
        throw Error(ErrorKind::Runtime, "scatter sum: a masked sum needs the masked pipeline and a kept target");
    struct Data {
        std::vector<graph::ImageHandle> lights;
        graph::ImageHandle mask, sum;
    };
    const auto& data = graph.addPass<Data>(
        "scatter_sum_masked",
        [&](graph::PassBuilder& b, Data& d) {
            b.stage(stageId(FrameStage::March));
            for (graph::ImageHandle h : lights) d.lights.push_back(b.read(h, graph::Access::FragmentStorageRead));
            d.mask = b.read(mask, graph::Access::DepthStencilRead);
            d.sum = b.write(target, graph::Access::ColorReadWrite);  // unmasked pixels keep their sum
        },
        [this, frame](graph::PassContext& pc, const Data& d) {
            const auto& fn = frame.ctx->fn();
            VkCommandBuffer cmd = pc.cmd();
            VkRenderingAttachmentInfo color, stencil;
            const VkRenderingInfo ri =
                maskedRendering(frame, color, pc.image(d.sum).view, stencil, pc.image(d.mask).view, maskFormat_);
            fn.vkCmdBeginRendering(cmd, &ri);
            setViewport(*frame.ctx, cmd, frame.width, frame.height);
            fn.vkCmdBindPipeline(cmd, VK_PIPELINE_BIND_POINT_GRAPHICS, maskedPipeline_.handle());
            vk::DescriptorWriter w;
            bindLights(w, pc, d.lights);
            w.push(*frame.ctx, cmd, maskedPipeline_);
            glm::uvec4 params(uint32_t(d.lights.size()), 0u, 0u, 0u);
            fn.vkCmdPushConstants(cmd, maskedPipeline_.layout(), VK_SHADER_STAGE_FRAGMENT_BIT, 0, sizeof(params),
                                  &params);
            fn.vkCmdDraw(cmd, 3, 1, 0, 0);
            fn.vkCmdEndRendering(cmd);
        });
    return data.sum;
}

}  // namespace tavs::passes
