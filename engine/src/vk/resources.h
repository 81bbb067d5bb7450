// Creates and destroys images (with their views) and buffers on the sub-allocator. Implements the
// frame graph's PersistentAllocator, and is what the Vulkan backend's transient pools draw from.
#pragma once
#include <string>

#include "graph/persistent.h"
#include "vk/memory.h"

namespace tavs::vk {

class Context;

class ResourceAllocator : public graph::PersistentAllocator {
public:
    ResourceAllocator(const Context& ctx, MemoryAllocator& memory) : ctx_(ctx), memory_(memory) {}
    graph::PhysicalImage createImage(const graph::ImageDesc& desc, VkImageUsageFlags usage,
                                     const std::string& name) override;
    void destroyImage(graph::PhysicalImage& image) override;
    // A sampled colour image with `mipLevels` levels (its view covers them all), device-local; freed
    // with destroyImage.
    graph::PhysicalImage createSampledImage(VkFormat format, uint32_t width, uint32_t height, uint32_t mipLevels,
                                            VkImageUsageFlags usage, const std::string& name);
    graph::PhysicalBuffer createBuffer(const graph::BufferDesc& desc, VkBufferUsageFlags usage, bool hostVisible,
                                       const std::string& name) override;
    void destroyBuffer(graph::PhysicalBuffer& buffer) override;
    const Context& context() const { return ctx_; }
    size_t liveImages() const { return liveImages_; }
    size_t liveBuffers() const { return liveBuffers_; }

private:
    // Destroys whatever of the image or buffer exists (also a partly created one).
    void release(graph::PhysicalImage& image);
    void release(graph::PhysicalBuffer& buffer);
    VkImageView createView(VkImage image, VkFormat format, VkImageAspectFlags aspect, const std::string& name,
                           uint32_t mipLevels = 1);
    graph::PhysicalImage create(const graph::ImageDesc& desc, uint32_t mipLevels, VkImageUsageFlags usage,
                                const std::string& name);
    const Context& ctx_;
    MemoryAllocator& memory_;
    size_t liveImages_ = 0, liveBuffers_ = 0;
};

// An RAII buffer for engine-owned data (meshes, uniforms, readback).
class Buffer {
public:
    Buffer() = default;
    Buffer(ResourceAllocator& alloc, VkDeviceSize size, VkBufferUsageFlags usage, bool hostVisible,
           const std::string& name);
    ~Buffer();
    Buffer(Buffer&& o) noexcept { *this = std::move(o); }
    Buffer& operator=(Buffer&& o) noexcept;
    Buffer(const Buffer&) = delete;
    Buffer& operator=(const Buffer&) = delete;
    const graph::PhysicalBuffer& physical() const { return buffer_; }
    VkBuffer handle() const { return buffer_.buffer; }
    VkDeviceSize size() const { return buffer_.size; }
    void* mapped() const { return buffer_.mapped; }
    void upload(const void* data, VkDeviceSize size, VkDeviceSize offset = 0);  // host-visible only
    void invalidate();  // before reading GPU-written data on the host (non-coherent memory)

private:
    ResourceAllocator* alloc_ = nullptr;
    graph::PhysicalBuffer buffer_{};
};

}  // namespace tavs::vk
