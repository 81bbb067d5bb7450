#include "passes/readback_pass.h"

namespace tavs::passes {
namespace {

// The host reads the buffer after the frame's fence: make the transfer's writes visible to host reads.
void makeVisibleToHost(const PassFrame& frame, VkCommandBuffer cmd, VkBuffer buffer) {
    VkBufferMemoryBarrier2 bar{VK_STRUCTURE_TYPE_BUFFER_MEMORY_BARRIER_2};
    bar.srcStageMask = VK_PIPELINE_STAGE_2_ALL_TRANSFER_BIT;
    bar.srcAccessMask = VK_ACCESS_2_TRANSFER_WRITE_BIT;
    bar.dstStageMask = VK_PIPELINE_STAGE_2_HOST_BIT;
    bar.dstAccessMask = VK_ACCESS_2_HOST_READ_BIT;
    bar.srcQueueFamilyIndex = bar.dstQueueFamilyIndex = VK_QUEUE_FAMILY_IGNORED;
    bar.buffer = buffer;
    bar.size = VK_WHOLE_SIZE;
    VkDependencyInfo dep{VK_STRUCTURE_TYPE_DEPENDENCY_INFO};
    dep.bufferMemoryBarrierCount = 1;
    dep.pBufferMemoryBarriers = &bar;
    frame.ctx->fn().vkCmdPipelineBarrier2(cmd, &dep);
}

}  // namespace

void addReadbackPass(graph::FrameGraph& graph, const PassFrame& frame, const std::string& name,
                     graph::ImageHandle image, graph::PersistentBuffer& target) {
    struct Data {
        graph::ImageHandle image;
        graph::BufferHandle buffer;
    };
    graph.addPass<Data>(
        "readback_" + name,
        [&](graph::PassBuilder& b, Data& d) {
            b.stage(stageId(FrameStage::Readback));
            d.image = b.read(image, graph::Access::TransferSrc);
            d.buffer = b.write(graph.usePersistent(target), graph::Access::TransferDst);
            b.sideEffect();
        },
        [frame](graph::PassContext& pc, const Data& d) {
            const auto& fn = frame.ctx->fn();
            const auto& img = pc.image(d.image);
            VkBufferImageCopy region{};
            // Colour images copy their colour; a stencil mask its stencil (1 byte per pixel); depth its depth.
            const VkImageAspectFlags all = graph::aspectOf(img.desc.format);
            const VkImageAspectFlags aspect = (all & VK_IMAGE_ASPECT_COLOR_BIT)     ? VK_IMAGE_ASPECT_COLOR_BIT
                                              : (all & VK_IMAGE_ASPECT_STENCIL_BIT) ? VK_IMAGE_ASPECT_STENCIL_BIT
                                                                                    : VK_IMAGE_ASPECT_DEPTH_BIT;
            region.imageSubresource = {aspect, 0, 0, 1};
            region.imageExtent = {img.desc.width, img.desc.height, 1};
            fn.vkCmdCopyImageToBuffer(pc.cmd(), img.image, VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL,
                                      pc.buffer(d.buffer).buffer, 1, &region);
            makeVisibleToHost(frame, pc.cmd(), pc.buffer(d.buffer).buffer);
        });
}

void addReadbackFillPass(graph::FrameGraph& graph, const PassFrame& frame, const std::string& name, uint32_t pattern,
                         graph::PersistentBuffer& target) {
    struct Data {
        graph::BufferHandle buffer;
    };
    graph.addPass<Data>(
        "readback_" + name,
        [&](graph::PassBuilder& b, Data& d) {
            b.stage(stageId(FrameStage::Readback));
            d.buffer = b.write(graph.usePersistent(target), graph::Access::TransferDst);
            b.sideEffect();
        },
        [frame, pattern](graph::PassContext& pc, const Data& d) {
            const VkBuffer buffer = pc.buffer(d.buffer).buffer;
            frame.ctx->fn().vkCmdFillBuffer(pc.cmd(), buffer, 0, VK_WHOLE_SIZE, pattern);
            makeVisibleToHost(frame, pc.cmd(), buffer);
        });
}

}  // namespace tavs::passes
