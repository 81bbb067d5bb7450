// Counts samples that pass the stencil test of up to kRanges draws per frame (occlusion queries, summed),
// read back without stalling from a ring of query pools, like GpuTimer. The temporal method uses it to measure
// how much of the screen its motion mask covered.
#pragma once
#include <cstdint>
#include <optional>
#include <vector>

#include <vulkan/vulkan.h>

namespace tavs::vk {

class Context;

struct OcclusionResult {
    uint64_t frame = 0;
    uint64_t samples = 0;
    uint64_t pixels = 0;  // the frame's pixel count, for a coverage fraction
};

class OcclusionCounter {
public:
    OcclusionCounter(const Context& ctx, uint32_t framesInFlight);
    ~OcclusionCounter();
    OcclusionCounter(const OcclusionCounter&) = delete;
    OcclusionCounter& operator=(const OcclusionCounter&) = delete;

    void beginFrame(uint64_t frame, uint64_t pixels);  // collects finished results, selects this frame's pool
    // Around one draw (inside rendering); a frame may count kRanges draws, which add up.
    static constexpr uint32_t kRanges = 2;
    void begin(VkCommandBuffer cmd);
    void end(VkCommandBuffer cmd);
    void collect();
    const std::optional<OcclusionResult>& lastCompleted() const { return last_; }

private:
    void release();
    struct Slot {
        VkQueryPool pool = VK_NULL_HANDLE;
        uint64_t frame = 0;
        uint64_t pixels = 0;
        uint32_t used = 0;  // queries begun this frame
        bool pending = false;
    };
    const Context& ctx_;
    std::vector<Slot> ring_;
    Slot* current_ = nullptr;
    std::optional<OcclusionResult> last_;
};

}  // namespace tavs::vk
