// The public Status an internal error becomes, decided by its kind and VkResult only (api/status_for.h):
// the whole table, and the VkResult a failed TAVS_VK call carries into it.
#include <gtest/gtest.h>
#include <vulkan/vulkan.h>

#include "api/status_for.h"
#include "vk/check.h"

namespace tavs::test {
namespace {

// Results that name the outcome whatever the kind.
struct ByResult {
    VkResult result;
    Status status;
};
constexpr ByResult kByResult[] = {
    {VK_ERROR_DEVICE_LOST, Status::DeviceLost},
    {VK_ERROR_OUT_OF_HOST_MEMORY, Status::OutOfMemory},
    {VK_ERROR_OUT_OF_DEVICE_MEMORY, Status::OutOfMemory},
    {VK_ERROR_FEATURE_NOT_PRESENT, Status::Unsupported},
    {VK_ERROR_EXTENSION_NOT_PRESENT, Status::Unsupported},
    {VK_ERROR_FORMAT_NOT_SUPPORTED, Status::Unsupported},
};

// Any other result (VK_SUCCESS: no call failed): the kind decides.
constexpr VkResult kOtherResults[] = {
    VK_SUCCESS,       VK_ERROR_INITIALIZATION_FAILED, VK_ERROR_OUT_OF_POOL_MEMORY, VK_ERROR_TOO_MANY_OBJECTS,
    VK_ERROR_UNKNOWN, VK_ERROR_VALIDATION_FAILED_EXT};

struct ByKind {
    ErrorKind kind;
    Status status;
};
constexpr ByKind kByKind[] = {
    {ErrorKind::BadInput, Status::InvalidArgument},
    {ErrorKind::Unsupported, Status::Unsupported},
    {ErrorKind::Vulkan, Status::VulkanError},
    {ErrorKind::Runtime, Status::InternalError},
};

TEST(StatusFor, ResultsThatNameTheOutcomeWinOverTheKind) {
    for (const ByKind& k : kByKind)
        for (const ByResult& r : kByResult)
            EXPECT_EQ(statusFor(Error(k.kind, "m", r.result)), r.status)
                << "kind " << int(k.kind) << ", VkResult " << int(r.result);
}

TEST(StatusFor, OtherwiseTheKindDecides) {
    for (const ByKind& k : kByKind)
        for (VkResult r : kOtherResults)
            EXPECT_EQ(statusFor(Error(k.kind, "m", r)), k.status) << "kind " << int(k.kind) << ", VkResult " << int(r);
}

TEST(StatusFor, TheMessageDoesNotMatter) {
    EXPECT_EQ(statusFor(Error(ErrorKind::Vulkan, "VK_ERROR_DEVICE_LOST: the device lacks OUT_OF_MEMORY")),
              Status::VulkanError);
    EXPECT_EQ(statusFor(Error(ErrorKind::Runtime, "")), Status::InternalError);
}

TEST(StatusFor, AFailedVulkanCallCarriesItsResult) {
    try {
        TAVS_VK(VK_ERROR_OUT_OF_DEVICE_MEMORY);
        FAIL() << "TAVS_VK did not throw";
    } catch (const Error& e) {
        EXPECT_EQ(e.kind(), ErrorKind::Vulkan);
        EXPECT_EQ(e.vkResult(), int32_t(VK_ERROR_OUT_OF_DEVICE_MEMORY));
        EXPECT_EQ(statusFor(e), Status::OutOfMemory);
    }
    try {
        vk::check(VK_ERROR_DEVICE_LOST, "d.vkQueueSubmit2(queue, 1, &submit, fence)");
        FAIL() << "vk::check did not throw";
    } catch (const Error& e) {
        EXPECT_EQ(e.vkResult(), int32_t(VK_ERROR_DEVICE_LOST));
        EXPECT_EQ(statusFor(e), Status::DeviceLost);
    }
    EXPECT_EQ(Error(ErrorKind::Runtime, "no call failed").vkResult(), int32_t(VK_SUCCESS));
}

}  // namespace
}  // namespace tavs::test
