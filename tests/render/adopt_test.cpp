// The host-device path: the test plays a host engine. It creates its own VkInstance (validation layer,
// synchronization validation, its own debug messenger counting errors) and VkDevice with the features
// tavs requires (vk::requiredFeatures, what the public tavs::requiredDeviceFeatures wraps: a feature
// tavs uses but the list lacks shows up here as a validation error), adopts them with
// vk::Context::adopt, records tavs frames into ITS command buffer and
// submits them itself. The images must equal the owned-device render bit for bit (same lavapipe, same
// shaders, same command stream: nothing may differ but who created the device), the messenger must
// see no error, and the device must survive the adopted Context (the test destroys it afterwards).
#include <atomic>
#include <cstdio>

#include <gtest/gtest.h>
#include <vulkan/vulkan.h>

#include "support/gpu_test.h"
#include "vk/context.h"
#include "support/image_diff.h"

namespace tavs::test {
namespace {

#define HOST_VK(call) ASSERT_EQ((call), VK_SUCCESS) << #call

std::atomic<uint32_t> g_hostErrors{0};

VKAPI_ATTR VkBool32 VKAPI_CALL hostMessenger(VkDebugUtilsMessageSeverityFlagBitsEXT severity,
                                             VkDebugUtilsMessageTypeFlagsEXT,
                                             const VkDebugUtilsMessengerCallbackDataEXT* data, void*) {
    if (severity & VK_DEBUG_UTILS_MESSAGE_SEVERITY_ERROR_BIT_EXT) {
        g_hostErrors.fetch_add(1);
        std::fprintf(stderr, "host messenger: validation error: %s\n", data->pMessage ? data->pMessage : "");
    }
    return VK_FALSE;
}

// What a host engine owns. Everything goes through the loader's vkGetInstanceProcAddr.
struct Host {
    PFN_vkGetInstanceProcAddr gipa = vkGetInstanceProcAddr;
    VkInstance instance = VK_NULL_HANDLE;
    VkDebugUtilsMessengerEXT messenger = VK_NULL_HANDLE;
    VkPhysicalDevice physical = VK_NULL_HANDLE;
    VkDevice device = VK_NULL_HANDLE;
    uint32_t family = 0;
    VkQueue queue = VK_NULL_HANDLE;
    PFN_vkGetDeviceProcAddr gdpa = nullptr;
    bool preciseOcclusion = false;

    template <class F>
    F instanceFn(const char* name) const {
        return reinterpret_cast<F>(gipa(instance, name));
    }
    template <class F>
    F deviceFn(const char* name) const {
        return reinterpret_cast<F>(gdpa(device, name));
    }
};

void createHost(Host& h) {
    auto createInstance = reinterpret_cast<PFN_vkCreateInstance>(h.gipa(nullptr, "vkCreateInstance"));
    ASSERT_NE(createInstance, nullptr);
    const char* layers[] = {"VK_LAYER_KHRONOS_validation"};
    const char* extensions[] = {VK_EXT_DEBUG_UTILS_EXTENSION_NAME, VK_EXT_VALIDATION_FEATURES_EXTENSION_NAME};
    VkValidationFeatureEnableEXT enables[] = {VK_VALIDATION_FEATURE_ENABLE_SYNCHRONIZATION_VALIDATION_EXT};
    VkValidationFeaturesEXT features{VK_STRUCTURE_TYPE_VALIDATION_FEATURES_EXT};
    features.enabledValidationFeatureCount = 1;
    features.pEnabledValidationFeatures = enables;
    VkDebugUtilsMessengerCreateInfoEXT mci{VK_STRUCTURE_TYPE_DEBUG_UTILS_MESSENGER_CREATE_INFO_EXT, &features};
    mci.messageSeverity =
        VK_DEBUG_UTILS_MESSAGE_SEVERITY_WARNING_BIT_EXT | VK_DEBUG_UTILS_MESSAGE_SEVERITY_ERROR_BIT_EXT;
    mci.messageType = VK_DEBUG_UTILS_MESSAGE_TYPE_GENERAL_BIT_EXT | VK_DEBUG_UTILS_MESSAGE_TYPE_VALIDATION_BIT_EXT;
    mci.pfnUserCallback = &hostMessenger;
    VkApplicationInfo app{VK_STRUCTURE_TYPE_APPLICATION_INFO};
    app.pApplicationName = "tavs adopt test host";
    app.apiVersion = VK_API_VERSION_1_3;
    VkInstanceCreateInfo ici{VK_STRUCTURE_TYPE_INSTANCE_CREATE_INFO, &mci};  // messenger also covers create/destroy
    ici.pApplicationInfo = &app;
    ici.enabledLayerCount = 1;
    ici.ppEnabledLayerNames = layers;
    ici.enabledExtensionCount = 2;
    ici.ppEnabledExtensionNames = extensions;
    HOST_VK(createInstance(&ici, nullptr, &h.instance));
    auto createMessenger = h.instanceFn<PFN_vkCreateDebugUtilsMessengerEXT>("vkCreateDebugUtilsMessengerEXT");
    ASSERT_NE(createMessenger, nullptr);
    mci.pNext = nullptr;
    HOST_VK(createMessenger(h.instance, &mci, nullptr, &h.messenger));

    auto enumerate = h.instanceFn<PFN_vkEnumeratePhysicalDevices>("vkEnumeratePhysicalDevices");
    auto props = h.instanceFn<PFN_vkGetPhysicalDeviceProperties>("vkGetPhysicalDeviceProperties");
    auto families =
        h.instanceFn<PFN_vkGetPhysicalDeviceQueueFamilyProperties>("vkGetPhysicalDeviceQueueFamilyProperties");
    uint32_t n = 0;
    HOST_VK(enumerate(h.instance, &n, nullptr));
    std::vector<VkPhysicalDevice> devices(n);
    HOST_VK(enumerate(h.instance, &n, devices.data()));
    for (VkPhysicalDevice pd : devices) {
        VkPhysicalDeviceProperties p{};
        props(pd, &p);
        if (std::strstr(p.deviceName, "llvmpipe")) h.physical = pd;  // the same device the owned path picks in tests
    }
    ASSERT_NE(h.physical, VK_NULL_HANDLE) << "no lavapipe device";
    uint32_t nf = 0;
    families(h.physical, &nf, nullptr);
    std::vector<VkQueueFamilyProperties> fam(nf);
    families(h.physical, &nf, fam.data());
    h.family = UINT32_MAX;
    for (uint32_t i = 0; i < nf && h.family == UINT32_MAX; ++i)
        if ((fam[i].queueFlags & VK_QUEUE_GRAPHICS_BIT) && fam[i].timestampValidBits > 0) h.family = i;
    ASSERT_NE(h.family, UINT32_MAX);

    float priority = 1.0f;
    VkDeviceQueueCreateInfo qci{VK_STRUCTURE_TYPE_DEVICE_QUEUE_CREATE_INFO};
    qci.queueFamilyIndex = h.family;
    qci.queueCount = 1;
    qci.pQueuePriorities = &priority;
    // What tavs requires of a device, plus precise occlusion queries, which tavs uses when the host says so.
    VkPhysicalDeviceFeatures2 f2;
    VkPhysicalDeviceVulkan12Features f12;
    VkPhysicalDeviceVulkan13Features f13;
    vk::requiredFeatures(f2, f12, f13);
    VkPhysicalDeviceFeatures supported{};
    h.instanceFn<PFN_vkGetPhysicalDeviceFeatures>("vkGetPhysicalDeviceFeatures")(h.physical, &supported);
    f2.features.occlusionQueryPrecise = supported.occlusionQueryPrecise;
    h.preciseOcclusion = supported.occlusionQueryPrecise;
    VkDeviceCreateInfo dci{VK_STRUCTURE_TYPE_DEVICE_CREATE_INFO, &f2};
    dci.queueCreateInfoCount = 1;
    dci.pQueueCreateInfos = &qci;
    dci.enabledExtensionCount = vk::kRequiredDeviceExtensionCount;
    dci.ppEnabledExtensionNames = vk::kRequiredDeviceExtensions;
    auto createDevice = h.instanceFn<PFN_vkCreateDevice>("vkCreateDevice");
    HOST_VK(createDevice(h.physical, &dci, nullptr, &h.device));
    h.gdpa = h.instanceFn<PFN_vkGetDeviceProcAddr>("vkGetDeviceProcAddr");
    h.deviceFn<PFN_vkGetDeviceQueue>("vkGetDeviceQueue")(h.device, h.family, 0, &h.queue);
}

void destroyHost(Host& h) {
    if (h.device) {
        EXPECT_EQ(h.deviceFn<PFN_vkDeviceWaitIdle>("vkDeviceWaitIdle")(h.device), VK_SUCCESS);
        h.deviceFn<PFN_vkDestroyDevice>("vkDestroyDevice")(h.device, nullptr);
    }
    if (h.messenger)
        h.instanceFn<PFN_vkDestroyDebugUtilsMessengerEXT>("vkDestroyDebugUtilsMessengerEXT")(h.instance, h.messenger,
                                                                                             nullptr);
    if (h.instance) h.instanceFn<PFN_vkDestroyInstance>("vkDestroyInstance")(h.instance, nullptr);
}

class Adopt : public GpuTest {};

TEST_F(Adopt, HostDeviceRendersLikeTheOwnedDevice) {
    const scene::Scene scene = bundledScene("assets/default_scene.glb");
    render::RendererSettings settings;
    settings.width = 128;
    settings.height = 96;
    const int frames = 3;
    const RenderResult owned = renderScene(scene, settings, frames);

    Host h;
    createHost(h);
    if (HasFatalFailure()) return destroyHost(h);
    const uint32_t errorsBefore = g_hostErrors.load();
    {
        vk::AdoptInfo info;
        info.instance = h.instance;
        info.physicalDevice = h.physical;
        info.device = h.device;
        info.queueFamily = h.family;
        info.getInstanceProcAddr = h.gipa;
        info.getDeviceProcAddr = h.gdpa;
        info.occlusionQueryPreciseEnabled = h.preciseOcclusion;
        auto ctx = vk::Context::adopt(info);
        ASSERT_FALSE(ctx->ownsDevice());
        EXPECT_EQ(ctx->device(), h.device);

        // The host's own command pool, command buffer and fence; tavs only records into the buffer.
        VkCommandPool pool = VK_NULL_HANDLE;
        VkCommandBuffer cmd = VK_NULL_HANDLE;
        VkFence fence = VK_NULL_HANDLE;
        VkCommandPoolCreateInfo pci{VK_STRUCTURE_TYPE_COMMAND_POOL_CREATE_INFO};
        pci.flags = VK_COMMAND_POOL_CREATE_RESET_COMMAND_BUFFER_BIT;
        pci.queueFamilyIndex = h.family;
        HOST_VK(h.deviceFn<PFN_vkCreateCommandPool>("vkCreateCommandPool")(h.device, &pci, nullptr, &pool));
        VkCommandBufferAllocateInfo cai{VK_STRUCTURE_TYPE_COMMAND_BUFFER_ALLOCATE_INFO};
        cai.commandPool = pool;
        cai.level = VK_COMMAND_BUFFER_LEVEL_PRIMARY;
        cai.commandBufferCount = 1;
        HOST_VK(h.deviceFn<PFN_vkAllocateCommandBuffers>("vkAllocateCommandBuffers")(h.device, &cai, &cmd));
        VkFenceCreateInfo fci{VK_STRUCTURE_TYPE_FENCE_CREATE_INFO};
        HOST_VK(h.deviceFn<PFN_vkCreateFence>("vkCreateFence")(h.device, &fci, nullptr, &fence));
        auto begin = h.deviceFn<PFN_vkBeginCommandBuffer>("vkBeginCommandBuffer");
        auto end = h.deviceFn<PFN_vkEndCommandBuffer>("vkEndCommandBuffer");
        auto submit = h.deviceFn<PFN_vkQueueSubmit>("vkQueueSubmit");
        auto wait = h.deviceFn<PFN_vkWaitForFences>("vkWaitForFences");
        auto resetFence = h.deviceFn<PFN_vkResetFences>("vkResetFences");
        auto resetCmd = h.deviceFn<PFN_vkResetCommandBuffer>("vkResetCommandBuffer");

        std::vector<float> beauty, surface, depth;
        {
            render::Renderer renderer(*ctx, settings);
            renderer.setScene(scene);
            for (int k = 0; k < frames; ++k) {
                render::FrameRequest req;
                req.time = double(k) / 30.0;
                if (k == frames - 1) req.readback = {render::Aov::Beauty, render::Aov::Surface, render::Aov::Depth};
                HOST_VK(resetCmd(cmd, 0));
                VkCommandBufferBeginInfo bi{VK_STRUCTURE_TYPE_COMMAND_BUFFER_BEGIN_INFO};
                bi.flags = VK_COMMAND_BUFFER_USAGE_ONE_TIME_SUBMIT_BIT;
                HOST_VK(begin(cmd, &bi));
                renderer.record(cmd, uint64_t(k), req);
                HOST_VK(end(cmd));
                VkSubmitInfo si{VK_STRUCTURE_TYPE_SUBMIT_INFO};
                si.commandBufferCount = 1;
                si.pCommandBuffers = &cmd;
                HOST_VK(submit(h.queue, 1, &si, fence));
                HOST_VK(wait(h.device, 1, &fence, VK_TRUE, UINT64_MAX));
                HOST_VK(resetFence(h.device, 1, &fence));
            }
            beauty = renderer.readAov(render::Aov::Beauty, uint64_t(frames - 1));
            surface = renderer.readAov(render::Aov::Surface, uint64_t(frames - 1));
            depth = renderer.readAov(render::Aov::Depth, uint64_t(frames - 1));
            auto t = renderer.lastTimings();
            ASSERT_TRUE(t) << "timestamps work on the host device too";
            EXPECT_EQ(t->frame, uint64_t(frames - 1));
        }
        EXPECT_TRUE(sameBits(beauty, owned.beauty)) << "beauty differs from the owned-device render";
        EXPECT_TRUE(sameBits(surface, owned.surface)) << "surface differs from the owned-device render";
        EXPECT_TRUE(sameBits(depth, owned.depth)) << "depth differs from the owned-device render";

        h.deviceFn<PFN_vkDestroyFence>("vkDestroyFence")(h.device, fence, nullptr);
        h.deviceFn<PFN_vkDestroyCommandPool>("vkDestroyCommandPool")(h.device, pool, nullptr);
    }  // the adopted Context is destroyed here; the device must still work

    VkFence probe = VK_NULL_HANDLE;
    VkFenceCreateInfo fci{VK_STRUCTURE_TYPE_FENCE_CREATE_INFO};
    EXPECT_EQ(h.deviceFn<PFN_vkCreateFence>("vkCreateFence")(h.device, &fci, nullptr, &probe), VK_SUCCESS)
        << "the device does not work after the adopted Context was destroyed";
    if (probe) h.deviceFn<PFN_vkDestroyFence>("vkDestroyFence")(h.device, probe, nullptr);
    destroyHost(h);  // the validation layer reports (through our messenger) any tavs object left alive
    EXPECT_EQ(g_hostErrors.load(), errorsBefore) << "the host's messenger saw validation errors (see stderr)";
}

}  // namespace
}  // namespace tavs::test
