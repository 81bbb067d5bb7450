#include "passes/surface_pass.h"

#include "shaders/embedded.h"

namespace tavs::passes {

SurfacePass::SurfacePass(const vk::Context& ctx) {
    vk::GraphicsPipelineDesc d;
    d.name = "surface";
    d.vert = shaders::surface_vert();
    d.frag = shaders::surface_frag();
    d.vertexInput.stride = render::GpuScene::kVertexStride;
    d.vertexInput.attributes = {{0, 0, VK_FORMAT_R32G32B32_SFLOAT, 0}, {1, 0, VK_FORMAT_R32G32B32_SFLOAT, 12}};
    d.cull = VK_CULL_MODE_NONE;
    d.depthTest = true;
    d.depthWrite = true;
    d.depthCompare = VK_COMPARE_OP_LESS;
    // Depth clamp: geometry nearer than the near plane is still the visible surface (its distance is
    // exact in the distance target), so no view ray slips through a surface the near plane cut away
    // (it would see the outside of a closed room, or enter a shadow volume through its missing cap).
    // The far side is kept by the shader (fragments past the far distance are discarded).
    d.depthClamp = true;
    d.colorFormats = {kHdrFormat, kDistanceFormat};
    d.depthFormat = kDepthFormat;
    d.bindings = {{gpu::kBindingFrame, VK_DESCRIPTOR_TYPE_UNIFORM_BUFFER, VK_SHADER_STAGE_VERTEX_BIT | VK_SHADER_STAGE_FRAGMENT_BIT},
                  {gpu::kBindingShadowMap, VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER, VK_SHADER_STAGE_FRAGMENT_BIT}};
    d.pushConstantSize = sizeof(gpu::DrawPush);
    d.pushConstantStages = VK_SHADER_STAGE_VERTEX_BIT | VK_SHADER_STAGE_FRAGMENT_BIT;
    pipeline_ = vk::Pipeline(ctx, d);
}

SurfaceOutputs SurfacePass::add(graph::FrameGraph& graph, const PassFrame& frame, graph::ImageHandle shadowMap) const {
    struct Data {
        SurfaceOutputs out;
        graph::ImageHandle shadowMap;
    };
    const auto& data = graph.addPass<Data>(
        "surface",
        [&](graph::PassBuilder& b, Data& d) {
            d.out.radiance = b.write(b.createImage("surface", {kHdrFormat, frame.width, frame.height}), graph::Access::ColorWrite);
            d.out.distance = b.write(b.createImage("distance", {kDistanceFormat, frame.width, frame.height}), graph::Access::ColorWrite);
            d.out.depth = b.write(b.createImage("camera_depth", {kDepthFormat, frame.width, frame.height}), graph::Access::DepthStencilWrite);
            d.shadowMap = b.read(shadowMap, graph::Access::FragmentSampled);
        },
        [this, frame](graph::PassContext& pc, const Data& d) {
            const auto& fn = frame.ctx->fn();
            VkCommandBuffer cmd = pc.cmd();
            // Rays that hit nothing run to the camera's far distance.
            VkRenderingAttachmentInfo colors[2] = {clearedColorAttachment(pc.image(d.out.radiance).view, {{0.0f, 0.0f, 0.0f, 0.0f}}),
                                                   clearedColorAttachment(pc.image(d.out.distance).view, {{frame.cameraFar, 0.0f, 0.0f, 0.0f}})};
            VkRenderingAttachmentInfo depth{VK_STRUCTURE_TYPE_RENDERING_ATTACHMENT_INFO};
            depth.imageView = pc.image(d.out.depth).view;
            depth.imageLayout = VK_IMAGE_LAYOUT_DEPTH_STENCIL_ATTACHMENT_OPTIMAL;
            depth.loadOp = VK_ATTACHMENT_LOAD_OP_CLEAR;
            depth.storeOp = VK_ATTACHMENT_STORE_OP_STORE;
            depth.clearValue.depthStencil = {1.0f, 0};
            VkRenderingInfo ri{VK_STRUCTURE_TYPE_RENDERING_INFO};
            ri.renderArea = {{0, 0}, {frame.width, frame.height}};
            ri.layerCount = 1;
            ri.colorAttachmentCount = 2;
            ri.pColorAttachments = colors;
            ri.pDepthAttachment = &depth;
            fn.vkCmdBeginRendering(cmd, &ri);
            setViewport(*frame.ctx, cmd, frame.width, frame.height);
            fn.vkCmdBindPipeline(cmd, VK_PIPELINE_BIND_POINT_GRAPHICS, pipeline_.handle());
            vk::DescriptorWriter w;
            w.uniform(gpu::kBindingFrame, frame.uniforms, 0, sizeof(gpu::FrameUniforms));
            w.sampled(gpu::kBindingShadowMap, pc.image(d.shadowMap).view, frame.shadowSampler());
            w.push(*frame.ctx, cmd, pipeline_);
            for (const auto& item : frame.scene->items()) {
                const auto& mesh = frame.scene->meshes()[item.mesh];
                gpu::DrawPush push{};
                push.model = (*frame.world)[item.node];
                push.baseColor = mesh.baseColor;
                drawMesh(*frame.ctx, cmd, pipeline_, mesh, push, MeshTopology::Triangles);
            }
            fn.vkCmdEndRendering(cmd);
        });
    return data.out;
}

}  // namespace tavs::passes
