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
}

}  // namespace tavs::vk
