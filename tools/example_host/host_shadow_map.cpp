#include "host_shadow_map.h"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <limits>

#include <glm/gtc/matrix_transform.hpp>
#include <glm/gtc/type_ptr.hpp>

#include "host_renderer.h"

namespace host {
namespace {

// The same biases tavs uses for its own map (Settings::shadowBiasConstant / Slope), away from the light.
constexpr float kBiasConstant = 1.25f, kBiasSlope = 4.0f;

glm::vec3 perpendicular(glm::vec3 d) { return std::abs(d.y) < 0.9f ? glm::vec3(0, 1, 0) : glm::vec3(1, 0, 0); }

}  // namespace

ShadowMapper::ShadowMapper(const Device& device, const Scene& scene, uint32_t size, bool reversedZ)
    : device_(device), scene_(scene), size_(size), reversedZ_(reversedZ) {
    // World bounds of every draw over the animation (64 samples), padded: near/far and the box are fixed.
    std::vector<glm::vec3> lo(scene.primitives.size(), glm::vec3(std::numeric_limits<float>::max())),
        hi(lo.size(), -lo[0]);
    for (size_t p = 0; p < scene.primitives.size(); ++p)
        for (size_t v = 0; v + 2 < scene.primitives[p].positions.size(); v += 3) {
            const glm::vec3 x = glm::make_vec3(&scene.primitives[p].positions[v]);
            lo[p] = glm::min(lo[p], x);
            hi[p] = glm::max(hi[p], x);
        }
    boundsMin_ = glm::vec3(std::numeric_limits<float>::max());
    boundsMax_ = -boundsMin_;
    const int samples = scene.duration > 0.0f ? 64 : 1;
    for (int s = 0; s < samples; ++s) {
        const auto world = scene.worldTransforms(samples > 1 ? scene.duration * double(s) / double(samples - 1) : 0.0);
        for (const Draw& d : scene.draws) {
            if (lo[d.primitive].x > hi[d.primitive].x) continue;
            for (int c = 0; c < 8; ++c) {
                const glm::vec3 x((c & 1) ? hi[d.primitive].x : lo[d.primitive].x,
                                  (c & 2) ? hi[d.primitive].y : lo[d.primitive].y,
                                  (c & 4) ? hi[d.primitive].z : lo[d.primitive].z);
                const glm::vec3 w = glm::vec3(world[d.node] * glm::vec4(x, 1.0f));
                boundsMin_ = glm::min(boundsMin_, w);
                boundsMax_ = glm::max(boundsMax_, w);
            }
        }
    }
    if (boundsMin_.x > boundsMax_.x) boundsMin_ = boundsMax_ = glm::vec3(0.0f);
    sceneMin_ = boundsMin_;
    sceneMax_ = boundsMax_;
    const glm::vec3 pad = 0.05f * (boundsMax_ - boundsMin_) + 1e-3f;
    boundsMin_ -= pad;
    boundsMax_ += pad;

    DepthPassOptions o;
    o.reversedZ = reversedZ;
    o.biasConstant = reversedZ ? -kBiasConstant : kBiasConstant;
    o.biasSlope = reversedZ ? -kBiasSlope : kBiasSlope;
    pass_ = std::make_unique<DepthPrepass>(device, o);
    image_ = device.createImage(kDepthFormat, size, size,
                                VK_IMAGE_USAGE_DEPTH_STENCIL_ATTACHMENT_BIT | VK_IMAGE_USAGE_SAMPLED_BIT,
                                VK_IMAGE_ASPECT_DEPTH_BIT);
}

ShadowMapper::~ShadowMapper() { device_.destroy(image_); }

glm::mat4 ShadowMapper::lightViewProj(const tavs::Light& light) const {
    const glm::vec3 dir = glm::normalize(glm::make_vec3(light.direction));
    const glm::vec3 centre = 0.5f * (boundsMin_ + boundsMax_);
    const float radius = std::max(0.5f * glm::length(boundsMax_ - boundsMin_), 1e-4f);
    if (light.type == tavs::LightType::Spot) {
        const glm::vec3 pos = glm::make_vec3(light.position);
        float farthest = 1e-3f;
        for (int c = 0; c < 8; ++c) {
            const glm::vec3 x((c & 1) ? boundsMax_.x : boundsMin_.x, (c & 2) ? boundsMax_.y : boundsMin_.y,
                              (c & 4) ? boundsMax_.z : boundsMin_.z);
            farthest = std::max(farthest, glm::length(x - pos));
        }
        const float zfar = farthest, znear = 2e-3f * farthest;
        const float fov = std::min(2.0f * light.outerConeAngle + 0.05f, glm::radians(170.0f));
        const glm::mat4 view = glm::lookAtRH(pos, pos + dir, perpendicular(dir));
        // Reversed-Z: near and far swapped, depth 1 at the near plane and 0 at the far one.
        const glm::mat4 proj =
            reversedZ_ ? glm::perspectiveRH_ZO(fov, 1.0f, zfar, znear) : glm::perspectiveRH_ZO(fov, 1.0f, znear, zfar);
        return proj * view;
    }
    const glm::vec3 eye = centre - dir * (2.0f * radius);
    const glm::mat4 view = glm::lookAtRH(eye, centre, perpendicular(dir));
    const float n = 0.5f * radius, f = 3.5f * radius;
    const glm::mat4 proj = reversedZ_ ? glm::orthoRH_ZO(-radius, radius, -radius, radius, f, n)
                                      : glm::orthoRH_ZO(-radius, radius, -radius, radius, n, f);
    return proj * view;
}

tavs::ShadowMapInput ShadowMapper::record(VkCommandBuffer cmd, const MeshSet& meshes,
                                          const std::vector<glm::mat4>& world, const tavs::Light& light) {
    // From where the last frame left it (tavs's scatter pass sampled it, the pass before wrote it).
    imageBarrier(cmd, image_.image, VK_IMAGE_ASPECT_DEPTH_BIT, layout_, VK_IMAGE_LAYOUT_DEPTH_ATTACHMENT_OPTIMAL,
                 VK_PIPELINE_STAGE_2_EARLY_FRAGMENT_TESTS_BIT | VK_PIPELINE_STAGE_2_LATE_FRAGMENT_TESTS_BIT |
                     VK_PIPELINE_STAGE_2_FRAGMENT_SHADER_BIT,
                 VK_ACCESS_2_DEPTH_STENCIL_ATTACHMENT_WRITE_BIT,
                 VK_PIPELINE_STAGE_2_EARLY_FRAGMENT_TESTS_BIT | VK_PIPELINE_STAGE_2_LATE_FRAGMENT_TESTS_BIT,
                 VK_ACCESS_2_DEPTH_STENCIL_ATTACHMENT_READ_BIT | VK_ACCESS_2_DEPTH_STENCIL_ATTACHMENT_WRITE_BIT);
    layout_ = VK_IMAGE_LAYOUT_DEPTH_ATTACHMENT_OPTIMAL;
    const glm::mat4 viewProj = lightViewProj(light);
    pass_->record(cmd, image_, scene_, meshes, world, viewProj);
    tavs::ShadowMapInput in;
    in.image = image_.image;
    in.view = image_.view;
    in.format = kDepthFormat;
    in.width = in.height = size_;
    in.layout = layout_;
    in.stages = VK_PIPELINE_STAGE_2_EARLY_FRAGMENT_TESTS_BIT | VK_PIPELINE_STAGE_2_LATE_FRAGMENT_TESTS_BIT;
    in.access = VK_ACCESS_2_DEPTH_STENCIL_ATTACHMENT_READ_BIT | VK_ACCESS_2_DEPTH_STENCIL_ATTACHMENT_WRITE_BIT;
    std::memcpy(in.lightViewProj, glm::value_ptr(viewProj), sizeof in.lightViewProj);
    in.reversedZ = reversedZ_;
    in.restoreLayout = true;
    return in;
}

}  // namespace host
