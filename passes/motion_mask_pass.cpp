#include "passes/motion_mask_pass.h"

#include "passes/caster_slab.h"
#include "shaders/embedded.h"

namespace tavs::passes {

MotionMaskPass::MotionMaskPass(const vk::Context& ctx, VkFormat stencilFormat) : stencilFormat_(stencilFormat) {
    vk::GraphicsPipelineDesc d;
    d.name = "motion_mask";
    d.vert = shaders::motion_mask_vert();
    d.geom = shaders::motion_mask_geom();
    d.vertexInput.stride = frame::GpuScene::kVertexStride;
    d.vertexInput.attributes = {{0, 0, VK_FORMAT_R32G32B32_SFLOAT, 0}};
    d.topology = VK_PRIMITIVE_TOPOLOGY_TRIANGLE_LIST_WITH_ADJACENCY;
    d.cull = VK_CULL_MODE_NONE;
    d.depthClamp = true;
    d.stencilTest = true;
    d.stencilFront = d.stencilBack = stencilMarkLight();
    d.dynamicStencilMasks = true;
    if (graph::aspectOf(stencilFormat) & VK_IMAGE_ASPECT_DEPTH_BIT) d.depthFormat = stencilFormat;
    d.stencilFormat = stencilFormat;
    d.bindings = {{gpu::kBindingFrame, VK_DESCRIPTOR_TYPE_UNIFORM_BUFFER,
                   VK_SHADER_STAGE_VERTEX_BIT | VK_SHADER_STAGE_GEOMETRY_BIT}};
    d.pushConstantSize = sizeof(gpu::DrawPush);
    d.pushConstantStages = VK_SHADER_STAGE_VERTEX_BIT | VK_SHADER_STAGE_GEOMETRY_BIT;
    pipeline_ = vk::Pipeline(ctx, d);
}

graph::ImageHandle MotionMaskPass::add(graph::FrameGraph& graph, const PassFrame& frame, graph::ImageHandle stencil,
                                       const std::vector<uint32_t>& movers,
                                       std::vector<const std::vector<glm::mat4>*> poses, bool keepDepth,
                                       bool accumulate, const std::vector<bool>& footprintOnly) const {
    struct Data {
        graph::ImageHandle stencil;
    };
    const auto& data = graph.addPass<Data>(
        frame.passName("motion_mask"),
        [&](graph::PassBuilder& b, Data& d) {
            b.stage(stageId(FrameStage::Mask));
            d.stencil = b.write(stencil, keepDepth || accumulate ? graph::Access::DepthStencilReadWrite
                                                                 : graph::Access::DepthStencilWrite);
        },
        [this, frame, movers, poses, keepDepth, accumulate, footprintOnly](graph::PassContext& pc, const Data& d) {
            const auto& fn = frame.ctx->fn();
            VkCommandBuffer cmd = pc.cmd();
            VkRenderingAttachmentInfo att[2];
            // The camera's depth is kept for the masked surface pass; another light's mask is added to.
            beginMaskMarking(frame, cmd, pc.image(d.stencil).view, stencilFormat_, accumulate, keepDepth || accumulate,
                             att);
            fn.vkCmdBindPipeline(cmd, VK_PIPELINE_BIND_POINT_GRAPHICS, pipeline_.handle());
            vk::DescriptorWriter()
                .uniform(gpu::kBindingFrame, frame.uniforms, frame.uniformOffset, sizeof(gpu::FrameUniforms))
                .push(*frame.ctx, cmd, pipeline_);
            for (const auto* pose : poses) {
                for (size_t m = 0; m < movers.size(); ++m) {
                    const auto& item = frame.scene->items()[movers[m]];
                    const bool slabs = footprintOnly.empty() || !footprintOnly[m];
                    const auto& full = frame.scene->meshes()[item.mesh];
                    const auto& mesh = full.maskProxy ? *full.maskProxy : full;
                    gpu::DrawPush push{};
                    push.model = (*pose)[item.node];
                    push.baseColor = mesh.baseColor;
                    push.flags = glm::uvec4(
                        (mesh.closed ? 1u : 0u) | (slabs ? 0u : 2u),
                        floatBits(slabStart(*frame.light, push.model, mesh.boundsMin, mesh.boundsMax)), 0u, 0u);
                    drawMesh(*frame.ctx, cmd, pipeline_, mesh, push, MeshTopology::Adjacency);
                }
            }
            fn.vkCmdEndRendering(cmd);
        });
    return data.stencil;
}

}  // namespace tavs::passes
