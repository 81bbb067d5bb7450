// The frame graph's Vulkan backend: transient resources from per-frame-slot pools (so a frame in flight
// never shares a transient with the frame being recorded), sync2 barriers, and per-pass debug labels
// plus timestamps, nested in frame and stage label groups.
#pragma once
#include <memory>
#include <vector>

#include "graph/backend.h"
#include "vk/gpu_timer.h"
#include "vk/resources.h"

namespace tavs::vk {

class VulkanBackend : public graph::Backend {
public:
    VulkanBackend(const Context& ctx, ResourceAllocator& alloc, uint32_t framesInFlight);
    ~VulkanBackend() override;

    // Selects the transient pool and timer slot for this frame; call before FrameGraph::execute.
    void beginFrame(uint64_t frame);
    GpuTimer& timer() { return timer_; }
    void trimTransients();  // frees every pooled transient (resize, shutdown)

    graph::PhysicalImage acquireTransientImage(const graph::ImageDesc& desc, VkImageUsageFlags usage,
                                               const std::string& name) override;
    void releaseTransientImage(const graph::PhysicalImage& image) override;
    graph::PhysicalBuffer acquireTransientBuffer(const graph::BufferDesc& desc, VkBufferUsageFlags usage,
                                                 const std::string& name) override;
    void releaseTransientBuffer(const graph::PhysicalBuffer& buffer) override;
    void pipelineBarrier(VkCommandBuffer cmd, std::span<const VkImageMemoryBarrier2> images,
                         std::span<const VkBufferMemoryBarrier2> buffers) override;
    void beginPass(VkCommandBuffer cmd, uint32_t slot, const std::string& name, graph::StageId stage) override;
    void endPass(VkCommandBuffer cmd, uint32_t slot) override;
    void beginGroup(VkCommandBuffer cmd, const std::string& name) override;
    void beginStageGroup(VkCommandBuffer cmd, graph::StageId stage) override;  // named as FrameStage names it
    void endGroup(VkCommandBuffer cmd) override;

private:
    struct PooledImage {
        graph::PhysicalImage image;
        bool inUse = false;
        uint64_t lastFrame = 0;
    };
    struct PooledBuffer {
        graph::PhysicalBuffer buffer;
        bool inUse = false;
        uint64_t lastFrame = 0;
    };
    struct Pool {
        std::vector<PooledImage> images;
        std::vector<PooledBuffer> buffers;
    };
    const Context& ctx_;
    ResourceAllocator& alloc_;
    std::vector<Pool> pools_;
    Pool* pool_ = nullptr;
    uint64_t frame_ = 0;
    GpuTimer timer_;
};

}  // namespace tavs::vk
