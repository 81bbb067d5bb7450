// The graphics pipelines the hosts draw their meshes with: the depth pre-pass, the host's shadow map and
// tavs-view's forward pass. All read MeshSet's vertices (interleaved position + normal), draw triangle
// lists without culling (the room's walls are seen from inside; surfaces are two-sided) through dynamic
// rendering, with the viewport and scissor set per draw; MeshPipelineDesc holds what differs.
#pragma once
#include <span>

#include "host_vulkan.h"

namespace host {

constexpr VkFormat kDepthFormat = VK_FORMAT_D32_SFLOAT;  // every host depth image: camera and shadow map

struct MeshPipelineDesc {
    VkPipelineLayout layout = VK_NULL_HANDLE;
    std::span<const uint32_t> vertexShader;
    std::span<const uint32_t> fragmentShader;    // empty: depth only
    bool normals = false;                        // also feed the normal, at location 1
    VkFormat colorFormat = VK_FORMAT_UNDEFINED;  // UNDEFINED: no colour attachment
    bool depthWrite = true;
    VkCompareOp depthCompare = VK_COMPARE_OP_LESS;
    float biasConstant = 0.0f, biasSlope = 0.0f;  // depth bias, on when either is non-zero
};

VkShaderModule createShader(const Device& device, std::span<const uint32_t> code);
VkPipeline createMeshPipeline(const Device& device, const MeshPipelineDesc& desc);
// Sets the dynamic viewport and scissor to the whole width x height attachment.
void setViewport(VkCommandBuffer cmd, uint32_t width, uint32_t height);

}  // namespace host
