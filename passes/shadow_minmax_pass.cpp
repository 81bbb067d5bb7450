#include "passes/shadow_minmax_pass.h"

#include <algorithm>

#include "core/error.h"
#include "shaders/embedded.h"

namespace tavs::passes {
namespace {

// The CPU side of common/shadow_minmax.glsl's layout: level 0 has one footprint per texel plus one.
glm::uvec2 levelSize(glm::uvec2 size0, uint32_t k) { return (size0 + ((1u << k) - 1u)) >> k; }

}  // namespace

uint32_t minmaxLevelCount(glm::uvec2 mapExtent) {
    const uint32_t n = std::max(mapExtent.x, mapExtent.y) + 1u;
    uint32_t levels = 1;
    while ((1u << (levels - 1)) < n) ++levels;
    return levels;
}

glm::uvec2 minmaxAtlasExtent(glm::uvec2 mapExtent) {
    const glm::uvec2 size0 = mapExtent + 1u;
    uint32_t column = 0;  // levels 1.. stacked in one column right of level 0
    for (uint32_t k = 1; k < minmaxLevelCount(mapExtent); ++k) column += levelSize(size0, k).y;
    return {size0.x + levelSize(size0, 1).x, std::max(size0.y, column)};
}

glm::uvec2 minmaxLevelOrigin(glm::uvec2 mapExtent, uint32_t k) {
    const glm::uvec2 size0 = mapExtent + 1u;
    if (k == 0) return {0u, 0u};
    uint32_t y = 0;
    for (uint32_t j = 1; j < k; ++j) y += levelSize(size0, j).y;
    return {size0.x, y};
}

glm::uvec2 minmaxLevelExtent(glm::uvec2 mapExtent, uint32_t k) { return levelSize(mapExtent + 1u, k); }

ShadowMinMaxPass::ShadowMinMaxPass(const vk::Context& ctx) {
    vk::ComputePipelineDesc d;
    d.name = "shadow_minmax";
    d.comp = shaders::shadow_minmax_comp();
    d.bindings = {{gpu::kBindingShadowDepth, VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER, VK_SHADER_STAGE_COMPUTE_BIT},
                  {gpu::kBindingOutput, VK_DESCRIPTOR_TYPE_STORAGE_IMAGE, VK_SHADER_STAGE_COMPUTE_BIT}};
    d.pushConstantSize = sizeof(gpu::MinMaxPush);
    pipeline_ = vk::Pipeline(ctx, d);
}

graph::ImageHandle ShadowMinMaxPass::add(graph::FrameGraph& graph, const PassFrame& frame, graph::ImageHandle shadowMap,
                                         glm::uvec2 mapExtent, graph::ImageHandle target,
                                         const MapTexelRect* changed) const {
    struct Data {
        graph::ImageHandle depth, pyramid;
    };
    if (changed && !target.valid()) throw Error(ErrorKind::Runtime, "shadow_minmax: an update needs its target");
    const glm::uvec2 atlas = minmaxAtlasExtent(mapExtent);
    const glm::uvec2 size0 = mapExtent + 1u;
    // Level 0's footprint p reads texels p - 1 and p per axis: texels first .. last reach footprints
    // first .. last + 1. Level k's texel p reduces level k - 1's 2p and 2p + 1.
    MapTexelRect footprints{{0u, 0u}, size0 - 1u};
    if (changed) footprints = {changed->first, glm::min(changed->last + 1u, size0 - 1u)};
    const auto& data = graph.addPass<Data>(
        frame.passName(changed ? "shadow_minmax_update" : "shadow_minmax"),
        [&](graph::PassBuilder& b, Data& d) {
            b.stage(stageId(FrameStage::Shadow));
            d.depth = b.read(shadowMap, graph::Access::ComputeSampled);
            if (!target.valid())
                target = b.createImage(frame.passName("shadow_minmax"), {kMinmaxPyramidFormat, atlas.x, atlas.y});
            // Levels read earlier levels (barriers inside); an update also keeps what it does not write.
            d.pyramid =
                b.write(target, changed ? graph::Access::ComputeStorageReadWrite : graph::Access::ComputeStorageWrite);
        },
        [this, frame, mapExtent, size0, footprints](graph::PassContext& pc, const Data& d) {
            const auto& fn = frame.ctx->fn();
            VkCommandBuffer cmd = pc.cmd();
            fn.vkCmdBindPipeline(cmd, VK_PIPELINE_BIND_POINT_COMPUTE, pipeline_.handle());
            const auto& depth = pc.image(d.depth);
            vk::DescriptorWriter()
                .sampled(gpu::kBindingShadowDepth, aspectView(depth, VK_IMAGE_ASPECT_DEPTH_BIT),
                         frame.samplers->nearestClamp.handle())
                .storageImage(gpu::kBindingOutput, pc.image(d.pyramid).view)
                .push(*frame.ctx, cmd, pipeline_);
            // The first dispatch writes levels 0 and 1 (one invocation per level-1 texel, shadow_minmax.comp),
            // each later one level k >= 2.
            const uint32_t levels = minmaxLevelCount(mapExtent);
            for (uint32_t k = 0; k < levels; k += k == 0 ? 2 : 1) {
                if (k > 0)  // level k reads what level k - 1 wrote
                    computeBarrier(*frame.ctx, cmd, VK_ACCESS_2_SHADER_STORAGE_WRITE_BIT,
                                   VK_ACCESS_2_SHADER_STORAGE_READ_BIT);
                gpu::MinMaxPush push{};
                push.level = k;
                push.reversedZ = frame.light && frame.light->shadowReversedZ ? 1u : 0u;
                const uint32_t written = std::max(k, 1u);  // the level whose texels the invocations are
                const glm::uvec2 first = footprints.first >> written;
                const glm::uvec2 last = glm::min(footprints.last >> written, levelSize(size0, written) - 1u);
                push.firstX = first.x;
                push.firstY = first.y;
                push.lastX = last.x;
                push.lastY = last.y;
                fn.vkCmdPushConstants(cmd, pipeline_.layout(), VK_SHADER_STAGE_COMPUTE_BIT, 0, sizeof(push), &push);
                const glm::uvec2 n = last - first + 1u;
                fn.vkCmdDispatch(cmd, (n.x + 7) / 8, (n.y + 7) / 8, 1);
            }
        });
    return data.pyramid;
}

}  // namespace tavs::passes
