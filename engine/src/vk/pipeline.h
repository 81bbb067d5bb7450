// Pipelines for dynamic rendering (no VkRenderPass objects) with one push-descriptor set and push
// constants. A GraphicsPipelineDesc states every fixed-function choice explicitly.
#pragma once
#include <cstdint>
#include <span>
#include <string>
#include <vector>

#include <vulkan/vulkan.h>

namespace tavs::vk {

class Context;

struct DescriptorBinding {
    uint32_t binding;
    VkDescriptorType type;
    VkShaderStageFlags stages;
};

struct VertexInput {
    uint32_t stride = 0;  // 0 = no vertex buffer
    std::vector<VkVertexInputAttributeDescription> attributes;
};

struct GraphicsPipelineDesc {
    std::string name;
    std::span<const uint32_t> vert, geom, frag;  // geom/frag may be empty
    // Fragment-shader specialization constants: value i for constant_id i (32-bit each). A variant chosen
    // this way is compiled without the code its constants rule out.
    std::vector<uint32_t> fragConstants;
    VertexInput vertexInput;
    VkPrimitiveTopology topology = VK_PRIMITIVE_TOPOLOGY_TRIANGLE_LIST;
    VkCullModeFlags cull = VK_CULL_MODE_NONE;
    VkFrontFace frontFace = VK_FRONT_FACE_COUNTER_CLOCKWISE;
    bool dynamicCull = false;  // cull mode and front face set while recording (per draw)
    bool depthClamp = false;
    bool depthBias = false;  // dynamic depth bias
    bool depthTest = false, depthWrite = false;
    VkCompareOp depthCompare = VK_COMPARE_OP_LESS_OR_EQUAL;
    bool stencilTest = false;
    VkStencilOpState stencilFront{}, stencilBack{};
    bool dynamicStencilMasks = false;  // stencil compare mask, write mask and reference set while recording
    std::vector<VkFormat> colorFormats;
    std::vector<VkPipelineColorBlendAttachmentState> blend;  // per colour attachment; empty = no blending, write RGBA
    VkFormat depthFormat = VK_FORMAT_UNDEFINED;
    VkFormat stencilFormat = VK_FORMAT_UNDEFINED;
    std::vector<DescriptorBinding> bindings;  // one push-descriptor set (set 0)
    uint32_t pushConstantSize = 0;
    VkShaderStageFlags pushConstantStages = 0;
};

struct ComputePipelineDesc {
    std::string name;
    std::span<const uint32_t> comp;
    // Specialization constants: value i for constant_id i (32-bit each), as GraphicsPipelineDesc::fragConstants.
    std::vector<uint32_t> constants;
    std::vector<DescriptorBinding> bindings;
    uint32_t pushConstantSize = 0;
};

class Pipeline {
public:
    Pipeline() = default;
    Pipeline(const Context& ctx, const GraphicsPipelineDesc& desc);
    Pipeline(const Context& ctx, const ComputePipelineDesc& desc);
    ~Pipeline();
    Pipeline(Pipeline&& o) noexcept { *this = std::move(o); }
    Pipeline& operator=(Pipeline&& o) noexcept;
    Pipeline(const Pipeline&) = delete;
    Pipeline& operator=(const Pipeline&) = delete;

    VkPipeline handle() const { return pipeline_; }
    VkPipelineLayout layout() const { return layout_; }
    VkPipelineBindPoint bindPoint() const { return bindPoint_; }
    VkShaderStageFlags pushStages() const { return pushStages_; }
    bool dynamicCull() const { return dynamicCull_; }

private:
    void createLayout(const std::vector<DescriptorBinding>& bindings, uint32_t pushSize, VkShaderStageFlags pushStages);
    void destroy();
    const Context* ctx_ = nullptr;
    VkDescriptorSetLayout setLayout_ = VK_NULL_HANDLE;
    VkPipelineLayout layout_ = VK_NULL_HANDLE;
    VkPipeline pipeline_ = VK_NULL_HANDLE;
    VkPipelineBindPoint bindPoint_ = VK_PIPELINE_BIND_POINT_GRAPHICS;
    VkShaderStageFlags pushStages_ = 0;
    bool dynamicCull_ = false;
};

// Push-descriptor writes for one draw/dispatch.
class DescriptorWriter {
public:
    DescriptorWriter& sampled(uint32_t binding, VkImageView view, VkSampler sampler,
                              VkImageLayout layout = VK_IMAGE_LAYOUT_SHADER_READ_ONLY_OPTIMAL);
    DescriptorWriter& storageImage(uint32_t binding, VkImageView view);
    DescriptorWriter& uniform(uint32_t binding, VkBuffer buffer, VkDeviceSize offset, VkDeviceSize range);
    DescriptorWriter& storageBuffer(uint32_t binding, VkBuffer buffer, VkDeviceSize offset, VkDeviceSize range);
    void push(const Context& ctx, VkCommandBuffer cmd, const Pipeline& pipeline);

private:
    std::vector<VkDescriptorImageInfo> images_;
    std::vector<VkDescriptorBufferInfo> buffers_;
    struct Entry {
        uint32_t binding;
        VkDescriptorType type;
        size_t index;
    };
    std::vector<Entry> entries_;
};

// A sampler owned by the engine (RAII).
class Sampler {
public:
    Sampler() = default;
    // compare: a depth-comparison sampler, LESS_OR_EQUAL with a white border (depth 1: outside the map is
    // lit), or with reversedZ GREATER_OR_EQUAL with a black border (depth 0, the far plane of such maps).
    Sampler(const Context& ctx, VkFilter filter, VkSamplerAddressMode address, bool compare = false,
            bool reversedZ = false);
    Sampler(const Context& ctx, const VkSamplerCreateInfo& info);
    ~Sampler();
    Sampler(Sampler&& o) noexcept { *this = std::move(o); }
    Sampler& operator=(Sampler&& o) noexcept;
    Sampler(const Sampler&) = delete;
    Sampler& operator=(const Sampler&) = delete;
    VkSampler handle() const { return sampler_; }

private:
    const Context* ctx_ = nullptr;
    VkSampler sampler_ = VK_NULL_HANDLE;
};

}  // namespace tavs::vk
