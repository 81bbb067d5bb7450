#include "compose_pass.h"

#include <stdexcept>

#include <glm/glm.hpp>

#include "shaders/embedded.h"

namespace view {
namespace {

struct Push {
    glm::uvec4 params;  // width, height, mode, tint the mask
    glm::vec4 exposure;
};
static_assert(sizeof(Push) == 32, "Push must match view_compose.comp");

}  // namespace

ComposePass::ComposePass(const host::Device& device) : device_(device) {
    const VkDevice d = device.device();
    VkSamplerCreateInfo sci{VK_STRUCTURE_TYPE_SAMPLER_CREATE_INFO};
    sci.magFilter = sci.minFilter = VK_FILTER_NEAREST;
    sci.addressModeU = sci.addressModeV = sci.addressModeW = VK_SAMPLER_ADDRESS_MODE_CLAMP_TO_EDGE;
    HOST_CHECK(vkCreateSampler(d, &sci, nullptr, &sampler_));
    VkDescriptorSetLayoutBinding b[4] = {
        {0, VK_DESCRIPTOR_TYPE_STORAGE_IMAGE, 1, VK_SHADER_STAGE_COMPUTE_BIT, nullptr},
        {1, VK_DESCRIPTOR_TYPE_STORAGE_IMAGE, 1, VK_SHADER_STAGE_COMPUTE_BIT, nullptr},
        {2, VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER, 1, VK_SHADER_STAGE_COMPUTE_BIT, nullptr},
        {3, VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER, 1, VK_SHADER_STAGE_COMPUTE_BIT, nullptr}};
    layout_ = createPushLayout(device, b, VK_SHADER_STAGE_COMPUTE_BIT, sizeof(Push));
    VkComputePipelineCreateInfo pci{VK_STRUCTURE_TYPE_COMPUTE_PIPELINE_CREATE_INFO};
    pci.stage.sType = VK_STRUCTURE_TYPE_PIPELINE_SHADER_STAGE_CREATE_INFO;
    pci.stage.stage = VK_SHADER_STAGE_COMPUTE_BIT;
    pci.stage.module = host::createShader(device, tavs::shaders::view_compose_comp());
    pci.stage.pName = "main";
    pci.layout = layout_.pipeline;
    const VkResult r = vkCreateComputePipelines(d, VK_NULL_HANDLE, 1, &pci, nullptr, &pipeline_);
    vkDestroyShaderModule(d, pci.stage.module, nullptr);
    HOST_CHECK(r);
}

ComposePass::~ComposePass() {
    const VkDevice d = device_.device();
    if (pipeline_) vkDestroyPipeline(d, pipeline_, nullptr);
    destroyPushLayout(device_, layout_);
    if (sampler_) vkDestroySampler(d, sampler_, nullptr);
}

void ComposePass::record(VkCommandBuffer cmd, const host::Image& radiance, const host::Image& display,
                         VkImageView scatter, VkImageView mask, const ComposeParams& p) const {
    host::imageBarrier(cmd, radiance.image, VK_IMAGE_ASPECT_COLOR_BIT, VK_IMAGE_LAYOUT_COLOR_ATTACHMENT_OPTIMAL,
                       VK_IMAGE_LAYOUT_GENERAL, VK_PIPELINE_STAGE_2_COLOR_ATTACHMENT_OUTPUT_BIT,
                       VK_ACCESS_2_COLOR_ATTACHMENT_WRITE_BIT, VK_PIPELINE_STAGE_2_COMPUTE_SHADER_BIT,
                       VK_ACCESS_2_SHADER_STORAGE_READ_BIT | VK_ACCESS_2_SHADER_STORAGE_WRITE_BIT);
    // The previous frame's blit / readback read the display image and its compose pass wrote it.
    host::imageBarrier(
        cmd, display.image, VK_IMAGE_ASPECT_COLOR_BIT, VK_IMAGE_LAYOUT_UNDEFINED, VK_IMAGE_LAYOUT_GENERAL,
        VK_PIPELINE_STAGE_2_COMPUTE_SHADER_BIT | VK_PIPELINE_STAGE_2_TRANSFER_BIT, VK_ACCESS_2_SHADER_STORAGE_WRITE_BIT,
        VK_PIPELINE_STAGE_2_COMPUTE_SHADER_BIT, VK_ACCESS_2_SHADER_STORAGE_WRITE_BIT);
    vkCmdBindPipeline(cmd, VK_PIPELINE_BIND_POINT_COMPUTE, pipeline_);
    VkDescriptorImageInfo images[4] = {{VK_NULL_HANDLE, radiance.view, VK_IMAGE_LAYOUT_GENERAL},
                                       {VK_NULL_HANDLE, display.view, VK_IMAGE_LAYOUT_GENERAL},
                                       {sampler_, scatter, VK_IMAGE_LAYOUT_SHADER_READ_ONLY_OPTIMAL},
                                       {sampler_, mask ? mask : scatter, VK_IMAGE_LAYOUT_SHADER_READ_ONLY_OPTIMAL}};
    VkWriteDescriptorSet w[4];
    for (uint32_t i = 0; i < 4; ++i) {
        w[i] = {VK_STRUCTURE_TYPE_WRITE_DESCRIPTOR_SET};
        w[i].dstBinding = i;
        w[i].descriptorCount = 1;
        w[i].descriptorType = i < 2 ? VK_DESCRIPTOR_TYPE_STORAGE_IMAGE : VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER;
        w[i].pImageInfo = &images[i];
    }
    layout_.pushDescriptors(cmd, VK_PIPELINE_BIND_POINT_COMPUTE, layout_.pipeline, 0, 4, w);
    const Push push{glm::uvec4(radiance.width, radiance.height, uint32_t(p.mode), p.showMask && mask ? 1u : 0u),
                    glm::vec4(p.exposure, 0.0f, 0.0f, 0.0f)};
    vkCmdPushConstants(cmd, layout_.pipeline, VK_SHADER_STAGE_COMPUTE_BIT, 0, sizeof push, &push);
    vkCmdDispatch(cmd, (radiance.width + 7) / 8, (radiance.height + 7) / 8, 1);
    for (const host::Image* img : {&radiance, &display})
        host::imageBarrier(cmd, img->image, VK_IMAGE_ASPECT_COLOR_BIT, VK_IMAGE_LAYOUT_GENERAL,
                           VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL, VK_PIPELINE_STAGE_2_COMPUTE_SHADER_BIT,
                           VK_ACCESS_2_SHADER_STORAGE_WRITE_BIT, VK_PIPELINE_STAGE_2_TRANSFER_BIT,
                           VK_ACCESS_2_TRANSFER_READ_BIT);
}

}  // namespace view
