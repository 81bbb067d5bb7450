#include "passes/lowres_mask_pass.h"

#include "shaders/embedded.h"

namespace tavs::passes {

LowresMaskPass::LowresMaskPass(const vk::Context& ctx, VkFormat stencilFormat)
    : stencilFormat_(stencilFormat),
      pipeline_(ctx, fullscreenMarkingPipeline("lowres_mask", shaders::lowres_mask_frag(), {gpu::kBindingMotionMask},
                                               stencilFormat)) {}

graph::ImageHandle LowresMaskPass::add(graph::FrameGraph& graph, const PassFrame& frame, graph::ImageHandle motionMask,
                                       uint32_t scale, uint32_t bits) const {
    struct Data {
        graph::ImageHandle mask, stencil;
    };
    const glm::uvec2 low = lowresExtent(frame.width, frame.height, scale);
    const auto& data = graph.addPass<Data>(
        "lowres_mask",
        [&](graph::PassBuilder& b, Data& d) {
            b.stage(stageId(FrameStage::Mask));
            d.mask = b.read(motionMask, graph::Access::FragmentSampled);
            d.stencil =
                b.write(b.createImage("lowres_mask", {stencilFormat_, low.x, low.y}), graph::Access::DepthStencilWrite);
        },
        [this, frame, scale, bits, low](graph::PassContext& pc, const Data& d) {
            const auto& fn = frame.ctx->fn();
            VkCommandBuffer cmd = pc.cmd();
            PassFrame reduced = frame;  // the render area is the reduced grid
            reduced.width = low.x;
            reduced.height = low.y;
            VkRenderingAttachmentInfo att[2];
            beginMaskMarking(reduced, cmd, pc.image(d.stencil).view, stencilFormat_, false, false, att);
            fn.vkCmdBindPipeline(cmd, VK_PIPELINE_BIND_POINT_GRAPHICS, pipeline_.handle());
            const graph::PhysicalImage& mask = pc.image(d.mask);
            vk::DescriptorWriter()
                .sampled(gpu::kBindingMotionMask, aspectView(mask, VK_IMAGE_ASPECT_STENCIL_BIT),
                         frame.samplers->nearestClamp.handle())
                .push(*frame.ctx, cmd, pipeline_);
            gpu::LowresPush push = lowresPush(frame, scale);
            for (uint32_t bit = 1; bit < 0x100; bit <<= 1) {
                if (!(bits & bit)) continue;
                push.mode = bit;
                fn.vkCmdSetStencilWriteMask(cmd, VK_STENCIL_FACE_FRONT_AND_BACK, bit);
                fn.vkCmdPushConstants(cmd, pipeline_.layout(), VK_SHADER_STAGE_FRAGMENT_BIT, 0, sizeof(push), &push);
                fn.vkCmdDraw(cmd, 3, 1, 0, 0);
            }
            fn.vkCmdEndRendering(cmd);
        });
    return data.stencil;
}

}  // namespace tavs::passes
