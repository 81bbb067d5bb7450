#include "push_layout.h"

#include <stdexcept>

namespace view {

PushLayout createPushLayout(const host::Device& device, std::span<const VkDescriptorSetLayoutBinding> bindings,
                            VkShaderStageFlags pushStages, uint32_t pushSize) {
    PushLayout l;
    l.pushDescriptors = reinterpret_cast<PFN_vkCmdPushDescriptorSetKHR>(
        vkGetDeviceProcAddr(device.device(), "vkCmdPushDescriptorSetKHR"));
    if (!l.pushDescriptors) throw std::runtime_error("vkCmdPushDescriptorSetKHR is missing");
    VkDescriptorSetLayoutCreateInfo dci{VK_STRUCTURE_TYPE_DESCRIPTOR_SET_LAYOUT_CREATE_INFO};
    dci.flags = VK_DESCRIPTOR_SET_LAYOUT_CREATE_PUSH_DESCRIPTOR_BIT_KHR;
    dci.bindingCount = uint32_t(bindings.size());
    dci.pBindings = bindings.data();
    HOST_CHECK(vkCreateDescriptorSetLayout(device.device(), &dci, nullptr, &l.set));
    const VkPushConstantRange push{pushStages, 0, pushSize};
    VkPipelineLayoutCreateInfo lci{VK_STRUCTURE_TYPE_PIPELINE_LAYOUT_CREATE_INFO};
    lci.setLayoutCount = 1;
    lci.pSetLayouts = &l.set;
    lci.pushConstantRangeCount = 1;
    lci.pPushConstantRanges = &push;
    try {
        HOST_CHECK(vkCreatePipelineLayout(device.device(), &lci, nullptr, &l.pipeline));
    } catch (...) {
        vkDestroyDescriptorSetLayout(device.device(), l.set, nullptr);
        throw;
    }
    return l;
}

void destroyPushLayout(const host::Device& device, PushLayout& l) {
    if (l.pipeline) vkDestroyPipelineLayout(device.device(), l.pipeline, nullptr);
    if (l.set) vkDestroyDescriptorSetLayout(device.device(), l.set, nullptr);
    l = {};
}

}  // namespace view
