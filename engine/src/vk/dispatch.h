// Function tables for the instance and device tavs works with. Loaded from the vkGetInstanceProcAddr /
// vkGetDeviceProcAddr we are handed, never from global prototypes, so the host's loader and layers apply.
#pragma once
#include <vulkan/vulkan.h>

namespace tavs::vk {

struct Dispatch {
#define TAVS_INSTANCE_FN(name) PFN_##name name = nullptr;
#define TAVS_INSTANCE_FN_OPTIONAL(name) PFN_##name name = nullptr;
#define TAVS_DEVICE_FN(name) PFN_##name name = nullptr;
#define TAVS_DEVICE_FN_OPTIONAL(name) PFN_##name name = nullptr;
#include "vk/dispatch_list.inl"

    // Throws tavs::Error naming the first required entry point that could not be loaded.
    void loadInstance(PFN_vkGetInstanceProcAddr gipa, VkInstance instance);
    void loadDevice(PFN_vkGetDeviceProcAddr gdpa, VkDevice device);
};

}  // namespace tavs::vk
