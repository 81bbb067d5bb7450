// Per-resource synchronisation tracking: given what has happened to a resource so far and the next
// access, decide whether a barrier is needed and what it is. Images and buffers share it (buffers
// simply never change layout). Internal to the graph.
#pragma once
#include <optional>

#include <vulkan/vulkan.h>

#include "graph/frame_graph.h"

namespace tavs::graph {

struct SyncUse {
    VkPipelineStageFlags2 stages = VK_PIPELINE_STAGE_2_NONE;
    VkAccessFlags2 access = VK_ACCESS_2_NONE;
    VkImageLayout layout = VK_IMAGE_LAYOUT_UNDEFINED;  // ignored for buffers
    bool writes = false;
    bool image = true;
};

struct SyncBarrier {
    VkPipelineStageFlags2 srcStages, dstStages;
    VkAccessFlags2 srcAccess, dstAccess;
    VkImageLayout oldLayout, newLayout;
};

// Granite-style tracking. A write must be made available once (srcAccess = the write's access) and
// visible to every later reader's stage/access; a reader already covered by an earlier barrier needs
// nothing (read-after-read), one at a new stage gets its own barrier chained after the earlier ones.
// A later write or layout transition waits for every reader since the last write with srcAccess 0
// (write-after-read needs only an execution dependency).
struct SyncState {
    VkImageLayout layout = VK_IMAGE_LAYOUT_UNDEFINED;
    bool hasWrite = false;   // a write (or layout transition) that later accesses must be ordered after
    bool available = false;  // a barrier has already made that write available
    VkPipelineStageFlags2 writeStages = VK_PIPELINE_STAGE_2_NONE;
    VkAccessFlags2 writeAccess = VK_ACCESS_2_NONE;                 // write bits only
    VkPipelineStageFlags2 chainStages = VK_PIPELINE_STAGE_2_NONE;  // dst stages of barriers since the write
    VkAccessFlags2 visibleAccess = VK_ACCESS_2_NONE;               // accesses the write is visible to
    VkPipelineStageFlags2 readStages = VK_PIPELINE_STAGE_2_NONE;   // readers since the last write

    // A state handed in from outside (imported or persistent): access with write bits = a pending write.
    static SyncState fromExternal(VkImageLayout layout, VkPipelineStageFlags2 stages, VkAccessFlags2 access);
    // The state to hand to the next frame: everything it must wait for, and a pending write's access.
    ImageState toExternal() const;
};

// Applies `use` to `state`; returns the barrier that must precede it, if any.
std::optional<SyncBarrier> applyUse(SyncState& state, const SyncUse& use);

}  // namespace tavs::graph
