#include "passes/scatter_sum_pass.h"

#include "core/error.h"
#include "shaders/embedded.h"

namespace tavs::passes {

ScatterSumPass::ScatterSumPass(const vk::Context& ctx) {
    vk::ComputePipelineDesc d;
    d.name = "scatter_sum";
    d.comp = shaders::scatter_sum_comp();
    for (uint32_t i = 0; i < gpu::kMaxLights; ++i)
        d.bindings.push_back(
            {gpu::kBindingLightScatter + i, VK_DESCRIPTOR_TYPE_STORAGE_IMAGE, VK_SHADER_STAGE_COMPUTE_BIT});
    d.bindings.push_back({gpu::kBindingOutput, VK_DESCRIPTOR_TYPE_STORAGE_IMAGE, VK_SHADER_STAGE_COMPUTE_BIT});
    d.pushConstantSize = sizeof(glm::uvec4);
    pipeline_ = vk::Pipeline(ctx, d);
}

graph::ImageHandle ScatterSumPass::add(graph::FrameGraph& graph, const PassFrame& frame,
                                       const std::vector<graph::ImageHandle>& lights, graph::ImageHandle target) const {
    if (lights.empty() || lights.size() > gpu::kMaxLights)
        throw Error(ErrorKind::Runtime, "scatter sum: expected 1.." + std::to_string(gpu::kMaxLights) + " images");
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
            // The bindings past the count are never read; the first image keeps them valid.
            for (uint32_t i = 0; i < gpu::kMaxLights; ++i)
                w.storageImage(gpu::kBindingLightScatter + i,
                               pc.image(i < d.lights.size() ? d.lights[i] : d.lights[0]).view);
            w.storageImage(gpu::kBindingOutput, pc.image(d.sum).view);
            w.push(*frame.ctx, cmd, pipeline_);
            glm::uvec4 params(uint32_t(d.lights.size()), frame.width, frame.height, 0u);
            fn.vkCmdPushConstants(cmd, pipeline_.layout(), VK_SHADER_STAGE_COMPUTE_BIT, 0, sizeof(params), &params);
            fn.vkCmdDispatch(cmd, (frame.width + 7) / 8, (frame.height + 7) / 8, 1);
        });
    return data.sum;
}

}  // namespace tavs::passes
