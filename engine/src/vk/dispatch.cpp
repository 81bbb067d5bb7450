#include "vk/dispatch.h"

#include <string>

#include "core/error.h"

namespace tavs::vk {

void Dispatch::loadInstance(PFN_vkGetInstanceProcAddr gipa, VkInstance instance) {
    if (!gipa) throw Error(ErrorKind::Vulkan, "vkGetInstanceProcAddr is null");
#define TAVS_INSTANCE_FN(name)                                  \
    name = reinterpret_cast<PFN_##name>(gipa(instance, #name)); \
    if (!name) throwUnsupported(std::string("Vulkan entry point not found: ") + #name);
#define TAVS_INSTANCE_FN_OPTIONAL(name) name = reinterpret_cast<PFN_##name>(gipa(instance, #name));
#include "vk/dispatch_list.inl"
}

void Dispatch::loadDevice(PFN_vkGetDeviceProcAddr gdpa, VkDevice device) {
    if (!gdpa) throw Error(ErrorKind::Vulkan, "vkGetDeviceProcAddr is null");
#define TAVS_DEVICE_FN(name)                                  \
    name = reinterpret_cast<PFN_##name>(gdpa(device, #name)); \
    if (!name) throwUnsupported(std::string("Vulkan device entry point not found: ") + #name);
#define TAVS_DEVICE_FN_OPTIONAL(name) name = reinterpret_cast<PFN_##name>(gdpa(device, #name));
#include "vk/dispatch_list.inl"
    // The label commands are instance-extension commands on a command buffer: when the instance has
    // them, take the device's own entry points (no loader trampoline, and a host's or a test's
    // vkGetDeviceProcAddr sees every label tavs records).
    if (vkCmdBeginDebugUtilsLabelEXT && vkCmdEndDebugUtilsLabelEXT) {
        auto begin = reinterpret_cast<PFN_vkCmdBeginDebugUtilsLabelEXT>(gdpa(device, "vkCmdBeginDebugUtilsLabelEXT"));
        auto end = reinterpret_cast<PFN_vkCmdEndDebugUtilsLabelEXT>(gdpa(device, "vkCmdEndDebugUtilsLabelEXT"));
        if (begin && end) {
            vkCmdBeginDebugUtilsLabelEXT = begin;
            vkCmdEndDebugUtilsLabelEXT = end;
        }
    }
}

}  // namespace tavs::vk
