#include "vk/pipeline.h"

#include "vk/check.h"
#include "vk/context.h"

namespace tavs::vk {
namespace {

VkShaderModule createModule(const Context& ctx, std::span<const uint32_t> code, const std::string& name) {
    VkShaderModuleCreateInfo ci{VK_STRUCTURE_TYPE_SHADER_MODULE_CREATE_INFO};
    ci.codeSize = code.size() * sizeof(uint32_t);
    ci.pCode = code.data();
    VkShaderModule m = VK_NULL_HANDLE;
    TAVS_VK(ctx.fn().vkCreateShaderModule(ctx.device(), &ci, ctx.allocator(), &m));
    ctx.setName(VK_OBJECT_TYPE_SHADER_MODULE, uint64_t(m), name);
    return m;
}

}  // namespace

void Pipeline::createLayout(const std::vector<DescriptorBinding>& bindings, uint32_t pushSize,
                            VkShaderStageFlags pushStages) {
    std::vector<VkDescriptorSetLayoutBinding> b;
    for (const auto& x : bindings) b.push_back({x.binding, x.type, 1, x.stages, nullptr});
    VkDescriptorSetLayoutCreateInfo li{VK_STRUCTURE_TYPE_DESCRIPTOR_SET_LAYOUT_CREATE_INFO};
    li.flags = VK_DESCRIPTOR_SET_LAYOUT_CREATE_PUSH_DESCRIPTOR_BIT_KHR;
    li.bindingCount = uint32_t(b.size());
    li.pBindings = b.data();
    TAVS_VK(ctx_->fn().vkCreateDescriptorSetLayout(ctx_->device(), &li, ctx_->allocator(), &setLayout_));
    VkPushConstantRange range{pushStages, 0, pushSize};
    VkPipelineLayoutCreateInfo pli{VK_STRUCTURE_TYPE_PIPELINE_LAYOUT_CREATE_INFO};
    pli.setLayoutCount = 1;
    pli.pSetLayouts = &setLayout_;
    pli.pushConstantRangeCount = pushSize ? 1 : 0;
    pli.pPushConstantRanges = &range;
    TAVS_VK(ctx_->fn().vkCreatePipelineLayout(ctx_->device(), &pli, ctx_->allocator(), &layout_));
    pushStages_ = pushStages;
}

Pipeline::Pipeline(const Context& ctx, const GraphicsPipelineDesc& desc) : ctx_(&ctx) {
    bindPoint_ = VK_PIPELINE_BIND_POINT_GRAPHICS;
    dynamicCull_ = desc.dynamicCull;
    VkShaderStageFlags pushStages = desc.pushConstantStages;
    if (desc.pushConstantSize && !pushStages) {
        pushStages = VK_SHADER_STAGE_VERTEX_BIT | VK_SHADER_STAGE_FRAGMENT_BIT;
        if (!desc.geom.empty()) pushStages |= VK_SHADER_STAGE_GEOMETRY_BIT;
    }
    std::vector<VkShaderModule> modules;
    try {
        createLayout(desc.bindings, desc.pushConstantSize, pushStages);

        std::vector<VkPipelineShaderStageCreateInfo> stages;
        std::vector<VkSpecializationMapEntry> fragEntries;
        for (uint32_t i = 0; i < desc.fragConstants.size(); ++i)
            fragEntries.push_back({i, uint32_t(i * sizeof(uint32_t)), sizeof(uint32_t)});
        VkSpecializationInfo fragSpecialization{uint32_t(fragEntries.size()), fragEntries.data(),
                                                desc.fragConstants.size() * sizeof(uint32_t),
                                                desc.fragConstants.data()};
        auto addStage = [&](std::span<const uint32_t> code, VkShaderStageFlagBits stage, const char* suffix) {
            if (code.empty()) return;
            VkShaderModule m = createModule(ctx, code, desc.name + suffix);
            modules.push_back(m);
            VkPipelineShaderStageCreateInfo si{VK_STRUCTURE_TYPE_PIPELINE_SHADER_STAGE_CREATE_INFO};
            si.stage = stage;
            si.module = m;
            si.pName = "main";
            if (stage == VK_SHADER_STAGE_FRAGMENT_BIT && !fragEntries.empty())
                si.pSpecializationInfo = &fragSpecialization;
            stages.push_back(si);
        };
        addStage(desc.vert, VK_SHADER_STAGE_VERTEX_BIT, ".vert");
        addStage(desc.geom, VK_SHADER_STAGE_GEOMETRY_BIT, ".geom");
        addStage(desc.frag, VK_SHADER_STAGE_FRAGMENT_BIT, ".frag");

        VkVertexInputBindingDescription vb{0, desc.vertexInput.stride, VK_VERTEX_INPUT_RATE_VERTEX};
        VkPipelineVertexInputStateCreateInfo vi{VK_STRUCTURE_TYPE_PIPELINE_VERTEX_INPUT_STATE_CREATE_INFO};
        if (desc.vertexInput.stride) {
            vi.vertexBindingDescriptionCount = 1;
            vi.pVertexBindingDescriptions = &vb;
            vi.vertexAttributeDescriptionCount = uint32_t(desc.vertexInput.attributes.size());
            vi.pVertexAttributeDescriptions = desc.vertexInput.attributes.data();
        }
        VkPipelineInputAssemblyStateCreateInfo ia{VK_STRUCTURE_TYPE_PIPELINE_INPUT_ASSEMBLY_STATE_CREATE_INFO};
        ia.topology = desc.topology;
        VkPipelineViewportStateCreateInfo vp{VK_STRUCTURE_TYPE_PIPELINE_VIEWPORT_STATE_CREATE_INFO};
        vp.viewportCount = 1;
        vp.scissorCount = 1;
        VkPipelineRasterizationStateCreateInfo rs{VK_STRUCTURE_TYPE_PIPELINE_RASTERIZATION_STATE_CREATE_INFO};
        rs.polygonMode = VK_POLYGON_MODE_FILL;
        rs.cullMode = desc.cull;
        rs.frontFace = desc.frontFace;
        rs.depthClampEnable = desc.depthClamp ? VK_TRUE : VK_FALSE;
        rs.depthBiasEnable = desc.depthBias ? VK_TRUE : VK_FALSE;
        rs.lineWidth = 1.0f;
        VkPipelineMultisampleStateCreateInfo ms{VK_STRUCTURE_TYPE_PIPELINE_MULTISAMPLE_STATE_CREATE_INFO};
        ms.rasterizationSamples = VK_SAMPLE_COUNT_1_BIT;
        VkPipelineDepthStencilStateCreateInfo ds{VK_STRUCTURE_TYPE_PIPELINE_DEPTH_STENCIL_STATE_CREATE_INFO};
        ds.depthTestEnable = desc.depthTest ? VK_TRUE : VK_FALSE;
        ds.depthWriteEnable = desc.depthWrite ? VK_TRUE : VK_FALSE;
        ds.depthCompareOp = desc.depthCompare;
        ds.stencilTestEnable = desc.stencilTest ? VK_TRUE : VK_FALSE;
        ds.front = desc.stencilFront;
        ds.back = desc.stencilBack;
        std::vector<VkPipelineColorBlendAttachmentState> blend = desc.blend;
        if (blend.empty()) {
            VkPipelineColorBlendAttachmentState off{};
            off.colorWriteMask = VK_COLOR_COMPONENT_R_BIT | VK_COLOR_COMPONENT_G_BIT | VK_COLOR_COMPONENT_B_BIT |
                                 VK_COLOR_COMPONENT_A_BIT;
            blend.assign(desc.colorFormats.size(), off);
        }
        VkPipelineColorBlendStateCreateInfo cb{VK_STRUCTURE_TYPE_PIPELINE_COLOR_BLEND_STATE_CREATE_INFO};
        cb.attachmentCount = uint32_t(blend.size());
        cb.pAttachments = blend.data();
        std::vector<VkDynamicState> dyn = {VK_DYNAMIC_STATE_VIEWPORT, VK_DYNAMIC_STATE_SCISSOR};
        if (desc.depthBias) dyn.push_back(VK_DYNAMIC_STATE_DEPTH_BIAS);
        if (desc.dynamicCull) dyn.insert(dyn.end(), {VK_DYNAMIC_STATE_CULL_MODE, VK_DYNAMIC_STATE_FRONT_FACE});
        if (desc.dynamicStencilMasks)
            dyn.insert(dyn.end(), {VK_DYNAMIC_STATE_STENCIL_COMPARE_MASK, VK_DYNAMIC_STATE_STENCIL_WRITE_MASK,
                                   VK_DYNAMIC_STATE_STENCIL_REFERENCE});
        VkPipelineDynamicStateCreateInfo dy{VK_STRUCTURE_TYPE_PIPELINE_DYNAMIC_STATE_CREATE_INFO};
        dy.dynamicStateCount = uint32_t(dyn.size());
        dy.pDynamicStates = dyn.data();
        VkPipelineRenderingCreateInfo ri{VK_STRUCTURE_TYPE_PIPELINE_RENDERING_CREATE_INFO};
        ri.colorAttachmentCount = uint32_t(desc.colorFormats.size());
        ri.pColorAttachmentFormats = desc.colorFormats.data();
        ri.depthAttachmentFormat = desc.depthFormat;
        ri.stencilAttachmentFormat = desc.stencilFormat;

        VkGraphicsPipelineCreateInfo gi{VK_STRUCTURE_TYPE_GRAPHICS_PIPELINE_CREATE_INFO, &ri};
        gi.stageCount = uint32_t(stages.size());
        gi.pStages = stages.data();
        gi.pVertexInputState = &vi;
        gi.pInputAssemblyState = &ia;
        gi.pViewportState = &vp;
        gi.pRasterizationState = &rs;
        gi.pMultisampleState = &ms;
        gi.pDepthStencilState = &ds;
        gi.pColorBlendState = &cb;
        gi.pDynamicState = &dy;
        gi.layout = layout_;
        VkResult r =
            ctx.fn().vkCreateGraphicsPipelines(ctx.device(), VK_NULL_HANDLE, 1, &gi, ctx.allocator(), &pipeline_);
        for (VkShaderModule m : modules) ctx.fn().vkDestroyShaderModule(ctx.device(), m, ctx.allocator());
        modules.clear();
        if (r != VK_SUCCESS)
            throw Error(ErrorKind::Vulkan, "vkCreateGraphicsPipelines (" + desc.name + ") failed: " + resultName(r),
                        int32_t(r));
    } catch (...) {  // the destructor does not run for a constructor that throws
        for (VkShaderModule m : modules) ctx.fn().vkDestroyShaderModule(ctx.device(), m, ctx.allocator());
        destroy();
        throw;
    }
    ctx.setName(VK_OBJECT_TYPE_PIPELINE, uint64_t(pipeline_), desc.name);
}

Pipeline::Pipeline(const Context& ctx, const ComputePipelineDesc& desc) : ctx_(&ctx) {
    bindPoint_ = VK_PIPELINE_BIND_POINT_COMPUTE;
    VkShaderModule m = VK_NULL_HANDLE;
    try {
        createLayout(desc.bindings, desc.pushConstantSize, VK_SHADER_STAGE_COMPUTE_BIT);
        m = createModule(ctx, desc.comp, desc.name + ".comp");
    } catch (...) {  // the destructor does not run for a constructor that throws
        destroy();
        throw;
    }
    std::vector<VkSpecializationMapEntry> entries;
    for (uint32_t i = 0; i < desc.constants.size(); ++i)
        entries.push_back({i, uint32_t(i * sizeof(uint32_t)), sizeof(uint32_t)});
    const VkSpecializationInfo specialization{uint32_t(entries.size()), entries.data(),
                                              desc.constants.size() * sizeof(uint32_t), desc.constants.data()};
    VkComputePipelineCreateInfo ci{VK_STRUCTURE_TYPE_COMPUTE_PIPELINE_CREATE_INFO};
    ci.stage = {VK_STRUCTURE_TYPE_PIPELINE_SHADER_STAGE_CREATE_INFO, nullptr, 0, VK_SHADER_STAGE_COMPUTE_BIT, m, "main",
                entries.empty() ? nullptr : &specialization};
    ci.layout = layout_;
    VkResult r = ctx.fn().vkCreateComputePipelines(ctx.device(), VK_NULL_HANDLE, 1, &ci, ctx.allocator(), &pipeline_);
    ctx.fn().vkDestroyShaderModule(ctx.device(), m, ctx.allocator());
    if (r != VK_SUCCESS) {
        destroy();
        throw Error(ErrorKind::Vulkan, "vkCreateComputePipelines (" + desc.name + ") failed: " + resultName(r),
                    int32_t(r));
    }
    ctx.setName(VK_OBJECT_TYPE_PIPELINE, uint64_t(pipeline_), desc.name);
}

void Pipeline::destroy() {
    if (!ctx_) return;
    const auto& d = ctx_->fn();
    if (pipeline_) d.vkDestroyPipeline(ctx_->device(), pipeline_, ctx_->allocator());
    if (layout_) d.vkDestroyPipelineLayout(ctx_->device(), layout_, ctx_->allocator());
    if (setLayout_) d.vkDestroyDescriptorSetLayout(ctx_->device(), setLayout_, ctx_->allocator());
    pipeline_ = VK_NULL_HANDLE;
    layout_ = VK_NULL_HANDLE;
    setLayout_ = VK_NULL_HANDLE;
}

Pipeline::~Pipeline() { destroy(); }

Pipeline& Pipeline::operator=(Pipeline&& o) noexcept {
    if (this != &o) {
        destroy();
        ctx_ = o.ctx_;
        setLayout_ = o.setLayout_;
        layout_ = o.layout_;
        pipeline_ = o.pipeline_;
        bindPoint_ = o.bindPoint_;
        pushStages_ = o.pushStages_;
        dynamicCull_ = o.dynamicCull_;
        o.ctx_ = nullptr;
        o.setLayout_ = VK_NULL_HANDLE;
        o.layout_ = VK_NULL_HANDLE;
        o.pipeline_ = VK_NULL_HANDLE;
    }
    return *this;
}

DescriptorWriter& DescriptorWriter::sampled(uint32_t binding, VkImageView view, VkSampler sampler,
                                            VkImageLayout layout) {
    images_.push_back({sampler, view, layout});
    entries_.push_back({binding, VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER, images_.size() - 1});
    return *this;
}
DescriptorWriter& DescriptorWriter::storageImage(uint32_t binding, VkImageView view) {
    images_.push_back({VK_NULL_HANDLE, view, VK_IMAGE_LAYOUT_GENERAL});
    entries_.push_back({binding, VK_DESCRIPTOR_TYPE_STORAGE_IMAGE, images_.size() - 1});
    return *this;
}
DescriptorWriter& DescriptorWriter::uniform(uint32_t binding, VkBuffer buffer, VkDeviceSize offset,
                                            VkDeviceSize range) {
    buffers_.push_back({buffer, offset, range});
    entries_.push_back({binding, VK_DESCRIPTOR_TYPE_UNIFORM_BUFFER, buffers_.size() - 1});
    return *this;
}
DescriptorWriter& DescriptorWriter::storageBuffer(uint32_t binding, VkBuffer buffer, VkDeviceSize offset,
                                                  VkDeviceSize range) {
    buffers_.push_back({buffer, offset, range});
    entries_.push_back({binding, VK_DESCRIPTOR_TYPE_STORAGE_BUFFER, buffers_.size() - 1});
    return *this;
}

void DescriptorWriter::push(const Context& ctx, VkCommandBuffer cmd, const Pipeline& pipeline) {
    std::vector<VkWriteDescriptorSet> writes;
    for (const auto& e : entries_) {
        VkWriteDescriptorSet w{VK_STRUCTURE_TYPE_WRITE_DESCRIPTOR_SET};
        w.dstBinding = e.binding;
        w.descriptorCount = 1;
        w.descriptorType = e.type;
        if (e.type == VK_DESCRIPTOR_TYPE_UNIFORM_BUFFER || e.type == VK_DESCRIPTOR_TYPE_STORAGE_BUFFER)
            w.pBufferInfo = &buffers_[e.index];
        else
            w.pImageInfo = &images_[e.index];
        writes.push_back(w);
    }
    if (!writes.empty())
        ctx.fn().vkCmdPushDescriptorSetKHR(cmd, pipeline.bindPoint(), pipeline.layout(), 0, uint32_t(writes.size()),
                                           writes.data());
}

Sampler::Sampler(const Context& ctx, VkFilter filter, VkSamplerAddressMode address, bool compare, bool reversedZ)
    : ctx_(&ctx) {
    VkSamplerCreateInfo si{VK_STRUCTURE_TYPE_SAMPLER_CREATE_INFO};
    si.magFilter = filter;
    si.minFilter = filter;
    si.mipmapMode = VK_SAMPLER_MIPMAP_MODE_NEAREST;
    si.addressModeU = si.addressModeV = si.addressModeW = address;
    si.borderColor = reversedZ ? VK_BORDER_COLOR_FLOAT_TRANSPARENT_BLACK : VK_BORDER_COLOR_FLOAT_OPAQUE_WHITE;
    si.compareEnable = compare ? VK_TRUE : VK_FALSE;
    si.compareOp = reversedZ ? VK_COMPARE_OP_GREATER_OR_EQUAL : VK_COMPARE_OP_LESS_OR_EQUAL;
    si.maxLod = 0.0f;
    TAVS_VK(ctx.fn().vkCreateSampler(ctx.device(), &si, ctx.allocator(), &sampler_));
}

Sampler::Sampler(const Context& ctx, const VkSamplerCreateInfo& info) : ctx_(&ctx) {
    TAVS_VK(ctx.fn().vkCreateSampler(ctx.device(), &info, ctx.allocator(), &sampler_));
}

Sampler::~Sampler() {
    if (ctx_ && sampler_) ctx_->fn().vkDestroySampler(ctx_->device(), sampler_, ctx_->allocator());
}

Sampler& Sampler::operator=(Sampler&& o) noexcept {
    if (this != &o) {
        if (ctx_ && sampler_) ctx_->fn().vkDestroySampler(ctx_->device(), sampler_, ctx_->allocator());
        ctx_ = o.ctx_;
        sampler_ = o.sampler_;
        o.ctx_ = nullptr;
        o.sampler_ = VK_NULL_HANDLE;
    }
    return *this;
}

}  // namespace tavs::vk
