// tavs-view's surface shading: a forward pass over the scene (depth-tested against the host's pre-pass
// depth, no depth writes) that computes the surface term exactly as tavs's own surface pass does
// (shaders/surface.frag: one-sided Lambert, spot cone, 1/d^2, PCF shadow, ambient, extinction), against
// the viewer's own shadow map (host::ShadowMapper, the map it also hands tavs), into a linear RGBA32F
// radiance image that the compose pass finishes.
#pragma once
#include <vector>

#include <glm/glm.hpp>

#include "host_renderer.h"
#include "push_layout.h"

namespace view {

// What tavs's surface pass uses besides the light and medium (engine/src/frame/settings.h,
// SurfaceSettings, and tavs-render's defaults): the viewer shades with the same values.
constexpr float kAmbient = 0.02f;  // ambient radiance on surfaces
constexpr int kPcfRadius = 1;      // (2r+1)^2 bilinear shadow comparisons

struct ShadowMapView {
    VkImageView view = VK_NULL_HANDLE;  // depth, SHADER_READ_ONLY_OPTIMAL when the pass runs
    glm::mat4 viewProj{1.0f};           // world -> the map's clip space
    uint32_t size = 0;                  // texels per side
    bool reversedZ = false;
};

struct ForwardParams {
    glm::mat4 viewProj{1.0f};
    glm::vec3 cameraPos{0.0f};
    tavs::Light light;
    tavs::Medium medium;
    ShadowMapView shadow;
    // The scene's world bounds over its animation: tavs derives the light's radius (the 1/d^2 clamp)
    // and a directional light's entry plane from them.
    glm::vec3 boundsMin{0.0f}, boundsMax{0.0f};
};

class ForwardPass {
public:
    ForwardPass(const host::Device& device, uint32_t framesInFlight);
    ~ForwardPass();
    ForwardPass(const ForwardPass&) = delete;
    ForwardPass& operator=(const ForwardPass&) = delete;
    // radiance: RGBA32F (any prior contents discarded), cleared to 0 where nothing is drawn and left in
    // COLOR_ATTACHMENT_OPTIMAL; depth in DEPTH_ATTACHMENT_OPTIMAL.
    void record(VkCommandBuffer cmd, uint32_t slot, const host::Image& radiance, const host::Image& depth,
                const host::Scene& scene, const host::MeshSet& meshes, const std::vector<glm::mat4>& world,
                const ForwardParams& p) const;

private:
    const host::Device& device_;
    VkSampler shadowSampler_ = VK_NULL_HANDLE, shadowSamplerReversed_ = VK_NULL_HANDLE;
    PushLayout layout_;
    VkPipeline pipeline_ = VK_NULL_HANDLE;
    std::vector<host::Buffer> uniforms_;  // FrameUniforms per frame-in-flight slot
};

}  // namespace view
