#include "passes/image_copy_pass.h"

namespace tavs::passes {

graph::ImageHandle addImageCopyPass(graph::FrameGraph& graph, const PassFrame& frame, const std::string& name,
                                    FrameStage stage, graph::ImageHandle src, graph::ImageHandle dst,
                                    const graph::ImageDesc& desc, VkImageAspectFlags aspect) {
    struct Data {
        graph::ImageHandle src, dst;
    };
    const auto& data = graph.addPass<Data>(
        name,
        [&](graph::PassBuilder& b, Data& d) {
            b.stage(stageId(stage));
            d.src = b.read(src, graph::Access::TransferSrc);
            d.dst = b.write(dst.valid() ? dst : b.createImage(name, desc), graph::Access::TransferDst);
        },
        [frame, desc, aspect](graph::PassContext& pc, const Data& d) {
            VkImageCopy region{};
            region.srcSubresource = {aspect, 0, 0, 1};
            region.dstSubresource = region.srcSubresource;
            region.extent = {desc.width, desc.height, 1};
            frame.ctx->fn().vkCmdCopyImage(pc.cmd(), pc.image(d.src).image, VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL,
                                           pc.image(d.dst).image, VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL, 1, &region);
        });
    return data.dst;
}

}  // namespace tavs::passes
