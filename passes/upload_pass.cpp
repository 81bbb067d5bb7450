#include "passes/upload_pass.h"

namespace tavs::passes {

void addUploadPass(graph::FrameGraph& graph, const PassFrame& frame, std::vector<frame::BufferCopy> copies) {
    struct Data {};
    graph.addPass<Data>(
        "upload_meshes",
        [](graph::PassBuilder& b, Data&) {
            b.stage(stageId(FrameStage::Upload));
            b.sideEffect();
        },
        [frame, copies = std::move(copies)](graph::PassContext& pc, const Data&) {
            const auto& fn = frame.ctx->fn();
            for (const auto& c : copies) {
                const VkBufferCopy region{0, 0, c.size};
                fn.vkCmdCopyBuffer(pc.cmd(), c.src, c.dst, 1, &region);
            }
            VkMemoryBarrier2 bar{VK_STRUCTURE_TYPE_MEMORY_BARRIER_2};
            bar.srcStageMask = VK_PIPELINE_STAGE_2_COPY_BIT;
            bar.srcAccessMask = VK_ACCESS_2_TRANSFER_WRITE_BIT;
            bar.dstStageMask = VK_PIPELINE_STAGE_2_VERTEX_ATTRIBUTE_INPUT_BIT | VK_PIPELINE_STAGE_2_INDEX_INPUT_BIT;
            bar.dstAccessMask = VK_ACCESS_2_VERTEX_ATTRIBUTE_READ_BIT | VK_ACCESS_2_INDEX_READ_BIT;
            VkDependencyInfo dep{VK_STRUCTURE_TYPE_DEPENDENCY_INFO};
            dep.memoryBarrierCount = 1;
            dep.pMemoryBarriers = &bar;
            fn.vkCmdPipelineBarrier2(pc.cmd(), &dep);
        });
}

}  // namespace tavs::passes
