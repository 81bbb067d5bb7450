// The public Status for an internal error, decided by its kind and VkResult only. Inline so the API
// tests can check the table without the library exporting it.
#pragma once
#include <vulkan/vulkan.h>

#include "core/error.h"
#include "tavs/tavs.h"

namespace tavs {

// The VkResult decides first where it names the outcome (a lost device is lost whatever the call was
// doing, and the pass latches on DeviceLost); otherwise the kind does.
constexpr Status statusFor(ErrorKind kind, int32_t vkResult) {
    switch (VkResult(vkResult)) {
        case VK_ERROR_DEVICE_LOST: return Status::DeviceLost;
        case VK_ERROR_OUT_OF_HOST_MEMORY:
        case VK_ERROR_OUT_OF_DEVICE_MEMORY: return Status::OutOfMemory;
        case VK_ERROR_FEATURE_NOT_PRESENT:
        case VK_ERROR_EXTENSION_NOT_PRESENT:
        case VK_ERROR_FORMAT_NOT_SUPPORTED: return Status::Unsupported;
        default: break;
    }
    switch (kind) {
        case ErrorKind::BadInput: return Status::InvalidArgument;
        case ErrorKind::Unsupported: return Status::Unsupported;
        case ErrorKind::Vulkan: return Status::VulkanError;
        case ErrorKind::Runtime: return Status::InternalError;
    }
    return Status::InternalError;
}

inline Status statusFor(const Error& e) { return statusFor(e.kind(), e.vkResult()); }

}  // namespace tavs
