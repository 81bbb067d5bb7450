#include "forward_pass.h"

#include <cmath>
#include <cstring>
#include <stdexcept>

#include <glm/gtc/type_ptr.hpp>

#include "shaders/embedded.h"

namespace view {
namespace {

struct FrameUniforms {
    glm::mat4 viewProj;
    glm::vec4 lightPos, lightDir, lightColor, sigmaT, cameraPos;
};
static_assert(sizeof(FrameUniforms) == 144, "FrameUniforms must match view_push.glsl (std140)");
struct Push {
    glm::mat4 model;
    glm::vec4 baseColor;
};
static_assert(sizeof(Push) == 80, "Push must match view_push.glsl");

}  // namespace

ForwardPass::ForwardPass(const host::Device& device, uint32_t framesInFlight) : device_(device) {
    for (uint32_t i = 0; i < framesInFlight; ++i)
        uniforms_.push_back(device.createBuffer(sizeof(FrameUniforms), VK_BUFFER_USAGE_UNIFORM_BUFFER_BIT));
    pushDescriptors_ = reinterpret_cast<PFN_vkCmdPushDescriptorSetKHR>(
        vkGetDeviceProcAddr(device.device(), "vkCmdPushDescriptorSetKHR"));
    if (!pushDescriptors_) throw std::runtime_error("vkCmdPushDescriptorSetKHR is missing");
    const VkDevice d = device.device();
    VkSamplerCreateInfo sci{VK_STRUCTURE_TYPE_SAMPLER_CREATE_INFO};
    sci.magFilter = sci.minFilter = VK_FILTER_NEAREST;
    sci.addressModeU = sci.addressModeV = sci.addressModeW = VK_SAMPLER_ADDRESS_MODE_CLAMP_TO_EDGE;
    HOST_CHECK(vkCreateSampler(d, &sci, nullptr, &sampler_));
    // The scatter image's view may change from frame to frame: push descriptors (tavs requires the
    // extension, so the host has it) avoid updating a set that a frame in flight still uses.
    VkDescriptorSetLayoutBinding b[3] = {
        {0, VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER, 1, VK_SHADER_STAGE_FRAGMENT_BIT, nullptr},
        {1, VK_DESCRIPTOR_TYPE_UNIFORM_BUFFER, 1, VK_SHADER_STAGE_VERTEX_BIT | VK_SHADER_STAGE_FRAGMENT_BIT, nullptr},
        {2, VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER, 1, VK_SHADER_STAGE_FRAGMENT_BIT, nullptr}};
    VkDescriptorSetLayoutCreateInfo dci{VK_STRUCTURE_TYPE_DESCRIPTOR_SET_LAYOUT_CREATE_INFO};
    dci.flags = VK_DESCRIPTOR_SET_LAYOUT_CREATE_PUSH_DESCRIPTOR_BIT_KHR;
    dci.bindingCount = 3;
    dci.pBindings = b;
    HOST_CHECK(vkCreateDescriptorSetLayout(d, &dci, nullptr, &setLayout_));
    VkPushConstantRange push{VK_SHADER_STAGE_VERTEX_BIT | VK_SHADER_STAGE_FRAGMENT_BIT, 0, sizeof(Push)};
    VkPipelineLayoutCreateInfo lci{VK_STRUCTURE_TYPE_PIPELINE_LAYOUT_CREATE_INFO};
    lci.setLayoutCount = 1;
    lci.pSetLayouts = &setLayout_;
    lci.pushConstantRangeCount = 1;
    lci.pPushConstantRanges = &push;
    HOST_CHECK(vkCreatePipelineLayout(d, &lci, nullptr, &layout_));

    host::MeshPipelineDesc desc;
    desc.layout = layout_;
    desc.vertexShader = tavs::shaders::view_forward_vert();
    desc.fragmentShader = tavs::shaders::view_forward_frag();
    desc.normals = true;
    desc.colorFormat = VK_FORMAT_R8G8B8A8_UNORM;
    desc.depthWrite = false;  // the pre-pass wrote it; tavs read it
    desc.depthCompare = VK_COMPARE_OP_LESS_OR_EQUAL;
    pipeline_ = host::createMeshPipeline(device, desc);
}

ForwardPass::~ForwardPass() {
    const VkDevice d = device_.device();
    if (pipeline_) vkDestroyPipeline(d, pipeline_, nullptr);
    if (layout_) vkDestroyPipelineLayout(d, layout_, nullptr);
    if (setLayout_) vkDestroyDescriptorSetLayout(d, setLayout_, nullptr);
    if (sampler_) vkDestroySampler(d, sampler_, nullptr);
    for (host::Buffer& b : uniforms_) device_.destroy(b);
}

void ForwardPass::record(VkCommandBuffer cmd, uint32_t slot, const host::Image& color, const host::Image& depth,
                         VkImageView scatter, VkImageView mask, const host::Scene& scene, const host::MeshSet& meshes,
                         const std::vector<glm::mat4>& world, const ForwardParams& p) const {
    // The previous frame's blit / readback read this image: wait for it, discard the contents.
    host::imageBarrier(cmd, color.image, VK_IMAGE_ASPECT_COLOR_BIT, VK_IMAGE_LAYOUT_UNDEFINED,
                       VK_IMAGE_LAYOUT_COLOR_ATTACHMENT_OPTIMAL, VK_PIPELINE_STAGE_2_TRANSFER_BIT, 0,
                       VK_PIPELINE_STAGE_2_COLOR_ATTACHMENT_OUTPUT_BIT, VK_ACCESS_2_COLOR_ATTACHMENT_WRITE_BIT);
    VkRenderingAttachmentInfo ca{VK_STRUCTURE_TYPE_RENDERING_ATTACHMENT_INFO};
    ca.imageView = color.view;
    ca.imageLayout = VK_IMAGE_LAYOUT_COLOR_ATTACHMENT_OPTIMAL;
    ca.loadOp = VK_ATTACHMENT_LOAD_OP_CLEAR;
    ca.storeOp = VK_ATTACHMENT_STORE_OP_STORE;
    ca.clearValue.color = {{0.0f, 0.0f, 0.0f, 1.0f}};
    VkRenderingAttachmentInfo da{VK_STRUCTURE_TYPE_RENDERING_ATTACHMENT_INFO};
    da.imageView = depth.view;
    da.imageLayout = VK_IMAGE_LAYOUT_DEPTH_ATTACHMENT_OPTIMAL;
    da.loadOp = VK_ATTACHMENT_LOAD_OP_LOAD;
    da.storeOp = VK_ATTACHMENT_STORE_OP_STORE;
    VkRenderingInfo ri{VK_STRUCTURE_TYPE_RENDERING_INFO};
    ri.renderArea = {{0, 0}, {color.width, color.height}};
    ri.layerCount = 1;
    ri.colorAttachmentCount = 1;
    ri.pColorAttachments = &ca;
    ri.pDepthAttachment = &da;
    vkCmdBeginRendering(cmd, &ri);
    vkCmdBindPipeline(cmd, VK_PIPELINE_BIND_POINT_GRAPHICS, pipeline_);
    host::setViewport(cmd, color.width, color.height);
    FrameUniforms push{};  // this slot's buffer: the host waited for the slot's previous frame
    push.viewProj = p.viewProj;
    push.lightPos = glm::vec4(p.light.position[0], p.light.position[1], p.light.position[2],
                              p.light.type == tavs::LightType::Directional ? 1.0f : 0.0f);
    push.lightDir =
        glm::vec4(p.light.direction[0], p.light.direction[1], p.light.direction[2], std::cos(p.light.outerConeAngle));
    push.lightColor = glm::vec4(p.light.color[0] * p.light.intensity, p.light.color[1] * p.light.intensity,
                                p.light.color[2] * p.light.intensity, std::cos(p.light.innerConeAngle));
    push.sigmaT = glm::vec4(p.medium.sigmaA[0] + p.medium.sigmaS[0], p.medium.sigmaA[1] + p.medium.sigmaS[1],
                            p.medium.sigmaA[2] + p.medium.sigmaS[2], p.exposure);
    push.cameraPos = glm::vec4(p.cameraPos, p.showMask ? 2.0f : p.scatterOnly ? 1.0f : 0.0f);
    std::memcpy(uniforms_.at(slot).mapped, &push, sizeof push);
    VkDescriptorImageInfo ii{sampler_, scatter, VK_IMAGE_LAYOUT_SHADER_READ_ONLY_OPTIMAL};
    VkDescriptorImageInfo mi{sampler_, mask ? mask : scatter, VK_IMAGE_LAYOUT_SHADER_READ_ONLY_OPTIMAL};
    VkDescriptorBufferInfo bi{uniforms_[slot].buffer, 0, sizeof(FrameUniforms)};
    VkWriteDescriptorSet w[3] = {{VK_STRUCTURE_TYPE_WRITE_DESCRIPTOR_SET},
                                 {VK_STRUCTURE_TYPE_WRITE_DESCRIPTOR_SET},
                                 {VK_STRUCTURE_TYPE_WRITE_DESCRIPTOR_SET}};
    w[0].dstBinding = 0;
    w[0].descriptorCount = 1;
    w[0].descriptorType = VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER;
    w[0].pImageInfo = &ii;
    w[1].dstBinding = 1;
    w[1].descriptorCount = 1;
    w[1].descriptorType = VK_DESCRIPTOR_TYPE_UNIFORM_BUFFER;
    w[1].pBufferInfo = &bi;
    w[2].dstBinding = 2;
    w[2].descriptorCount = 1;
    w[2].descriptorType = VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER;
    w[2].pImageInfo = &mi;
    pushDescriptors_(cmd, VK_PIPELINE_BIND_POINT_GRAPHICS, layout_, 0, 3, w);
    Push draw{};
    for (const host::Draw& d : scene.draws) {
        const host::GpuMesh& m = meshes[d.primitive];
        draw.model = world[d.node];
        draw.baseColor = scene.primitives[d.primitive].color;
        vkCmdPushConstants(cmd, layout_, VK_SHADER_STAGE_VERTEX_BIT | VK_SHADER_STAGE_FRAGMENT_BIT, 0, sizeof draw,
                           &draw);
        VkDeviceSize offset = 0;
        vkCmdBindVertexBuffers(cmd, 0, 1, &m.vertices.buffer, &offset);
        vkCmdBindIndexBuffer(cmd, m.indices.buffer, 0, VK_INDEX_TYPE_UINT32);
        vkCmdDrawIndexed(cmd, m.indexCount, 1, 0, 0, 0);
    }
    vkCmdEndRendering(cmd);
    host::imageBarrier(cmd, color.image, VK_IMAGE_ASPECT_COLOR_BIT, VK_IMAGE_LAYOUT_COLOR_ATTACHMENT_OPTIMAL,
                       VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL, VK_PIPELINE_STAGE_2_COLOR_ATTACHMENT_OUTPUT_BIT,
                       VK_ACCESS_2_COLOR_ATTACHMENT_WRITE_BIT, VK_PIPELINE_STAGE_2_TRANSFER_BIT,
                       VK_ACCESS_2_TRANSFER_READ_BIT);
}

}  // namespace view
