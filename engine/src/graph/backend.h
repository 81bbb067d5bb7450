// What the frame graph needs from a device. VulkanBackend (vk/vulkan_backend.h) implements it for
// real; NullBackend (tests) records the calls so the graph is unit-tested without a GPU.
#pragma once
#include <cstdint>
#include <span>
#include <string>

#include <vulkan/vulkan.h>

namespace tavs::graph {

// Which stage of the frame a pass belongs to: the graph only carries it (to the plan and the backend's
// timestamps); what the ids mean is up to the user of the graph. Every pass must declare one.
using StageId = uint8_t;
inline constexpr StageId kNoStage = 0xFF;

struct ImageDesc {
    VkFormat format = VK_FORMAT_UNDEFINED;
    uint32_t width = 0, height = 0;
    friend bool operator==(const ImageDesc&, const ImageDesc&) = default;
};
struct BufferDesc {
    VkDeviceSize size = 0;
    friend bool operator==(const BufferDesc&, const BufferDesc&) = default;
};

VkImageAspectFlags aspectOf(VkFormat format);  // colour, depth, stencil or depth|stencil

struct PhysicalImage {
    VkImage image = VK_NULL_HANDLE;
    VkImageView view = VK_NULL_HANDLE;         // all aspects (attachment use)
    VkImageView depthView = VK_NULL_HANDLE;    // depth aspect only, for sampling a depth/stencil image
    VkImageView stencilView = VK_NULL_HANDLE;  // stencil aspect only
    ImageDesc desc;
    VkImageUsageFlags usage = 0;
    void* allocation = nullptr;  // backend-private
};
struct PhysicalBuffer {
    VkBuffer buffer = VK_NULL_HANDLE;
    VkDeviceSize size = 0;
    VkBufferUsageFlags usage = 0;
    void* mapped = nullptr;      // host-visible buffers only
    void* allocation = nullptr;  // backend-private
};

class Backend {
public:
    virtual ~Backend() = default;
    // Transient resources: the backend may hand back a pooled resource of the same desc and a
    // superset of the usage (contents undefined). Released at the end of the frame's execute().
    virtual PhysicalImage acquireTransientImage(const ImageDesc& desc, VkImageUsageFlags usage,
                                                const std::string& name) = 0;
    virtual void releaseTransientImage(const PhysicalImage& image) = 0;
    virtual PhysicalBuffer acquireTransientBuffer(const BufferDesc& desc, VkBufferUsageFlags usage,
                                                  const std::string& name) = 0;
    virtual void releaseTransientBuffer(const PhysicalBuffer& buffer) = 0;

    virtual void pipelineBarrier(VkCommandBuffer cmd, std::span<const VkImageMemoryBarrier2> images,
                                 std::span<const VkBufferMemoryBarrier2> buffers) = 0;
    // Bracket one pass: a debug label with the pass's name and a begin/end timestamp pair.
    virtual void beginPass(VkCommandBuffer cmd, uint32_t slot, const std::string& name, StageId stage) = 0;
    virtual void endPass(VkCommandBuffer cmd, uint32_t slot) = 0;
    // Debug-label groups around the passes, so that a capture (RenderDoc) shows a tree: execute() opens
    // one group for the frame and, inside it, one per run of consecutive passes of one stage, named by
    // the backend. Groups nest; endGroup closes the innermost.
    virtual void beginGroup(VkCommandBuffer cmd, const std::string& name) = 0;
    virtual void beginStageGroup(VkCommandBuffer cmd, StageId stage) = 0;
    virtual void endGroup(VkCommandBuffer cmd) = 0;
};

}  // namespace tavs::graph
