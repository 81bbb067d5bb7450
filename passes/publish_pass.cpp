#include "passes/publish_pass.h"

namespace tavs::passes {

graph::ImageHandle addClearPass(graph::FrameGraph& graph, const PassFrame& frame, const std::string& name,
                                graph::ImageHandle target) {
    struct Data {
        graph::ImageHandle image;
    };
    const auto& data = graph.addPass<Data>(
        name,
        [&](graph::PassBuilder& b, Data& d) {
            b.stage(stageId(FrameStage::Combine));
            d.image = b.write(target, graph::Access::TransferDst);
        },
        [frame](graph::PassContext& pc, const Data& d) {
            VkClearColorValue zero{};
            VkImageSubresourceRange range{VK_IMAGE_ASPECT_COLOR_BIT, 0, 1, 0, 1};
            frame.ctx->fn().vkCmdClearColorImage(pc.cmd(), pc.image(d.image).image,
                                                 VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL, &zero, 1, &range);
        });
    return data.image;
}

void addPublishPass(graph::FrameGraph& graph, const std::string& name, graph::ImageHandle image) {
    struct Data {
        graph::ImageHandle image;
    };
    graph.addPass<Data>(
        name,
        [&](graph::PassBuilder& b, Data& d) {
            b.stage(stageId(FrameStage::Combine));
            d.image = b.read(image, graph::Access::ShaderSampled);
            b.sideEffect();
        },
        [](graph::PassContext&, const Data&) {});
}

}  // namespace tavs::passes
