#include "passes/shadow_volume_pass.h"

#include <algorithm>
#include <vector>

#include "passes/caster_slab.h"
#include "shaders/embedded.h"
#include "vk/check.h"

namespace tavs::passes {
namespace {

void requireBlendable(const vk::Context& ctx, VkFormat f, const char* what) {
    VkFormatProperties fp{};
    ctx.fn().vkGetPhysicalDeviceFormatProperties(ctx.physicalDevice(), f, &fp);
    if (!(fp.optimalTilingFeatures & VK_FORMAT_FEATURE_COLOR_ATTACHMENT_BLEND_BIT))
        throwUnsupported(std::string("the device cannot blend ") + what + ", needed by the shadow-volume pass");
}

}  // namespace

ShadowVolumePass::ShadowVolumePass(const vk::Context& ctx, VkFormat stencilFormat) : stencilFormat_(stencilFormat) {
    requireBlendable(ctx, kVolumeBoundsFormat, "R32G32_SFLOAT");
    requireBlendable(ctx, kVolumeCountFormat, "R32_SFLOAT");
    vk::GraphicsPipelineDesc d;
    d.name = "shadow_volumes";
    d.vert = shaders::shadow_volume_vert();
    d.geom = shaders::shadow_volume_geom();
    d.frag = shaders::shadow_volume_frag();
    d.vertexInput.stride = frame::GpuScene::kVertexStride;
    d.vertexInput.attributes = {{0, 0, VK_FORMAT_R32G32B32_SFLOAT, 0}};
    d.topology = VK_PRIMITIVE_TOPOLOGY_TRIANGLE_LIST_WITH_ADJACENCY;
    d.cull = VK_CULL_MODE_NONE;
    d.depthClamp = true;  // no near/far clipping: a quad between the camera and the near plane still counts
    d.colorFormats = {kVolumeBoundsFormat, kVolumeCountFormat};
    VkPipelineColorBlendAttachmentState maxBlend{};
    maxBlend.blendEnable = VK_TRUE;
    maxBlend.srcColorBlendFactor = maxBlend.dstColorBlendFactor = VK_BLEND_FACTOR_ONE;
    maxBlend.colorBlendOp = VK_BLEND_OP_MAX;
    maxBlend.srcAlphaBlendFactor = maxBlend.dstAlphaBlendFactor = VK_BLEND_FACTOR_ONE;
    maxBlend.alphaBlendOp = VK_BLEND_OP_MAX;
    maxBlend.colorWriteMask = VK_COLOR_COMPONENT_R_BIT | VK_COLOR_COMPONENT_G_BIT;
    VkPipelineColorBlendAttachmentState addBlend = maxBlend;
    addBlend.colorBlendOp = VK_BLEND_OP_ADD;
    addBlend.alphaBlendOp = VK_BLEND_OP_ADD;
    addBlend.colorWriteMask = VK_COLOR_COMPONENT_R_BIT;
    d.blend = {maxBlend, addBlend};
    d.bindings = {{gpu::kBindingFrame, VK_DESCRIPTOR_TYPE_UNIFORM_BUFFER,
                   VK_SHADER_STAGE_VERTEX_BIT | VK_SHADER_STAGE_GEOMETRY_BIT | VK_SHADER_STAGE_FRAGMENT_BIT},
                  {gpu::kBindingSceneDepth, VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER, VK_SHADER_STAGE_FRAGMENT_BIT}};
    d.pushConstantSize = sizeof(gpu::DrawPush);
    d.pushConstantStages = VK_SHADER_STAGE_VERTEX_BIT | VK_SHADER_STAGE_GEOMETRY_BIT;
    pipeline_ = vk::Pipeline(ctx, d);
    // The slabs that widen the bounds: same attachments and blending (they add 0 to the count).
    vk::GraphicsPipelineDesc slab = d;
    slab.name = "shadow_volume_slabs";
    slab.bindings.push_back(
        {gpu::kBindingShadowMap, VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER, VK_SHADER_STAGE_GEOMETRY_BIT});
    slab.bindings.push_back(
        {gpu::kBindingPyramid, VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER, VK_SHADER_STAGE_GEOMETRY_BIT});
    slab.geom = shaders::shadow_volume_slab_geom();
    slab.frag = shaders::shadow_volume_slab_frag();
    slabPipeline_ = vk::Pipeline(ctx, slab);
    slab.name = "shadow_volume_slab_pieces";
    slab.geom = shaders::shadow_volume_slab_pieces_geom();
    slabPiecesPipeline_ = vk::Pipeline(ctx, slab);
    slab.geom = shaders::shadow_volume_slab_geom();
    // Masked variant: stencil EQUAL 1, no writes; the shader declares early_fragment_tests, so the
    // fragments of unmasked pixels never run it.
    d.name = "shadow_volumes_masked";
    d.stencilTest = true;
    d.stencilFront = d.stencilBack = stencilLightTest();  // this light's bit of the mask
    d.dynamicStencilMasks = true;
    d.stencilFormat = stencilFormat;
    if (graph::aspectOf(stencilFormat) & VK_IMAGE_ASPECT_DEPTH_BIT) d.depthFormat = stencilFormat;
    maskedPipeline_ = vk::Pipeline(ctx, d);
    d.name = "shadow_volume_slabs_masked";
    d.geom = slab.geom;
    d.frag = slab.frag;
    d.bindings = slab.bindings;
    maskedSlabPipeline_ = vk::Pipeline(ctx, d);
    d.name = "shadow_volume_slab_pieces_masked";
    d.geom = shaders::shadow_volume_slab_pieces_geom();
    maskedSlabPiecesPipeline_ = vk::Pipeline(ctx, d);
}

ShadowVolumeOutputs ShadowVolumePass::add(graph::FrameGraph& graph, const PassFrame& frame, graph::ImageHandle distance,
                                          const std::vector<uint32_t>& casters, graph::ImageHandle shadowMap,
                                          graph::ImageHandle pyramid, graph::ImageHandle mask) const {
    struct Data {
        ShadowVolumeOutputs out;
        graph::ImageHandle distance, shadowMap, pyramid, mask;
    };
    const bool masked = mask.valid();
    const auto& data = graph.addPass<Data>(
        frame.passName("shadow_volumes"),
        [&](graph::PassBuilder& b, Data& d) {
            b.stage(stageId(FrameStage::Volumes));
            d.out.bounds = b.write(
                b.createImage(frame.passName("volume_bounds"), {kVolumeBoundsFormat, frame.width, frame.height}),
                graph::Access::ColorWrite);
            d.out.count =
                b.write(b.createImage(frame.passName("volume_count"), {kVolumeCountFormat, frame.width, frame.height}),
                        graph::Access::ColorWrite);
            d.distance = b.read(distance, graph::Access::FragmentSampled);
            d.shadowMap = b.read(shadowMap, graph::Access::GeometryShaderSampled);
            d.pyramid = b.read(pyramid, graph::Access::GeometryShaderSampled);
            if (masked) d.mask = b.read(mask, graph::Access::DepthStencilRead);
        },
        [this, frame, casters, masked](graph::PassContext& pc, const Data& d) {
            const auto& fn = frame.ctx->fn();
            VkCommandBuffer cmd = pc.cmd();
            VkRenderingAttachmentInfo colors[2] = {
                clearedColorAttachment(pc.image(d.out.bounds).view, {{-3.0e38f, -3.0e38f, 0.0f, 0.0f}}),
                clearedColorAttachment(pc.image(d.out.count).view, {{0.0f, 0.0f, 0.0f, 0.0f}})};
            VkRenderingInfo ri{VK_STRUCTURE_TYPE_RENDERING_INFO};
            ri.renderArea = {{0, 0}, {frame.width, frame.height}};
            ri.layerCount = 1;
            ri.colorAttachmentCount = 2;
            ri.pColorAttachments = colors;
            VkRenderingAttachmentInfo stencil{};
            if (masked) attachMaskStencil(ri, stencil, pc.image(d.mask).view, stencilFormat_);
            fn.vkCmdBeginRendering(cmd, &ri);
            setViewport(*frame.ctx, cmd, frame.width, frame.height);
            // First the volumes (bounds and count), then every caster's slabs (bounds only): those with long
            // edges through the pipeline that cuts them into pieces.
            // Per caster, once: where its slabs start and whether its edges are long in the map.
            const frame::LightState& light = *frame.light;
            std::vector<float> starts(casters.size());
            std::vector<bool> longEdges(casters.size());
            for (size_t i = 0; i < casters.size(); ++i) {
                const auto& item = frame.scene->items()[casters[i]];
                const auto& mesh = frame.scene->meshes()[item.mesh];
                const glm::mat4& m = (*frame.world)[item.node];
                starts[i] = slabStart(light, m, mesh.boundsMin, mesh.boundsMax);
                const float scale = std::max(
                    {glm::length(glm::vec3(m[0])), glm::length(glm::vec3(m[1])), glm::length(glm::vec3(m[2]))});
                const float texel = light.type == scene::LightType::Directional
                                        ? light.shadowTexel
                                        : light.shadowTexel * std::max(starts[i], 0.5f * light.znear);
                // A point light's slabs are one piece each: its faces have no one depth plane.
                longEdges[i] =
                    light.type != scene::LightType::Point && mesh.longestEdge * scale > kSlabPieceTexels * texel;
            }
            const vk::Pipeline* volumes = masked ? &maskedPipeline_ : &pipeline_;
            const vk::Pipeline* shortSlabs = masked ? &maskedSlabPipeline_ : &slabPipeline_;
            const vk::Pipeline* longSlabs = masked ? &maskedSlabPiecesPipeline_ : &slabPiecesPipeline_;
            for (const vk::Pipeline* pipeline : {volumes, shortSlabs, longSlabs}) {
                fn.vkCmdBindPipeline(cmd, VK_PIPELINE_BIND_POINT_GRAPHICS, pipeline->handle());
                if (masked) setStencilLightTest(frame, cmd);
                vk::DescriptorWriter writer;
                writer.uniform(gpu::kBindingFrame, frame.uniforms, frame.uniformOffset, sizeof(gpu::FrameUniforms))
                    .sampled(gpu::kBindingSceneDepth, pc.image(d.distance).view, frame.samplers->nearestClamp.handle());
                if (pipeline != volumes)
                    writer.sampled(gpu::kBindingShadowMap, pc.image(d.shadowMap).view, frame.shadowSampler())
                        .sampled(gpu::kBindingPyramid, pc.image(d.pyramid).view, frame.samplers->nearestClamp.handle());
                writer.push(*frame.ctx, cmd, *pipeline);
                for (size_t i = 0; i < casters.size(); ++i) {
                    if (pipeline != volumes && longEdges[i] != (pipeline == longSlabs)) continue;
                    const auto& item = frame.scene->items()[casters[i]];
                    const auto& mesh = frame.scene->meshes()[item.mesh];
                    gpu::DrawPush push{};
                    push.model = (*frame.world)[item.node];
                    push.baseColor = mesh.baseColor;
                    push.flags = glm::uvec4(mesh.closed ? 1u : 0u, floatBits(starts[i]), 0u, 0u);
                    drawMesh(*frame.ctx, cmd, *pipeline, mesh, push, MeshTopology::Adjacency);
                }
            }
            fn.vkCmdEndRendering(cmd);
        });
    return data.out;
}

}  // namespace tavs::passes
