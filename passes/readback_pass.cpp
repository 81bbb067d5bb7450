#include "passes/readback_pass.h"

namespace tavs::passes {

void addReadbackPass(graph::FrameGraph& graph, const PassFrame& frame, const std::string& name, graph::ImageHandle image,
                     graph::PersistentBuffer& target) {
    struct Data {
        graph::ImageHandle image;
        graph::BufferHandle buffer;
    };
    graph.addPass<Data>(
        "readback_" + name,
        [&](graph::PassBuilder& b, Data& d) {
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
            fn.vkCmdCopyImageToBuffer(pc.cmd(), img.image, VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL, pc.buffer(d.buffer).buffer, 1, &region);
            // The host reads the buffer after the frame's fence: make the copy visible to host reads.
            VkBufferMemoryBarrier2 bar{VK_STRUCTURE_TYPE_BUFFER_MEMORY_BARRIER_2};
            bar.srcStageMask = VK_PIPELINE_STAGE_2_COPY_BIT;
            bar.srcAccessMask = VK_ACCESS_2_TRANSFER_WRITE_BIT;
            bar.dstStageMask = VK_PIPELINE_STAGE_2_HOST_BIT;
            bar.dstAccessMask = VK_ACCESS_2_HOST_READ_BIT;
            bar.srcQueueFamilyIndex = bar.dstQueueFamilyIndex = VK_QUEUE_FAMILY_IGNORED;
            bar.buffer = pc.buffer(d.buffer).buffer;
            bar.size = VK_WHOLE_SIZE;
            VkDependencyInfo dep{VK_STRUCTURE_TYPE_DEPENDENCY_INFO};
            dep.bufferMemoryBarrierCount = 1;
            dep.pBufferMemoryBarriers = &bar;
            fn.vkCmdPipelineBarrier2(pc.cmd(), &dep);
        });
}

}  // namespace tavs::passes
