// The pipeline layout both of tavs-view's passes use: one push-descriptor set (tavs requires
// VK_KHR_push_descriptor, so the host has it: no descriptor set to keep per frame in flight, and
// tavs's output views may change from frame to frame) and one push-constant range.
#pragma once
#include <span>

#include "host_vulkan.h"

namespace view {

struct PushLayout {
    VkDescriptorSetLayout set = VK_NULL_HANDLE;
    VkPipelineLayout pipeline = VK_NULL_HANDLE;
    PFN_vkCmdPushDescriptorSetKHR pushDescriptors = nullptr;
};

// Throws std::runtime_error on failure (nothing is left created).
PushLayout createPushLayout(const host::Device& device, std::span<const VkDescriptorSetLayoutBinding> bindings,
                            VkShaderStageFlags pushStages, uint32_t pushSize);
void destroyPushLayout(const host::Device& device, PushLayout& layout);

}  // namespace view
