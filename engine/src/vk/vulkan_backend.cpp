#include "vk/vulkan_backend.h"

#include <algorithm>
#include <string>

#include "core/frame_stage.h"

#include "vk/check.h"
#include "vk/context.h"

namespace tavs::vk {
namespace {
// Pooled transients unused for this many frames are freed (keeps memory bounded across resizes).
constexpr uint64_t kTransientMaxIdleFrames = 8;
}  // namespace

VulkanBackend::VulkanBackend(const Context& ctx, ResourceAllocator& alloc, uint32_t framesInFlight)
    : ctx_(ctx), alloc_(alloc), pools_(std::max(1u, framesInFlight)), timer_(ctx, framesInFlight) {
    pool_ = &pools_[0];
}

VulkanBackend::~VulkanBackend() { trimTransients(); }

void VulkanBackend::trimTransients() {
    for (auto& p : pools_) {
        for (auto& i : p.images) alloc_.destroyImage(i.image);
        for (auto& b : p.buffers) alloc_.destroyBuffer(b.buffer);
        p.images.clear();
        p.buffers.clear();
    }
}

void VulkanBackend::beginFrame(uint64_t frame) {
    frame_ = frame;
    pool_ = &pools_[frame % pools_.size()];
    // Free what this slot has not used for a while; everything in it belongs to a frame that is done.
    std::erase_if(pool_->images, [&](PooledImage& i) {
        if (i.inUse || frame - i.lastFrame <= kTransientMaxIdleFrames) return false;
        alloc_.destroyImage(i.image);
        return true;
    });
    std::erase_if(pool_->buffers, [&](PooledBuffer& b) {
        if (b.inUse || frame - b.lastFrame <= kTransientMaxIdleFrames) return false;
        alloc_.destroyBuffer(b.buffer);
        return true;
    });
    timer_.beginFrame(frame);
}

graph::PhysicalImage VulkanBackend::acquireTransientImage(const graph::ImageDesc& desc, VkImageUsageFlags usage,
                                                          const std::string& name) {
    for (auto& i : pool_->images) {
        if (!i.inUse && i.image.desc == desc && (i.image.usage & usage) == usage) {
            i.inUse = true;
            i.lastFrame = frame_;
            return i.image;
        }
    }
    pool_->images.push_back({alloc_.createImage(desc, usage, name), true, frame_});
    return pool_->images.back().image;
}

void VulkanBackend::releaseTransientImage(const graph::PhysicalImage& image) {
    for (auto& i : pool_->images)
        if (i.image.image == image.image) i.inUse = false;
}

graph::PhysicalBuffer VulkanBackend::acquireTransientBuffer(const graph::BufferDesc& desc, VkBufferUsageFlags usage,
                                                            const std::string& name) {
    for (auto& b : pool_->buffers) {
        if (!b.inUse && b.buffer.size == desc.size && (b.buffer.usage & usage) == usage) {
            b.inUse = true;
            b.lastFrame = frame_;
            return b.buffer;
        }
    }
    pool_->buffers.push_back({alloc_.createBuffer(desc, usage, false, name), true, frame_});
    return pool_->buffers.back().buffer;
}

void VulkanBackend::releaseTransientBuffer(const graph::PhysicalBuffer& buffer) {
    for (auto& b : pool_->buffers)
        if (b.buffer.buffer == buffer.buffer) b.inUse = false;
}

void VulkanBackend::pipelineBarrier(VkCommandBuffer cmd, std::span<const VkImageMemoryBarrier2> images,
                                    std::span<const VkBufferMemoryBarrier2> buffers) {
    if (images.empty() && buffers.empty()) return;
    VkDependencyInfo dep{VK_STRUCTURE_TYPE_DEPENDENCY_INFO};
    dep.imageMemoryBarrierCount = uint32_t(images.size());
    dep.pImageMemoryBarriers = images.data();
    dep.bufferMemoryBarrierCount = uint32_t(buffers.size());
    dep.pBufferMemoryBarriers = buffers.data();
    ctx_.fn().vkCmdPipelineBarrier2(cmd, &dep);
}

void VulkanBackend::beginPass(VkCommandBuffer cmd, uint32_t slot, const std::string& name, graph::StageId stage) {
    beginGroup(cmd, name);
    timer_.writeBegin(cmd, slot, name, stage);
}

void VulkanBackend::endPass(VkCommandBuffer cmd, uint32_t slot) {
    timer_.writeEnd(cmd, slot);
    endGroup(cmd);
}

void VulkanBackend::beginGroup(VkCommandBuffer cmd, const std::string& name) {
    if (!ctx_.fn().vkCmdBeginDebugUtilsLabelEXT) return;
    VkDebugUtilsLabelEXT label{VK_STRUCTURE_TYPE_DEBUG_UTILS_LABEL_EXT};
    label.pLabelName = name.c_str();
    ctx_.fn().vkCmdBeginDebugUtilsLabelEXT(cmd, &label);
}

void VulkanBackend::beginStageGroup(VkCommandBuffer cmd, graph::StageId stage) {
    const auto s = frameStageFromId(stage);
    beginGroup(cmd, s ? std::string(frameStageName(*s)) : "stage " + std::to_string(stage));
}

void VulkanBackend::endGroup(VkCommandBuffer cmd) {
    if (ctx_.fn().vkCmdEndDebugUtilsLabelEXT) ctx_.fn().vkCmdEndDebugUtilsLabelEXT(cmd);
}

}  // namespace tavs::vk
