#include "support/vk_fault_injector.h"

#include <cstdio>
#include <cstring>
#include <map>
#include <utility>

namespace tavs::test::fault {
namespace {

struct State {
    PFN_vkGetDeviceProcAddr real = &vkGetDeviceProcAddr;  // the loader's
    uint64_t target = 0;                                  // 0: disarmed
    uint64_t calls = 0;
    VkResult result = VK_ERROR_OUT_OF_DEVICE_MEMORY;
    bool fired = false;
    std::string firedCall;
    std::map<std::pair<std::string, uint64_t>, int> live;  // (type, handle)
};
State g;

// Counts a fallible call; true when it is the armed one (which then fails without reaching the driver).
bool failHere(const char* call) {
    if (g.target == 0) return false;
    if (++g.calls != g.target) return false;
    g.fired = true;
    g.firedCall = call;
    return true;
}

template <class H>
uint64_t bits(H handle) {
    return uint64_t(reinterpret_cast<uintptr_t>(handle));
}

void track(const char* type, uint64_t handle) { g.live[{type, handle}] = 1; }
void untrack(const char* type, uint64_t handle) {
    // An unknown handle is a double destroy or a handle that never came from a successful create:
    // kept in the list so the test fails on it.
    if (g.live.erase({type, handle}) == 0) g.live[{std::string("destroyed unknown ") + type, handle}] = 1;
}

// vkCreateX / vkDestroyX with the usual (device, info, allocator, out) shape.
#define TAVS_FAULT_OBJECT(Type)                                                                               \
    PFN_vkCreate##Type real_vkCreate##Type = nullptr;                                                         \
    PFN_vkDestroy##Type real_vkDestroy##Type = nullptr;                                                       \
    VKAPI_ATTR VkResult VKAPI_CALL wrap_vkCreate##Type(VkDevice d, const Vk##Type##CreateInfo* info,          \
                                                       const VkAllocationCallbacks* a, Vk##Type* out) {       \
        if (failHere("vkCreate" #Type)) return g.result;                                                      \
        const VkResult r = real_vkCreate##Type(d, info, a, out);                                              \
        if (r == VK_SUCCESS) track("Vk" #Type, bits(*out));                                                   \
        return r;                                                                                             \
    }                                                                                                         \
    VKAPI_ATTR void VKAPI_CALL wrap_vkDestroy##Type(VkDevice d, Vk##Type h, const VkAllocationCallbacks* a) { \
        if (h) untrack("Vk" #Type, bits(h));                                                                  \
        real_vkDestroy##Type(d, h, a);                                                                        \
    }
TAVS_FAULT_OBJECT(CommandPool)
TAVS_FAULT_OBJECT(Fence)
TAVS_FAULT_OBJECT(Buffer)
TAVS_FAULT_OBJECT(Image)
TAVS_FAULT_OBJECT(ImageView)
TAVS_FAULT_OBJECT(Sampler)
TAVS_FAULT_OBJECT(ShaderModule)
TAVS_FAULT_OBJECT(DescriptorSetLayout)
TAVS_FAULT_OBJECT(PipelineLayout)
TAVS_FAULT_OBJECT(QueryPool)
#undef TAVS_FAULT_OBJECT

PFN_vkAllocateMemory real_vkAllocateMemory = nullptr;
PFN_vkFreeMemory real_vkFreeMemory = nullptr;
VKAPI_ATTR VkResult VKAPI_CALL wrap_vkAllocateMemory(VkDevice d, const VkMemoryAllocateInfo* info,
                                                     const VkAllocationCallbacks* a, VkDeviceMemory* out) {
    if (failHere("vkAllocateMemory")) return g.result;
    const VkResult r = real_vkAllocateMemory(d, info, a, out);
    if (r == VK_SUCCESS) track("VkDeviceMemory", bits(*out));
    return r;
}
VKAPI_ATTR void VKAPI_CALL wrap_vkFreeMemory(VkDevice d, VkDeviceMemory m, const VkAllocationCallbacks* a) {
    if (m) untrack("VkDeviceMemory", bits(m));
    real_vkFreeMemory(d, m, a);
}

// Pipelines: on failure every output handle is VK_NULL_HANDLE (the spec's rule for these calls).
#define TAVS_FAULT_PIPELINES(Kind)                                                                                   \
    PFN_vkCreate##Kind##Pipelines real_vkCreate##Kind##Pipelines = nullptr;                                          \
    VKAPI_ATTR VkResult VKAPI_CALL wrap_vkCreate##Kind##Pipelines(VkDevice d, VkPipelineCache cache, uint32_t n,     \
                                                                  const Vk##Kind##PipelineCreateInfo* infos,         \
                                                                  const VkAllocationCallbacks* a, VkPipeline* out) { \
        if (failHere("vkCreate" #Kind "Pipelines")) {                                                                \
            for (uint32_t i = 0; i < n; ++i) out[i] = VK_NULL_HANDLE;                                                \
            return g.result;                                                                                         \
        }                                                                                                            \
        const VkResult r = real_vkCreate##Kind##Pipelines(d, cache, n, infos, a, out);                               \
        for (uint32_t i = 0; i < n; ++i)                                                                             \
            if (out[i]) track("VkPipeline", bits(out[i]));                                                           \
        return r;                                                                                                    \
    }
TAVS_FAULT_PIPELINES(Graphics)
TAVS_FAULT_PIPELINES(Compute)
#undef TAVS_FAULT_PIPELINES
PFN_vkDestroyPipeline real_vkDestroyPipeline = nullptr;
VKAPI_ATTR void VKAPI_CALL wrap_vkDestroyPipeline(VkDevice d, VkPipeline p, const VkAllocationCallbacks* a) {
    if (p) untrack("VkPipeline", bits(p));
    real_vkDestroyPipeline(d, p, a);
}

PFN_vkAllocateCommandBuffers real_vkAllocateCommandBuffers = nullptr;
VKAPI_ATTR VkResult VKAPI_CALL wrap_vkAllocateCommandBuffers(VkDevice d, const VkCommandBufferAllocateInfo* info,
                                                             VkCommandBuffer* out) {
    if (failHere("vkAllocateCommandBuffers")) {
        for (uint32_t i = 0; i < info->commandBufferCount; ++i) out[i] = VK_NULL_HANDLE;
        return g.result;
    }
    return real_vkAllocateCommandBuffers(d, info, out);
}

// Fallible calls that create nothing: counted and failed, otherwise forwarded.
#define TAVS_FAULT_CALL(name, params, args)             \
    PFN_##name real_##name = nullptr;                   \
    VKAPI_ATTR VkResult VKAPI_CALL wrap_##name params { \
        if (failHere(#name)) return g.result;           \
        return real_##name args;                        \
    }
TAVS_FAULT_CALL(vkMapMemory,
                (VkDevice d, VkDeviceMemory m, VkDeviceSize o, VkDeviceSize s, VkMemoryMapFlags f, void** p),
                (d, m, o, s, f, p))
TAVS_FAULT_CALL(vkBindBufferMemory, (VkDevice d, VkBuffer b, VkDeviceMemory m, VkDeviceSize o), (d, b, m, o))
TAVS_FAULT_CALL(vkBindImageMemory, (VkDevice d, VkImage i, VkDeviceMemory m, VkDeviceSize o), (d, i, m, o))
TAVS_FAULT_CALL(vkBeginCommandBuffer, (VkCommandBuffer c, const VkCommandBufferBeginInfo* i), (c, i))
TAVS_FAULT_CALL(vkEndCommandBuffer, (VkCommandBuffer c), (c))
TAVS_FAULT_CALL(vkQueueSubmit2, (VkQueue q, uint32_t n, const VkSubmitInfo2* s, VkFence f), (q, n, s, f))
#undef TAVS_FAULT_CALL

struct Entry {
    const char* name;
    PFN_vkVoidFunction* real;
    PFN_vkVoidFunction wrapper;
};
#define TAVS_FAULT_ENTRY(name)                                        \
    {                                                                 \
#name, reinterpret_cast < PFN_vkVoidFunction*>(&real_##name), \
            reinterpret_cast < PFN_vkVoidFunction>(&wrap_##name)      \
    }
#define TAVS_FAULT_OBJECT_ENTRIES(Type) TAVS_FAULT_ENTRY(vkCreate##Type), TAVS_FAULT_ENTRY(vkDestroy##Type)
const Entry kEntries[] = {
    TAVS_FAULT_OBJECT_ENTRIES(CommandPool),
    TAVS_FAULT_OBJECT_ENTRIES(Fence),
    TAVS_FAULT_OBJECT_ENTRIES(Buffer),
    TAVS_FAULT_OBJECT_ENTRIES(Image),
    TAVS_FAULT_OBJECT_ENTRIES(ImageView),
    TAVS_FAULT_OBJECT_ENTRIES(Sampler),
    TAVS_FAULT_OBJECT_ENTRIES(ShaderModule),
    TAVS_FAULT_OBJECT_ENTRIES(DescriptorSetLayout),
    TAVS_FAULT_OBJECT_ENTRIES(PipelineLayout),
    TAVS_FAULT_OBJECT_ENTRIES(QueryPool),
    TAVS_FAULT_ENTRY(vkAllocateMemory),
    TAVS_FAULT_ENTRY(vkFreeMemory),
    TAVS_FAULT_ENTRY(vkCreateGraphicsPipelines),
    TAVS_FAULT_ENTRY(vkCreateComputePipelines),
    TAVS_FAULT_ENTRY(vkDestroyPipeline),
    TAVS_FAULT_ENTRY(vkAllocateCommandBuffers),
    TAVS_FAULT_ENTRY(vkMapMemory),
    TAVS_FAULT_ENTRY(vkBindBufferMemory),
    TAVS_FAULT_ENTRY(vkBindImageMemory),
    TAVS_FAULT_ENTRY(vkBeginCommandBuffer),
    TAVS_FAULT_ENTRY(vkEndCommandBuffer),
    TAVS_FAULT_ENTRY(vkQueueSubmit2),
};
#undef TAVS_FAULT_OBJECT_ENTRIES
#undef TAVS_FAULT_ENTRY

VKAPI_ATTR PFN_vkVoidFunction VKAPI_CALL interposer(VkDevice device, const char* name) {
    for (const Entry& e : kEntries)
        if (std::strcmp(name, e.name) == 0) {
            *e.real = g.real(device, name);
            return *e.real ? e.wrapper : nullptr;
        }
    return g.real(device, name);
}

}  // namespace

void setRealGetDeviceProcAddr(PFN_vkGetDeviceProcAddr real) { g.real = real ? real : &vkGetDeviceProcAddr; }
PFN_vkGetDeviceProcAddr getDeviceProcAddr() { return &interposer; }

void arm(uint64_t n, VkResult result) {
    g.target = n;
    g.calls = 0;
    g.result = result;
    g.fired = false;
    g.firedCall.clear();
}
void disarm() { g.target = 0; }
uint64_t callsSinceArm() { return g.calls; }
bool fired() { return g.fired; }
const std::string& firedCall() { return g.firedCall; }

size_t liveObjectCount() { return g.live.size(); }
std::vector<std::string> liveObjects() {
    std::vector<std::string> out;
    for (const auto& [key, unused] : g.live) {
        char hex[32];
        std::snprintf(hex, sizeof hex, " 0x%llx", static_cast<unsigned long long>(key.second));
        out.push_back(key.first + hex);
    }
    return out;
}

}  // namespace tavs::test::fault
