#include "vk/check.h"

#include <cctype>

namespace tavs::vk {

const char* resultName(VkResult r) {
    switch (r) {
#define CASE(x) \
    case x: return #x;
        CASE(VK_SUCCESS)
        CASE(VK_NOT_READY)
        CASE(VK_TIMEOUT)
        CASE(VK_EVENT_SET)
        CASE(VK_EVENT_RESET)
        CASE(VK_INCOMPLETE)
        CASE(VK_ERROR_OUT_OF_HOST_MEMORY)
        CASE(VK_ERROR_OUT_OF_DEVICE_MEMORY)
        CASE(VK_ERROR_INITIALIZATION_FAILED)
        CASE(VK_ERROR_DEVICE_LOST)
        CASE(VK_ERROR_MEMORY_MAP_FAILED)
        CASE(VK_ERROR_LAYER_NOT_PRESENT)
        CASE(VK_ERROR_EXTENSION_NOT_PRESENT)
        CASE(VK_ERROR_FEATURE_NOT_PRESENT)
        CASE(VK_ERROR_INCOMPATIBLE_DRIVER)
        CASE(VK_ERROR_TOO_MANY_OBJECTS)
        CASE(VK_ERROR_FORMAT_NOT_SUPPORTED)
        CASE(VK_ERROR_FRAGMENTED_POOL)
        CASE(VK_ERROR_UNKNOWN)
        CASE(VK_ERROR_OUT_OF_POOL_MEMORY)
        CASE(VK_ERROR_INVALID_EXTERNAL_HANDLE)
        CASE(VK_ERROR_FRAGMENTATION)
        CASE(VK_ERROR_INVALID_OPAQUE_CAPTURE_ADDRESS)
        CASE(VK_PIPELINE_COMPILE_REQUIRED)
        CASE(VK_ERROR_SURFACE_LOST_KHR)
        CASE(VK_ERROR_NATIVE_WINDOW_IN_USE_KHR)
        CASE(VK_SUBOPTIMAL_KHR)
        CASE(VK_ERROR_OUT_OF_DATE_KHR)
        CASE(VK_ERROR_VALIDATION_FAILED_EXT)
#undef CASE
        default: return "VK_RESULT_UNKNOWN";
    }
}

void throwVulkan(const char* call, VkResult r) {
    // The macro hands us the whole expression ("ctx_->fn().vkCreateImage(dev, &info, ...)"): keep the entry
    // point's name, the first identifier "vk<Upper>...".
    const std::string text(call);
    auto identifier = [](char c) { return std::isalnum(static_cast<unsigned char>(c)) || c == '_'; };
    std::string name = text.substr(0, text.find('('));
    for (size_t i = 0; i + 2 < text.size(); ++i) {
        if (text.compare(i, 2, "vk") != 0 || !std::isupper(static_cast<unsigned char>(text[i + 2]))) continue;
        if (i > 0 && identifier(text[i - 1])) continue;
        size_t end = i;
        while (end < text.size() && identifier(text[end])) ++end;
        name = text.substr(i, end - i);
        break;
    }
    throw Error(ErrorKind::Vulkan, name + " failed: " + resultName(r) + " (" + std::to_string(int(r)) + ")",
                int32_t(r));
}

}  // namespace tavs::vk
