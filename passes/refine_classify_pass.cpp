#include "passes/refine_classify_pass.h"

#include <span>
#include <utility>
#include <vector>

#include "shaders/embedded.h"

namespace tavs::passes {
namespace {

// The compute passes before the stencil: each reads up to three images (sampled, at their bindings) and
// writes a new one at kBindingOutput, one invocation per texel in 8 x 8 groups (the mean: one group).
struct ComputeStep {
    const char* name;
    std::vector<std::pair<uint32_t, graph::ImageHandle>> inputs;
    graph::ImageDesc output;
    bool singleGroup = false;
};

graph::ImageHandle addComputeStep(graph::FrameGraph& graph, const PassFrame& frame, const vk::Pipeline& pipeline,
                                  const ComputeStep& step, const gpu::LowresPush& push) {
    struct Data {
        graph::ImageHandle inputs[3], output;
    };
    const auto& data = graph.addPass<Data>(
        frame.passName(step.name),
        [&](graph::PassBuilder& b, Data& d) {
            b.stage(stageId(FrameStage::March));
            for (size_t k = 0; k < step.inputs.size(); ++k)
                d.inputs[k] = b.read(step.inputs[k].second, graph::Access::ComputeSampled);
            d.output =
                b.write(b.createImage(frame.passName(step.name), step.output), graph::Access::ComputeStorageWrite);
        },
        [frame, &pipeline, step, push](graph::PassContext& pc, const Data& d) {
            const auto& fn = frame.ctx->fn();
            VkCommandBuffer cmd = pc.cmd();
            fn.vkCmdBindPipeline(cmd, VK_PIPELINE_BIND_POINT_COMPUTE, pipeline.handle());
            vk::DescriptorWriter w;
            for (size_t k = 0; k < step.inputs.size(); ++k)
                w.sampled(step.inputs[k].first, pc.image(d.inputs[k]).view, frame.samplers->nearestClamp.handle());
            w.storageImage(gpu::kBindingOutput, pc.image(d.output).view).push(*frame.ctx, cmd, pipeline);
            fn.vkCmdPushConstants(cmd, pipeline.layout(), VK_SHADER_STAGE_COMPUTE_BIT, 0, sizeof(push), &push);
            if (step.singleGroup)
                fn.vkCmdDispatch(cmd, 1, 1, 1);
            else
                fn.vkCmdDispatch(cmd, (step.output.width + 7) / 8, (step.output.height + 7) / 8, 1);
        });
    return data.output;
}

vk::Pipeline computePipeline(const vk::Context& ctx, const char* name, std::span<const uint32_t> code,
                             std::vector<uint32_t> inputs) {
    vk::ComputePipelineDesc d;
    d.name = name;
    d.comp = code;
    for (uint32_t binding : inputs)
        d.bindings.push_back({binding, VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER, VK_SHADER_STAGE_COMPUTE_BIT});
    d.bindings.push_back({gpu::kBindingOutput, VK_DESCRIPTOR_TYPE_STORAGE_IMAGE, VK_SHADER_STAGE_COMPUTE_BIT});
    d.pushConstantSize = sizeof(gpu::LowresPush);
    return vk::Pipeline(ctx, d);
}

}  // namespace

RefineClassifyPass::RefineClassifyPass(const vk::Context& ctx, VkFormat stencilFormat) : stencilFormat_(stencilFormat) {
    pipeline_ = vk::Pipeline(ctx, fullscreenMarkingPipeline("refine_classify", shaders::refine_classify_frag(),
                                                            {gpu::kBindingRefineCells}, stencilFormat));
    historyPipeline_ = vk::Pipeline(
        ctx, fullscreenMarkingPipeline(
                 "refine_history", shaders::refine_history_frag(),
                 {gpu::kBindingRefineCells, gpu::kBindingPreviousRefineCells, gpu::kBindingMotionMask}, stencilFormat));
    meanPipeline_ = computePipeline(ctx, "lowres_mean", shaders::lowres_mean_comp(), {gpu::kBindingLowresScatter});
    curvaturePipeline_ =
        computePipeline(ctx, "lowres_curvature", shaders::lowres_curvature_comp(), {gpu::kBindingLowresScatter});
    cellsPipeline_ =
        computePipeline(ctx, "refine_cells", shaders::refine_cells_comp(),
                        {gpu::kBindingLowresCurvature, gpu::kBindingDistanceMinMax, gpu::kBindingLowresMean});
}

graph::ImageHandle RefineClassifyPass::addCells(graph::FrameGraph& graph, const PassFrame& frame,
                                                graph::ImageHandle lowres, graph::ImageHandle minmax, uint32_t scale,
                                                const frame::RefineRule& rule) const {
    const gpu::LowresPush push = lowresPush(frame, scale, rule);
    const glm::uvec2 low = lowresExtent(frame.width, frame.height, scale), cellGrid = 2u * low - 1u;
    const graph::ImageHandle mean =
        addComputeStep(graph, frame, meanPipeline_,
                       {"lowres_mean", {{gpu::kBindingLowresScatter, lowres}}, {kHdrFormat, 1, 1}, true}, push);
    const graph::ImageHandle curvature = addComputeStep(
        graph, frame, curvaturePipeline_,
        {"lowres_curvature", {{gpu::kBindingLowresScatter, lowres}}, {VK_FORMAT_R32G32_SFLOAT, low.x, low.y}}, push);
    return addComputeStep(graph, frame, cellsPipeline_,
                          {"refine_cells",
                           {{gpu::kBindingLowresCurvature, curvature},
                            {gpu::kBindingDistanceMinMax, minmax},
                            {gpu::kBindingLowresMean, mean}},
                           {VK_FORMAT_R32_SFLOAT, cellGrid.x, cellGrid.y}},
                          push);
}

graph::ImageHandle RefineClassifyPass::addMarks(graph::FrameGraph& graph, const PassFrame& frame,
                                                const RefineMarkInputs& in) const {
    struct Data {
        graph::ImageHandle cells, previous, motion, stencil;
    };
    const bool load = in.stencil.valid();
    const bool history = in.previousCells.valid();
    gpu::LowresPush push = lowresPush(frame, in.scale);
    push.mode = in.mode;
    push.bits = frame.maskBit | in.footprintBits << 8;
    const vk::Pipeline& pipeline = history ? historyPipeline_ : pipeline_;
    const auto& data = graph.addPass<Data>(
        frame.passName(in.name),
        [&](graph::PassBuilder& b, Data& d) {
            b.stage(stageId(FrameStage::March));
            d.cells = b.read(in.cells, graph::Access::FragmentSampled);
            if (history) {
                d.previous = b.read(in.previousCells, graph::Access::FragmentSampled);
                d.motion = b.read(in.motionMask, graph::Access::FragmentSampled);
            }
            graph::ImageHandle stencil =
                load ? in.stencil : b.createImage("refine_mask", {stencilFormat_, frame.width, frame.height});
            d.stencil =
                b.write(stencil, load ? graph::Access::DepthStencilReadWrite : graph::Access::DepthStencilWrite);
        },
        [frame, push, load, history, &pipeline, clear = in.clear, format = stencilFormat_](graph::PassContext& pc,
                                                                                           const Data& d) {
            const auto& fn = frame.ctx->fn();
            VkCommandBuffer cmd = pc.cmd();
            VkRenderingAttachmentInfo att[2];
            beginMaskMarking(frame, cmd, pc.image(d.stencil).view, format, load, load, att);
            if (clear) fn.vkCmdSetStencilReference(cmd, VK_STENCIL_FACE_FRONT_AND_BACK, 0);
            fn.vkCmdBindPipeline(cmd, VK_PIPELINE_BIND_POINT_GRAPHICS, pipeline.handle());
            VkSampler nearest = frame.samplers->nearestClamp.handle();
            vk::DescriptorWriter w;
            w.sampled(gpu::kBindingRefineCells, pc.image(d.cells).view, nearest);
            if (history) {
                const graph::PhysicalImage& motion = pc.image(d.motion);
                w.sampled(gpu::kBindingPreviousRefineCells, pc.image(d.previous).view, nearest)
                    .sampled(gpu::kBindingMotionMask, aspectView(motion, VK_IMAGE_ASPECT_STENCIL_BIT), nearest);
            }
            w.push(*frame.ctx, cmd, pipeline);
            fn.vkCmdPushConstants(cmd, pipeline.layout(), VK_SHADER_STAGE_FRAGMENT_BIT, 0, sizeof(push), &push);
            fn.vkCmdDraw(cmd, 3, 1, 0, 0);
            fn.vkCmdEndRendering(cmd);
        });
    return data.stencil;
}

}  // namespace tavs::passes
