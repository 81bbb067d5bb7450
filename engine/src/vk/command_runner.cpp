#include "vk/command_runner.h"

#include "vk/check.h"
#include "vk/context.h"

namespace tavs::vk {

CommandRunner::CommandRunner(const Context& ctx, uint32_t framesInFlight) : ctx_(ctx) {
    if (!ctx.ownsDevice() || !ctx.queue())
        throw Error(ErrorKind::Runtime, "CommandRunner needs a device owned by tavs");
    const auto& d = ctx.fn();
    VkCommandPoolCreateInfo pi{VK_STRUCTURE_TYPE_COMMAND_POOL_CREATE_INFO};
    pi.flags = VK_COMMAND_POOL_CREATE_RESET_COMMAND_BUFFER_BIT;
    pi.queueFamilyIndex = ctx.queueFamily();
    TAVS_VK(d.vkCreateCommandPool(ctx.device(), &pi, ctx.allocator(), &pool_));
    slots_.resize(framesInFlight ? framesInFlight : 1);
    try {
        for (auto& s : slots_) {
            VkCommandBufferAllocateInfo ai{VK_STRUCTURE_TYPE_COMMAND_BUFFER_ALLOCATE_INFO};
            ai.commandPool = pool_;
            ai.level = VK_COMMAND_BUFFER_LEVEL_PRIMARY;
            ai.commandBufferCount = 1;
            TAVS_VK(d.vkAllocateCommandBuffers(ctx.device(), &ai, &s.cmd));
            VkFenceCreateInfo fi{VK_STRUCTURE_TYPE_FENCE_CREATE_INFO};
            TAVS_VK(d.vkCreateFence(ctx.device(), &fi, ctx.allocator(), &s.fence));
        }
    } catch (...) {
        release();  // the destructor does not run for a constructor that throws
        throw;
    }
}

CommandRunner::~CommandRunner() { release(); }

void CommandRunner::release() {
    const auto& d = ctx_.fn();
    for (auto& s : slots_) {
        if (s.submitted) d.vkWaitForFences(ctx_.device(), 1, &s.fence, VK_TRUE, UINT64_MAX);
        if (s.fence) d.vkDestroyFence(ctx_.device(), s.fence, ctx_.allocator());
    }
    slots_.clear();
    if (pool_) d.vkDestroyCommandPool(ctx_.device(), pool_, ctx_.allocator());
    pool_ = VK_NULL_HANDLE;
}

VkCommandBuffer CommandRunner::begin(uint64_t frame) {
    const auto& d = ctx_.fn();
    Slot& s = slots_[frame % slots_.size()];
    if (s.submitted) {
        TAVS_VK(d.vkWaitForFences(ctx_.device(), 1, &s.fence, VK_TRUE, UINT64_MAX));
        TAVS_VK(d.vkResetFences(ctx_.device(), 1, &s.fence));
        s.submitted = false;
    }
    if (s.recording) {  // a frame abandoned by a failure while it was recorded: drop its commands
        TAVS_VK(d.vkResetCommandBuffer(s.cmd, 0));
        s.recording = false;
    }
    VkCommandBufferBeginInfo bi{VK_STRUCTURE_TYPE_COMMAND_BUFFER_BEGIN_INFO};
    bi.flags = VK_COMMAND_BUFFER_USAGE_ONE_TIME_SUBMIT_BIT;
    TAVS_VK(d.vkBeginCommandBuffer(s.cmd, &bi));
    s.recording = true;
    current_ = &s;
    return s.cmd;
}

void CommandRunner::submit() {
    if (!current_) throw Error(ErrorKind::Runtime, "CommandRunner::submit without begin");
    const auto& d = ctx_.fn();
    TAVS_VK(d.vkEndCommandBuffer(current_->cmd));
    current_->recording = false;  // executable now (a failed submit leaves it so; begin() re-begins it)
    VkCommandBufferSubmitInfo ci{VK_STRUCTURE_TYPE_COMMAND_BUFFER_SUBMIT_INFO};
    ci.commandBuffer = current_->cmd;
    VkSubmitInfo2 si{VK_STRUCTURE_TYPE_SUBMIT_INFO_2};
    si.commandBufferInfoCount = 1;
    si.pCommandBufferInfos = &ci;
    TAVS_VK(d.vkQueueSubmit2(ctx_.queue(), 1, &si, current_->fence));
    current_->submitted = true;
    current_ = nullptr;
}

void CommandRunner::waitIdle() {
    const auto& d = ctx_.fn();
    for (auto& s : slots_) {
        if (!s.submitted) continue;
        TAVS_VK(d.vkWaitForFences(ctx_.device(), 1, &s.fence, VK_TRUE, UINT64_MAX));
        TAVS_VK(d.vkResetFences(ctx_.device(), 1, &s.fence));
        s.submitted = false;
    }
}

}  // namespace tavs::vk
