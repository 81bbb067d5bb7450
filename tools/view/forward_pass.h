// tavs-view's own lighting: a forward Lambert pass over the scene (depth-tested against the host's
// pre-pass depth, no depth writes) that adds tavs's scatter image per pixel and tonemaps into an RGBA8
// colour image, which the viewer blits to the swapchain (and reads back for --screenshot).
#pragma once
#include <vector>

#include <glm/glm.hpp>

#include "host_renderer.h"

namespace view {

struct ForwardParams {
    glm::mat4 viewProj{1.0f};
    glm::vec3 cameraPos{0.0f};
    tavs::Light light;
    tavs::Medium medium;
    float exposure = 1.0f;
    bool scatterOnly = false;
    bool showMask = false;  // tint the pixels tavs marched this frame (needs the mask view)
};

class ForwardPass {
public:
    ForwardPass(const host::Device& device, uint32_t framesInFlight);
    ~ForwardPass();
    ForwardPass(const ForwardPass&) = delete;
    ForwardPass& operator=(const ForwardPass&) = delete;
    // color: RGBA8 (any prior contents discarded), left in TRANSFER_SRC_OPTIMAL; depth in DEPTH_ATTACHMENT_OPTIMAL.
    // mask: tavs's mask view (FrameOutputs::maskView) or null.
    void record(VkCommandBuffer cmd, uint32_t slot, const host::Image& color, const host::Image& depth,
                VkImageView scatter, VkImageView mask, const host::Scene& scene, const host::MeshSet& meshes,
                const std::vector<glm::mat4>& world, const ForwardParams& p) const;

private:
    const host::Device& device_;
    VkSampler sampler_ = VK_NULL_HANDLE;
    VkDescriptorSetLayout setLayout_ = VK_NULL_HANDLE;
    VkPipelineLayout layout_ = VK_NULL_HANDLE;
    VkPipeline pipeline_ = VK_NULL_HANDLE;
    PFN_vkCmdPushDescriptorSetKHR pushDescriptors_ = nullptr;
    std::vector<host::Buffer> uniforms_;  // FrameUniforms per frame-in-flight slot
};

}  // namespace view
