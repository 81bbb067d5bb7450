// tavs::requiredDeviceFeatures() and tavs::checkDeviceSupport() as a host uses them, and the Status a
// device that lacks a feature, or runs out of memory, or fails otherwise, gives createPass: each decided
// by the error's type (a host vkGetInstanceProcAddr / vkGetDeviceProcAddr that fakes the device).
#include <cstring>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "host_support.h"

namespace tavs::test {
namespace {

struct Log {
    std::string text;
    static void callback(void* user, tavs::LogLevel, const char* message) { static_cast<Log*>(user)->text += message; }
};

TEST(DeviceFeatures, FillsAndLinksTheChain) {
    tavs::RequiredDeviceFeatures req;
    tavs::requiredDeviceFeatures(&req);
    EXPECT_EQ(req.features2.sType, VK_STRUCTURE_TYPE_PHYSICAL_DEVICE_FEATURES_2);
    EXPECT_EQ(req.v12.sType, VK_STRUCTURE_TYPE_PHYSICAL_DEVICE_VULKAN_1_2_FEATURES);
    EXPECT_EQ(req.v13.sType, VK_STRUCTURE_TYPE_PHYSICAL_DEVICE_VULKAN_1_3_FEATURES);
    EXPECT_EQ(req.features2.pNext, &req.v12);
    EXPECT_EQ(req.v12.pNext, &req.v13);
    EXPECT_EQ(req.v13.pNext, nullptr) << "the host chains its own structs here";
    EXPECT_TRUE(req.features2.features.geometryShader);
    EXPECT_TRUE(req.features2.features.depthClamp);
    EXPECT_TRUE(req.features2.features.independentBlend);
    EXPECT_FALSE(req.features2.features.occlusionQueryPrecise) << "optional: the host decides";
    EXPECT_TRUE(req.v12.hostQueryReset);
    EXPECT_TRUE(req.v13.dynamicRendering);
    EXPECT_TRUE(req.v13.synchronization2);
    ASSERT_EQ(req.extensionCount, 1u);
    EXPECT_STREQ(req.extensions[0], VK_KHR_PUSH_DESCRIPTOR_EXTENSION_NAME);
}

// The host's vkGetInstanceProcAddr, reporting a device without geometry shaders.
PFN_vkGetPhysicalDeviceFeatures2 realGetFeatures2 = nullptr;
VKAPI_ATTR void VKAPI_CALL getFeatures2NoGeometry(VkPhysicalDevice pd, VkPhysicalDeviceFeatures2* f) {
    realGetFeatures2(pd, f);
    f->features.geometryShader = VK_FALSE;
}
VKAPI_ATTR PFN_vkVoidFunction VKAPI_CALL getInstanceProcAddrNoGeometry(VkInstance instance, const char* name) {
    if (std::strcmp(name, "vkGetPhysicalDeviceFeatures2") == 0) {
        realGetFeatures2 = reinterpret_cast<PFN_vkGetPhysicalDeviceFeatures2>(vkGetInstanceProcAddr(instance, name));
        return reinterpret_cast<PFN_vkVoidFunction>(&getFeatures2NoGeometry);
    }
    return vkGetInstanceProcAddr(instance, name);
}

// The host's vkGetDeviceProcAddr, whose vkAllocateMemory fails with `allocateResult`.
VkResult allocateResult = VK_SUCCESS;
VKAPI_ATTR VkResult VKAPI_CALL failingAllocate(VkDevice, const VkMemoryAllocateInfo*, const VkAllocationCallbacks*,
                                               VkDeviceMemory*) {
    return allocateResult;
}
VKAPI_ATTR PFN_vkVoidFunction VKAPI_CALL getDeviceProcAddrFailingAllocate(VkDevice device, const char* name) {
    if (std::strcmp(name, "vkAllocateMemory") == 0) return reinterpret_cast<PFN_vkVoidFunction>(&failingAllocate);
    return vkGetDeviceProcAddr(device, name);
}

tavs::Settings small() {
    tavs::Settings s;
    s.width = 32;
    s.height = 24;
    return s;
}

class DeviceSupport : public HostTest {};

TEST_F(DeviceSupport, TheHostDeviceIsSupported) {
    const host::Device& d = hostDevice();
    Log log;
    EXPECT_EQ(tavs::checkDeviceSupport(d.instance(), d.physical(), vkGetInstanceProcAddr, &Log::callback, &log),
              tavs::Status::Ok)
        << log.text;
    EXPECT_EQ(tavs::checkDeviceSupport(d.instance(), VK_NULL_HANDLE, vkGetInstanceProcAddr),
              tavs::Status::InvalidArgument);
    EXPECT_EQ(tavs::checkDeviceSupport(d.instance(), d.physical(), nullptr), tavs::Status::InvalidArgument);
}

TEST_F(DeviceSupport, AMissingFeatureIsUnsupported) {
    const host::Device& d = hostDevice();
    Log log;
    EXPECT_EQ(
        tavs::checkDeviceSupport(d.instance(), d.physical(), &getInstanceProcAddrNoGeometry, &Log::callback, &log),
        tavs::Status::Unsupported);
    EXPECT_NE(log.text.find("geometryShader"), std::string::npos) << log.text;

    tavs::HostDevice hd = d.hostDevice(2);
    hd.getInstanceProcAddr = &getInstanceProcAddrNoGeometry;
    std::unique_ptr<tavs::VolumetricPass> pass;
    EXPECT_EQ(tavs::createPass(hd, small(), &pass), tavs::Status::Unsupported);
    EXPECT_FALSE(pass);
}

TEST_F(DeviceSupport, AFailedAllocationIsOutOfMemoryOrAVulkanError) {
    tavs::HostDevice hd = hostDevice().hostDevice(2);
    hd.getDeviceProcAddr = &getDeviceProcAddrFailingAllocate;
    std::unique_ptr<tavs::VolumetricPass> pass;
    allocateResult = VK_ERROR_OUT_OF_DEVICE_MEMORY;
    EXPECT_EQ(tavs::createPass(hd, small(), &pass), tavs::Status::OutOfMemory);
    allocateResult = VK_ERROR_OUT_OF_HOST_MEMORY;
    EXPECT_EQ(tavs::createPass(hd, small(), &pass), tavs::Status::OutOfMemory);
    allocateResult = VK_ERROR_INVALID_EXTERNAL_HANDLE;
    EXPECT_EQ(tavs::createPass(hd, small(), &pass), tavs::Status::VulkanError);
    EXPECT_FALSE(pass);
}

}  // namespace
}  // namespace tavs::test
