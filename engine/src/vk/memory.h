// A small device-memory sub-allocator (VMA is not packaged in Debian 12): 64 MiB blocks per memory
// type, first-fit free lists with coalescing, dedicated allocations for large requests. Host-visible
// blocks stay mapped for their lifetime. Leaks are reported at destruction.
#pragma once
#include <cstdint>
#include <map>
#include <memory>
#include <vector>

#include <vulkan/vulkan.h>

namespace tavs::vk {

class Context;

struct Allocation {
    VkDeviceMemory memory = VK_NULL_HANDLE;
    VkDeviceSize offset = 0;
    VkDeviceSize size = 0;
    uint32_t memoryType = 0;
    int block = -1;          // -1: dedicated
    void* mapped = nullptr;  // host pointer at `offset`, when host-visible
};

class MemoryAllocator {
public:
    explicit MemoryAllocator(const Context& ctx, VkDeviceSize blockSize = 64ull << 20);
    ~MemoryAllocator();
    MemoryAllocator(const MemoryAllocator&) = delete;
    MemoryAllocator& operator=(const MemoryAllocator&) = delete;

    // `required` must be met; `preferred` is tried first (e.g. DEVICE_LOCAL for host-visible data).
    Allocation allocate(const VkMemoryRequirements& req, VkMemoryPropertyFlags required,
                        VkMemoryPropertyFlags preferred = 0);
    void free(const Allocation& a);
    size_t liveAllocations() const { return live_; }
    VkDeviceSize bytesInBlocks() const;

private:
    struct Block {
        VkDeviceMemory memory = VK_NULL_HANDLE;
        uint32_t memoryType = 0;
        VkDeviceSize size = 0;
        void* mapped = nullptr;
        std::map<VkDeviceSize, VkDeviceSize> freeRanges;  // offset -> size
    };
    uint32_t findType(uint32_t typeBits, VkMemoryPropertyFlags flags) const;
    VkDeviceMemory allocateMemory(uint32_t type, VkDeviceSize size, void** mapped);
    bool allocateFromBlock(Block& b, VkDeviceSize size, VkDeviceSize align, VkDeviceSize* offset);

    const Context& ctx_;
    VkDeviceSize blockSize_;
    VkDeviceSize granularity_;
    std::vector<std::unique_ptr<Block>> blocks_;
    size_t live_ = 0;
};

}  // namespace tavs::vk
