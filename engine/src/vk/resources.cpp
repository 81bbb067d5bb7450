#include "vk/resources.h"

#include <cstring>

#include "vk/check.h"
#include "vk/context.h"

namespace tavs::vk {

VkImageView ResourceAllocator::createView(VkImage image, VkFormat format, VkImageAspectFlags aspect,
                                          const std::string& name, uint32_t mipLevels) {
    VkImageViewCreateInfo vi{VK_STRUCTURE_TYPE_IMAGE_VIEW_CREATE_INFO};
    vi.image = image;
    vi.viewType = VK_IMAGE_VIEW_TYPE_2D;
    vi.format = format;
    vi.subresourceRange = {aspect, 0, mipLevels, 0, 1};
    VkImageView view = VK_NULL_HANDLE;
    TAVS_VK(ctx_.fn().vkCreateImageView(ctx_.device(), &vi, ctx_.allocator(), &view));
    ctx_.setName(VK_OBJECT_TYPE_IMAGE_VIEW, uint64_t(view), name);
    return view;
}

graph::PhysicalImage ResourceAllocator::createImage(const graph::ImageDesc& desc, VkImageUsageFlags usage,
                                                    const std::string& name) {
    return create(desc, 1, usage, name);
}

graph::PhysicalImage ResourceAllocator::createSampledImage(VkFormat format, uint32_t width, uint32_t height,
                                                           uint32_t mipLevels, VkImageUsageFlags usage,
                                                           const std::string& name) {
    return create({format, width, height}, mipLevels, usage, name);
}

graph::PhysicalImage ResourceAllocator::create(const graph::ImageDesc& desc, uint32_t mipLevels,
                                               VkImageUsageFlags usage, const std::string& name) {
    if (desc.width == 0 || desc.height == 0 || desc.format == VK_FORMAT_UNDEFINED)
        throw Error(ErrorKind::Runtime, "image '" + name + "': empty extent or undefined format");
    const auto& d = ctx_.fn();
    VkImageCreateInfo ci{VK_STRUCTURE_TYPE_IMAGE_CREATE_INFO};
    ci.imageType = VK_IMAGE_TYPE_2D;
    ci.format = desc.format;
    ci.extent = {desc.width, desc.height, 1};
    ci.mipLevels = mipLevels;
    ci.arrayLayers = 1;
    ci.samples = VK_SAMPLE_COUNT_1_BIT;
    ci.tiling = VK_IMAGE_TILING_OPTIMAL;
    ci.usage = usage;
    ci.sharingMode = VK_SHARING_MODE_EXCLUSIVE;
    ci.initialLayout = VK_IMAGE_LAYOUT_UNDEFINED;
    graph::PhysicalImage img;
    img.desc = desc;
    img.usage = usage;
    TAVS_VK(d.vkCreateImage(ctx_.device(), &ci, ctx_.allocator(), &img.image));
    try {
        ctx_.setName(VK_OBJECT_TYPE_IMAGE, uint64_t(img.image), name);
        VkMemoryRequirements req{};
        d.vkGetImageMemoryRequirements(ctx_.device(), img.image, &req);
        auto* a = new Allocation(memory_.allocate(req, VK_MEMORY_PROPERTY_DEVICE_LOCAL_BIT));
        img.allocation = a;
        TAVS_VK(d.vkBindImageMemory(ctx_.device(), img.image, a->memory, a->offset));
        VkImageAspectFlags aspect = graph::aspectOf(desc.format);
        img.view = createView(img.image, desc.format, aspect, name, mipLevels);
        if (aspect & VK_IMAGE_ASPECT_DEPTH_BIT)
            img.depthView = createView(img.image, desc.format, VK_IMAGE_ASPECT_DEPTH_BIT, name + ".depth");
        if (aspect & VK_IMAGE_ASPECT_STENCIL_BIT)
            img.stencilView = createView(img.image, desc.format, VK_IMAGE_ASPECT_STENCIL_BIT, name + ".stencil");
    } catch (...) {
        release(img);
        throw;
    }
    ++liveImages_;
    return img;
}

void ResourceAllocator::destroyImage(graph::PhysicalImage& img) {
    if (!img.image) return;
    release(img);
    --liveImages_;
}

void ResourceAllocator::release(graph::PhysicalImage& img) {
    const auto& d = ctx_.fn();
    for (VkImageView v : {img.view, img.depthView, img.stencilView})
        if (v) d.vkDestroyImageView(ctx_.device(), v, ctx_.allocator());
    d.vkDestroyImage(ctx_.device(), img.image, ctx_.allocator());
    auto* a = static_cast<Allocation*>(img.allocation);
    if (a) {
        memory_.free(*a);
        delete a;
    }
    img = {};
}

graph::PhysicalBuffer ResourceAllocator::createBuffer(const graph::BufferDesc& desc, VkBufferUsageFlags usage,
                                                      bool hostVisible, const std::string& name) {
    if (desc.size == 0) throw Error(ErrorKind::Runtime, "buffer '" + name + "': size 0");
    const auto& d = ctx_.fn();
    VkBufferCreateInfo ci{VK_STRUCTURE_TYPE_BUFFER_CREATE_INFO};
    ci.size = desc.size;
    ci.usage = usage;
    ci.sharingMode = VK_SHARING_MODE_EXCLUSIVE;
    graph::PhysicalBuffer buf;
    buf.size = desc.size;
    buf.usage = usage;
    TAVS_VK(d.vkCreateBuffer(ctx_.device(), &ci, ctx_.allocator(), &buf.buffer));
    try {
        ctx_.setName(VK_OBJECT_TYPE_BUFFER, uint64_t(buf.buffer), name);
        VkMemoryRequirements req{};
        d.vkGetBufferMemoryRequirements(ctx_.device(), buf.buffer, &req);
        VkMemoryPropertyFlags required =
            hostVisible ? VK_MEMORY_PROPERTY_HOST_VISIBLE_BIT : VK_MEMORY_PROPERTY_DEVICE_LOCAL_BIT;
        VkMemoryPropertyFlags preferred = hostVisible ? VK_MEMORY_PROPERTY_HOST_COHERENT_BIT : 0;
        auto* a = new Allocation(memory_.allocate(req, required, preferred));
        buf.allocation = a;
        buf.mapped = a->mapped;
        TAVS_VK(d.vkBindBufferMemory(ctx_.device(), buf.buffer, a->memory, a->offset));
    } catch (...) {
        release(buf);
        throw;
    }
    ++liveBuffers_;
    return buf;
}

void ResourceAllocator::destroyBuffer(graph::PhysicalBuffer& buf) {
    if (!buf.buffer) return;
    release(buf);
    --liveBuffers_;
}

void ResourceAllocator::release(graph::PhysicalBuffer& buf) {
    ctx_.fn().vkDestroyBuffer(ctx_.device(), buf.buffer, ctx_.allocator());
    auto* a = static_cast<Allocation*>(buf.allocation);
    if (a) {
        memory_.free(*a);
        delete a;
    }
    buf = {};
}

Buffer::Buffer(ResourceAllocator& alloc, VkDeviceSize size, VkBufferUsageFlags usage, bool hostVisible,
               const std::string& name)
    : alloc_(&alloc), buffer_(alloc.createBuffer({size}, usage, hostVisible, name)) {}

Buffer::~Buffer() {
    if (alloc_) alloc_->destroyBuffer(buffer_);
}

Buffer& Buffer::operator=(Buffer&& o) noexcept {
    if (this != &o) {
        if (alloc_) alloc_->destroyBuffer(buffer_);
        alloc_ = o.alloc_;
        buffer_ = o.buffer_;
        o.alloc_ = nullptr;
        o.buffer_ = {};
    }
    return *this;
}

namespace {
// Non-coherent memory needs an explicit flush (host writes -> device) or invalidate (device -> host).
// The whole mapping is used: offset 0 and VK_WHOLE_SIZE are always multiples of nonCoherentAtomSize.
template <class Fn>
void syncNonCoherent(const Context& ctx, const Allocation& a, Fn fn, const char* call) {
    if (ctx.info().memory.memoryTypes[a.memoryType].propertyFlags & VK_MEMORY_PROPERTY_HOST_COHERENT_BIT) return;
    VkMappedMemoryRange r{VK_STRUCTURE_TYPE_MAPPED_MEMORY_RANGE};
    r.memory = a.memory;
    r.offset = 0;
    r.size = VK_WHOLE_SIZE;
    check(fn(ctx.device(), 1, &r), call);
}
}  // namespace

void Buffer::upload(const void* data, VkDeviceSize size, VkDeviceSize offset) {
    if (!buffer_.mapped) throw Error(ErrorKind::Runtime, "Buffer::upload on a buffer that is not host-visible");
    if (offset + size > buffer_.size) throw Error(ErrorKind::Runtime, "Buffer::upload past the end of the buffer");
    std::memcpy(static_cast<char*>(buffer_.mapped) + offset, data, size_t(size));
    const auto& ctx = alloc_->context();
    syncNonCoherent(ctx, *static_cast<Allocation*>(buffer_.allocation), ctx.fn().vkFlushMappedMemoryRanges,
                    "vkFlushMappedMemoryRanges");
}

void Buffer::invalidate() {
    const auto& ctx = alloc_->context();
    syncNonCoherent(ctx, *static_cast<Allocation*>(buffer_.allocation), ctx.fn().vkInvalidateMappedMemoryRanges,
                    "vkInvalidateMappedMemoryRanges");
}

}  // namespace tavs::vk
