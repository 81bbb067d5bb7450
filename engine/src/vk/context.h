// The Vulkan device tavs renders with: either created here (headless, no window or surface: the tools
// and tests) or adopted from handles a host engine already owns. An adopted device is never destroyed,
// and nothing is submitted on it by tavs.
#pragma once
#include <atomic>
#include <cstdint>
#include <memory>
#include <mutex>
#include <string>
#include <vector>

#include <vulkan/vulkan.h>

#include "vk/dispatch.h"

namespace tavs::vk {

// The features and extensions tavs requires of every device, owned or adopted (checkRequirements checks
// the same list). Resets all three structs, links f2 -> v12 -> v13 (v13.pNext null) and sets the flags.
void requiredFeatures(VkPhysicalDeviceFeatures2& f2, VkPhysicalDeviceVulkan12Features& v12,
                      VkPhysicalDeviceVulkan13Features& v13);
extern const char* const kRequiredDeviceExtensions[];
extern const uint32_t kRequiredDeviceExtensionCount;

struct HeadlessOptions {
    // Khronos validation layer with synchronization validation and a debug messenger that counts
    // errors. Default: on when TAVS_VALIDATION=1 in the environment or in debug builds.
    bool validation = defaultValidation();
    std::string preferredDevice;  // substring of deviceName; empty = env TAVS_DEVICE or the first suitable
    bool quiet = false;           // do not print the device line
    // Loads the device's entry points through this instead of the loader's vkGetDeviceProcAddr (tests
    // interpose on it to inject failures); null: the loader's.
    PFN_vkGetDeviceProcAddr getDeviceProcAddr = nullptr;
    static bool defaultValidation();
};

struct AdoptInfo {
    VkInstance instance = VK_NULL_HANDLE;
    VkPhysicalDevice physicalDevice = VK_NULL_HANDLE;
    VkDevice device = VK_NULL_HANDLE;
    uint32_t queueFamily = 0;
    PFN_vkGetInstanceProcAddr getInstanceProcAddr = nullptr;
    PFN_vkGetDeviceProcAddr getDeviceProcAddr = nullptr;
    bool occlusionQueryPreciseEnabled = false;  // the host enabled VkPhysicalDeviceFeatures::occlusionQueryPrecise
    const VkAllocationCallbacks* allocator = nullptr;  // used for every object tavs creates on the device
};

struct DeviceInfo {
    std::string deviceName;
    std::string driverName;
    std::string driverInfo;
    uint32_t apiVersion = 0;
    float timestampPeriod = 1.0f;     // ns per tick
    uint32_t timestampValidBits = 0;  // of the queue family we use
    VkPhysicalDeviceLimits limits{};
    VkPhysicalDeviceMemoryProperties memory{};
    bool preciseOcclusion = false;  // occlusion queries count samples (else they only say "some")
};

class Context {
public:
    static std::unique_ptr<Context> createHeadless(const HeadlessOptions& options = {});
    static std::unique_ptr<Context> adopt(const AdoptInfo& info);
    ~Context();
    Context(const Context&) = delete;
    Context& operator=(const Context&) = delete;

    const Dispatch& fn() const { return d_; }
    VkInstance instance() const { return instance_; }
    VkPhysicalDevice physicalDevice() const { return physical_; }
    VkDevice device() const { return device_; }
    uint32_t queueFamily() const { return queueFamily_; }
    VkQueue queue() const { return queue_; }  // owned contexts only
    bool ownsDevice() const { return ownsDevice_; }
    // Host allocation callbacks for every object tavs creates and destroys (nullptr: the driver's).
    const VkAllocationCallbacks* allocator() const { return allocator_; }
    const DeviceInfo& info() const { return info_; }
    bool debugLabels() const { return d_.vkCmdBeginDebugUtilsLabelEXT != nullptr; }
    void setName(VkObjectType type, uint64_t handle, const std::string& name) const;

    // Validation messages seen by our messenger (owned contexts with validation on).
    bool validationEnabled() const { return messenger_ != VK_NULL_HANDLE; }
    uint32_t validationErrorCount() const { return validationErrors_.load(); }
    std::vector<std::string> validationMessages() const;

    // Checks the device meets tavs's requirements (Vulkan 1.3, requiredFeatures(), the required device
    // extensions, a graphics+compute queue with timestamps); reports what is missing.
    static void checkRequirements(const Dispatch& d, VkPhysicalDevice pd, std::string* whyNot);

private:
    Context() = default;
    void finishSetup();
    static VKAPI_ATTR VkBool32 VKAPI_CALL messengerCallback(VkDebugUtilsMessageSeverityFlagBitsEXT severity,
                                                            VkDebugUtilsMessageTypeFlagsEXT types,
                                                            const VkDebugUtilsMessengerCallbackDataEXT* data,
                                                            void* user);

    Dispatch d_{};
    VkInstance instance_ = VK_NULL_HANDLE;
    VkPhysicalDevice physical_ = VK_NULL_HANDLE;
    VkDevice device_ = VK_NULL_HANDLE;
    VkQueue queue_ = VK_NULL_HANDLE;
    uint32_t queueFamily_ = 0;
    bool ownsDevice_ = false;
    const VkAllocationCallbacks* allocator_ = nullptr;
    VkDebugUtilsMessengerEXT messenger_ = VK_NULL_HANDLE;
    DeviceInfo info_{};
    std::atomic<uint32_t> validationErrors_{0};
    mutable std::mutex messagesMutex_;
    std::vector<std::string> messages_;
};

}  // namespace tavs::vk
