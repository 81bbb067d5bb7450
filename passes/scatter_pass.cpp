#include "passes/scatter_pass.h"

#include "shaders/embedded.h"

namespace tavs::passes {

ScatterPass::ScatterPass(const vk::Context& ctx) {
    vk::GraphicsPipelineDesc d;
    d.name = "scatter";
    d.vert = shaders::fullscreen_vert();
    d.frag = shaders::scatter_frag();
    d.colorFormats = {kHdrFormat};
    d.bindings = {{gpu::kBindingFrame, VK_DESCRIPTOR_TYPE_UNIFORM_BUFFER, VK_SHADER_STAGE_FRAGMENT_BIT},
                  {gpu::kBindingShadowMap, VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER, VK_SHADER_STAGE_FRAGMENT_BIT},
                  {gpu::kBindingSceneDepth, VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER, VK_SHADER_STAGE_FRAGMENT_BIT},
                  {gpu::kBindingInputA, VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER, VK_SHADER_STAGE_FRAGMENT_BIT},
                  {gpu::kBindingInputB, VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER, VK_SHADER_STAGE_FRAGMENT_BIT}};
    d.pushConstantSize = sizeof(glm::uvec4);
    d.pushConstantStages = VK_SHADER_STAGE_FRAGMENT_BIT;
    pipeline_ = vk::Pipeline(ctx, d);
}

graph::ImageHandle ScatterPass::add(graph::FrameGraph& graph, const PassFrame& frame, const ScatterInputs& in) const {
    struct Data {
        graph::ImageHandle shadowMap, distance, bounds, count, scatter;
    };
    const bool volumes = in.method == ScatterMethod::Hybrid && in.volumes.bounds.valid();
    const char* name = in.method == ScatterMethod::Full ? "scatter_full" : "scatter_hybrid";
    const auto& data = graph.addPass<Data>(
        name,
        [&](graph::PassBuilder& b, Data& d) {
            d.shadowMap = b.read(in.shadowMap, graph::Access::FragmentSampled);
            d.distance = b.read(in.distance, graph::Access::FragmentSampled);
            if (volumes) {
                d.bounds = b.read(in.volumes.bounds, graph::Access::FragmentSampled);
                d.count = b.read(in.volumes.count, graph::Access::FragmentSampled);
            }
            d.scatter = b.write(b.createImage("scatter", {kHdrFormat, frame.width, frame.height}), graph::Access::ColorWrite);
        },
        [this, frame, in, volumes](graph::PassContext& pc, const Data& d) {
            const auto& fn = frame.ctx->fn();
            VkCommandBuffer cmd = pc.cmd();
            VkRenderingAttachmentInfo color{VK_STRUCTURE_TYPE_RENDERING_ATTACHMENT_INFO};
            color.imageView = pc.image(d.scatter).view;
            color.imageLayout = VK_IMAGE_LAYOUT_COLOR_ATTACHMENT_OPTIMAL;
            color.loadOp = VK_ATTACHMENT_LOAD_OP_DONT_CARE;  // every pixel is written
            color.storeOp = VK_ATTACHMENT_STORE_OP_STORE;
            VkRenderingInfo ri{VK_STRUCTURE_TYPE_RENDERING_INFO};
            ri.renderArea = {{0, 0}, {frame.width, frame.height}};
            ri.layerCount = 1;
            ri.colorAttachmentCount = 1;
            ri.pColorAttachments = &color;
            fn.vkCmdBeginRendering(cmd, &ri);
            setViewport(*frame.ctx, cmd, frame.width, frame.height);
            fn.vkCmdBindPipeline(cmd, VK_PIPELINE_BIND_POINT_GRAPHICS, pipeline_.handle());
            VkSampler nearest = frame.samplers->nearestClamp.handle();
            // Without volumes the shader never reads bindings A/B; the distance image keeps them valid.
            VkImageView boundsView = volumes ? pc.image(d.bounds).view : pc.image(d.distance).view;
            VkImageView countView = volumes ? pc.image(d.count).view : pc.image(d.distance).view;
            vk::DescriptorWriter()
                .uniform(gpu::kBindingFrame, frame.uniforms, 0, sizeof(gpu::FrameUniforms))
                .sampled(gpu::kBindingShadowMap, pc.image(d.shadowMap).view, frame.samplers->shadowCompare.handle())
                .sampled(gpu::kBindingSceneDepth, pc.image(d.distance).view, nearest)
                .sampled(gpu::kBindingInputA, boundsView, nearest)
                .sampled(gpu::kBindingInputB, countView, nearest)
                .push(*frame.ctx, cmd, pipeline_);
            glm::uvec4 params(uint32_t(in.method), in.steps, volumes ? 1u : 0u, in.cameraVolumeCount);
            fn.vkCmdPushConstants(cmd, pipeline_.layout(), VK_SHADER_STAGE_FRAGMENT_BIT, 0, sizeof(params), &params);
            fn.vkCmdDraw(cmd, 3, 1, 0, 0);
            fn.vkCmdEndRendering(cmd);
        });
    return data.scatter;
}

}  // namespace tavs::passes
