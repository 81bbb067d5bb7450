// tavs-view's swapchain: recreated on resize (and after a minimise, once the framebuffer is non-zero).
#pragma once
#include <vector>

#include <vulkan/vulkan.h>

#include "host_vulkan.h"

namespace view {

class Swapchain {
public:
    Swapchain(const host::Device& device, VkSurfaceKHR surface) : device_(device), surface_(surface) {}
    ~Swapchain() { destroy(); }
    Swapchain(const Swapchain&) = delete;
    Swapchain& operator=(const Swapchain&) = delete;
    void create(uint32_t width, uint32_t height);  // the device must be idle
    VkSwapchainKHR handle() const { return swapchain_; }
    VkExtent2D extent() const { return extent_; }
    VkImage image(uint32_t i) const { return images_[i]; }
    VkSemaphore renderDone(uint32_t i) const { return renderDone_[i]; }  // one per image: present waits on it

private:
    void destroy();
    const host::Device& device_;
    VkSurfaceKHR surface_;
    VkSwapchainKHR swapchain_ = VK_NULL_HANDLE;
    VkExtent2D extent_{};
    std::vector<VkImage> images_;
    std::vector<VkSemaphore> renderDone_;
};

}  // namespace view
