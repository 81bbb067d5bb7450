#include "forward_pass.h"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <stdexcept>

#include "shaders/embedded.h"

namespace view {
namespace {

struct FrameUniforms {
    glm::mat4 viewProj, lightViewProj;
    glm::vec4 lightPos, lightDir, lightRadiance, sigmaT, cameraPos, shadowParams, ambient, lightPlane;
};
static_assert(sizeof(FrameUniforms) == 2 * 64 + 8 * 16, "FrameUniforms must match view_push.glsl (std140)");
struct Push {
    glm::mat4 model;
    glm::vec4 baseColor;
};
static_assert(sizeof(Push) == 80, "Push must match view_push.glsl");

// The shadow-map sampler tavs samples its own map with: bilinear depth comparison (LESS_OR_EQUAL; a
// reversed-Z map GREATER_OR_EQUAL), outside the map = lit (the border is the far depth).
VkSampler createShadowSampler(VkDevice device, bool reversedZ) {
    VkSamplerCreateInfo sci{VK_STRUCTURE_TYPE_SAMPLER_CREATE_INFO};
    sci.magFilter = sci.minFilter = VK_FILTER_LINEAR;
    sci.mipmapMode = VK_SAMPLER_MIPMAP_MODE_NEAREST;
    sci.addressModeU = sci.addressModeV = sci.addressModeW = VK_SAMPLER_ADDRESS_MODE_CLAMP_TO_BORDER;
    sci.borderColor = reversedZ ? VK_BORDER_COLOR_FLOAT_TRANSPARENT_BLACK : VK_BORDER_COLOR_FLOAT_OPAQUE_WHITE;
    sci.compareEnable = VK_TRUE;
    sci.compareOp = reversedZ ? VK_COMPARE_OP_GREATER_OR_EQUAL : VK_COMPARE_OP_LESS_OR_EQUAL;
    VkSampler s = VK_NULL_HANDLE;
    HOST_CHECK(vkCreateSampler(device, &sci, nullptr, &s));
    return s;
}

FrameUniforms frameUniforms(const ForwardParams& p) {
    const tavs::Light& l = p.light;
    const glm::vec3 dir = glm::normalize(glm::vec3(l.direction[0], l.direction[1], l.direction[2]));
    const glm::vec3 radiance = glm::vec3(l.color[0], l.color[1], l.color[2]) * l.intensity;
    const bool present = l.intensity > 0.0f && (l.color[0] > 0.0f || l.color[1] > 0.0f || l.color[2] > 0.0f);
    // As tavs derives them from the scene's bounds (engine/src/frame/frame_setup.cpp, lightState).
    const glm::vec3 centre = 0.5f * (p.boundsMin + p.boundsMax);
    const float boundsRadius = std::max(0.5f * glm::length(p.boundsMax - p.boundsMin), 1e-6f);
    FrameUniforms u{};
    u.viewProj = p.viewProj;
    u.lightViewProj = p.shadow.viewProj;
    u.lightPos =
        glm::vec4(l.position[0], l.position[1], l.position[2], l.type == tavs::LightType::Directional ? 1.0f : 0.0f);
    u.lightDir = glm::vec4(dir, std::cos(l.outerConeAngle));
    u.lightRadiance = glm::vec4(radiance, std::cos(l.innerConeAngle));
    u.sigmaT = glm::vec4(p.medium.sigmaA[0] + p.medium.sigmaS[0], p.medium.sigmaA[1] + p.medium.sigmaS[1],
                         p.medium.sigmaA[2] + p.medium.sigmaS[2], 1e-4f * boundsRadius);
    u.cameraPos = glm::vec4(p.cameraPos, 0.0f);
    u.shadowParams = glm::vec4(1.0f / float(std::max(p.shadow.size, 1u)), float(kPcfRadius), present ? 1.0f : 0.0f,
                               p.shadow.reversedZ ? 1.0f : 0.0f);
    u.ambient = glm::vec4(glm::vec3(kAmbient), 0.0f);
    // Where a directional light enters the bounding sphere; a spot light's range.
    u.lightPlane = glm::vec4(centre - dir * boundsRadius, l.type == tavs::LightType::Directional ? 0.0f : l.range);
    return u;
}

}  // namespace

ForwardPass::ForwardPass(const host::Device& device, uint32_t framesInFlight) : device_(device) {
    for (uint32_t i = 0; i < framesInFlight; ++i)
        uniforms_.push_back(device.createBuffer(sizeof(FrameUniforms), VK_BUFFER_USAGE_UNIFORM_BUFFER_BIT));
    const VkDevice d = device.device();
    shadowSampler_ = createShadowSampler(d, false);
    shadowSamplerReversed_ = createShadowSampler(d, true);
    VkDescriptorSetLayoutBinding b[2] = {
        {0, VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER, 1, VK_SHADER_STAGE_FRAGMENT_BIT, nullptr},
        {1, VK_DESCRIPTOR_TYPE_UNIFORM_BUFFER, 1, VK_SHADER_STAGE_VERTEX_BIT | VK_SHADER_STAGE_FRAGMENT_BIT, nullptr}};
    layout_ = createPushLayout(device, b, VK_SHADER_STAGE_VERTEX_BIT | VK_SHADER_STAGE_FRAGMENT_BIT, sizeof(Push));

    host::MeshPipelineDesc desc;
    desc.layout = layout_.pipeline;
    desc.vertexShader = tavs::shaders::view_forward_vert();
    desc.fragmentShader = tavs::shaders::view_forward_frag();
    desc.normals = true;
    desc.colorFormat = VK_FORMAT_R32G32B32A32_SFLOAT;
    desc.depthWrite = false;  // the pre-pass wrote it; tavs read it
    desc.depthCompare = VK_COMPARE_OP_LESS_OR_EQUAL;
    pipeline_ = host::createMeshPipeline(device, desc);
}

ForwardPass::~ForwardPass() {
    const VkDevice d = device_.device();
    if (pipeline_) vkDestroyPipeline(d, pipeline_, nullptr);
    destroyPushLayout(device_, layout_);
    if (shadowSampler_) vkDestroySampler(d, shadowSampler_, nullptr);
    if (shadowSamplerReversed_) vkDestroySampler(d, shadowSamplerReversed_, nullptr);
    for (host::Buffer& b : uniforms_) device_.destroy(b);
}

void ForwardPass::record(VkCommandBuffer cmd, uint32_t slot, const host::Image& radiance, const host::Image& depth,
                         const host::Scene& scene, const host::MeshSet& meshes, const std::vector<glm::mat4>& world,
                         const ForwardParams& p) const {
    // The previous frame's compose pass and readback used this image: wait for them, discard the contents.
    host::imageBarrier(cmd, radiance.image, VK_IMAGE_ASPECT_COLOR_BIT, VK_IMAGE_LAYOUT_UNDEFINED,
                       VK_IMAGE_LAYOUT_COLOR_ATTACHMENT_OPTIMAL,
                       VK_PIPELINE_STAGE_2_COMPUTE_SHADER_BIT | VK_PIPELINE_STAGE_2_TRANSFER_BIT,
                       VK_ACCESS_2_SHADER_STORAGE_WRITE_BIT, VK_PIPELINE_STAGE_2_COLOR_ATTACHMENT_OUTPUT_BIT,
                       VK_ACCESS_2_COLOR_ATTACHMENT_WRITE_BIT);
    VkRenderingAttachmentInfo ca{VK_STRUCTURE_TYPE_RENDERING_ATTACHMENT_INFO};
    ca.imageView = radiance.view;
    ca.imageLayout = VK_IMAGE_LAYOUT_COLOR_ATTACHMENT_OPTIMAL;
    ca.loadOp = VK_ATTACHMENT_LOAD_OP_CLEAR;
    ca.storeOp = VK_ATTACHMENT_STORE_OP_STORE;
    ca.clearValue.color = {{0.0f, 0.0f, 0.0f, 1.0f}};  // no surface: tavs's surface AOV is 0 there too
    VkRenderingAttachmentInfo da{VK_STRUCTURE_TYPE_RENDERING_ATTACHMENT_INFO};
    da.imageView = depth.view;
    da.imageLayout = VK_IMAGE_LAYOUT_DEPTH_ATTACHMENT_OPTIMAL;
    da.loadOp = VK_ATTACHMENT_LOAD_OP_LOAD;
    da.storeOp = VK_ATTACHMENT_STORE_OP_STORE;
    VkRenderingInfo ri{VK_STRUCTURE_TYPE_RENDERING_INFO};
    ri.renderArea = {{0, 0}, {radiance.width, radiance.height}};
    ri.layerCount = 1;
    ri.colorAttachmentCount = 1;
    ri.pColorAttachments = &ca;
    ri.pDepthAttachment = &da;
    vkCmdBeginRendering(cmd, &ri);
    vkCmdBindPipeline(cmd, VK_PIPELINE_BIND_POINT_GRAPHICS, pipeline_);
    host::setViewport(cmd, radiance.width, radiance.height);
    const FrameUniforms u = frameUniforms(p);  // this slot's buffer: the host waited for the slot's previous frame
    std::memcpy(uniforms_.at(slot).mapped, &u, sizeof u);
    VkDescriptorImageInfo si{p.shadow.reversedZ ? shadowSamplerReversed_ : shadowSampler_, p.shadow.view,
                             VK_IMAGE_LAYOUT_SHADER_READ_ONLY_OPTIMAL};
    VkDescriptorBufferInfo bi{uniforms_[slot].buffer, 0, sizeof(FrameUniforms)};
    VkWriteDescriptorSet w[2] = {{VK_STRUCTURE_TYPE_WRITE_DESCRIPTOR_SET}, {VK_STRUCTURE_TYPE_WRITE_DESCRIPTOR_SET}};
    w[0].dstBinding = 0;
    w[0].descriptorCount = 1;
    w[0].descriptorType = VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER;
    w[0].pImageInfo = &si;
    w[1].dstBinding = 1;
    w[1].descriptorCount = 1;
    w[1].descriptorType = VK_DESCRIPTOR_TYPE_UNIFORM_BUFFER;
    w[1].pBufferInfo = &bi;
    layout_.pushDescriptors(cmd, VK_PIPELINE_BIND_POINT_GRAPHICS, layout_.pipeline, 0, 2, w);
    Push draw{};
    for (const host::Draw& d : scene.draws) {
        const host::GpuMesh& m = meshes[d.primitive];
        draw.model = world[d.node];
        draw.baseColor = scene.primitives[d.primitive].color;
        vkCmdPushConstants(cmd, layout_.pipeline, VK_SHADER_STAGE_VERTEX_BIT | VK_SHADER_STAGE_FRAGMENT_BIT, 0,
                           sizeof draw, &draw);
        VkDeviceSize offset = 0;
        vkCmdBindVertexBuffers(cmd, 0, 1, &m.vertices.buffer, &offset);
        vkCmdBindIndexBuffer(cmd, m.indices.buffer, 0, VK_INDEX_TYPE_UINT32);
        vkCmdDrawIndexed(cmd, m.indexCount, 1, 0, 0, 0);
    }
    vkCmdEndRendering(cmd);
}

}  // namespace view
