#include "passes/upload_pass.h"

namespace tavs::passes {
namespace {

VkImageMemoryBarrier2 layoutBarrier(const frame::ImageCopy& c, bool toTransfer) {
    VkImageMemoryBarrier2 b{VK_STRUCTURE_TYPE_IMAGE_MEMORY_BARRIER_2};
    if (toTransfer) {
        b.dstStageMask = VK_PIPELINE_STAGE_2_COPY_BIT;
        b.dstAccessMask = VK_ACCESS_2_TRANSFER_WRITE_BIT;
        b.oldLayout = VK_IMAGE_LAYOUT_UNDEFINED;
        b.newLayout = VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL;
    } else {
        b.srcStageMask = VK_PIPELINE_STAGE_2_COPY_BIT;
        b.srcAccessMask = VK_ACCESS_2_TRANSFER_WRITE_BIT;
        b.dstStageMask = VK_PIPELINE_STAGE_2_FRAGMENT_SHADER_BIT | VK_PIPELINE_STAGE_2_VERTEX_SHADER_BIT;
        b.dstAccessMask = VK_ACCESS_2_SHADER_SAMPLED_READ_BIT;
        b.oldLayout = VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL;
        b.newLayout = VK_IMAGE_LAYOUT_SHADER_READ_ONLY_OPTIMAL;
    }
    b.srcQueueFamilyIndex = b.dstQueueFamilyIndex = VK_QUEUE_FAMILY_IGNORED;
    b.image = c.dst;
    b.subresourceRange = {VK_IMAGE_ASPECT_COLOR_BIT, 0, c.mipLevels, 0, 1};
    return b;
}

}  // namespace

void addUploadPass(graph::FrameGraph& graph, const PassFrame& frame, frame::UploadBatch copies) {
    struct Data {};
    graph.addPass<Data>(
        "upload_meshes",
        [](graph::PassBuilder& b, Data&) {
            b.stage(stageId(FrameStage::Upload));
            b.sideEffect();
        },
        [frame, copies = std::move(copies)](graph::PassContext& pc, const Data&) {
            const auto& fn = frame.ctx->fn();
            VkCommandBuffer cmd = pc.cmd();
            for (const auto& c : copies.buffers) {
                const VkBufferCopy region{0, 0, c.size};
                fn.vkCmdCopyBuffer(cmd, c.src, c.dst, 1, &region);
            }
            std::vector<VkImageMemoryBarrier2> images;
            VkDependencyInfo dep{VK_STRUCTURE_TYPE_DEPENDENCY_INFO};
            if (!copies.images.empty()) {
                for (const auto& c : copies.images) images.push_back(layoutBarrier(c, true));
                dep.imageMemoryBarrierCount = uint32_t(images.size());
                dep.pImageMemoryBarriers = images.data();
                fn.vkCmdPipelineBarrier2(cmd, &dep);
                for (const auto& c : copies.images)
                    fn.vkCmdCopyBufferToImage(cmd, c.src, c.dst, VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL,
                                              uint32_t(c.regions.size()), c.regions.data());
                images.clear();
                for (const auto& c : copies.images) images.push_back(layoutBarrier(c, false));
            }
            VkMemoryBarrier2 bar{VK_STRUCTURE_TYPE_MEMORY_BARRIER_2};
            bar.srcStageMask = VK_PIPELINE_STAGE_2_COPY_BIT;
            bar.srcAccessMask = VK_ACCESS_2_TRANSFER_WRITE_BIT;
            // Vertex and index buffers, the texture coordinates the vertex shaders read as storage, and the
            // vertices and adjacency the slab extraction reads as storage.
            bar.dstStageMask = VK_PIPELINE_STAGE_2_VERTEX_ATTRIBUTE_INPUT_BIT | VK_PIPELINE_STAGE_2_INDEX_INPUT_BIT |
                               VK_PIPELINE_STAGE_2_VERTEX_SHADER_BIT | VK_PIPELINE_STAGE_2_COMPUTE_SHADER_BIT;
            bar.dstAccessMask = VK_ACCESS_2_VERTEX_ATTRIBUTE_READ_BIT | VK_ACCESS_2_INDEX_READ_BIT |
                                VK_ACCESS_2_SHADER_STORAGE_READ_BIT;
            dep.memoryBarrierCount = 1;
            dep.pMemoryBarriers = &bar;
            dep.imageMemoryBarrierCount = uint32_t(images.size());
            dep.pImageMemoryBarriers = images.data();
            fn.vkCmdPipelineBarrier2(cmd, &dep);
        });
}

}  // namespace tavs::passes
