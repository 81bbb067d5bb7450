#include "passes/shadow_map_pass.h"

#include "passes/image_copy_pass.h"

#include "shaders/embedded.h"

namespace tavs::passes {

glm::uvec2 shadowMapExtent(const frame::LightState& light, const frame::ShadowMapSettings& settings) {
    if (light.type == scene::LightType::Point)
        return {gpu::kPointFaceColumns * settings.size, gpu::kPointFaceRows * settings.size};
    return glm::uvec2(settings.size);
}

ShadowMapPass::ShadowMapPass(const vk::Context& ctx) {
    vk::GraphicsPipelineDesc d;  // opaque casters: depth only, no fragment shader
    d.name = "shadow_map";
    d.vert = shaders::shadow_map_vert();
    d.vertexInput.stride = frame::GpuScene::kVertexStride;
    d.vertexInput.attributes = {{0, 0, VK_FORMAT_R32G32B32_SFLOAT, 0}};
    d.cull = VK_CULL_MODE_NONE;  // open meshes (a single plane) must cast too
    d.depthBias = true;
    d.depthTest = true;
    d.depthWrite = true;
    d.depthCompare = VK_COMPARE_OP_LESS_OR_EQUAL;
    d.depthFormat = kShadowMapFormat;
    d.bindings = {{gpu::kBindingFrame, VK_DESCRIPTOR_TYPE_UNIFORM_BUFFER, VK_SHADER_STAGE_VERTEX_BIT}};
    d.pushConstantSize = sizeof(gpu::DrawPush);
    d.pushConstantStages = VK_SHADER_STAGE_VERTEX_BIT;
    pipeline_ = vk::Pipeline(ctx, d);
    // Alpha-masked casters: the same state, plus the alpha test (discarded fragments let the light through).
    d.name = "shadow_map_masked";
    d.vert = shaders::shadow_map_masked_vert();
    d.frag = shaders::shadow_map_masked_frag();
    d.bindings.push_back({gpu::kBindingTexcoords, VK_DESCRIPTOR_TYPE_STORAGE_BUFFER, VK_SHADER_STAGE_VERTEX_BIT});
    d.bindings.push_back(
        {gpu::kBindingBaseColorTexture, VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER, VK_SHADER_STAGE_FRAGMENT_BIT});
    d.pushConstantStages = VK_SHADER_STAGE_VERTEX_BIT | VK_SHADER_STAGE_FRAGMENT_BIT;
    maskedPipeline_ = vk::Pipeline(ctx, d);
}

graph::ImageHandle ShadowMapPass::add(graph::FrameGraph& graph, const PassFrame& frame,
                                      const frame::ShadowMapSettings& settings) const {
    return addDraw(graph, frame, settings, "shadow_map", {}, true, ItemMotion::Any);
}

graph::ImageHandle ShadowMapPass::addStatic(graph::FrameGraph& graph, const PassFrame& frame,
                                            const frame::ShadowMapSettings& settings, graph::ImageHandle cache) const {
    return addDraw(graph, frame, settings, "shadow_map_static", cache, true, ItemMotion::Static);
}

graph::ImageHandle ShadowMapPass::addOverStatic(graph::FrameGraph& graph, const PassFrame& frame,
                                                const frame::ShadowMapSettings& settings, graph::ImageHandle cache,
                                                graph::ImageHandle target) const {
    const glm::uvec2 extent = shadowMapExtent(*frame.light, settings);
    const graph::ImageHandle copy =
        addImageCopyPass(graph, frame, frame.passName("shadow_map_copy"), FrameStage::Shadow, cache, target,
                         {kShadowMapFormat, extent.x, extent.y}, VK_IMAGE_ASPECT_DEPTH_BIT);
    return addDraw(graph, frame, settings, "shadow_map", copy, false, ItemMotion::Moving);
}

graph::ImageHandle ShadowMapPass::addDraw(graph::FrameGraph& graph, const PassFrame& frame,
                                          const frame::ShadowMapSettings& settings, const char* name,
                                          graph::ImageHandle target, bool clear, ItemMotion motion) const {
    struct Data {
        graph::ImageHandle depth;
    };
    const auto& data = graph.addPass<Data>(
        frame.passName(name),
        [&](graph::PassBuilder& b, Data& d) {
            b.stage(stageId(FrameStage::Shadow));
            const glm::uvec2 extent = shadowMapExtent(*frame.light, settings);
            d.depth = target.valid()
                          ? target
                          : b.createImage(frame.passName("shadow_map"), {kShadowMapFormat, extent.x, extent.y});
            d.depth = b.write(d.depth, clear ? graph::Access::DepthStencilWrite : graph::Access::DepthStencilReadWrite);
        },
        [this, frame, settings, clear, motion](graph::PassContext& pc, const Data& d) {
            const auto& fn = frame.ctx->fn();
            VkCommandBuffer cmd = pc.cmd();
            VkRenderingAttachmentInfo depth{VK_STRUCTURE_TYPE_RENDERING_ATTACHMENT_INFO};
            depth.imageView = pc.image(d.depth).view;
            depth.imageLayout = VK_IMAGE_LAYOUT_DEPTH_STENCIL_ATTACHMENT_OPTIMAL;
            depth.loadOp = clear ? VK_ATTACHMENT_LOAD_OP_CLEAR : VK_ATTACHMENT_LOAD_OP_LOAD;
            depth.storeOp = VK_ATTACHMENT_STORE_OP_STORE;
            depth.clearValue.depthStencil = {1.0f, 0};
            const glm::uvec2 extent = shadowMapExtent(*frame.light, settings);
            VkRenderingInfo ri{VK_STRUCTURE_TYPE_RENDERING_INFO};
            ri.renderArea = {{0, 0}, {extent.x, extent.y}};
            ri.layerCount = 1;
            ri.pDepthAttachment = &depth;
            fn.vkCmdBeginRendering(cmd, &ri);
            fn.vkCmdSetDepthBias(cmd, settings.biasConstant, 0.0f, settings.biasSlope);
            vk::DescriptorWriter common;
            common.uniform(gpu::kBindingFrame, frame.uniforms, frame.uniformOffset, sizeof(gpu::FrameUniforms));
            // A point light draws its six cube faces, each into its tile (the viewport clips to the face's
            // frustum, the scissor keeps the tile's texels to that face); spot and directional one map.
            const bool point = frame.light->type == scene::LightType::Point;
            for (uint32_t face = 0; face < (point ? 6u : 1u); ++face) {
                const uint32_t n = settings.size;
                if (point)
                    setViewport(*frame.ctx, cmd, n, n, (face % gpu::kPointFaceColumns) * n,
                                (face / gpu::kPointFaceColumns) * n);
                else
                    setViewport(*frame.ctx, cmd, n, n);
                fn.vkCmdBindPipeline(cmd, VK_PIPELINE_BIND_POINT_GRAPHICS, pipeline_.handle());
                common.push(*frame.ctx, cmd, pipeline_);
                drawItems(frame, cmd, pipeline_, ItemFilter::Opaque, face, motion);
                if (frame.scene->hasMaskedMeshes()) {
                    fn.vkCmdBindPipeline(cmd, VK_PIPELINE_BIND_POINT_GRAPHICS, maskedPipeline_.handle());
                    drawMaterialItems(frame, cmd, maskedPipeline_, common, ItemFilter::Masked, face, motion);
                }
            }
            fn.vkCmdEndRendering(cmd);
        });
    return data.depth;
}

}  // namespace tavs::passes
