#include "vk/context.h"

#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <iterator>

#include "vk/check.h"

namespace tavs::vk {
namespace {

constexpr const char* kValidationLayer = "VK_LAYER_KHRONOS_validation";

struct FeatureChain {
    VkPhysicalDeviceFeatures2& f2;
    VkPhysicalDeviceVulkan12Features& v12;
    VkPhysicalDeviceVulkan13Features& v13;
};

// One list for what requiredFeatures() enables and checkRequirements() asks of a device. Shadow volumes
// need geometry shaders, depth clamp (no near-plane clipping of their quads) and independent blend (MAX
// bounds and ADD counts in one pass); the timestamp and coverage query pools are reset from the host.
struct RequiredFeature {
    const char* name;
    VkBool32& (*flag)(const FeatureChain&);
};
#define TAVS_FEATURE(member, path)                                                \
    {                                                                             \
#member, [](const FeatureChain& c) -> VkBool32& { return c.path.member; } \
    }
constexpr RequiredFeature kRequiredFeatures[] = {
    TAVS_FEATURE(geometryShader, f2.features),   TAVS_FEATURE(depthClamp, f2.features),
    TAVS_FEATURE(independentBlend, f2.features), TAVS_FEATURE(hostQueryReset, v12),
    TAVS_FEATURE(dynamicRendering, v13),         TAVS_FEATURE(synchronization2, v13),
};
#undef TAVS_FEATURE

bool hasInstanceLayer(PFN_vkEnumerateInstanceLayerProperties enumerate, const char* name) {
    uint32_t n = 0;
    TAVS_VK(enumerate(&n, nullptr));
    std::vector<VkLayerProperties> layers(n);
    TAVS_VK(enumerate(&n, layers.data()));
    for (const auto& l : layers)
        if (std::strcmp(l.layerName, name) == 0) return true;
    return false;
}

bool hasInstanceExtension(PFN_vkEnumerateInstanceExtensionProperties enumerate, const char* layer, const char* name) {
    uint32_t n = 0;
    if (enumerate(layer, &n, nullptr) != VK_SUCCESS) return false;
    std::vector<VkExtensionProperties> exts(n);
    if (enumerate(layer, &n, exts.data()) != VK_SUCCESS) return false;
    for (const auto& e : exts)
        if (std::strcmp(e.extensionName, name) == 0) return true;
    return false;
}

bool hasDeviceExtension(const Dispatch& d, VkPhysicalDevice pd, const char* name) {
    uint32_t n = 0;
    TAVS_VK(d.vkEnumerateDeviceExtensionProperties(pd, nullptr, &n, nullptr));
    std::vector<VkExtensionProperties> exts(n);
    TAVS_VK(d.vkEnumerateDeviceExtensionProperties(pd, nullptr, &n, exts.data()));
    for (const auto& e : exts)
        if (std::strcmp(e.extensionName, name) == 0) return true;
    return false;
}

uint32_t pickQueueFamily(const Dispatch& d, VkPhysicalDevice pd) {
    uint32_t n = 0;
    d.vkGetPhysicalDeviceQueueFamilyProperties(pd, &n, nullptr);
    std::vector<VkQueueFamilyProperties> families(n);
    d.vkGetPhysicalDeviceQueueFamilyProperties(pd, &n, families.data());
    for (uint32_t i = 0; i < n; ++i) {
        const VkQueueFlags need = VK_QUEUE_GRAPHICS_BIT | VK_QUEUE_COMPUTE_BIT;
        if ((families[i].queueFlags & need) == need && families[i].timestampValidBits > 0) return i;
    }
    return UINT32_MAX;
}

}  // namespace

const char* const kRequiredDeviceExtensions[] = {VK_KHR_PUSH_DESCRIPTOR_EXTENSION_NAME};
const uint32_t kRequiredDeviceExtensionCount = uint32_t(std::size(kRequiredDeviceExtensions));

void requiredFeatures(VkPhysicalDeviceFeatures2& f2, VkPhysicalDeviceVulkan12Features& v12,
                      VkPhysicalDeviceVulkan13Features& v13) {
    v13 = {VK_STRUCTURE_TYPE_PHYSICAL_DEVICE_VULKAN_1_3_FEATURES};
    v12 = {VK_STRUCTURE_TYPE_PHYSICAL_DEVICE_VULKAN_1_2_FEATURES, &v13};
    f2 = {VK_STRUCTURE_TYPE_PHYSICAL_DEVICE_FEATURES_2, &v12};
    const FeatureChain chain{f2, v12, v13};
    for (const auto& f : kRequiredFeatures) f.flag(chain) = VK_TRUE;
}

bool HeadlessOptions::defaultValidation() {
    const char* env = std::getenv("TAVS_VALIDATION");
    if (env) return std::strcmp(env, "0") != 0;
#ifdef NDEBUG
    return false;
#else
    return true;
#endif
}

void Context::checkRequirements(const Dispatch& d, VkPhysicalDevice pd, std::string* whyNot) {
    VkPhysicalDeviceProperties props{};
    d.vkGetPhysicalDeviceProperties(pd, &props);
    std::string missing;
    auto need = [&](bool ok, const char* what) {
        if (!ok) missing += (missing.empty() ? "" : ", ") + std::string(what);
    };
    need(props.apiVersion >= VK_API_VERSION_1_3, "Vulkan 1.3");
    if (props.apiVersion >= VK_API_VERSION_1_3) {
        VkPhysicalDeviceVulkan13Features f13{VK_STRUCTURE_TYPE_PHYSICAL_DEVICE_VULKAN_1_3_FEATURES};
        VkPhysicalDeviceVulkan12Features f12{VK_STRUCTURE_TYPE_PHYSICAL_DEVICE_VULKAN_1_2_FEATURES, &f13};
        VkPhysicalDeviceFeatures2 f2{VK_STRUCTURE_TYPE_PHYSICAL_DEVICE_FEATURES_2, &f12};
        d.vkGetPhysicalDeviceFeatures2(pd, &f2);
        const FeatureChain supported{f2, f12, f13};
        for (const auto& f : kRequiredFeatures) need(f.flag(supported), f.name);
        for (const char* e : kRequiredDeviceExtensions) need(hasDeviceExtension(d, pd, e), e);
        need(pickQueueFamily(d, pd) != UINT32_MAX, "a graphics+compute queue with timestamps");
    }
    if (whyNot) *whyNot = missing;
}

std::unique_ptr<Context> Context::createHeadless(const HeadlessOptions& options) {
    std::unique_ptr<Context> ctx(new Context());
    auto gipa = vkGetInstanceProcAddr;  // the loader's; everything else comes through it
    auto createInstance = reinterpret_cast<PFN_vkCreateInstance>(gipa(nullptr, "vkCreateInstance"));
    auto enumLayers =
        reinterpret_cast<PFN_vkEnumerateInstanceLayerProperties>(gipa(nullptr, "vkEnumerateInstanceLayerProperties"));
    auto enumExts = reinterpret_cast<PFN_vkEnumerateInstanceExtensionProperties>(
        gipa(nullptr, "vkEnumerateInstanceExtensionProperties"));
    if (!createInstance || !enumLayers || !enumExts)
        throw Error(ErrorKind::Vulkan, "no Vulkan loader entry points (is libvulkan1 installed?)");

    std::vector<const char*> layers, extensions;
    bool validation = options.validation;
    if (validation && !hasInstanceLayer(enumLayers, kValidationLayer)) {
        std::fprintf(stderr, "tavs: validation requested but %s is not installed; continuing without it\n",
                     kValidationLayer);
        validation = false;
    }
    bool debugUtils = hasInstanceExtension(enumExts, nullptr, VK_EXT_DEBUG_UTILS_EXTENSION_NAME);
    if (debugUtils) extensions.push_back(VK_EXT_DEBUG_UTILS_EXTENSION_NAME);
    if (validation) layers.push_back(kValidationLayer);
    bool validationFeatures =
        validation && hasInstanceExtension(enumExts, kValidationLayer, VK_EXT_VALIDATION_FEATURES_EXTENSION_NAME);
    if (validationFeatures) extensions.push_back(VK_EXT_VALIDATION_FEATURES_EXTENSION_NAME);

    VkApplicationInfo app{VK_STRUCTURE_TYPE_APPLICATION_INFO};
    app.pApplicationName = "tavs";
    app.pEngineName = "tavs";
    app.apiVersion = VK_API_VERSION_1_3;
    VkInstanceCreateInfo ici{VK_STRUCTURE_TYPE_INSTANCE_CREATE_INFO};
    ici.pApplicationInfo = &app;
    ici.enabledLayerCount = uint32_t(layers.size());
    ici.ppEnabledLayerNames = layers.data();
    ici.enabledExtensionCount = uint32_t(extensions.size());
    ici.ppEnabledExtensionNames = extensions.data();
    // Synchronization validation is off by default in the layer; turn it on explicitly.
    VkValidationFeatureEnableEXT enables[] = {VK_VALIDATION_FEATURE_ENABLE_SYNCHRONIZATION_VALIDATION_EXT};
    VkValidationFeaturesEXT vf{VK_STRUCTURE_TYPE_VALIDATION_FEATURES_EXT};
    vf.enabledValidationFeatureCount = 1;
    vf.pEnabledValidationFeatures = enables;
    if (validationFeatures) ici.pNext = &vf;
    TAVS_VK(createInstance(&ici, nullptr, &ctx->instance_));
    ctx->d_.loadInstance(gipa, ctx->instance_);
    auto& d = ctx->d_;

    if (validation && debugUtils && d.vkCreateDebugUtilsMessengerEXT) {
        VkDebugUtilsMessengerCreateInfoEXT mci{VK_STRUCTURE_TYPE_DEBUG_UTILS_MESSENGER_CREATE_INFO_EXT};
        mci.messageSeverity =
            VK_DEBUG_UTILS_MESSAGE_SEVERITY_WARNING_BIT_EXT | VK_DEBUG_UTILS_MESSAGE_SEVERITY_ERROR_BIT_EXT;
        mci.messageType = VK_DEBUG_UTILS_MESSAGE_TYPE_GENERAL_BIT_EXT | VK_DEBUG_UTILS_MESSAGE_TYPE_VALIDATION_BIT_EXT |
                          VK_DEBUG_UTILS_MESSAGE_TYPE_PERFORMANCE_BIT_EXT;
        mci.pfnUserCallback = &Context::messengerCallback;
        mci.pUserData = ctx.get();
        TAVS_VK(d.vkCreateDebugUtilsMessengerEXT(ctx->instance_, &mci, nullptr, &ctx->messenger_));
    }

    uint32_t count = 0;
    TAVS_VK(d.vkEnumeratePhysicalDevices(ctx->instance_, &count, nullptr));
    std::vector<VkPhysicalDevice> devices(count);
    TAVS_VK(d.vkEnumeratePhysicalDevices(ctx->instance_, &count, devices.data()));
    std::string preferred = options.preferredDevice;
    if (preferred.empty())
        if (const char* env = std::getenv("TAVS_DEVICE")) preferred = env;
    std::string reasons;
    for (VkPhysicalDevice pd : devices) {
        VkPhysicalDeviceProperties props{};
        d.vkGetPhysicalDeviceProperties(pd, &props);
        std::string why;
        checkRequirements(d, pd, &why);
        if (!why.empty()) {
            reasons += std::string(" ") + props.deviceName + " lacks " + why + ";";
            continue;
        }
        if (!preferred.empty() && std::string(props.deviceName).find(preferred) == std::string::npos) continue;
        ctx->physical_ = pd;
        break;
    }
    if (!ctx->physical_)
        throw Error(ErrorKind::Unsupported, "no suitable Vulkan device (" + std::to_string(count) + " found" +
                                                (preferred.empty() ? "" : ", wanted '" + preferred + "'") + ";" +
                                                reasons + ")");

    ctx->queueFamily_ = pickQueueFamily(d, ctx->physical_);
    float priority = 1.0f;
    VkDeviceQueueCreateInfo qci{VK_STRUCTURE_TYPE_DEVICE_QUEUE_CREATE_INFO};
    qci.queueFamilyIndex = ctx->queueFamily_;
    qci.queueCount = 1;
    qci.pQueuePriorities = &priority;
    VkPhysicalDeviceFeatures2 f2;
    VkPhysicalDeviceVulkan12Features f12;
    VkPhysicalDeviceVulkan13Features f13;
    requiredFeatures(f2, f12, f13);
    VkPhysicalDeviceFeatures supported{};
    {
        VkPhysicalDeviceFeatures2 q{VK_STRUCTURE_TYPE_PHYSICAL_DEVICE_FEATURES_2};
        d.vkGetPhysicalDeviceFeatures2(ctx->physical_, &q);
        supported = q.features;
    }
    // Beyond the requirements: enabled where the device has them, never asked of a host's device.
    f2.features.fragmentStoresAndAtomics = supported.fragmentStoresAndAtomics;
    f2.features.occlusionQueryPrecise = supported.occlusionQueryPrecise;  // mask coverage counts
    f2.features.shaderStorageImageWriteWithoutFormat = supported.shaderStorageImageWriteWithoutFormat;
    VkDeviceCreateInfo dci{VK_STRUCTURE_TYPE_DEVICE_CREATE_INFO, &f2};
    dci.queueCreateInfoCount = 1;
    dci.pQueueCreateInfos = &qci;
    dci.enabledExtensionCount = kRequiredDeviceExtensionCount;
    dci.ppEnabledExtensionNames = kRequiredDeviceExtensions;
    TAVS_VK(d.vkCreateDevice(ctx->physical_, &dci, nullptr, &ctx->device_));
    ctx->ownsDevice_ = true;
    d.loadDevice(options.getDeviceProcAddr ? options.getDeviceProcAddr : d.vkGetDeviceProcAddr, ctx->device_);
    d.vkGetDeviceQueue(ctx->device_, ctx->queueFamily_, 0, &ctx->queue_);
    ctx->finishSetup();
    ctx->info_.preciseOcclusion = supported.occlusionQueryPrecise;
    if (!options.quiet)
        std::fprintf(stderr, "tavs: device %s, driver %s%s\n", ctx->info_.deviceName.c_str(),
                     ctx->info_.driverInfo.c_str(), ctx->validationEnabled() ? ", validation on" : "");
    return ctx;
}

std::unique_ptr<Context> Context::adopt(const AdoptInfo& info) {
    if (!info.instance || !info.physicalDevice || !info.device || !info.getInstanceProcAddr || !info.getDeviceProcAddr)
        throw Error(ErrorKind::BadInput,
                    "adopt: instance, physical device, device and both proc-addr functions are required");
    std::unique_ptr<Context> ctx(new Context());
    ctx->instance_ = info.instance;
    ctx->physical_ = info.physicalDevice;
    ctx->device_ = info.device;
    ctx->queueFamily_ = info.queueFamily;
    ctx->ownsDevice_ = false;
    ctx->allocator_ = info.allocator;
    ctx->d_.loadInstance(info.getInstanceProcAddr, info.instance);
    std::string why;
    checkRequirements(ctx->d_, info.physicalDevice, &why);
    if (!why.empty()) throw Error(ErrorKind::Unsupported, "host device lacks " + why);
    ctx->d_.loadDevice(info.getDeviceProcAddr, info.device);
    ctx->finishSetup();
    ctx->info_.preciseOcclusion = info.occlusionQueryPreciseEnabled;
    return ctx;
}

void Context::finishSetup() {
    VkPhysicalDeviceDriverProperties driver{VK_STRUCTURE_TYPE_PHYSICAL_DEVICE_DRIVER_PROPERTIES};
    VkPhysicalDeviceProperties2 p2{VK_STRUCTURE_TYPE_PHYSICAL_DEVICE_PROPERTIES_2, &driver};
    d_.vkGetPhysicalDeviceProperties2(physical_, &p2);
    info_.deviceName = p2.properties.deviceName;
    info_.driverName = driver.driverName;
    info_.driverInfo = driver.driverInfo;
    info_.apiVersion = p2.properties.apiVersion;
    info_.timestampPeriod = p2.properties.limits.timestampPeriod;
    info_.limits = p2.properties.limits;
    d_.vkGetPhysicalDeviceMemoryProperties(physical_, &info_.memory);
    uint32_t n = 0;
    d_.vkGetPhysicalDeviceQueueFamilyProperties(physical_, &n, nullptr);
    std::vector<VkQueueFamilyProperties> families(n);
    d_.vkGetPhysicalDeviceQueueFamilyProperties(physical_, &n, families.data());
    if (queueFamily_ >= n)
        throw Error(ErrorKind::BadInput, "queue family " + std::to_string(queueFamily_) + " out of range");
    info_.timestampValidBits = families[queueFamily_].timestampValidBits;
}

Context::~Context() {
    if (ownsDevice_ && device_) {
        d_.vkDeviceWaitIdle(device_);
        d_.vkDestroyDevice(device_, nullptr);
    }
    if (ownsDevice_ && instance_) {
        if (messenger_) d_.vkDestroyDebugUtilsMessengerEXT(instance_, messenger_, nullptr);
        d_.vkDestroyInstance(instance_, nullptr);
    }
}

void Context::setName(VkObjectType type, uint64_t handle, const std::string& name) const {
    if (!d_.vkSetDebugUtilsObjectNameEXT || !handle) return;
    VkDebugUtilsObjectNameInfoEXT ni{VK_STRUCTURE_TYPE_DEBUG_UTILS_OBJECT_NAME_INFO_EXT};
    ni.objectType = type;
    ni.objectHandle = handle;
    ni.pObjectName = name.c_str();
    d_.vkSetDebugUtilsObjectNameEXT(device_, &ni);
}

std::vector<std::string> Context::validationMessages() const {
    std::lock_guard<std::mutex> lock(messagesMutex_);
    return messages_;
}

VKAPI_ATTR VkBool32 VKAPI_CALL Context::messengerCallback(VkDebugUtilsMessageSeverityFlagBitsEXT severity,
                                                          VkDebugUtilsMessageTypeFlagsEXT,
                                                          const VkDebugUtilsMessengerCallbackDataEXT* data,
                                                          void* user) {
    auto* self = static_cast<Context*>(user);
    const bool error = severity & VK_DEBUG_UTILS_MESSAGE_SEVERITY_ERROR_BIT_EXT;
    std::string text =
        std::string(error ? "validation error: " : "validation warning: ") + (data->pMessage ? data->pMessage : "");
    std::fprintf(stderr, "tavs: %s\n", text.c_str());
    if (error) self->validationErrors_.fetch_add(1);
    std::lock_guard<std::mutex> lock(self->messagesMutex_);
    if (self->messages_.size() < 1000) self->messages_.push_back(std::move(text));
    return VK_FALSE;
}

}  // namespace tavs::vk
