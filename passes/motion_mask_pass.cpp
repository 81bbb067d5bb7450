#include "passes/motion_mask_pass.h"

#include <algorithm>
#include <optional>
#include <vector>

#include "passes/caster_slab.h"
#include "passes/outline_footprint.h"
#include "shaders/embedded.h"

namespace tavs::passes {

MotionMaskPass::MotionMaskPass(const vk::Context& ctx, VkFormat stencilFormat) : stencilFormat_(stencilFormat) {
    vk::GraphicsPipelineDesc d;
    d.name = "motion_mask";
    d.vert = shaders::motion_mask_vert();
    d.geom = shaders::motion_mask_geom();
    d.vertexInput.stride = frame::GpuScene::kVertexStride;
    d.vertexInput.attributes = {{0, 0, VK_FORMAT_R32G32B32_SFLOAT, 0}};
    d.topology = VK_PRIMITIVE_TOPOLOGY_TRIANGLE_LIST_WITH_ADJACENCY;
    d.cull = VK_CULL_MODE_NONE;
    d.depthClamp = true;
    d.stencilTest = true;
    d.stencilFront = d.stencilBack = stencilMarkLight();
    d.dynamicStencilMasks = true;
    if (graph::aspectOf(stencilFormat) & VK_IMAGE_ASPECT_DEPTH_BIT) d.depthFormat = stencilFormat;
    d.stencilFormat = stencilFormat;
    d.bindings = {{gpu::kBindingFrame, VK_DESCRIPTOR_TYPE_UNIFORM_BUFFER,
                   VK_SHADER_STAGE_VERTEX_BIT | VK_SHADER_STAGE_GEOMETRY_BIT}};
    d.pushConstantSize = sizeof(gpu::DrawPush);
    d.pushConstantStages = VK_SHADER_STAGE_VERTEX_BIT | VK_SHADER_STAGE_GEOMETRY_BIT;
    pipeline_ = vk::Pipeline(ctx, d);
    // The footprint alone: the mover's own triangles (not its mask proxy) through the same vertex shader,
    // so exactly the surface pass's coverage of it, whatever a proxy's margin; no slabs.
    vk::GraphicsPipelineDesc f = d;
    f.name = "motion_mask_footprint";
    f.geom = {};
    f.topology = VK_PRIMITIVE_TOPOLOGY_TRIANGLE_LIST;
    f.bindings = {{gpu::kBindingFrame, VK_DESCRIPTOR_TYPE_UNIFORM_BUFFER, VK_SHADER_STAGE_VERTEX_BIT}};
    f.pushConstantStages = VK_SHADER_STAGE_VERTEX_BIT;
    footprintPipeline_ = vk::Pipeline(ctx, f);
    vk::GraphicsPipelineDesc r = f;
    r.name = "motion_mask_rows";
    r.vert = shaders::motion_mask_rows_vert();
    r.vertexInput = {};
    r.pushConstantSize = sizeof(gpu::MaskRowsPush);
    rowsPipeline_ = vk::Pipeline(ctx, r);
    vk::GraphicsPipelineDesc q = r;
    q.name = "motion_mask_quad";
    q.vert = shaders::motion_mask_quad_vert();
    q.pushConstantSize = sizeof(gpu::MaskQuadPush);
    quadPipeline_ = vk::Pipeline(ctx, q);
}

namespace {

// One quad through shaders/motion_mask_quad.vert: triangles (a, b, c) and (b, d, c).
void drawQuad(const vk::Context& ctx, VkCommandBuffer cmd, const vk::Pipeline& pipeline, glm::vec4 a, glm::vec4 b,
              glm::vec4 c, glm::vec4 d) {
    gpu::MaskQuadPush push{{a, b, c, d}};
    ctx.fn().vkCmdPushConstants(cmd, pipeline.layout(), VK_SHADER_STAGE_VERTEX_BIT, 0, sizeof(push), &push);
    ctx.fn().vkCmdDraw(cmd, 6, 1, 0, 0);
}

// A convex polygon as the fan from its first corner, two triangles a quad: (c_i, c_i+1, c_0) and
// (c_i+1, c_i+2, c_0), the last quad of an even count degenerate.
void drawConvexFan(const vk::Context& ctx, VkCommandBuffer cmd, const vk::Pipeline& pipeline,
                   const std::vector<glm::vec4>& c) {
    for (size_t i = 1; i + 1 < c.size(); i += 2)
        drawQuad(ctx, cmd, pipeline, c[i], c[i + 1], c[0], i + 2 < c.size() ? c[i + 2] : c[i + 1]);
}

// The pyramid's faces as quads: each side (two near corners, their two directions to infinity), then the
// near cap as a fan.
void drawPyramid(const vk::Context& ctx, VkCommandBuffer cmd, const vk::Pipeline& pipeline, const MaskPyramid& p) {
    const size_t n = p.nearCorners.size();
    for (size_t i = 0; i < n; ++i) {
        const size_t j = (i + 1) % n;
        drawQuad(ctx, cmd, pipeline, p.nearCorners[i], p.nearCorners[j], p.farCorners[i], p.farCorners[j]);
    }
    drawConvexFan(ctx, cmd, pipeline, p.nearCorners);
}

}  // namespace

graph::ImageHandle MotionMaskPass::add(graph::FrameGraph& graph, const PassFrame& frame, graph::ImageHandle stencil,
                                       const std::vector<uint32_t>& movers,
                                       std::vector<const std::vector<glm::mat4>*> poses, bool keepDepth,
                                       bool accumulate, const std::vector<bool>& footprintOnly,
                                       const MaskDeltaMarks& delta,
                                       const std::vector<std::optional<MaskPyramid>>& pyramids) const {
    struct Data {
        graph::ImageHandle stencil;
    };
    const auto& data = graph.addPass<Data>(
        frame.passName("motion_mask"),
        [&](graph::PassBuilder& b, Data& d) {
            b.stage(stageId(FrameStage::Mask));
            d.stencil = b.write(stencil, keepDepth || accumulate ? graph::Access::DepthStencilReadWrite
                                                                 : graph::Access::DepthStencilWrite);
        },
        [this, frame, movers, poses, keepDepth, accumulate, footprintOnly, delta, pyramids](graph::PassContext& pc,
                                                                                            const Data& d) {
            const auto& fn = frame.ctx->fn();
            VkCommandBuffer cmd = pc.cmd();
            VkRenderingAttachmentInfo att[2];
            // The camera's depth is kept for the masked surface pass; another light's mask is added to.
            beginMaskMarking(frame, cmd, pc.image(d.stencil).view, stencilFormat_, accumulate, keepDepth || accumulate,
                             att);
            fn.vkCmdBindPipeline(cmd, VK_PIPELINE_BIND_POINT_GRAPHICS, pipeline_.handle());
            vk::DescriptorWriter()
                .uniform(gpu::kBindingFrame, frame.uniforms, frame.uniformOffset, sizeof(gpu::FrameUniforms))
                .push(*frame.ctx, cmd, pipeline_);
            auto pyramidOf = [&](size_t pose, size_t m) -> const MaskPyramid* {
                const size_t k = pose * movers.size() + m;
                return k < pyramids.size() && pyramids[k] ? &*pyramids[k] : nullptr;
            };
            for (size_t pose = 0; pose < poses.size(); ++pose) {
                for (size_t m = 0; m < movers.size(); ++m) {
                    const auto& item = frame.scene->items()[movers[m]];
                    // Casts nothing this light's values see: its footprint alone (drawn below).
                    if (!footprintOnly.empty() && footprintOnly[m]) continue;
                    if (pyramidOf(pose, m)) continue;  // drawn below
                    const auto& full = frame.scene->meshes()[item.mesh];
                    const auto& mesh = full.maskProxy ? *full.maskProxy : full;
                    gpu::DrawPush push{};
                    push.model = (*poses[pose])[item.node];
                    push.baseColor = mesh.baseColor;
                    push.flags = glm::uvec4(
                        mesh.closed ? 1u : 0u,
                        floatBits(slabStart(*frame.light, push.model, mesh.boundsMin, mesh.boundsMax)), 0u, 0u);
                    drawMesh(*frame.ctx, cmd, pipeline_, mesh, push, MeshTopology::Adjacency);
                }
            }
            if (!pyramids.empty()) {
                fn.vkCmdBindPipeline(cmd, VK_PIPELINE_BIND_POINT_GRAPHICS, quadPipeline_.handle());
                vk::DescriptorWriter()
                    .uniform(gpu::kBindingFrame, frame.uniforms, frame.uniformOffset, sizeof(gpu::FrameUniforms))
                    .push(*frame.ctx, cmd, quadPipeline_);
                for (size_t pose = 0; pose < poses.size(); ++pose)
                    for (size_t m = 0; m < movers.size(); ++m)
                        if (const MaskPyramid* p = pyramidOf(pose, m);
                            p && (footprintOnly.empty() || !footprintOnly[m]))
                            drawPyramid(*frame.ctx, cmd, quadPipeline_, *p);
            }
            // The footprints: every pixel whose visible surface may change. Drawn from the movers' own
            // triangles through the surface pass's vertex expression, so they are the surface pass's coverage
            // bit for bit; a proxy's footprint contains the mover's only up to vertex snapping (1/256 pixel on
            // lavapipe), which its 1e-5 margin does not always exceed.
            // A high-polygon mover's footprint is its outline's polygon, grown to hold it
            // (passes/outline_footprint.h): drawing its own triangles twice would cost more than the rest of
            // the mask. Decided once per mover and pose, from the same inputs as the temporal frame's
            // rectangle that holds it.
            struct Footprint {
                const frame::GpuMesh* mesh;
                glm::mat4 model;
                std::optional<OutlineFootprint> polygon;
            };
            std::vector<Footprint> footprints;
            const glm::mat4 cameraClip = frame.camera ? frame.camera->proj * frame.camera->view : glm::mat4(0.0f);
            for (const auto* pose : poses)
                for (uint32_t m : movers) {
                    const auto& item = frame.scene->items()[m];
                    Footprint f{&frame.scene->meshes()[item.mesh], (*pose)[item.node], std::nullopt};
                    if (frame.camera)
                        f.polygon = outlineFootprint(cameraClip, *f.mesh, f.model, frame.width, frame.height);
                    footprints.push_back(f);
                }
            const uint32_t footprintBits =
                frame.maskBit | (delta.footprints ? kFootprintBit : 0u) | (delta.surface ? kSurfaceBit : 0u);
            // The world point whose projection is NDC point p (on depth 0.5): the quad shader projects it back.
            const glm::mat4 clipToWorld = glm::inverse(cameraClip);
            auto unprojected = [&](glm::vec2 p) { return clipToWorld * glm::vec4(p, 0.5f, 1.0f); };
            for (const bool polygons : {false, true}) {
                const vk::Pipeline& pipeline = polygons ? quadPipeline_ : footprintPipeline_;
                fn.vkCmdBindPipeline(cmd, VK_PIPELINE_BIND_POINT_GRAPHICS, pipeline.handle());
                fn.vkCmdSetStencilWriteMask(cmd, VK_STENCIL_FACE_FRONT_AND_BACK, footprintBits);
                vk::DescriptorWriter()
                    .uniform(gpu::kBindingFrame, frame.uniforms, frame.uniformOffset, sizeof(gpu::FrameUniforms))
                    .push(*frame.ctx, cmd, pipeline);
                for (const Footprint& f : footprints) {
                    if (f.polygon.has_value() != polygons) continue;
                    if (!polygons) {
                        gpu::DrawPush push{};
                        push.model = f.model;
                        drawMesh(*frame.ctx, cmd, pipeline, *f.mesh, push, MeshTopology::Triangles);
                        continue;
                    }
                    std::vector<glm::vec4> corners;
                    for (const glm::vec2& c : f.polygon->polygon) corners.push_back(unprojected(c));
                    drawConvexFan(*frame.ctx, cmd, pipeline, corners);
                }
            }
            if (delta.rows && delta.rowsCount > 0 && delta.rowsFirst < frame.height) {
                fn.vkCmdBindPipeline(cmd, VK_PIPELINE_BIND_POINT_GRAPHICS, rowsPipeline_.handle());
                fn.vkCmdSetStencilWriteMask(cmd, VK_STENCIL_FACE_FRONT_AND_BACK, frame.maskBit | kFootprintBit);
                vk::DescriptorWriter()
                    .uniform(gpu::kBindingFrame, frame.uniforms, frame.uniformOffset, sizeof(gpu::FrameUniforms))
                    .push(*frame.ctx, cmd, rowsPipeline_);
                gpu::MaskRowsPush push{delta.rowsFirst, std::min(delta.rowsCount, frame.height - delta.rowsFirst), 0u,
                                       0u};
                fn.vkCmdPushConstants(cmd, rowsPipeline_.layout(), VK_SHADER_STAGE_VERTEX_BIT, 0, sizeof(push), &push);
                fn.vkCmdDraw(cmd, 6, 1, 0, 0);
            }
            fn.vkCmdEndRendering(cmd);
        });
    return data.stencil;
}

}  // namespace tavs::passes
