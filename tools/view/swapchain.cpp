#include "swapchain.h"

#include <algorithm>
#include <stdexcept>

namespace view {

void Swapchain::create(uint32_t width, uint32_t height) {
    VkSurfaceCapabilitiesKHR caps{};
    HOST_CHECK(vkGetPhysicalDeviceSurfaceCapabilitiesKHR(device_.physical(), surface_, &caps));
    uint32_t n = 0;
    HOST_CHECK(vkGetPhysicalDeviceSurfaceFormatsKHR(device_.physical(), surface_, &n, nullptr));
    std::vector<VkSurfaceFormatKHR> formats(n);
    HOST_CHECK(vkGetPhysicalDeviceSurfaceFormatsKHR(device_.physical(), surface_, &n, formats.data()));
    if (formats.empty()) throw std::runtime_error("the surface has no formats");
    VkSurfaceFormatKHR format = formats[0];
    for (const auto& f : formats)
        if (f.format == VK_FORMAT_B8G8R8A8_UNORM || f.format == VK_FORMAT_R8G8B8A8_UNORM)
            format = f;  // the shader applies gamma
    if (!(caps.supportedUsageFlags & VK_IMAGE_USAGE_TRANSFER_DST_BIT))
        throw std::runtime_error("swapchain images cannot be blitted to");
    extent_ = caps.currentExtent.width != UINT32_MAX
                  ? caps.currentExtent
                  : VkExtent2D{std::clamp(width, caps.minImageExtent.width, caps.maxImageExtent.width),
                               std::clamp(height, caps.minImageExtent.height, caps.maxImageExtent.height)};
    VkSwapchainKHR old = swapchain_;
    VkSwapchainCreateInfoKHR ci{VK_STRUCTURE_TYPE_SWAPCHAIN_CREATE_INFO_KHR};
    ci.surface = surface_;
    ci.minImageCount = std::max(caps.minImageCount, 2u);
    if (caps.maxImageCount) ci.minImageCount = std::min(ci.minImageCount, caps.maxImageCount);
    ci.imageFormat = format.format;
    ci.imageColorSpace = format.colorSpace;
    ci.imageExtent = extent_;
    ci.imageArrayLayers = 1;
    ci.imageUsage = VK_IMAGE_USAGE_TRANSFER_DST_BIT;
    ci.imageSharingMode = VK_SHARING_MODE_EXCLUSIVE;
    ci.preTransform = caps.currentTransform;
    ci.compositeAlpha = (caps.supportedCompositeAlpha & VK_COMPOSITE_ALPHA_OPAQUE_BIT_KHR)
                            ? VK_COMPOSITE_ALPHA_OPAQUE_BIT_KHR
                            : VkCompositeAlphaFlagBitsKHR(caps.supportedCompositeAlpha & -caps.supportedCompositeAlpha);
    ci.presentMode = VK_PRESENT_MODE_FIFO_KHR;  // always supported
    ci.clipped = VK_TRUE;
    ci.oldSwapchain = old;
    VkSwapchainKHR fresh = VK_NULL_HANDLE;
    HOST_CHECK(vkCreateSwapchainKHR(device_.device(), &ci, nullptr, &fresh));
    destroy();  // the old one (retired by oldSwapchain) and its semaphores
    swapchain_ = fresh;
    HOST_CHECK(vkGetSwapchainImagesKHR(device_.device(), swapchain_, &n, nullptr));
    images_.resize(n);
    HOST_CHECK(vkGetSwapchainImagesKHR(device_.device(), swapchain_, &n, images_.data()));
    for (uint32_t i = 0; i < n; ++i) {
        VkSemaphoreCreateInfo sci{VK_STRUCTURE_TYPE_SEMAPHORE_CREATE_INFO};
        VkSemaphore s = VK_NULL_HANDLE;
        HOST_CHECK(vkCreateSemaphore(device_.device(), &sci, nullptr, &s));
        renderDone_.push_back(s);
    }
}

void Swapchain::destroy() {
    for (VkSemaphore s : renderDone_) vkDestroySemaphore(device_.device(), s, nullptr);
    renderDone_.clear();
    images_.clear();
    if (swapchain_) vkDestroySwapchainKHR(device_.device(), swapchain_, nullptr);
    swapchain_ = VK_NULL_HANDLE;
}

}  // namespace view
