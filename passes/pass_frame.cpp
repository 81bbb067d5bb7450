#include "passes/pass_frame.h"

#include "frame/casters.h"
#include "passes/screen_rects.h"
#include "shaders/embedded.h"

namespace tavs::passes {

void setViewport(const vk::Context& ctx, VkCommandBuffer cmd, uint32_t w, uint32_t h, uint32_t x, uint32_t y) {
    VkViewport vp{float(x), float(y), float(w), float(h), 0.0f, 1.0f};
    VkRect2D sc{{int32_t(x), int32_t(y)}, {w, h}};
    ctx.fn().vkCmdSetViewport(cmd, 0, 1, &vp);
    ctx.fn().vkCmdSetScissor(cmd, 0, 1, &sc);
}

void drawMesh(const vk::Context& ctx, VkCommandBuffer cmd, const vk::Pipeline& pipeline, const frame::GpuMesh& mesh,
              const gpu::DrawPush& push, MeshTopology topology) {
    drawMesh(ctx, cmd, pipeline, mesh, std::as_bytes(std::span(&push, 1)), topology);
}

void drawMesh(const vk::Context& ctx, VkCommandBuffer cmd, const vk::Pipeline& pipeline, const frame::GpuMesh& mesh,
              std::span<const std::byte> push, MeshTopology topology) {
    const bool adjacency = topology == MeshTopology::Adjacency;
    const uint32_t count = adjacency ? mesh.adjacencyCount : mesh.indexCount;
    if (!count) return;
    const auto& fn = ctx.fn();
    fn.vkCmdPushConstants(cmd, pipeline.layout(), pipeline.pushStages(), 0, uint32_t(push.size()), push.data());
    VkDeviceSize offset = 0;
    VkBuffer vb = mesh.vertices.handle();
    fn.vkCmdBindVertexBuffers(cmd, 0, 1, &vb, &offset);
    fn.vkCmdBindIndexBuffer(cmd, adjacency ? mesh.adjacency.handle() : mesh.indices.handle(), 0, VK_INDEX_TYPE_UINT32);
    fn.vkCmdDrawIndexed(cmd, count, 1, 0, 0, 0);
}

namespace {

bool accepts(ItemFilter filter, const frame::GpuMesh& mesh) {
    return filter == ItemFilter::All || (filter == ItemFilter::Masked) == mesh.masked();
}

bool accepts(ItemMotion motion, const scene::DrawItem& item) {
    return motion == ItemMotion::Any || (motion == ItemMotion::Moving) == item.moving;
}

// The dynamic cull state of a draw of `item` through `view` (passes/face_culling.h).
void setFaceCulling(const PassFrame& frame, VkCommandBuffer cmd, const vk::Pipeline& pipeline,
                    const scene::DrawItem& item, const DrawView* view) {
    if (!pipeline.dynamicCull()) return;
    const FaceCulling c = view && frame.cullHiddenFaces
                              ? hiddenFaceCulling(frame.scene->meshes()[item.mesh], (*frame.world)[item.node], *view)
                              : FaceCulling{};
    frame.ctx->fn().vkCmdSetCullMode(cmd, c.mode);
    frame.ctx->fn().vkCmdSetFrontFace(cmd, c.front);
}

}  // namespace

gpu::DrawPush drawPush(const PassFrame& frame, const scene::DrawItem& item, uint32_t lightFace) {
    const auto& mesh = frame.scene->meshes()[item.mesh];
    gpu::DrawPush push{};
    push.model = (*frame.world)[item.node];
    push.baseColor = mesh.baseColor;
    push.material = glm::vec4(mesh.alphaCutoff, mesh.texcoords.handle() ? 1.0f : 0.0f, 0.0f, 0.0f);
    push.flags.z = lightFace;
    return push;
}

void drawItems(const PassFrame& frame, VkCommandBuffer cmd, const vk::Pipeline& pipeline, ItemFilter filter,
               uint32_t lightFace, ItemMotion motion) {
    for (const auto& item : frame.scene->items()) {
        const auto& mesh = frame.scene->meshes()[item.mesh];
        if (accepts(filter, mesh) && accepts(motion, item))
            drawMesh(*frame.ctx, cmd, pipeline, mesh, drawPush(frame, item, lightFace), MeshTopology::Triangles);
    }
}

void drawMaterialItems(const PassFrame& frame, VkCommandBuffer cmd, const vk::Pipeline& pipeline,
                       const vk::DescriptorWriter& common, ItemFilter filter, uint32_t lightFace, ItemMotion motion,
                       const VkRect2D* within, const DrawView* view) {
    const frame::GpuScene& scene = *frame.scene;
    const glm::mat4 clip = frame.camera ? frame.camera->proj * frame.camera->view : glm::mat4(1.0f);
    for (const auto& item : scene.items()) {
        const auto& mesh = scene.meshes()[item.mesh];
        if (!accepts(filter, mesh) || !accepts(motion, item) || !mesh.indexCount) continue;
        if (within && frame.camera &&
            !boxMayCoverRect(clip, frame::transformedBox((*frame.world)[item.node], mesh.boundsMin, mesh.boundsMax),
                             *within, frame.width, frame.height))
            continue;
        const frame::GpuTexture& texture = scene.textures()[mesh.texture];
        vk::DescriptorWriter w = common;
        w.storageBuffer(gpu::kBindingTexcoords, mesh.texcoords.handle() ? mesh.texcoords.handle() : scene.noTexcoords(),
                        0, VK_WHOLE_SIZE);
        w.sampled(gpu::kBindingBaseColorTexture, texture.view, texture.sampler);
        w.push(*frame.ctx, cmd, pipeline);
        setFaceCulling(frame, cmd, pipeline, item, view);
        drawMesh(*frame.ctx, cmd, pipeline, mesh, drawPush(frame, item, lightFace), MeshTopology::Triangles);
    }
}

VkImageView aspectView(const graph::PhysicalImage& image, VkImageAspectFlagBits aspect) {
    const VkImageView only = aspect == VK_IMAGE_ASPECT_DEPTH_BIT ? image.depthView : image.stencilView;
    return only ? only : image.view;
}

void computeBarrier(const vk::Context& ctx, VkCommandBuffer cmd, VkAccessFlags2 src, VkAccessFlags2 dst,
                    bool indirect) {
    VkMemoryBarrier2 mb{VK_STRUCTURE_TYPE_MEMORY_BARRIER_2};
    mb.srcStageMask = mb.dstStageMask =
        VK_PIPELINE_STAGE_2_COMPUTE_SHADER_BIT | (indirect ? VK_PIPELINE_STAGE_2_DRAW_INDIRECT_BIT : 0);
    if (indirect) dst |= VK_ACCESS_2_INDIRECT_COMMAND_READ_BIT;
    mb.srcAccessMask = src;
    mb.dstAccessMask = dst;
    VkDependencyInfo dep{VK_STRUCTURE_TYPE_DEPENDENCY_INFO};
    dep.memoryBarrierCount = 1;
    dep.pMemoryBarriers = &mb;
    ctx.fn().vkCmdPipelineBarrier2(cmd, &dep);
}

void attachMaskStencil(VkRenderingInfo& ri, VkRenderingAttachmentInfo& attachment, VkImageView view, VkFormat format) {
    attachment = {VK_STRUCTURE_TYPE_RENDERING_ATTACHMENT_INFO};
    attachment.imageView = view;
    attachment.imageLayout = VK_IMAGE_LAYOUT_DEPTH_STENCIL_READ_ONLY_OPTIMAL;
    attachment.loadOp = VK_ATTACHMENT_LOAD_OP_LOAD;
    attachment.storeOp = VK_ATTACHMENT_STORE_OP_NONE;
    ri.pStencilAttachment = &attachment;
    if (graph::aspectOf(format) & VK_IMAGE_ASPECT_DEPTH_BIT) ri.pDepthAttachment = &attachment;
}

VkStencilOpState stencilMarkLight() {
    VkStencilOpState mark{};
    mark.failOp = VK_STENCIL_OP_KEEP;
    mark.passOp = VK_STENCIL_OP_REPLACE;
    mark.depthFailOp = VK_STENCIL_OP_REPLACE;
    mark.compareOp = VK_COMPARE_OP_ALWAYS;
    mark.compareMask = 0xff;
    mark.writeMask = 0x1;  // dynamic: the light's bit (PassFrame::maskBit)
    mark.reference = 0xff;
    return mark;
}

vk::GraphicsPipelineDesc fullscreenMarkingPipeline(const char* name, std::span<const uint32_t> frag,
                                                   const std::vector<uint32_t>& bindings, VkFormat stencilFormat) {
    vk::GraphicsPipelineDesc d;
    d.name = name;
    d.vert = shaders::fullscreen_vert();
    d.frag = frag;
    for (uint32_t binding : bindings)
        d.bindings.push_back({binding, VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER, VK_SHADER_STAGE_FRAGMENT_BIT});
    d.pushConstantSize = sizeof(gpu::LowresPush);
    d.pushConstantStages = VK_SHADER_STAGE_FRAGMENT_BIT;
    d.stencilTest = true;
    d.stencilFront = d.stencilBack = stencilMarkLight();
    d.dynamicStencilMasks = true;
    d.stencilFormat = stencilFormat;
    if (graph::aspectOf(stencilFormat) & VK_IMAGE_ASPECT_DEPTH_BIT) d.depthFormat = stencilFormat;
    return d;
}

void beginMaskMarking(const PassFrame& frame, VkCommandBuffer cmd, VkImageView view, VkFormat format, bool loadStencil,
                      bool loadDepth, VkRenderingAttachmentInfo (&att)[2]) {
    const auto& fn = frame.ctx->fn();
    VkRenderingAttachmentInfo& stencil = att[0];
    stencil = {VK_STRUCTURE_TYPE_RENDERING_ATTACHMENT_INFO};
    stencil.imageView = view;
    stencil.imageLayout = VK_IMAGE_LAYOUT_DEPTH_STENCIL_ATTACHMENT_OPTIMAL;
    stencil.loadOp = loadStencil ? VK_ATTACHMENT_LOAD_OP_LOAD : VK_ATTACHMENT_LOAD_OP_CLEAR;
    stencil.storeOp = VK_ATTACHMENT_STORE_OP_STORE;
    stencil.clearValue.depthStencil = {1.0f, 0};
    att[1] = stencil;
    if (loadDepth) att[1].loadOp = VK_ATTACHMENT_LOAD_OP_LOAD;
    VkRenderingInfo ri{VK_STRUCTURE_TYPE_RENDERING_INFO};
    ri.renderArea = {{0, 0}, {frame.width, frame.height}};
    ri.layerCount = 1;
    ri.pStencilAttachment = &att[0];
    if (graph::aspectOf(format) & VK_IMAGE_ASPECT_DEPTH_BIT) ri.pDepthAttachment = &att[1];
    fn.vkCmdBeginRendering(cmd, &ri);
    setViewport(*frame.ctx, cmd, frame.width, frame.height);
    fn.vkCmdSetStencilCompareMask(cmd, VK_STENCIL_FACE_FRONT_AND_BACK, 0xff);
    fn.vkCmdSetStencilWriteMask(cmd, VK_STENCIL_FACE_FRONT_AND_BACK, frame.maskBit);
    fn.vkCmdSetStencilReference(cmd, VK_STENCIL_FACE_FRONT_AND_BACK, 0xff);
}

VkStencilOpState stencilMaskedTest() {
    VkStencilOpState test{};
    test.failOp = test.passOp = test.depthFailOp = VK_STENCIL_OP_KEEP;
    test.compareOp = VK_COMPARE_OP_NOT_EQUAL;  // (0 & 0xff) != (stencil & 0xff): some light's bit is set
    test.compareMask = 0xff;
    test.writeMask = 0;
    test.reference = 0;
    return test;
}

VkStencilOpState stencilLightTest() {
    VkStencilOpState test = stencilMaskedTest();
    test.compareOp = VK_COMPARE_OP_EQUAL;  // (bit & bit) == (stencil & bit), masks set while recording
    return test;
}

bool drawsInFootprintRects(const PassFrame& frame) {
    return (frame.maskAlso & kFootprintBit) && !frame.footprintRects.empty();
}

void drawPerFootprintRect(const PassFrame& frame, VkCommandBuffer cmd, const std::function<void()>& draw) {
    if (!drawsInFootprintRects(frame)) {
        draw();
        return;
    }
    const auto& fn = frame.ctx->fn();
    for (const VkRect2D& r : frame.footprintRects) {
        fn.vkCmdSetScissor(cmd, 0, 1, &r);
        draw();
    }
    const VkRect2D whole{{0, 0}, {frame.width, frame.height}};
    fn.vkCmdSetScissor(cmd, 0, 1, &whole);
}

void setStencilLightTest(const PassFrame& frame, VkCommandBuffer cmd) {
    const auto& fn = frame.ctx->fn();
    fn.vkCmdSetStencilCompareMask(cmd, VK_STENCIL_FACE_FRONT_AND_BACK,
                                  frame.maskBit | frame.maskAlso | frame.maskClear);
    fn.vkCmdSetStencilWriteMask(cmd, VK_STENCIL_FACE_FRONT_AND_BACK, 0);
    fn.vkCmdSetStencilReference(cmd, VK_STENCIL_FACE_FRONT_AND_BACK, frame.maskBit | frame.maskAlso);
}

VkRenderingAttachmentInfo clearedColorAttachment(VkImageView view, VkClearColorValue clear) {
    VkRenderingAttachmentInfo a{VK_STRUCTURE_TYPE_RENDERING_ATTACHMENT_INFO};
    a.imageView = view;
    a.imageLayout = VK_IMAGE_LAYOUT_COLOR_ATTACHMENT_OPTIMAL;
    a.loadOp = VK_ATTACHMENT_LOAD_OP_CLEAR;
    a.storeOp = VK_ATTACHMENT_STORE_OP_STORE;
    a.clearValue.color = clear;
    return a;
}

vk::GraphicsPipelineDesc maskedFullscreenDesc(const char* name, std::span<const uint32_t> frag, VkFormat maskFormat) {
    vk::GraphicsPipelineDesc m;
    m.name = name;
    m.vert = shaders::fullscreen_vert();
    m.frag = frag;
    m.colorFormats = {kHdrFormat};
    m.stencilTest = true;
    m.stencilFront = m.stencilBack = stencilMaskedTest();
    m.stencilFormat = maskFormat;
    if (graph::aspectOf(maskFormat) & VK_IMAGE_ASPECT_DEPTH_BIT) m.depthFormat = maskFormat;
    return m;
}

VkPipelineColorBlendAttachmentState additiveBlend() {
    VkPipelineColorBlendAttachmentState add{};
    add.blendEnable = VK_TRUE;
    add.srcColorBlendFactor = add.dstColorBlendFactor = VK_BLEND_FACTOR_ONE;
    add.colorBlendOp = VK_BLEND_OP_ADD;
    add.srcAlphaBlendFactor = VK_BLEND_FACTOR_ZERO;
    add.dstAlphaBlendFactor = VK_BLEND_FACTOR_ONE;
    add.alphaBlendOp = VK_BLEND_OP_ADD;
    add.colorWriteMask =
        VK_COLOR_COMPONENT_R_BIT | VK_COLOR_COMPONENT_G_BIT | VK_COLOR_COMPONENT_B_BIT | VK_COLOR_COMPONENT_A_BIT;
    return add;
}

VkRenderingInfo maskedRendering(const PassFrame& frame, VkRenderingAttachmentInfo& color, VkImageView colorView,
                                VkRenderingAttachmentInfo& stencil, VkImageView maskView, VkFormat maskFormat) {
    color = clearedColorAttachment(colorView, {});
    color.loadOp = VK_ATTACHMENT_LOAD_OP_LOAD;
    VkRenderingInfo ri{VK_STRUCTURE_TYPE_RENDERING_INFO};
    ri.renderArea = {{0, 0}, {frame.width, frame.height}};
    ri.layerCount = 1;
    ri.colorAttachmentCount = 1;
    ri.pColorAttachments = &color;
    attachMaskStencil(ri, stencil, maskView, maskFormat);
    return ri;
}

glm::uvec2 lowresExtent(uint32_t w, uint32_t h, uint32_t scale) {
    return {(w + scale - 1) / scale, (h + scale - 1) / scale};
}

gpu::LowresPush lowresPush(const PassFrame& frame, uint32_t scale, const frame::RefineRule& rule) {
    gpu::LowresPush push{};
    push.scale = scale;
    push.width = frame.width;
    push.height = frame.height;
    push.depthTolerance = rule.depthTolerance;
    push.valueTolerance = rule.valueTolerance;
    push.blendBand = rule.blendBand;
    return push;
}

}  // namespace tavs::passes
