// A Vulkan layer around the fault injector (vk_fault_injector.h), so that a tool run as its own process
// can be swept the way the in-process tests are: enabled with VK_INSTANCE_LAYERS=VK_LAYER_TAVS_fault_injection
// (manifest in the build tree, found through VK_ADD_LAYER_PATH), it counts the device's fallible calls
// and fails the one TAVS_FAULT_LAYER_CALL names (1-based; 0 or unset: none). At vkDestroyDevice it writes
// one line to TAVS_FAULT_LAYER_REPORT: the number of calls counted, whether the armed one was reached and
// which entry point it was, and how many objects created through it were still alive.
#include <cstdio>
#include <cstdlib>
#include <cstring>

#include <vulkan/vk_layer.h>

#include "support/vk_fault_injector.h"

namespace {

PFN_vkGetInstanceProcAddr g_nextInstanceProcAddr = nullptr;
PFN_vkGetDeviceProcAddr g_nextDeviceProcAddr = nullptr;
VkInstance g_instance = VK_NULL_HANDLE;

template <class T, class Info>
T* findLink(const Info* info, VkStructureType type) {
    for (auto* p = static_cast<const VkBaseInStructure*>(info->pNext); p; p = p->pNext) {
        auto* link = reinterpret_cast<T*>(const_cast<VkBaseInStructure*>(p));
        if (p->sType == type && link->function == VK_LAYER_LINK_INFO) return link;
    }
    return nullptr;
}

void writeReport() {
    const char* path = std::getenv("TAVS_FAULT_LAYER_REPORT");
    if (!path || !*path) return;
    if (FILE* f = std::fopen(path, "w")) {
        namespace fault = tavs::test::fault;
        std::fprintf(f, "calls %llu fired %d call %s live %zu\n",
                     static_cast<unsigned long long>(fault::callsSinceArm()), fault::fired() ? 1 : 0,
                     fault::fired() ? fault::firedCall().c_str() : "-", fault::liveObjectCount());
        std::fclose(f);
    }
}

VKAPI_ATTR VkResult VKAPI_CALL layerCreateInstance(const VkInstanceCreateInfo* info, const VkAllocationCallbacks* a,
                                                   VkInstance* out) {
    auto* link = findLink<VkLayerInstanceCreateInfo>(info, VK_STRUCTURE_TYPE_LOADER_INSTANCE_CREATE_INFO);
    if (!link) return VK_ERROR_INITIALIZATION_FAILED;
    g_nextInstanceProcAddr = link->u.pLayerInfo->pfnNextGetInstanceProcAddr;
    link->u.pLayerInfo = link->u.pLayerInfo->pNext;
    auto next = reinterpret_cast<PFN_vkCreateInstance>(g_nextInstanceProcAddr(VK_NULL_HANDLE, "vkCreateInstance"));
    const VkResult r = next(info, a, out);
    if (r == VK_SUCCESS) g_instance = *out;
    return r;
}

VKAPI_ATTR VkResult VKAPI_CALL layerCreateDevice(VkPhysicalDevice gpu, const VkDeviceCreateInfo* info,
                                                 const VkAllocationCallbacks* a, VkDevice* out) {
    auto* link = findLink<VkLayerDeviceCreateInfo>(info, VK_STRUCTURE_TYPE_LOADER_DEVICE_CREATE_INFO);
    if (!link) return VK_ERROR_INITIALIZATION_FAILED;
    const PFN_vkGetInstanceProcAddr nextInstance = link->u.pLayerInfo->pfnNextGetInstanceProcAddr;
    g_nextDeviceProcAddr = link->u.pLayerInfo->pfnNextGetDeviceProcAddr;
    link->u.pLayerInfo = link->u.pLayerInfo->pNext;
    auto next = reinterpret_cast<PFN_vkCreateDevice>(nextInstance(g_instance, "vkCreateDevice"));
    const VkResult r = next(gpu, info, a, out);
    if (r != VK_SUCCESS) return r;
    namespace fault = tavs::test::fault;
    fault::setRealGetDeviceProcAddr(g_nextDeviceProcAddr);
    const char* call = std::getenv("TAVS_FAULT_LAYER_CALL");
    const unsigned long long n = call ? std::strtoull(call, nullptr, 10) : 0;
    // Counting needs an armed target: one that is never reached when no call is to fail.
    fault::arm(n ? n : UINT64_MAX, n % 2 ? VK_ERROR_OUT_OF_DEVICE_MEMORY : VK_ERROR_OUT_OF_HOST_MEMORY);
    return r;
}

VKAPI_ATTR void VKAPI_CALL layerDestroyDevice(VkDevice device, const VkAllocationCallbacks* a) {
    writeReport();
    auto next = reinterpret_cast<PFN_vkDestroyDevice>(g_nextDeviceProcAddr(device, "vkDestroyDevice"));
    next(device, a);
}

VKAPI_ATTR PFN_vkVoidFunction VKAPI_CALL layerGetDeviceProcAddr(VkDevice device, const char* name) {
    if (std::strcmp(name, "vkGetDeviceProcAddr") == 0)
        return reinterpret_cast<PFN_vkVoidFunction>(&layerGetDeviceProcAddr);
    if (std::strcmp(name, "vkDestroyDevice") == 0) return reinterpret_cast<PFN_vkVoidFunction>(&layerDestroyDevice);
    return tavs::test::fault::getDeviceProcAddr()(device, name);
}

VKAPI_ATTR PFN_vkVoidFunction VKAPI_CALL layerGetInstanceProcAddr(VkInstance instance, const char* name) {
    if (std::strcmp(name, "vkGetInstanceProcAddr") == 0)
        return reinterpret_cast<PFN_vkVoidFunction>(&layerGetInstanceProcAddr);
    if (std::strcmp(name, "vkCreateInstance") == 0) return reinterpret_cast<PFN_vkVoidFunction>(&layerCreateInstance);
    if (std::strcmp(name, "vkCreateDevice") == 0) return reinterpret_cast<PFN_vkVoidFunction>(&layerCreateDevice);
    if (std::strcmp(name, "vkGetDeviceProcAddr") == 0)
        return reinterpret_cast<PFN_vkVoidFunction>(&layerGetDeviceProcAddr);
    return g_nextInstanceProcAddr ? g_nextInstanceProcAddr(instance, name) : nullptr;
}

}  // namespace

extern "C" VKAPI_ATTR VkResult VKAPI_CALL vkNegotiateLoaderLayerInterfaceVersion(VkNegotiateLayerInterface* v) {
    if (!v || v->sType != LAYER_NEGOTIATE_INTERFACE_STRUCT) return VK_ERROR_INITIALIZATION_FAILED;
    if (v->loaderLayerInterfaceVersion > 2) v->loaderLayerInterfaceVersion = 2;
    v->pfnGetInstanceProcAddr = &layerGetInstanceProcAddr;
    v->pfnGetDeviceProcAddr = &layerGetDeviceProcAddr;
    v->pfnGetPhysicalDeviceProcAddr = nullptr;
    return VK_SUCCESS;
}
