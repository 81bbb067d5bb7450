#include "graph/sync_state.h"

namespace tavs::graph {

SyncState SyncState::fromExternal(VkImageLayout layout, VkPipelineStageFlags2 stages, VkAccessFlags2 access) {
    SyncState s;
    s.layout = layout;
    if (access & kWriteAccessMask) {
        s.hasWrite = true;
        s.writeStages = stages;
        s.writeAccess = access & kWriteAccessMask;
    } else {
        s.readStages = stages;
    }
    return s;
}

ImageState SyncState::toExternal() const {
    if (!hasWrite) return {layout, readStages, VK_ACCESS_2_NONE};
    // A pending layout transition alone has no write bits; MEMORY_WRITE keeps it a write so the next
    // frame's readers at other stages still get a barrier.
    VkAccessFlags2 access = writeAccess ? writeAccess : VK_ACCESS_2_MEMORY_WRITE_BIT;
    return {layout, writeStages | chainStages | readStages, access};
}

namespace {

bool covers(uint64_t have, uint64_t want) { return (want & ~have) == 0; }

void recordWrite(SyncState& s, const SyncUse& use) {
    s.hasWrite = true;
    s.available = false;
    s.writeStages = use.stages;
    s.writeAccess = use.access & kWriteAccessMask;
    s.chainStages = VK_PIPELINE_STAGE_2_NONE;
    s.visibleAccess = VK_ACCESS_2_NONE;
    s.readStages = VK_PIPELINE_STAGE_2_NONE;
}

}  // namespace

std::optional<SyncBarrier> applyUse(SyncState& s, const SyncUse& use) {
    const bool layoutChange = use.image && use.layout != s.layout;
    bool needed;
    if (layoutChange) {
        needed = true;
    } else if (use.writes) {
        needed = s.hasWrite || s.readStages != VK_PIPELINE_STAGE_2_NONE;  // WAW or WAR
    } else {
        needed = s.hasWrite && !(covers(s.chainStages, use.stages) && covers(s.visibleAccess, use.access));  // RAW
    }

    if (!needed) {
        if (use.writes) {
            recordWrite(s, use);  // first access of a resource with no history
        } else {
            s.readStages |= use.stages;
        }
        return std::nullopt;
    }

    SyncBarrier b{};
    if (s.hasWrite && !s.available) {
        b.srcStages = s.writeStages;
        b.srcAccess = s.writeAccess;
    } else {
        // Everything since the write is ordered after it through earlier barriers (execution
        // dependency chain), so waiting on those stages is enough; no memory to make available.
        b.srcStages = s.chainStages | s.readStages;
        b.srcAccess = VK_ACCESS_2_NONE;
    }
    b.dstStages = use.stages;
    b.dstAccess = use.access;
    b.oldLayout = use.image ? s.layout : VK_IMAGE_LAYOUT_UNDEFINED;
    b.newLayout = use.image ? use.layout : VK_IMAGE_LAYOUT_UNDEFINED;

    if (use.writes) {
        recordWrite(s, use);
    } else if (layoutChange) {
        // The transition is itself a write, visible only to this barrier's destination.
        s.hasWrite = true;
        s.available = true;
        s.chainStages = use.stages;
        s.visibleAccess = use.access;
        s.readStages = use.stages;
    } else {
        s.available = true;
        s.chainStages |= use.stages;
        s.visibleAccess |= use.access;
        s.readStages |= use.stages;
    }
    if (use.image) s.layout = use.layout;
    return b;
}

}  // namespace tavs::graph
