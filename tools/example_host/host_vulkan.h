// The example host's Vulkan device: its own VkInstance (optionally with the Khronos validation layer,
// synchronization validation and a debug messenger that counts errors), its own VkDevice with the
// features tavs requires (tavs/tavs.h lists them), its queue, and small image / buffer helpers.
// Every call is checked; failures throw std::runtime_error (the host's policy, not tavs's).
#pragma once
#include <atomic>
#include <cstdint>
#include <functional>
#include <string>
#include <vector>

#include <vulkan/vulkan.h>

#include "tavs/tavs.h"

namespace host {

void check(VkResult r, const char* call, const char* file, int line);
#define HOST_CHECK(call) ::host::check((call), #call, __FILE__, __LINE__)

struct DeviceOptions {
    bool validation = false;                      // layer + sync validation + counting messenger
    std::vector<const char*> instanceExtensions;  // e.g. glfwGetRequiredInstanceExtensions()
    bool swapchain = false;                       // enable VK_KHR_swapchain
    // Queue family filter (presentation support, for a windowed host); null = any graphics family.
    std::function<bool(VkInstance, VkPhysicalDevice, uint32_t)> familyOk;
    std::string preferredDevice = "llvmpipe";  // substring of deviceName, preferred when present
};

struct Image {
    VkImage image = VK_NULL_HANDLE;
    VkDeviceMemory memory = VK_NULL_HANDLE;
    VkImageView view = VK_NULL_HANDLE;
    VkFormat format = VK_FORMAT_UNDEFINED;
    uint32_t width = 0, height = 0;
};

struct Buffer {
    VkBuffer buffer = VK_NULL_HANDLE;
    VkDeviceMemory memory = VK_NULL_HANDLE;
    void* mapped = nullptr;  // host-visible, coherent, persistently mapped
    VkDeviceSize size = 0;
};

class Device {
public:
    explicit Device(const DeviceOptions& options);
    ~Device();
    Device(const Device&) = delete;
    Device& operator=(const Device&) = delete;

    VkInstance instance() const { return instance_; }
    VkPhysicalDevice physical() const { return physical_; }
    VkDevice device() const { return device_; }
    uint32_t family() const { return family_; }
    VkQueue queue() const { return queue_; }
    const std::string& deviceName() const { return deviceName_; }
    // Errors the host's own messenger saw (validation on), including those caused by tavs's commands.
    uint32_t validationErrors() const { return errors_.load(); }
    bool validationEnabled() const { return messenger_ != VK_NULL_HANDLE; }

    // What tavs::createPass needs from this device.
    tavs::HostDevice hostDevice(uint32_t framesInFlight) const;

    Image createImage(VkFormat format, uint32_t width, uint32_t height, VkImageUsageFlags usage,
                      VkImageAspectFlags aspect) const;
    void destroy(Image& image) const;
    Buffer createBuffer(VkDeviceSize size, VkBufferUsageFlags usage) const;  // host-visible (an example: no staging)
    void destroy(Buffer& buffer) const;

    // Records with `fill`, submits and waits (uploads, readbacks outside the frame loop).
    void submitAndWait(const std::function<void(VkCommandBuffer)>& fill) const;

private:
    static VKAPI_ATTR VkBool32 VKAPI_CALL messenger(VkDebugUtilsMessageSeverityFlagBitsEXT severity,
                                                    VkDebugUtilsMessageTypeFlagsEXT types,
                                                    const VkDebugUtilsMessengerCallbackDataEXT* data, void* user);
    // Memory of the first type that `req` allows and that has `flags`.
    VkDeviceMemory allocate(const VkMemoryRequirements& req, VkMemoryPropertyFlags flags) const;
    void release();

    VkInstance instance_ = VK_NULL_HANDLE;
    VkDebugUtilsMessengerEXT messenger_ = VK_NULL_HANDLE;
    VkPhysicalDevice physical_ = VK_NULL_HANDLE;
    VkDevice device_ = VK_NULL_HANDLE;
    uint32_t family_ = 0;
    VkQueue queue_ = VK_NULL_HANDLE;
    VkCommandPool pool_ = VK_NULL_HANDLE;  // submitAndWait's
    bool preciseOcclusion_ = false;
    std::string deviceName_;
    std::atomic<uint32_t> errors_{0};
};

// A pipeline barrier on one image (synchronization2).
void imageBarrier(VkCommandBuffer cmd, VkImage image, VkImageAspectFlags aspect, VkImageLayout from, VkImageLayout to,
                  VkPipelineStageFlags2 srcStage, VkAccessFlags2 srcAccess, VkPipelineStageFlags2 dstStage,
                  VkAccessFlags2 dstAccess);

// Copies a 2D colour image of `bytesPerTexel`-byte texels (in `layout`, readable by `stage`/`access`
// reads, left there) to host memory, row 0 at the top; waits for the device.
std::vector<uint8_t> readImage(const Device& device, VkImage image, uint32_t width, uint32_t height,
                               uint32_t bytesPerTexel, VkImageLayout layout, VkPipelineStageFlags2 stage,
                               VkAccessFlags2 access);
// readImage of an RGBA32F image, as floats.
std::vector<float> readRgba32f(const Device& device, VkImage image, uint32_t width, uint32_t height,
                               VkImageLayout layout, VkPipelineStageFlags2 stage, VkAccessFlags2 access);

}  // namespace host
