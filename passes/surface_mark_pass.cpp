#include "passes/surface_mark_pass.h"

#include "shaders/embedded.h"

namespace tavs::passes {

SurfaceMarkPass::SurfaceMarkPass(const vk::Context& ctx, VkFormat stencilFormat) : stencilFormat_(stencilFormat) {
    vk::GraphicsPipelineDesc d = fullscreenMarkingPipeline("surface_mark", shaders::surface_mark_frag(),
                                                           {gpu::kBindingSceneDepth}, stencilFormat);
    d.bindings.push_back({gpu::kBindingFrame, VK_DESCRIPTOR_TYPE_UNIFORM_BUFFER, VK_SHADER_STAGE_FRAGMENT_BIT});
    d.pushConstantSize = sizeof(gpu::SurfaceMarkPush);
    // Some light's bit set (the reference has none of them), then kSurfaceBit written.
    d.stencilFront.compareOp = d.stencilBack.compareOp = VK_COMPARE_OP_NOT_EQUAL;
    pipeline_ = vk::Pipeline(ctx, d);
}

graph::ImageHandle SurfaceMarkPass::add(graph::FrameGraph& graph, const PassFrame& frame, graph::ImageHandle stencil,
                                        graph::ImageHandle keptDistance,
                                        const std::optional<ShadowChangeRegion>& region, uint32_t lightBits,
                                        std::optional<VkRect2D> bounds) const {
    struct Data {
        graph::ImageHandle stencil, distance;
    };
    const auto& data = graph.addPass<Data>(
        frame.passName("surface_mark"),
        [&](graph::PassBuilder& b, Data& d) {
            b.stage(stageId(FrameStage::Mask));
            d.distance = b.read(keptDistance, graph::Access::FragmentSampled);
            d.stencil = b.write(stencil, graph::Access::DepthStencilReadWrite);
        },
        [this, frame, region, lightBits, bounds](graph::PassContext& pc, const Data& d) {
            const auto& fn = frame.ctx->fn();
            VkCommandBuffer cmd = pc.cmd();
            VkRenderingAttachmentInfo att[2];
            beginMaskMarking(frame, cmd, pc.image(d.stencil).view, stencilFormat_, true, true, att);
            if (bounds) fn.vkCmdSetScissor(cmd, 0, 1, &*bounds);
            fn.vkCmdBindPipeline(cmd, VK_PIPELINE_BIND_POINT_GRAPHICS, pipeline_.handle());
            fn.vkCmdSetStencilCompareMask(cmd, VK_STENCIL_FACE_FRONT_AND_BACK, lightBits);
            fn.vkCmdSetStencilWriteMask(cmd, VK_STENCIL_FACE_FRONT_AND_BACK, kSurfaceBit);
            fn.vkCmdSetStencilReference(cmd, VK_STENCIL_FACE_FRONT_AND_BACK, kSurfaceBit);
            vk::DescriptorWriter()
                .uniform(gpu::kBindingFrame, frame.uniforms, frame.uniformOffset, sizeof(gpu::FrameUniforms))
                .sampled(gpu::kBindingSceneDepth, pc.image(d.distance).view, frame.samplers->nearestClamp.handle())
                .push(*frame.ctx, cmd, pipeline_);
            gpu::SurfaceMarkPush push{};
            push.bounded = region ? 1u : 0u;
            if (region) {
                push.changeX0 = region->ndc.x;
                push.changeY0 = region->ndc.y;
                push.changeX1 = region->ndc.z;
                push.changeY1 = region->ndc.w;
                push.changeNearZ = region->nearZ;
            }
            fn.vkCmdPushConstants(cmd, pipeline_.layout(), VK_SHADER_STAGE_FRAGMENT_BIT, 0, sizeof(push), &push);
            fn.vkCmdDraw(cmd, 3, 1, 0, 0);
            fn.vkCmdEndRendering(cmd);
        });
    return data.stencil;
}

}  // namespace tavs::passes
