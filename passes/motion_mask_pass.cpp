#include "passes/motion_mask_pass.h"

#include <algorithm>
#include <cmath>
#include <cstring>

#include "shaders/embedded.h"

namespace tavs::passes {
namespace {

// Where this object's slabs may start (see motion_mask.geom): no texel the object covers stores a depth
// nearer the light than this. Spot: light-space depth z >= r cos(fov/2) for every point in the frustum,
// and the object's radial distance is at least that of its bounding sphere's nearest point. Point: a
// cube face's depth is the major-axis coordinate, z >= r / sqrt(3) (the face's corner ray). Directional:
// the nearest box corner's distance past the light's plane.
float slabStart(const frame::LightState& light, const glm::mat4& model, glm::vec3 bmin, glm::vec3 bmax) {
    if (light.type == scene::LightType::Directional) {
        float d = std::numeric_limits<float>::max();
        for (int c = 0; c < 8; ++c) {
            glm::vec3 p((c & 1) ? bmax.x : bmin.x, (c & 2) ? bmax.y : bmin.y, (c & 4) ? bmax.z : bmin.z);
            d = std::min(d, glm::dot(glm::vec3(model * glm::vec4(p, 1.0f)) - light.planePoint, light.direction));
        }
        return d;
    }
    glm::vec3 c = glm::vec3(model * glm::vec4(0.5f * (bmin + bmax), 1.0f));
    float radius = 0.0f;
    for (int k = 0; k < 8; ++k) {
        glm::vec3 p((k & 1) ? bmax.x : bmin.x, (k & 2) ? bmax.y : bmin.y, (k & 4) ? bmax.z : bmin.z);
        radius = std::max(radius, glm::length(glm::vec3(model * glm::vec4(p, 1.0f)) - c));
    }
    float nearest = std::max(glm::length(c - light.position) - radius, 0.0f);
    const float cosWidest = light.type == scene::LightType::Point ? 0.57735027f : std::cos(0.5f * light.fov);
    return std::max(nearest * cosWidest, 0.5f * light.znear);
}

uint32_t floatBits(float f) {
    uint32_t u;
    std::memcpy(&u, &f, sizeof u);
    return u;
}

}  // namespace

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
}

graph::ImageHandle MotionMaskPass::add(graph::FrameGraph& graph, const PassFrame& frame, graph::ImageHandle stencil,
                                       const std::vector<uint32_t>& movers,
                                       std::vector<const std::vector<glm::mat4>*> poses, bool keepDepth,
                                       bool accumulate) const {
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
        [this, frame, movers, poses, keepDepth, accumulate](graph::PassContext& pc, const Data& d) {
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
            for (const auto* pose : poses) {
                for (uint32_t index : movers) {
                    const auto& item = frame.scene->items()[index];
                    const auto& full = frame.scene->meshes()[item.mesh];
                    const auto& mesh = full.maskProxy ? *full.maskProxy : full;
                    gpu::DrawPush push{};
                    push.model = (*pose)[item.node];
                    push.baseColor = mesh.baseColor;
                    push.flags = glm::uvec4(
                        mesh.closed ? 1u : 0u,
                        floatBits(slabStart(*frame.light, push.model, mesh.boundsMin, mesh.boundsMax)), 0u, 0u);
                    drawMesh(*frame.ctx, cmd, pipeline_, mesh, push, MeshTopology::Adjacency);
                }
            }
            fn.vkCmdEndRendering(cmd);
        });
    return data.stencil;
}

}  // namespace tavs::passes
