#include "vk/memory.h"

#include <algorithm>
#include <cstdio>

#include "vk/check.h"
#include "vk/context.h"

namespace tavs::vk {
namespace {
VkDeviceSize alignUp(VkDeviceSize v, VkDeviceSize a) { return (v + a - 1) / a * a; }
}  // namespace

MemoryAllocator::MemoryAllocator(const Context& ctx, VkDeviceSize blockSize)
    : ctx_(ctx),
      blockSize_(blockSize),
      granularity_(std::max<VkDeviceSize>(1, ctx.info().limits.bufferImageGranularity)) {}

MemoryAllocator::~MemoryAllocator() {
    if (live_ != 0) std::fprintf(stderr, "tavs: %zu device memory allocations leaked\n", live_);
    for (auto& b : blocks_) {
        if (b->mapped) ctx_.fn().vkUnmapMemory(ctx_.device(), b->memory);
        ctx_.fn().vkFreeMemory(ctx_.device(), b->memory, ctx_.allocator());
    }
}

uint32_t MemoryAllocator::findType(uint32_t typeBits, VkMemoryPropertyFlags flags) const {
    const auto& mp = ctx_.info().memory;
    for (uint32_t i = 0; i < mp.memoryTypeCount; ++i)
        if ((typeBits & (1u << i)) && (mp.memoryTypes[i].propertyFlags & flags) == flags) return i;
    return UINT32_MAX;
}

VkDeviceMemory MemoryAllocator::allocateMemory(uint32_t type, VkDeviceSize size, void** mapped) {
    VkMemoryAllocateInfo ai{VK_STRUCTURE_TYPE_MEMORY_ALLOCATE_INFO};
    ai.allocationSize = size;
    ai.memoryTypeIndex = type;
    VkDeviceMemory mem = VK_NULL_HANDLE;
    TAVS_VK(ctx_.fn().vkAllocateMemory(ctx_.device(), &ai, ctx_.allocator(), &mem));
    *mapped = nullptr;
    if (ctx_.info().memory.memoryTypes[type].propertyFlags & VK_MEMORY_PROPERTY_HOST_VISIBLE_BIT) {
        VkResult r = ctx_.fn().vkMapMemory(ctx_.device(), mem, 0, VK_WHOLE_SIZE, 0, mapped);
        if (r != VK_SUCCESS) {
            ctx_.fn().vkFreeMemory(ctx_.device(), mem, ctx_.allocator());
            throwVulkan("vkMapMemory", r);
        }
    }
    return mem;
}

bool MemoryAllocator::allocateFromBlock(Block& b, VkDeviceSize size, VkDeviceSize align, VkDeviceSize* offset) {
    for (auto it = b.freeRanges.begin(); it != b.freeRanges.end(); ++it) {
        VkDeviceSize start = it->first, len = it->second;
        VkDeviceSize aligned = alignUp(start, align);
        if (aligned + size > start + len) continue;
        b.freeRanges.erase(it);
        if (aligned > start) b.freeRanges[start] = aligned - start;
        if (aligned + size < start + len) b.freeRanges[aligned + size] = start + len - (aligned + size);
        *offset = aligned;
        return true;
    }
    return false;
}

Allocation MemoryAllocator::allocate(const VkMemoryRequirements& req, VkMemoryPropertyFlags required,
                                     VkMemoryPropertyFlags preferred) {
    uint32_t type = findType(req.memoryTypeBits, required | preferred);
    if (type == UINT32_MAX) type = findType(req.memoryTypeBits, required);
    if (type == UINT32_MAX) throwUnsupported("no Vulkan memory type with the required properties");
    // Align everything to bufferImageGranularity so linear and optimal resources may share a block.
    VkDeviceSize align = std::max(req.alignment, granularity_);
    VkDeviceSize size = alignUp(req.size, align);
    Allocation a;
    a.memoryType = type;
    a.size = size;
    if (size > blockSize_ / 2) {
        a.memory = allocateMemory(type, size, &a.mapped);
        a.block = -1;
        ++live_;
        return a;
    }
    for (size_t i = 0; i < blocks_.size(); ++i) {
        Block& b = *blocks_[i];
        if (b.memoryType != type) continue;
        if (allocateFromBlock(b, size, align, &a.offset)) {
            a.memory = b.memory;
            a.block = int(i);
            a.mapped = b.mapped ? static_cast<char*>(b.mapped) + a.offset : nullptr;
            ++live_;
            return a;
        }
    }
    auto b = std::make_unique<Block>();
    b->memoryType = type;
    b->size = blockSize_;
    b->memory = allocateMemory(type, blockSize_, &b->mapped);
    b->freeRanges[0] = blockSize_;
    blocks_.push_back(std::move(b));
    Block& nb = *blocks_.back();
    allocateFromBlock(nb, size, align, &a.offset);
    a.memory = nb.memory;
    a.block = int(blocks_.size() - 1);
    a.mapped = nb.mapped ? static_cast<char*>(nb.mapped) + a.offset : nullptr;
    ++live_;
    return a;
}

void MemoryAllocator::free(const Allocation& a) {
    if (!a.memory) return;
    --live_;
    if (a.block < 0) {
        if (a.mapped) ctx_.fn().vkUnmapMemory(ctx_.device(), a.memory);
        ctx_.fn().vkFreeMemory(ctx_.device(), a.memory, ctx_.allocator());
        return;
    }
    Block& b = *blocks_[size_t(a.block)];
    VkDeviceSize off = a.offset, len = a.size;
    auto next = b.freeRanges.lower_bound(off);
    if (next != b.freeRanges.end() && off + len == next->first) {  // merge with the following range
        len += next->second;
        next = b.freeRanges.erase(next);
    }
    if (next != b.freeRanges.begin()) {  // merge with the preceding range
        auto prev = std::prev(next);
        if (prev->first + prev->second == off) {
            off = prev->first;
            len += prev->second;
            b.freeRanges.erase(prev);
        }
    }
    b.freeRanges[off] = len;
}

VkDeviceSize MemoryAllocator::bytesInBlocks() const {
    VkDeviceSize s = 0;
    for (const auto& b : blocks_) s += b->size;
    return s;
}

}  // namespace tavs::vk
