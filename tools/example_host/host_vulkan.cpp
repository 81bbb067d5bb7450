#include "host_vulkan.h"

#include <cstdio>
#include <cstring>
#include <stdexcept>

namespace host {

void check(VkResult r, const char* call, const char* file, int line) {
    if (r != VK_SUCCESS)
        throw std::runtime_error(std::string(call) + " failed with VkResult " + std::to_string(int(r)) + " at " + file +
                                 ":" + std::to_string(line));
}

VKAPI_ATTR VkBool32 VKAPI_CALL Device::messenger(VkDebugUtilsMessageSeverityFlagBitsEXT severity,
                                                 VkDebugUtilsMessageTypeFlagsEXT,
                                                 const VkDebugUtilsMessengerCallbackDataEXT* data, void* user) {
    if (severity & VK_DEBUG_UTILS_MESSAGE_SEVERITY_ERROR_BIT_EXT) {
        static_cast<Device*>(user)->errors_.fetch_add(1);
        std::fprintf(stderr, "host messenger: validation error: %s\n", data->pMessage ? data->pMessage : "");
    }
    return VK_FALSE;
}

Device::Device(const DeviceOptions& o) {
    std::vector<const char*> extensions = o.instanceExtensions, layers;
    VkValidationFeatureEnableEXT enables[] = {VK_VALIDATION_FEATURE_ENABLE_SYNCHRONIZATION_VALIDATION_EXT};
    VkValidationFeaturesEXT features{VK_STRUCTURE_TYPE_VALIDATION_FEATURES_EXT};
    features.enabledValidationFeatureCount = 1;
    features.pEnabledValidationFeatures = enables;
    VkDebugUtilsMessengerCreateInfoEXT mci{VK_STRUCTURE_TYPE_DEBUG_UTILS_MESSENGER_CREATE_INFO_EXT, &features};
    mci.messageSeverity =
        VK_DEBUG_UTILS_MESSAGE_SEVERITY_WARNING_BIT_EXT | VK_DEBUG_UTILS_MESSAGE_SEVERITY_ERROR_BIT_EXT;
    mci.messageType = VK_DEBUG_UTILS_MESSAGE_TYPE_GENERAL_BIT_EXT | VK_DEBUG_UTILS_MESSAGE_TYPE_VALIDATION_BIT_EXT;
    mci.pfnUserCallback = &Device::messenger;
    mci.pUserData = this;
    if (o.validation) {
        layers.push_back("VK_LAYER_KHRONOS_validation");
        extensions.push_back(VK_EXT_DEBUG_UTILS_EXTENSION_NAME);
        extensions.push_back(VK_EXT_VALIDATION_FEATURES_EXTENSION_NAME);
    }
    VkApplicationInfo app{VK_STRUCTURE_TYPE_APPLICATION_INFO};
    app.pApplicationName = "tavs example host";
    app.apiVersion = VK_API_VERSION_1_3;
    VkInstanceCreateInfo ici{VK_STRUCTURE_TYPE_INSTANCE_CREATE_INFO, o.validation ? &mci : nullptr};
    ici.pApplicationInfo = &app;
    ici.enabledLayerCount = uint32_t(layers.size());
    ici.ppEnabledLayerNames = layers.data();
    ici.enabledExtensionCount = uint32_t(extensions.size());
    ici.ppEnabledExtensionNames = extensions.data();
    HOST_CHECK(vkCreateInstance(&ici, nullptr, &instance_));
    try {
        if (o.validation) {
            auto create = reinterpret_cast<PFN_vkCreateDebugUtilsMessengerEXT>(
                vkGetInstanceProcAddr(instance_, "vkCreateDebugUtilsMessengerEXT"));
            if (!create) throw std::runtime_error("vkCreateDebugUtilsMessengerEXT is missing");
            mci.pNext = nullptr;
            HOST_CHECK(create(instance_, &mci, nullptr, &messenger_));
        }
        uint32_t n = 0;
        HOST_CHECK(vkEnumeratePhysicalDevices(instance_, &n, nullptr));
        std::vector<VkPhysicalDevice> devices(n);
        HOST_CHECK(vkEnumeratePhysicalDevices(instance_, &n, devices.data()));
        uint32_t bestScore = 0;
        for (VkPhysicalDevice pd : devices) {
            VkPhysicalDeviceProperties p{};
            vkGetPhysicalDeviceProperties(pd, &p);
            if (tavs::checkDeviceSupport(instance_, pd, vkGetInstanceProcAddr) != tavs::Status::Ok) continue;
            uint32_t nf = 0;
            vkGetPhysicalDeviceQueueFamilyProperties(pd, &nf, nullptr);
            std::vector<VkQueueFamilyProperties> fam(nf);
            vkGetPhysicalDeviceQueueFamilyProperties(pd, &nf, fam.data());
            for (uint32_t i = 0; i < nf; ++i) {
                if (!(fam[i].queueFlags & VK_QUEUE_GRAPHICS_BIT) || fam[i].timestampValidBits == 0) continue;
                if (o.familyOk && !o.familyOk(instance_, pd, i)) continue;
                const uint32_t score =
                    1 + (!o.preferredDevice.empty() && std::strstr(p.deviceName, o.preferredDevice.c_str()) ? 1 : 0);
                if (score > bestScore) {
                    bestScore = score;
                    physical_ = pd;
                    family_ = i;
                    deviceName_ = p.deviceName;
                }
                break;
            }
        }
        if (!physical_) throw std::runtime_error("no device tavs supports with a suitable graphics queue");

        // The features tavs requires, and precise occlusion queries where supported.
        VkPhysicalDeviceFeatures supported{};
        vkGetPhysicalDeviceFeatures(physical_, &supported);
        tavs::RequiredDeviceFeatures required;
        tavs::requiredDeviceFeatures(&required);
        required.features2.features.occlusionQueryPrecise = supported.occlusionQueryPrecise;
        preciseOcclusion_ = supported.occlusionQueryPrecise;
        std::vector<const char*> deviceExtensions(required.extensions, required.extensions + required.extensionCount);
        if (o.swapchain) deviceExtensions.push_back(VK_KHR_SWAPCHAIN_EXTENSION_NAME);
        float priority = 1.0f;
        VkDeviceQueueCreateInfo qci{VK_STRUCTURE_TYPE_DEVICE_QUEUE_CREATE_INFO};
        qci.queueFamilyIndex = family_;
        qci.queueCount = 1;
        qci.pQueuePriorities = &priority;
        VkDeviceCreateInfo dci{VK_STRUCTURE_TYPE_DEVICE_CREATE_INFO, &required.features2};
        dci.queueCreateInfoCount = 1;
        dci.pQueueCreateInfos = &qci;
        dci.enabledExtensionCount = uint32_t(deviceExtensions.size());
        dci.ppEnabledExtensionNames = deviceExtensions.data();
        HOST_CHECK(vkCreateDevice(physical_, &dci, nullptr, &device_));
        vkGetDeviceQueue(device_, family_, 0, &queue_);
        VkCommandPoolCreateInfo pci{VK_STRUCTURE_TYPE_COMMAND_POOL_CREATE_INFO};
        pci.flags = VK_COMMAND_POOL_CREATE_TRANSIENT_BIT;
        pci.queueFamilyIndex = family_;
        HOST_CHECK(vkCreateCommandPool(device_, &pci, nullptr, &pool_));
    } catch (...) {
        release();
        throw;
    }
}

Device::~Device() { release(); }

void Device::release() {
    if (device_) {
        vkDeviceWaitIdle(device_);
        if (pool_) vkDestroyCommandPool(device_, pool_, nullptr);
        vkDestroyDevice(device_, nullptr);
        device_ = VK_NULL_HANDLE;
    }
    if (messenger_) {
        auto destroyMessenger = reinterpret_cast<PFN_vkDestroyDebugUtilsMessengerEXT>(
            vkGetInstanceProcAddr(instance_, "vkDestroyDebugUtilsMessengerEXT"));
        if (destroyMessenger) destroyMessenger(instance_, messenger_, nullptr);
        messenger_ = VK_NULL_HANDLE;
    }
    if (instance_) vkDestroyInstance(instance_, nullptr);
    instance_ = VK_NULL_HANDLE;
}

tavs::HostDevice Device::hostDevice(uint32_t framesInFlight) const {
    tavs::HostDevice d;  // headerVersion = TAVS_VERSION: the header this host was compiled with
    d.instance = instance_;
    d.physicalDevice = physical_;
    d.device = device_;
    d.queueFamily = family_;
    d.getInstanceProcAddr = vkGetInstanceProcAddr;
    d.getDeviceProcAddr = vkGetDeviceProcAddr;
    d.framesInFlight = framesInFlight;
    d.occlusionQueryPreciseEnabled = preciseOcclusion_;
    return d;
}

VkDeviceMemory Device::allocate(const VkMemoryRequirements& req, VkMemoryPropertyFlags flags) const {
    VkPhysicalDeviceMemoryProperties mp{};
    vkGetPhysicalDeviceMemoryProperties(physical_, &mp);
    auto suitable = [&](uint32_t i) {
        return (req.memoryTypeBits & (1u << i)) && (mp.memoryTypes[i].propertyFlags & flags) == flags;
    };
    uint32_t type = 0;
    while (type < mp.memoryTypeCount && !suitable(type)) ++type;
    if (type == mp.memoryTypeCount) throw std::runtime_error("no suitable memory type");
    VkMemoryAllocateInfo mai{VK_STRUCTURE_TYPE_MEMORY_ALLOCATE_INFO};
    mai.allocationSize = req.size;
    mai.memoryTypeIndex = type;
    VkDeviceMemory memory = VK_NULL_HANDLE;
    HOST_CHECK(vkAllocateMemory(device_, &mai, nullptr, &memory));
    return memory;
}

Image Device::createImage(VkFormat format, uint32_t width, uint32_t height, VkImageUsageFlags usage,
                          VkImageAspectFlags aspect) const {
    Image img;
    img.format = format;
    img.width = width;
    img.height = height;
    VkImageCreateInfo ici{VK_STRUCTURE_TYPE_IMAGE_CREATE_INFO};
    ici.imageType = VK_IMAGE_TYPE_2D;
    ici.format = format;
    ici.extent = {width, height, 1};
    ici.mipLevels = 1;
    ici.arrayLayers = 1;
    ici.samples = VK_SAMPLE_COUNT_1_BIT;
    ici.tiling = VK_IMAGE_TILING_OPTIMAL;
    ici.usage = usage;
    ici.initialLayout = VK_IMAGE_LAYOUT_UNDEFINED;
    HOST_CHECK(vkCreateImage(device_, &ici, nullptr, &img.image));
    try {
        VkMemoryRequirements req{};
        vkGetImageMemoryRequirements(device_, img.image, &req);
        img.memory = allocate(req, VK_MEMORY_PROPERTY_DEVICE_LOCAL_BIT);
        HOST_CHECK(vkBindImageMemory(device_, img.image, img.memory, 0));
        VkImageViewCreateInfo vci{VK_STRUCTURE_TYPE_IMAGE_VIEW_CREATE_INFO};
        vci.image = img.image;
        vci.viewType = VK_IMAGE_VIEW_TYPE_2D;
        vci.format = format;
        vci.subresourceRange = {aspect, 0, 1, 0, 1};
        HOST_CHECK(vkCreateImageView(device_, &vci, nullptr, &img.view));
    } catch (...) {
        destroy(img);
        throw;
    }
    return img;
}

void Device::destroy(Image& img) const {
    if (img.view) vkDestroyImageView(device_, img.view, nullptr);
    if (img.image) vkDestroyImage(device_, img.image, nullptr);
    if (img.memory) vkFreeMemory(device_, img.memory, nullptr);
    img = Image{};
}

Buffer Device::createBuffer(VkDeviceSize size, VkBufferUsageFlags usage) const {
    Buffer b;
    b.size = size;
    VkBufferCreateInfo bci{VK_STRUCTURE_TYPE_BUFFER_CREATE_INFO};
    bci.size = size;
    bci.usage = usage;
    HOST_CHECK(vkCreateBuffer(device_, &bci, nullptr, &b.buffer));
    try {
        VkMemoryRequirements req{};
        vkGetBufferMemoryRequirements(device_, b.buffer, &req);
        b.memory = allocate(req, VK_MEMORY_PROPERTY_HOST_VISIBLE_BIT | VK_MEMORY_PROPERTY_HOST_COHERENT_BIT);
        HOST_CHECK(vkBindBufferMemory(device_, b.buffer, b.memory, 0));
        HOST_CHECK(vkMapMemory(device_, b.memory, 0, VK_WHOLE_SIZE, 0, &b.mapped));
    } catch (...) {
        destroy(b);
        throw;
    }
    return b;
}

void Device::destroy(Buffer& b) const {
    if (b.buffer) vkDestroyBuffer(device_, b.buffer, nullptr);
    if (b.memory) vkFreeMemory(device_, b.memory, nullptr);  // unmaps implicitly
    b = Buffer{};
}

void Device::submitAndWait(const std::function<void(VkCommandBuffer)>& fill) const {
    VkCommandBufferAllocateInfo cai{VK_STRUCTURE_TYPE_COMMAND_BUFFER_ALLOCATE_INFO};
    cai.commandPool = pool_;
    cai.level = VK_COMMAND_BUFFER_LEVEL_PRIMARY;
    cai.commandBufferCount = 1;
    VkCommandBuffer cmd = VK_NULL_HANDLE;
    HOST_CHECK(vkAllocateCommandBuffers(device_, &cai, &cmd));
    VkFence fence = VK_NULL_HANDLE;
    try {
        VkCommandBufferBeginInfo bi{VK_STRUCTURE_TYPE_COMMAND_BUFFER_BEGIN_INFO};
        bi.flags = VK_COMMAND_BUFFER_USAGE_ONE_TIME_SUBMIT_BIT;
        HOST_CHECK(vkBeginCommandBuffer(cmd, &bi));
        fill(cmd);
        HOST_CHECK(vkEndCommandBuffer(cmd));
        VkFenceCreateInfo fci{VK_STRUCTURE_TYPE_FENCE_CREATE_INFO};
        HOST_CHECK(vkCreateFence(device_, &fci, nullptr, &fence));
        VkSubmitInfo si{VK_STRUCTURE_TYPE_SUBMIT_INFO};
        si.commandBufferCount = 1;
        si.pCommandBuffers = &cmd;
        HOST_CHECK(vkQueueSubmit(queue_, 1, &si, fence));
        HOST_CHECK(vkWaitForFences(device_, 1, &fence, VK_TRUE, UINT64_MAX));
    } catch (...) {
        vkDeviceWaitIdle(device_);
        if (fence) vkDestroyFence(device_, fence, nullptr);
        vkFreeCommandBuffers(device_, pool_, 1, &cmd);
        throw;
    }
    vkDestroyFence(device_, fence, nullptr);
    vkFreeCommandBuffers(device_, pool_, 1, &cmd);
}

void imageBarrier(VkCommandBuffer cmd, VkImage image, VkImageAspectFlags aspect, VkImageLayout from, VkImageLayout to,
                  VkPipelineStageFlags2 srcStage, VkAccessFlags2 srcAccess, VkPipelineStageFlags2 dstStage,
                  VkAccessFlags2 dstAccess) {
    VkImageMemoryBarrier2 b{VK_STRUCTURE_TYPE_IMAGE_MEMORY_BARRIER_2};
    b.srcStageMask = srcStage;
    b.srcAccessMask = srcAccess;
    b.dstStageMask = dstStage;
    b.dstAccessMask = dstAccess;
    b.oldLayout = from;
    b.newLayout = to;
    b.srcQueueFamilyIndex = b.dstQueueFamilyIndex = VK_QUEUE_FAMILY_IGNORED;
    b.image = image;
    b.subresourceRange = {aspect, 0, 1, 0, 1};
    VkDependencyInfo di{VK_STRUCTURE_TYPE_DEPENDENCY_INFO};
    di.imageMemoryBarrierCount = 1;
    di.pImageMemoryBarriers = &b;
    vkCmdPipelineBarrier2(cmd, &di);
}

std::vector<uint8_t> readImage(const Device& device, VkImage image, uint32_t width, uint32_t height,
                               uint32_t bytesPerTexel, VkImageLayout layout, VkPipelineStageFlags2 stage,
                               VkAccessFlags2 access) {
    const VkDeviceSize bytes = VkDeviceSize(width) * height * bytesPerTexel;
    Buffer staging = device.createBuffer(bytes, VK_BUFFER_USAGE_TRANSFER_DST_BIT);
    std::vector<uint8_t> out(static_cast<size_t>(bytes));
    try {
        device.submitAndWait([&](VkCommandBuffer cmd) {
            // Wait for whatever wrote the image (its writes made visible to `stage` reads, as tavs does),
            // copy, and leave it in its layout for the next frame.
            imageBarrier(cmd, image, VK_IMAGE_ASPECT_COLOR_BIT, layout, VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL,
                         stage | VK_PIPELINE_STAGE_2_ALL_COMMANDS_BIT, access | VK_ACCESS_2_MEMORY_WRITE_BIT,
                         VK_PIPELINE_STAGE_2_COPY_BIT, VK_ACCESS_2_TRANSFER_READ_BIT);
            VkBufferImageCopy region{};
            region.imageSubresource = {VK_IMAGE_ASPECT_COLOR_BIT, 0, 0, 1};
            region.imageExtent = {width, height, 1};
            vkCmdCopyImageToBuffer(cmd, image, VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL, staging.buffer, 1, &region);
            imageBarrier(cmd, image, VK_IMAGE_ASPECT_COLOR_BIT, VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL, layout,
                         VK_PIPELINE_STAGE_2_COPY_BIT, 0, stage, access);
            VkMemoryBarrier2 mb{VK_STRUCTURE_TYPE_MEMORY_BARRIER_2};
            mb.srcStageMask = VK_PIPELINE_STAGE_2_COPY_BIT;
            mb.srcAccessMask = VK_ACCESS_2_TRANSFER_WRITE_BIT;
            mb.dstStageMask = VK_PIPELINE_STAGE_2_HOST_BIT;
            mb.dstAccessMask = VK_ACCESS_2_HOST_READ_BIT;
            VkDependencyInfo di{VK_STRUCTURE_TYPE_DEPENDENCY_INFO};
            di.memoryBarrierCount = 1;
            di.pMemoryBarriers = &mb;
            vkCmdPipelineBarrier2(cmd, &di);
        });
        std::memcpy(out.data(), staging.mapped, size_t(bytes));
    } catch (...) {
        device.destroy(staging);
        throw;
    }
    device.destroy(staging);
    return out;
}

std::vector<float> readRgba32f(const Device& device, VkImage image, uint32_t width, uint32_t height,
                               VkImageLayout layout, VkPipelineStageFlags2 stage, VkAccessFlags2 access) {
    const std::vector<uint8_t> bytes =
        readImage(device, image, width, height, 4 * sizeof(float), layout, stage, access);
    std::vector<float> out(bytes.size() / sizeof(float));
    std::memcpy(out.data(), bytes.data(), bytes.size());
    return out;
}

}  // namespace host
