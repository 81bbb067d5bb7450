// Every VkResult is checked; a failure throws tavs::Error(Vulkan) naming the call and the result, and
// carrying the VkResult (Error::vkResult()) for callers that decide by it.
#pragma once
#include <string>

#include <vulkan/vulkan.h>

#include "core/error.h"

namespace tavs::vk {

const char* resultName(VkResult r);

[[noreturn]] void throwVulkan(const char* call, VkResult r);

inline void check(VkResult r, const char* call) {
    if (r != VK_SUCCESS) throwVulkan(call, r);
}

}  // namespace tavs::vk

// TAVS_VK(d.vkCreateImage(...)) -> "vkCreateImage(...) failed: VK_ERROR_OUT_OF_DEVICE_MEMORY"
#define TAVS_VK(call) ::tavs::vk::check((call), #call)
