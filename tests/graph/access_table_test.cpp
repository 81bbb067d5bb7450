#include <gtest/gtest.h>

#include <string>

#include "graph/access.h"

namespace tavs::graph {
namespace {

struct Row {
    Access access;
    VkPipelineStageFlags2 stages;
    VkAccessFlags2 mask;
    VkImageLayout layout;
    bool writes, image, buffer;
    VkImageUsageFlags imageUsage;
    VkBufferUsageFlags bufferUsage;
};

constexpr VkPipelineStageFlags2 kTests =
    VK_PIPELINE_STAGE_2_EARLY_FRAGMENT_TESTS_BIT | VK_PIPELINE_STAGE_2_LATE_FRAGMENT_TESTS_BIT;
constexpr VkAccessFlags2 kDsRw =
    VK_ACCESS_2_DEPTH_STENCIL_ATTACHMENT_READ_BIT | VK_ACCESS_2_DEPTH_STENCIL_ATTACHMENT_WRITE_BIT;

// Written out independently of the table so a changed row shows up here.
const Row kRows[] = {
    {Access::VertexShaderSampled, VK_PIPELINE_STAGE_2_VERTEX_SHADER_BIT, VK_ACCESS_2_SHADER_SAMPLED_READ_BIT,
     VK_IMAGE_LAYOUT_SHADER_READ_ONLY_OPTIMAL, false, true, false, VK_IMAGE_USAGE_SAMPLED_BIT, 0},
    {Access::GeometryShaderSampled, VK_PIPELINE_STAGE_2_GEOMETRY_SHADER_BIT, VK_ACCESS_2_SHADER_SAMPLED_READ_BIT,
     VK_IMAGE_LAYOUT_SHADER_READ_ONLY_OPTIMAL, false, true, false, VK_IMAGE_USAGE_SAMPLED_BIT, 0},
    {Access::FragmentSampled, VK_PIPELINE_STAGE_2_FRAGMENT_SHADER_BIT, VK_ACCESS_2_SHADER_SAMPLED_READ_BIT,
     VK_IMAGE_LAYOUT_SHADER_READ_ONLY_OPTIMAL, false, true, false, VK_IMAGE_USAGE_SAMPLED_BIT, 0},
    {Access::ComputeSampled, VK_PIPELINE_STAGE_2_COMPUTE_SHADER_BIT, VK_ACCESS_2_SHADER_SAMPLED_READ_BIT,
     VK_IMAGE_LAYOUT_SHADER_READ_ONLY_OPTIMAL, false, true, false, VK_IMAGE_USAGE_SAMPLED_BIT, 0},
    {Access::FragmentStorageRead, VK_PIPELINE_STAGE_2_FRAGMENT_SHADER_BIT, VK_ACCESS_2_SHADER_STORAGE_READ_BIT,
     VK_IMAGE_LAYOUT_GENERAL, false, true, true, VK_IMAGE_USAGE_STORAGE_BIT, VK_BUFFER_USAGE_STORAGE_BUFFER_BIT},
    {Access::ComputeStorageRead, VK_PIPELINE_STAGE_2_COMPUTE_SHADER_BIT, VK_ACCESS_2_SHADER_STORAGE_READ_BIT,
     VK_IMAGE_LAYOUT_GENERAL, false, true, true, VK_IMAGE_USAGE_STORAGE_BIT, VK_BUFFER_USAGE_STORAGE_BUFFER_BIT},
    {Access::ComputeStorageWrite, VK_PIPELINE_STAGE_2_COMPUTE_SHADER_BIT, VK_ACCESS_2_SHADER_STORAGE_WRITE_BIT,
     VK_IMAGE_LAYOUT_GENERAL, true, true, true, VK_IMAGE_USAGE_STORAGE_BIT, VK_BUFFER_USAGE_STORAGE_BUFFER_BIT},
    {Access::ComputeStorageReadWrite, VK_PIPELINE_STAGE_2_COMPUTE_SHADER_BIT,
     VK_ACCESS_2_SHADER_STORAGE_READ_BIT | VK_ACCESS_2_SHADER_STORAGE_WRITE_BIT, VK_IMAGE_LAYOUT_GENERAL, true, true,
     true, VK_IMAGE_USAGE_STORAGE_BIT, VK_BUFFER_USAGE_STORAGE_BUFFER_BIT},
    {Access::ColorWrite, VK_PIPELINE_STAGE_2_COLOR_ATTACHMENT_OUTPUT_BIT, VK_ACCESS_2_COLOR_ATTACHMENT_WRITE_BIT,
     VK_IMAGE_LAYOUT_COLOR_ATTACHMENT_OPTIMAL, true, true, false, VK_IMAGE_USAGE_COLOR_ATTACHMENT_BIT, 0},
    {Access::ColorReadWrite, VK_PIPELINE_STAGE_2_COLOR_ATTACHMENT_OUTPUT_BIT,
     VK_ACCESS_2_COLOR_ATTACHMENT_READ_BIT | VK_ACCESS_2_COLOR_ATTACHMENT_WRITE_BIT,
     VK_IMAGE_LAYOUT_COLOR_ATTACHMENT_OPTIMAL, true, true, false, VK_IMAGE_USAGE_COLOR_ATTACHMENT_BIT, 0},
    {Access::DepthStencilWrite, kTests, kDsRw, VK_IMAGE_LAYOUT_DEPTH_STENCIL_ATTACHMENT_OPTIMAL, true, true, false,
     VK_IMAGE_USAGE_DEPTH_STENCIL_ATTACHMENT_BIT, 0},
    {Access::DepthStencilRead, kTests, VK_ACCESS_2_DEPTH_STENCIL_ATTACHMENT_READ_BIT,
     VK_IMAGE_LAYOUT_DEPTH_STENCIL_READ_ONLY_OPTIMAL, false, true, false, VK_IMAGE_USAGE_DEPTH_STENCIL_ATTACHMENT_BIT,
     0},
    {Access::DepthStencilReadWrite, kTests, kDsRw, VK_IMAGE_LAYOUT_DEPTH_STENCIL_ATTACHMENT_OPTIMAL, true, true, false,
     VK_IMAGE_USAGE_DEPTH_STENCIL_ATTACHMENT_BIT, 0},
    {Access::DepthStencilSampledRead, kTests | VK_PIPELINE_STAGE_2_FRAGMENT_SHADER_BIT,
     VK_ACCESS_2_DEPTH_STENCIL_ATTACHMENT_READ_BIT | VK_ACCESS_2_SHADER_SAMPLED_READ_BIT,
     VK_IMAGE_LAYOUT_DEPTH_STENCIL_READ_ONLY_OPTIMAL, false, true, false,
     VK_IMAGE_USAGE_DEPTH_STENCIL_ATTACHMENT_BIT | VK_IMAGE_USAGE_SAMPLED_BIT, 0},
    {Access::TransferSrc, VK_PIPELINE_STAGE_2_TRANSFER_BIT, VK_ACCESS_2_TRANSFER_READ_BIT,
     VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL, false, true, true, VK_IMAGE_USAGE_TRANSFER_SRC_BIT,
     VK_BUFFER_USAGE_TRANSFER_SRC_BIT},
    {Access::TransferDst, VK_PIPELINE_STAGE_2_TRANSFER_BIT, VK_ACCESS_2_TRANSFER_WRITE_BIT,
     VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL, true, true, true, VK_IMAGE_USAGE_TRANSFER_DST_BIT,
     VK_BUFFER_USAGE_TRANSFER_DST_BIT},
    {Access::IndirectRead, VK_PIPELINE_STAGE_2_DRAW_INDIRECT_BIT, VK_ACCESS_2_INDIRECT_COMMAND_READ_BIT,
     VK_IMAGE_LAYOUT_UNDEFINED, false, false, true, 0, VK_BUFFER_USAGE_INDIRECT_BUFFER_BIT},
    {Access::IndirectDrawStorageRead,
     VK_PIPELINE_STAGE_2_DRAW_INDIRECT_BIT | VK_PIPELINE_STAGE_2_VERTEX_SHADER_BIT |
         VK_PIPELINE_STAGE_2_FRAGMENT_SHADER_BIT,
     VK_ACCESS_2_INDIRECT_COMMAND_READ_BIT | VK_ACCESS_2_SHADER_STORAGE_READ_BIT, VK_IMAGE_LAYOUT_UNDEFINED, false,
     false, true, 0, VK_BUFFER_USAGE_INDIRECT_BUFFER_BIT | VK_BUFFER_USAGE_STORAGE_BUFFER_BIT},
    {Access::IndirectDispatchStorageRead,
     VK_PIPELINE_STAGE_2_DRAW_INDIRECT_BIT | VK_PIPELINE_STAGE_2_COMPUTE_SHADER_BIT,
     VK_ACCESS_2_INDIRECT_COMMAND_READ_BIT | VK_ACCESS_2_SHADER_STORAGE_READ_BIT, VK_IMAGE_LAYOUT_UNDEFINED, false,
     false, true, 0, VK_BUFFER_USAGE_INDIRECT_BUFFER_BIT | VK_BUFFER_USAGE_STORAGE_BUFFER_BIT},
    {Access::IndirectDispatchStorageWrite,
     VK_PIPELINE_STAGE_2_DRAW_INDIRECT_BIT | VK_PIPELINE_STAGE_2_COMPUTE_SHADER_BIT,
     VK_ACCESS_2_INDIRECT_COMMAND_READ_BIT | VK_ACCESS_2_SHADER_STORAGE_READ_BIT | VK_ACCESS_2_SHADER_STORAGE_WRITE_BIT,
     VK_IMAGE_LAYOUT_UNDEFINED, true, false, true, 0,
     VK_BUFFER_USAGE_INDIRECT_BUFFER_BIT | VK_BUFFER_USAGE_STORAGE_BUFFER_BIT},
    {Access::VertexBufferRead, VK_PIPELINE_STAGE_2_VERTEX_ATTRIBUTE_INPUT_BIT, VK_ACCESS_2_VERTEX_ATTRIBUTE_READ_BIT,
     VK_IMAGE_LAYOUT_UNDEFINED, false, false, true, 0, VK_BUFFER_USAGE_VERTEX_BUFFER_BIT},
    {Access::IndexBufferRead, VK_PIPELINE_STAGE_2_INDEX_INPUT_BIT, VK_ACCESS_2_INDEX_READ_BIT,
     VK_IMAGE_LAYOUT_UNDEFINED, false, false, true, 0, VK_BUFFER_USAGE_INDEX_BUFFER_BIT},
    {Access::UniformRead,
     VK_PIPELINE_STAGE_2_VERTEX_SHADER_BIT | VK_PIPELINE_STAGE_2_GEOMETRY_SHADER_BIT |
         VK_PIPELINE_STAGE_2_FRAGMENT_SHADER_BIT | VK_PIPELINE_STAGE_2_COMPUTE_SHADER_BIT,
     VK_ACCESS_2_UNIFORM_READ_BIT, VK_IMAGE_LAYOUT_UNDEFINED, false, false, true, 0,
     VK_BUFFER_USAGE_UNIFORM_BUFFER_BIT},
    {Access::HostRead, VK_PIPELINE_STAGE_2_HOST_BIT, VK_ACCESS_2_HOST_READ_BIT, VK_IMAGE_LAYOUT_UNDEFINED, false, false,
     true, 0, 0},
    {Access::ShaderSampled,
     VK_PIPELINE_STAGE_2_VERTEX_SHADER_BIT | VK_PIPELINE_STAGE_2_FRAGMENT_SHADER_BIT |
         VK_PIPELINE_STAGE_2_COMPUTE_SHADER_BIT,
     VK_ACCESS_2_SHADER_SAMPLED_READ_BIT, VK_IMAGE_LAYOUT_SHADER_READ_ONLY_OPTIMAL, false, true, false,
     VK_IMAGE_USAGE_SAMPLED_BIT, 0},
};

TEST(AccessTable, EveryRowMatchesTheSpecification) {
    ASSERT_EQ(std::size(kRows), static_cast<size_t>(Access::Count) - 1) << "a row is missing from this test";
    for (const Row& row : kRows) {
        SCOPED_TRACE(accessName(row.access));
        const AccessInfo info = accessInfo(row.access);
        EXPECT_EQ(info.stages, row.stages);
        EXPECT_EQ(info.access, row.mask);
        EXPECT_EQ(info.layout, row.layout);
        EXPECT_EQ(info.writes, row.writes);
        EXPECT_EQ(info.image, row.image);
        EXPECT_EQ(info.buffer, row.buffer);
        EXPECT_EQ(info.imageUsage, row.imageUsage);
        EXPECT_EQ(info.bufferUsage, row.bufferUsage);
    }
}

TEST(AccessTable, NoneIsValidForNothing) {
    constexpr AccessInfo none = accessInfo(Access::None);
    static_assert(none.stages == VK_PIPELINE_STAGE_2_NONE && none.layout == VK_IMAGE_LAYOUT_UNDEFINED);
    EXPECT_FALSE(none.image);
    EXPECT_FALSE(none.buffer);
    EXPECT_FALSE(none.writes);
}

TEST(AccessTable, WritesFlagAgreesWithWriteBits) {
    for (uint8_t i = 0; i < static_cast<uint8_t>(Access::Count); ++i) {
        const AccessInfo info = accessInfo(static_cast<Access>(i));
        EXPECT_EQ(info.writes, (info.access & kWriteAccessMask) != 0) << accessName(static_cast<Access>(i));
    }
}

TEST(AccessTable, NamesAreTheEnumerators) {
    EXPECT_STREQ(accessName(Access::FragmentSampled), "FragmentSampled");
    EXPECT_STREQ(accessName(Access::DepthStencilSampledRead), "DepthStencilSampledRead");
    EXPECT_STREQ(accessName(Access::HostRead), "HostRead");
    EXPECT_STREQ(accessName(Access::None), "None");
    EXPECT_STREQ(accessName(Access::Count), "<invalid Access>");
}

}  // namespace
}  // namespace tavs::graph
