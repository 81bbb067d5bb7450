#include "passes/surface_pass.h"

#include "core/error.h"
#include "shaders/embedded.h"

namespace tavs::passes {
namespace {

vk::GraphicsPipelineDesc surfaceDesc(VkFormat depthFormat) {
    vk::GraphicsPipelineDesc d;
    d.name = "surface";
    d.vert = shaders::surface_vert();
    d.frag = shaders::surface_frag();
    d.vertexInput.stride = frame::GpuScene::kVertexStride;
    d.vertexInput.attributes = {{0, 0, VK_FORMAT_R32G32B32_SFLOAT, 0}, {1, 0, VK_FORMAT_R32G32B32_SFLOAT, 12}};
    d.dynamicCull = true;  // closed meshes seen from outside: back faces culled (passes/face_culling.h)
    d.depthTest = true;
    d.depthWrite = true;
    d.depthCompare = VK_COMPARE_OP_LESS;
    // Depth clamp: geometry nearer than the near plane is still the visible surface (its distance is
    // exact in the distance target), so no view ray slips through a surface the near plane cut away
    // (it would see the outside of a closed room, or enter a shadow volume through its missing cap).
    // The far side is kept by the shader (fragments past the far distance are discarded).
    d.depthClamp = true;
    d.colorFormats = {kHdrFormat, kDistanceFormat};
    d.depthFormat = depthFormat;
    d.bindings = {
        {gpu::kBindingFrame, VK_DESCRIPTOR_TYPE_UNIFORM_BUFFER,
         VK_SHADER_STAGE_VERTEX_BIT | VK_SHADER_STAGE_FRAGMENT_BIT},
        {gpu::kBindingShadowMap, VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER, VK_SHADER_STAGE_FRAGMENT_BIT},
        {gpu::kBindingTexcoords, VK_DESCRIPTOR_TYPE_STORAGE_BUFFER, VK_SHADER_STAGE_VERTEX_BIT},
        {gpu::kBindingBaseColorTexture, VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER, VK_SHADER_STAGE_FRAGMENT_BIT}};
    d.pushConstantSize = sizeof(gpu::DrawPush);
    d.pushConstantStages = VK_SHADER_STAGE_VERTEX_BIT | VK_SHADER_STAGE_FRAGMENT_BIT;
    return d;
}

// A further light: the same shader and vertex positions at depth EQUAL (the first light's draw wrote the
// depth, and surface.vert's positions are precise, so the visible fragment passes again), its radiance
// added, the distance and the depth left as they are.
vk::GraphicsPipelineDesc additive(vk::GraphicsPipelineDesc d) {
    d.name += "_add";
    d.depthWrite = false;
    d.depthCompare = VK_COMPARE_OP_EQUAL;
    VkPipelineColorBlendAttachmentState keep{};
    keep.colorWriteMask = 0;
    d.blend = {additiveBlend(), keep};
    return d;
}

}  // namespace

SurfacePass::SurfacePass(const vk::Context& ctx, VkFormat depthFormat) : depthFormat_(depthFormat) {
    pipeline_ = LightKindPipelines(ctx, surfaceDesc(depthFormat));
    addPipeline_ = LightKindPipelines(ctx, additive(surfaceDesc(depthFormat)));
    if (!(graph::aspectOf(depthFormat) & VK_IMAGE_ASPECT_STENCIL_BIT)) return;
    vk::GraphicsPipelineDesc m = surfaceDesc(depthFormat);
    m.name = "surface_masked";
    m.stencilFormat = depthFormat;
    m.stencilTest = true;
    m.stencilFront = m.stencilBack = stencilMaskedTest();
    m.dynamicStencilMasks = true;  // which bits: SurfaceTargets::stencilBits
    maskedPipeline_ = LightKindPipelines(ctx, m);
    maskedAddPipeline_ = LightKindPipelines(ctx, additive(m));
    vk::GraphicsPipelineDesc c;
    c.name = "surface_clear";
    c.vert = shaders::surface_clear_vert();
    c.frag = shaders::surface_clear_frag();
    c.depthTest = true;
    c.depthWrite = true;
    c.depthCompare = VK_COMPARE_OP_ALWAYS;
    c.stencilTest = true;
    c.stencilFront = c.stencilBack = stencilMaskedTest();
    c.dynamicStencilMasks = true;
    c.colorFormats = {kHdrFormat, kDistanceFormat};
    c.depthFormat = c.stencilFormat = depthFormat;
    c.bindings = {{gpu::kBindingFrame, VK_DESCRIPTOR_TYPE_UNIFORM_BUFFER, VK_SHADER_STAGE_FRAGMENT_BIT}};
    clearPipeline_ = vk::Pipeline(ctx, c);
}

SurfaceOutputs SurfacePass::add(graph::FrameGraph& graph, const PassFrame& frame,
                                const std::vector<SurfaceLight>& lights, const SurfaceTargets* targets) const {
    struct Data {
        SurfaceOutputs out;
        std::vector<graph::ImageHandle> shadowMaps;  // per light
    };
    if (lights.empty()) throw Error(ErrorKind::Runtime, "surface pass: no light (pass an absent one)");
    const bool masked = targets && targets->masked;
    if (masked && !canMask())
        throw Error(ErrorKind::Runtime, "surface pass: masked drawing needs a depth/stencil format");
    const auto& data = graph.addPass<Data>(
        masked ? "surface_masked" : "surface",
        [&](graph::PassBuilder& b, Data& d) {
            b.stage(stageId(FrameStage::Surface));
            if (targets) {
                // Masked: the pixels outside the mask keep their contents, so they are read (kept) too.
                const graph::Access color = masked ? graph::Access::ColorReadWrite : graph::Access::ColorWrite;
                d.out.radiance = b.write(targets->images.radiance, color);
                d.out.distance = b.write(targets->images.distance, color);
                d.out.depth = b.write(targets->images.depth,
                                      masked ? graph::Access::DepthStencilReadWrite : graph::Access::DepthStencilWrite);
            } else {
                d.out.radiance = b.write(b.createImage("surface", {kHdrFormat, frame.width, frame.height}),
                                         graph::Access::ColorWrite);
                d.out.distance = b.write(b.createImage("distance", {kDistanceFormat, frame.width, frame.height}),
                                         graph::Access::ColorWrite);
                d.out.depth = b.write(b.createImage("camera_depth", {depthFormat_, frame.width, frame.height}),
                                      graph::Access::DepthStencilWrite);
            }
            for (const SurfaceLight& l : lights)
                d.shadowMaps.push_back(b.read(l.shadowMap, graph::Access::FragmentSampled));
        },
        [this, frame, lights, masked, bounds = masked ? targets->bounds : std::nullopt,
         stencilBits = masked ? targets->stencilBits : 0xffu](graph::PassContext& pc, const Data& d) {
            const auto& fn = frame.ctx->fn();
            VkCommandBuffer cmd = pc.cmd();
            // Rays that hit nothing run to the camera's far distance.
            VkRenderingAttachmentInfo colors[2] = {
                clearedColorAttachment(pc.image(d.out.radiance).view, {{0.0f, 0.0f, 0.0f, 0.0f}}),
                clearedColorAttachment(pc.image(d.out.distance).view, {{frame.cameraFar, 0.0f, 0.0f, 0.0f}})};
            VkRenderingAttachmentInfo depth{VK_STRUCTURE_TYPE_RENDERING_ATTACHMENT_INFO};
            depth.imageView = pc.image(d.out.depth).view;
            depth.imageLayout = VK_IMAGE_LAYOUT_DEPTH_STENCIL_ATTACHMENT_OPTIMAL;
            depth.loadOp = VK_ATTACHMENT_LOAD_OP_CLEAR;
            depth.storeOp = VK_ATTACHMENT_STORE_OP_STORE;
            depth.clearValue.depthStencil = {1.0f, 0};
            VkRenderingAttachmentInfo stencil = depth;
            if (masked) {
                // Everything is kept; the clear draw below resets the masked pixels.
                for (auto& c : colors) c.loadOp = VK_ATTACHMENT_LOAD_OP_LOAD;
                depth.loadOp = VK_ATTACHMENT_LOAD_OP_LOAD;
                stencil.loadOp = VK_ATTACHMENT_LOAD_OP_LOAD;
                stencil.storeOp = VK_ATTACHMENT_STORE_OP_STORE;
            }
            VkRenderingInfo ri{VK_STRUCTURE_TYPE_RENDERING_INFO};
            ri.renderArea = {{0, 0}, {frame.width, frame.height}};
            ri.layerCount = 1;
            ri.colorAttachmentCount = 2;
            ri.pColorAttachments = colors;
            ri.pDepthAttachment = &depth;
            if (masked) ri.pStencilAttachment = &stencil;
            fn.vkCmdBeginRendering(cmd, &ri);
            setViewport(*frame.ctx, cmd, frame.width, frame.height);
            if (bounds) fn.vkCmdSetScissor(cmd, 0, 1, &*bounds);
            if (masked) {
                fn.vkCmdSetStencilCompareMask(cmd, VK_STENCIL_FACE_FRONT_AND_BACK, stencilBits);
                fn.vkCmdSetStencilWriteMask(cmd, VK_STENCIL_FACE_FRONT_AND_BACK, 0);
                fn.vkCmdSetStencilReference(cmd, VK_STENCIL_FACE_FRONT_AND_BACK, 0);
                fn.vkCmdBindPipeline(cmd, VK_PIPELINE_BIND_POINT_GRAPHICS, clearPipeline_.handle());
                vk::DescriptorWriter()
                    .uniform(gpu::kBindingFrame, frame.uniforms, frame.uniformOffset, sizeof(gpu::FrameUniforms))
                    .push(*frame.ctx, cmd, clearPipeline_);
                fn.vkCmdDraw(cmd, 3, 1, 0, 0);
            }
            const std::optional<DrawView> view =
                frame.camera ? std::optional(cameraDrawView(*frame.camera)) : std::nullopt;
            for (size_t i = 0; i < lights.size(); ++i) {
                const PassFrame& lf = lights[i].frame;
                // A further light without light adds nothing.
                if (i > 0 && !lf.light->present) continue;
                const LightKindPipelines& variants =
                    i == 0 ? (masked ? maskedPipeline_ : pipeline_) : (masked ? maskedAddPipeline_ : addPipeline_);
                const vk::Pipeline& pipeline = variants.get(lightKindOf(lf));
                fn.vkCmdBindPipeline(cmd, VK_PIPELINE_BIND_POINT_GRAPHICS, pipeline.handle());
                vk::DescriptorWriter w;
                w.uniform(gpu::kBindingFrame, lf.uniforms, lf.uniformOffset, sizeof(gpu::FrameUniforms));
                w.sampled(gpu::kBindingShadowMap, pc.image(d.shadowMaps[i]).view, lf.shadowSampler());
                // Scissored to the bounds: only the items that can reach them.
                drawMaterialItems(lf, cmd, pipeline, w, ItemFilter::All, 0, ItemMotion::Any,
                                  bounds ? &*bounds : nullptr, view ? &*view : nullptr);
            }
            fn.vkCmdEndRendering(cmd);
        });
    return data.out;
}

}  // namespace tavs::passes
