// The example host's own shadow map for the scene's light, handed to tavs as FrameInputs::shadowMap:
// what an engine that already shadows its surfaces does instead of letting tavs render a second map.
// Spot: a perspective projection from the light wide enough for its cone; directional: an orthographic
// box around the scene. Near/far and the box come from the scene's bounds over the whole animation, so
// the projection only changes when the light moves (a changing projection resets tavs's history).
#pragma once
#include <memory>
#include <vector>

#include <glm/glm.hpp>

#include "host_scene.h"
#include "host_vulkan.h"
#include "tavs/tavs.h"

namespace host {

class DepthPrepass;
class MeshSet;

class ShadowMapper {
public:
    ShadowMapper(const Device& device, const Scene& scene, uint32_t size, bool reversedZ);
    ~ShadowMapper();
    ShadowMapper(const ShadowMapper&) = delete;
    ShadowMapper& operator=(const ShadowMapper&) = delete;

    glm::mat4 lightViewProj(const tavs::Light& light) const;
    // Renders the map for `light` at transforms `world` and describes it for tavs (restoreLayout = true).
    tavs::ShadowMapInput record(VkCommandBuffer cmd, const MeshSet& meshes, const std::vector<glm::mat4>& world,
                                const tavs::Light& light);
    // Where tavs left it (FrameOutputs::shadowMapLayout): the next record() transitions from there.
    void setLayout(VkImageLayout layout) { layout_ = layout; }
    VkImageLayout layout() const { return layout_; }
    const Image& image() const { return image_; }
    bool reversedZ() const { return reversedZ_; }
    uint32_t size() const { return size_; }
    // The world bounds of every draw over the whole animation (object-space boxes at 64 times), before
    // the padding the projection adds: what a host derives light-dependent terms of its shading from.
    glm::vec3 sceneBoundsMin() const { return sceneMin_; }
    glm::vec3 sceneBoundsMax() const { return sceneMax_; }

private:
    const Device& device_;
    const Scene& scene_;
    uint32_t size_;
    bool reversedZ_;
    glm::vec3 boundsMin_{0.0f}, boundsMax_{0.0f};  // padded
    glm::vec3 sceneMin_{0.0f}, sceneMax_{0.0f};
    std::unique_ptr<DepthPrepass> pass_;
    Image image_;
    VkImageLayout layout_ = VK_IMAGE_LAYOUT_UNDEFINED;
};

}  // namespace host
