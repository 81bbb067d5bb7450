// Per-pass GPU timestamps (bgfx-style): a ring of query pools, one per frame in flight plus one, each
// holding a begin/end pair per pass. A frame's results are read back only once they are available
// (non-blocking vkGetQueryPoolResults with availability), never stalling the CPU, and are tagged with
// their frame number. Ticks are masked to timestampValidBits and scaled by timestampPeriod.
#pragma once
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include <vulkan/vulkan.h>

#include "graph/backend.h"

namespace tavs::vk {

class Context;

struct PassTiming {
    std::string name;
    graph::StageId stage = graph::kNoStage;  // the stage the pass declared
    double beginMs = 0.0;                    // relative to the frame's first timestamp
    double endMs = 0.0;
    double ms() const { return endMs - beginMs; }
};

struct FrameTimings {
    uint64_t frame = 0;
    std::vector<PassTiming> passes;  // in execution order; passes that did not run are absent
    double gpuMs = 0.0;              // first begin to last end
};

class GpuTimer {
public:
    GpuTimer(const Context& ctx, uint32_t framesInFlight, uint32_t maxPasses = 64);
    ~GpuTimer();
    GpuTimer(const GpuTimer&) = delete;
    GpuTimer& operator=(const GpuTimer&) = delete;

    // Starts recording frame `frame`: collects whatever finished, then reuses the oldest pool. The
    // caller guarantees (frames-in-flight fencing) that the pool being reused is no longer executing.
    void beginFrame(uint64_t frame);
    void writeBegin(VkCommandBuffer cmd, uint32_t slot, const std::string& name, graph::StageId stage);
    void writeEnd(VkCommandBuffer cmd, uint32_t slot);
    // Polls every pending frame without waiting and keeps the newest completed one.
    void collect();
    const std::optional<FrameTimings>& lastCompleted() const { return last_; }

private:
    void release();
    struct Slot {
        VkQueryPool pool = VK_NULL_HANDLE;
        bool pending = false;
        uint64_t frame = 0;
        std::vector<std::string> names;  // by pass slot
        std::vector<graph::StageId> stages;
        std::vector<bool> used;
    };
    bool tryRead(Slot& s);

    const Context& ctx_;
    uint32_t maxPasses_;
    std::vector<Slot> ring_;
    Slot* current_ = nullptr;
    uint64_t mask_;
    std::optional<FrameTimings> last_;
};

}  // namespace tavs::vk
