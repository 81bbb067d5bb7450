// The access table itself (included by access.h). One row per Access: sync2 stages and access mask,
// the image layout it needs, whether it writes, which resource kinds it is valid for, and the usage
// flags a resource needs for it. Every barrier the graph emits is derived from these rows.
#pragma once

namespace tavs::graph {

namespace access_detail {

constexpr VkPipelineStageFlags2 kDepthTests =
    VK_PIPELINE_STAGE_2_EARLY_FRAGMENT_TESTS_BIT | VK_PIPELINE_STAGE_2_LATE_FRAGMENT_TESTS_BIT;
// Uniform buffers may be read by any shader stage we use. Tessellation bits are left out on purpose:
// they are invalid in a barrier unless the tessellation feature is enabled, and we never enable it.
constexpr VkPipelineStageFlags2 kAnyShader =
    VK_PIPELINE_STAGE_2_VERTEX_SHADER_BIT | VK_PIPELINE_STAGE_2_GEOMETRY_SHADER_BIT |
    VK_PIPELINE_STAGE_2_FRAGMENT_SHADER_BIT | VK_PIPELINE_STAGE_2_COMPUTE_SHADER_BIT;

constexpr AccessInfo sampled(VkPipelineStageFlags2 stage) {
    return {stage,
            VK_ACCESS_2_SHADER_SAMPLED_READ_BIT,
            VK_IMAGE_LAYOUT_SHADER_READ_ONLY_OPTIMAL,
            false,
            true,
            false,
            VK_IMAGE_USAGE_SAMPLED_BIT,
            0};
}
constexpr AccessInfo storage(VkPipelineStageFlags2 stage, VkAccessFlags2 access, bool writes) {
    return {stage, access, VK_IMAGE_LAYOUT_GENERAL,    writes,
            true,  true,   VK_IMAGE_USAGE_STORAGE_BIT, VK_BUFFER_USAGE_STORAGE_BUFFER_BIT};
}
constexpr AccessInfo bufferOnly(VkPipelineStageFlags2 stage, VkAccessFlags2 access, VkBufferUsageFlags usage) {
    return {stage, access, VK_IMAGE_LAYOUT_UNDEFINED, false, false, true, 0, usage};
}

}  // namespace access_detail

constexpr AccessInfo accessInfo(Access a) {
    using namespace access_detail;
    switch (a) {
        case Access::None:
            return {VK_PIPELINE_STAGE_2_NONE, VK_ACCESS_2_NONE, VK_IMAGE_LAYOUT_UNDEFINED, false, false, false, 0, 0};
        case Access::VertexShaderSampled: return sampled(VK_PIPELINE_STAGE_2_VERTEX_SHADER_BIT);
        case Access::GeometryShaderSampled: return sampled(VK_PIPELINE_STAGE_2_GEOMETRY_SHADER_BIT);
        case Access::FragmentSampled: return sampled(VK_PIPELINE_STAGE_2_FRAGMENT_SHADER_BIT);
        case Access::ComputeSampled: return sampled(VK_PIPELINE_STAGE_2_COMPUTE_SHADER_BIT);
        case Access::ShaderSampled:
            return sampled(VK_PIPELINE_STAGE_2_VERTEX_SHADER_BIT | VK_PIPELINE_STAGE_2_FRAGMENT_SHADER_BIT |
                           VK_PIPELINE_STAGE_2_COMPUTE_SHADER_BIT);
        case Access::FragmentStorageRead:
            return storage(VK_PIPELINE_STAGE_2_FRAGMENT_SHADER_BIT, VK_ACCESS_2_SHADER_STORAGE_READ_BIT, false);
        case Access::ComputeStorageRead:
            return storage(VK_PIPELINE_STAGE_2_COMPUTE_SHADER_BIT, VK_ACCESS_2_SHADER_STORAGE_READ_BIT, false);
        case Access::ComputeStorageWrite:
            return storage(VK_PIPELINE_STAGE_2_COMPUTE_SHADER_BIT, VK_ACCESS_2_SHADER_STORAGE_WRITE_BIT, true);
        case Access::ComputeStorageReadWrite:
            return storage(VK_PIPELINE_STAGE_2_COMPUTE_SHADER_BIT,
                           VK_ACCESS_2_SHADER_STORAGE_READ_BIT | VK_ACCESS_2_SHADER_STORAGE_WRITE_BIT, true);
        case Access::ColorWrite:
            return {VK_PIPELINE_STAGE_2_COLOR_ATTACHMENT_OUTPUT_BIT,
                    VK_ACCESS_2_COLOR_ATTACHMENT_WRITE_BIT,
                    VK_IMAGE_LAYOUT_COLOR_ATTACHMENT_OPTIMAL,
                    true,
                    true,
                    false,
                    VK_IMAGE_USAGE_COLOR_ATTACHMENT_BIT,
                    0};
        case Access::ColorReadWrite:
            return {VK_PIPELINE_STAGE_2_COLOR_ATTACHMENT_OUTPUT_BIT,
                    VK_ACCESS_2_COLOR_ATTACHMENT_READ_BIT | VK_ACCESS_2_COLOR_ATTACHMENT_WRITE_BIT,
                    VK_IMAGE_LAYOUT_COLOR_ATTACHMENT_OPTIMAL,
                    true,
                    true,
                    false,
                    VK_IMAGE_USAGE_COLOR_ATTACHMENT_BIT,
                    0};
        // Depth/stencil writes also test, so they read the attachment too.
        case Access::DepthStencilWrite:
        case Access::DepthStencilReadWrite:
            return {kDepthTests,
                    VK_ACCESS_2_DEPTH_STENCIL_ATTACHMENT_READ_BIT | VK_ACCESS_2_DEPTH_STENCIL_ATTACHMENT_WRITE_BIT,
                    VK_IMAGE_LAYOUT_DEPTH_STENCIL_ATTACHMENT_OPTIMAL,
                    true,
                    true,
                    false,
                    VK_IMAGE_USAGE_DEPTH_STENCIL_ATTACHMENT_BIT,
                    0};
        case Access::DepthStencilRead:
            return {kDepthTests,
                    VK_ACCESS_2_DEPTH_STENCIL_ATTACHMENT_READ_BIT,
                    VK_IMAGE_LAYOUT_DEPTH_STENCIL_READ_ONLY_OPTIMAL,
                    false,
                    true,
                    false,
                    VK_IMAGE_USAGE_DEPTH_STENCIL_ATTACHMENT_BIT,
                    0};
        case Access::DepthStencilSampledRead:
            return {kDepthTests | VK_PIPELINE_STAGE_2_FRAGMENT_SHADER_BIT,
                    VK_ACCESS_2_DEPTH_STENCIL_ATTACHMENT_READ_BIT | VK_ACCESS_2_SHADER_SAMPLED_READ_BIT,
                    VK_IMAGE_LAYOUT_DEPTH_STENCIL_READ_ONLY_OPTIMAL,
                    false,
                    true,
                    false,
                    VK_IMAGE_USAGE_DEPTH_STENCIL_ATTACHMENT_BIT | VK_IMAGE_USAGE_SAMPLED_BIT,
                    0};
        case Access::TransferSrc:
            return {VK_PIPELINE_STAGE_2_TRANSFER_BIT,
                    VK_ACCESS_2_TRANSFER_READ_BIT,
                    VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL,
                    false,
                    true,
                    true,
                    VK_IMAGE_USAGE_TRANSFER_SRC_BIT,
                    VK_BUFFER_USAGE_TRANSFER_SRC_BIT};
        case Access::TransferDst:
            return {VK_PIPELINE_STAGE_2_TRANSFER_BIT,
                    VK_ACCESS_2_TRANSFER_WRITE_BIT,
                    VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL,
                    true,
                    true,
                    true,
                    VK_IMAGE_USAGE_TRANSFER_DST_BIT,
                    VK_BUFFER_USAGE_TRANSFER_DST_BIT};
        case Access::IndirectRead:
            return bufferOnly(VK_PIPELINE_STAGE_2_DRAW_INDIRECT_BIT, VK_ACCESS_2_INDIRECT_COMMAND_READ_BIT,
                              VK_BUFFER_USAGE_INDIRECT_BUFFER_BIT);
        case Access::IndirectDrawStorageRead:
            return bufferOnly(VK_PIPELINE_STAGE_2_DRAW_INDIRECT_BIT | VK_PIPELINE_STAGE_2_VERTEX_SHADER_BIT |
                                  VK_PIPELINE_STAGE_2_FRAGMENT_SHADER_BIT,
                              VK_ACCESS_2_INDIRECT_COMMAND_READ_BIT | VK_ACCESS_2_SHADER_STORAGE_READ_BIT,
                              VK_BUFFER_USAGE_INDIRECT_BUFFER_BIT | VK_BUFFER_USAGE_STORAGE_BUFFER_BIT);
        case Access::IndirectDispatchStorageRead:
            return bufferOnly(VK_PIPELINE_STAGE_2_DRAW_INDIRECT_BIT | VK_PIPELINE_STAGE_2_COMPUTE_SHADER_BIT,
                              VK_ACCESS_2_INDIRECT_COMMAND_READ_BIT | VK_ACCESS_2_SHADER_STORAGE_READ_BIT,
                              VK_BUFFER_USAGE_INDIRECT_BUFFER_BIT | VK_BUFFER_USAGE_STORAGE_BUFFER_BIT);
        case Access::IndirectDispatchStorageWrite:
            return {VK_PIPELINE_STAGE_2_DRAW_INDIRECT_BIT | VK_PIPELINE_STAGE_2_COMPUTE_SHADER_BIT,
                    VK_ACCESS_2_INDIRECT_COMMAND_READ_BIT | VK_ACCESS_2_SHADER_STORAGE_READ_BIT |
                        VK_ACCESS_2_SHADER_STORAGE_WRITE_BIT,
                    VK_IMAGE_LAYOUT_UNDEFINED,
                    true,
                    false,
                    true,
                    0,
                    VK_BUFFER_USAGE_INDIRECT_BUFFER_BIT | VK_BUFFER_USAGE_STORAGE_BUFFER_BIT};
        case Access::VertexBufferRead:
            return bufferOnly(VK_PIPELINE_STAGE_2_VERTEX_ATTRIBUTE_INPUT_BIT, VK_ACCESS_2_VERTEX_ATTRIBUTE_READ_BIT,
                              VK_BUFFER_USAGE_VERTEX_BUFFER_BIT);
        case Access::IndexBufferRead:
            return bufferOnly(VK_PIPELINE_STAGE_2_INDEX_INPUT_BIT, VK_ACCESS_2_INDEX_READ_BIT,
                              VK_BUFFER_USAGE_INDEX_BUFFER_BIT);
        case Access::UniformRead:
            return bufferOnly(kAnyShader, VK_ACCESS_2_UNIFORM_READ_BIT, VK_BUFFER_USAGE_UNIFORM_BUFFER_BIT);
        // Buffers only: an image is read back by copying it into a buffer first. Host visibility is a
        // memory property, not a usage flag, so no usage bits.
        case Access::HostRead: return bufferOnly(VK_PIPELINE_STAGE_2_HOST_BIT, VK_ACCESS_2_HOST_READ_BIT, 0);
        case Access::Count: break;
    }
    return accessInfo(Access::None);
}

// Access bits that make an access a write (for states handed in from outside: imported, persistent).
constexpr VkAccessFlags2 kWriteAccessMask =
    VK_ACCESS_2_SHADER_WRITE_BIT | VK_ACCESS_2_SHADER_STORAGE_WRITE_BIT | VK_ACCESS_2_COLOR_ATTACHMENT_WRITE_BIT |
    VK_ACCESS_2_DEPTH_STENCIL_ATTACHMENT_WRITE_BIT | VK_ACCESS_2_TRANSFER_WRITE_BIT | VK_ACCESS_2_HOST_WRITE_BIT |
    VK_ACCESS_2_MEMORY_WRITE_BIT;

// Compile-time checks of the rows everything else relies on.
static_assert(accessInfo(Access::FragmentSampled).layout == VK_IMAGE_LAYOUT_SHADER_READ_ONLY_OPTIMAL);
static_assert(accessInfo(Access::FragmentSampled).stages == VK_PIPELINE_STAGE_2_FRAGMENT_SHADER_BIT);
static_assert(!accessInfo(Access::FragmentSampled).writes && !accessInfo(Access::FragmentSampled).buffer);
static_assert(accessInfo(Access::ComputeStorageWrite).layout == VK_IMAGE_LAYOUT_GENERAL);
static_assert(accessInfo(Access::ComputeStorageWrite).writes);
static_assert(accessInfo(Access::ColorWrite).layout == VK_IMAGE_LAYOUT_COLOR_ATTACHMENT_OPTIMAL);
static_assert(accessInfo(Access::DepthStencilWrite).stages == access_detail::kDepthTests);
static_assert(accessInfo(Access::DepthStencilRead).layout == VK_IMAGE_LAYOUT_DEPTH_STENCIL_READ_ONLY_OPTIMAL);
static_assert(accessInfo(Access::DepthStencilSampledRead).layout == VK_IMAGE_LAYOUT_DEPTH_STENCIL_READ_ONLY_OPTIMAL);
static_assert(accessInfo(Access::TransferSrc).layout == VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL);
static_assert(accessInfo(Access::TransferDst).layout == VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL);
static_assert(accessInfo(Access::IndirectRead).access == VK_ACCESS_2_INDIRECT_COMMAND_READ_BIT);
static_assert(!accessInfo(Access::HostRead).image && accessInfo(Access::HostRead).buffer);
static_assert(!accessInfo(Access::None).image && !accessInfo(Access::None).buffer);

// Every write row must carry a write bit, and no read row may (the sync tracking relies on it).
constexpr bool writeBitsMatchWritesFlag() {
    for (uint8_t i = 0; i < static_cast<uint8_t>(Access::Count); ++i) {
        AccessInfo info = accessInfo(static_cast<Access>(i));
        if (info.writes != ((info.access & kWriteAccessMask) != 0)) return false;
    }
    return true;
}
static_assert(writeBitsMatchWritesFlag());

}  // namespace tavs::graph
