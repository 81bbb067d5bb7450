// Owned-device path only (tools, tests): a command pool with one command buffer per frame in flight,
// each with a fence. The host path never uses this: the host records tavs into its own command buffers.
#pragma once
#include <vector>

#include <vulkan/vulkan.h>

namespace tavs::vk {

class Context;

class CommandRunner {
public:
    explicit CommandRunner(const Context& ctx, uint32_t framesInFlight = 1);
    ~CommandRunner();
    CommandRunner(const CommandRunner&) = delete;
    CommandRunner& operator=(const CommandRunner&) = delete;

    // Waits for the slot's previous submission, then begins its command buffer (dropping the commands of
    // a frame that was begun and never submitted).
    VkCommandBuffer begin(uint64_t frame);
    void submit();    // ends and submits the command buffer begun last
    void waitIdle();  // waits for every slot's fence
    uint32_t framesInFlight() const { return uint32_t(slots_.size()); }

private:
    void release();
    struct Slot {
        VkCommandBuffer cmd = VK_NULL_HANDLE;
        VkFence fence = VK_NULL_HANDLE;
        bool submitted = false;
        bool recording = false;  // begun and not yet ended
    };
    const Context& ctx_;
    VkCommandPool pool_ = VK_NULL_HANDLE;
    std::vector<Slot> slots_;
    Slot* current_ = nullptr;
};

}  // namespace tavs::vk
