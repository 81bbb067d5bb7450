// A failed Vulkan call's error names the entry point, whatever expression TAVS_VK was handed, and
// carries the VkResult.
#include <string>

#include <gtest/gtest.h>

#include "vk/check.h"

namespace tavs::test {
namespace {

std::string messageOf(const char* call, VkResult r) {
    try {
        vk::throwVulkan(call, r);
    } catch (const Error& e) {
        EXPECT_EQ(e.kind(), ErrorKind::Vulkan);
        EXPECT_EQ(e.vkResult(), int32_t(r));
        return e.what();
    }
    return {};
}

TEST(VulkanErrorMessage, NamesTheEntryPoint) {
    EXPECT_EQ(
        messageOf("d.vkCreateImage(ctx_.device(), &ci, ctx_.allocator(), &img.image)", VK_ERROR_OUT_OF_DEVICE_MEMORY),
        "vkCreateImage failed: VK_ERROR_OUT_OF_DEVICE_MEMORY (-2)");
    EXPECT_EQ(messageOf("ctx_->fn().vkCreatePipelineLayout(ctx_->device(), &pli, ctx_->allocator(), &layout_)",
                        VK_ERROR_OUT_OF_HOST_MEMORY),
              "vkCreatePipelineLayout failed: VK_ERROR_OUT_OF_HOST_MEMORY (-1)");
    EXPECT_EQ(messageOf("enumerate(&n, nullptr)", VK_ERROR_INITIALIZATION_FAILED),
              "enumerate failed: VK_ERROR_INITIALIZATION_FAILED (-3)");
    EXPECT_EQ(messageOf("vkMapMemory", VK_ERROR_MEMORY_MAP_FAILED),
              "vkMapMemory failed: VK_ERROR_MEMORY_MAP_FAILED (-5)");
}

}  // namespace
}  // namespace tavs::test
