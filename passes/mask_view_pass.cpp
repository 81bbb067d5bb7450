#include "passes/mask_view_pass.h"

#include "shaders/embedded.h"

namespace tavs::passes {

MaskViewPass::MaskViewPass(const vk::Context& ctx, VkFormat stencilFormat) : stencilFormat_(stencilFormat) {
    vk::GraphicsPipelineDesc d;
    d.name = "mask_view";
    d.vert = shaders::fullscreen_vert();
    d.frag = shaders::mask_view_frag();
    d.colorFormats = {kMaskViewFormat};
    d.stencilTest = true;
    d.stencilFront = d.stencilBack = stencilMaskedTest();
    d.stencilFormat = stencilFormat;
    if (graph::aspectOf(stencilFormat) & VK_IMAGE_ASPECT_DEPTH_BIT) d.depthFormat = stencilFormat;
    pipeline_ = vk::Pipeline(ctx, d);
}

graph::ImageHandle MaskViewPass::add(graph::FrameGraph& graph, const PassFrame& frame, graph::ImageHandle target,
                                     graph::ImageHandle stencil, float fill) const {
    struct Data {
        graph::ImageHandle target, stencil;
    };
    const bool masked = stencil.valid();
    const auto& data = graph.addPass<Data>(
        "mask_view",
        [&](graph::PassBuilder& b, Data& d) {
            b.stage(stageId(FrameStage::Mask));
            d.target = b.write(target, graph::Access::ColorWrite);
            if (masked) d.stencil = b.read(stencil, graph::Access::DepthStencilRead);
        },
        [this, frame, masked, fill](graph::PassContext& pc, const Data& d) {
            const auto& fn = frame.ctx->fn();
            VkCommandBuffer cmd = pc.cmd();
            VkRenderingAttachmentInfo color =
                clearedColorAttachment(pc.image(d.target).view, {{masked ? 0.0f : fill, 0.0f, 0.0f, 0.0f}});
            VkRenderingAttachmentInfo st{VK_STRUCTURE_TYPE_RENDERING_ATTACHMENT_INFO};
            VkRenderingInfo ri{VK_STRUCTURE_TYPE_RENDERING_INFO};
            ri.renderArea = {{0, 0}, {frame.width, frame.height}};
            ri.layerCount = 1;
            ri.colorAttachmentCount = 1;
            ri.pColorAttachments = &color;
            if (masked) attachMaskStencil(ri, st, pc.image(d.stencil).view, stencilFormat_);
            fn.vkCmdBeginRendering(cmd, &ri);
            if (masked) {
                setViewport(*frame.ctx, cmd, frame.width, frame.height);
                fn.vkCmdBindPipeline(cmd, VK_PIPELINE_BIND_POINT_GRAPHICS, pipeline_.handle());
                fn.vkCmdDraw(cmd, 3, 1, 0, 0);
            }
            fn.vkCmdEndRendering(cmd);
        });
    return data.target;
}

}  // namespace tavs::passes
