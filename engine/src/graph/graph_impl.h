// FrameGraph's private state, shared by the builder, compile and execute translation units.
#pragma once
#include <cstdint>
#include <functional>
#include <memory>
#include <string>
#include <unordered_map>
#include <vector>

#include "graph/frame_graph.h"
#include "graph/persistent.h"
#include "graph/sync_state.h"

namespace tavs::graph {

constexpr uint32_t kNoPass = UINT32_MAX;

enum class ResourceKind : uint8_t { Transient, Imported, Persistent };

struct Resource {
    std::string name;
    bool isImage = true;
    ResourceKind kind = ResourceKind::Transient;
    ImageDesc imageDesc;
    BufferDesc bufferDesc;
    PhysicalImage importedImage;  // Imported images
    PhysicalBuffer importedBuffer;
    PersistentImage* persistentImage = nullptr;
    PersistentBuffer* persistentBuffer = nullptr;
    SyncState initial;                        // state at the start of the frame
    bool hasFinal = false;                    // imported with a requested final state
    ImageState final;                         // layout unused for buffers
    std::vector<uint32_t> writerOf{kNoPass};  // writerOf[v]: pass that produced version v (none for v = 0)
    uint32_t version() const { return static_cast<uint32_t>(writerOf.size() - 1); }
};

// Everything one pass declared about one resource (reads and a write of the same resource in one
// pass are folded into one entry; their layouts must agree).
struct ResourceUse {
    uint32_t resource = 0;
    uint32_t inVersion = 0;       // version read, or overwritten by the write
    bool dependsOnInput = false;  // reads inVersion (read(), or a read-write access) -> keeps its writer
    bool writes = false;          // produced inVersion + 1
    VkPipelineStageFlags2 stages = VK_PIPELINE_STAGE_2_NONE;
    VkAccessFlags2 access = VK_ACCESS_2_NONE;
    VkImageLayout layout = VK_IMAGE_LAYOUT_UNDEFINED;
    VkImageUsageFlags imageUsage = 0;
    VkBufferUsageFlags bufferUsage = 0;
    Access firstAccess = Access::None;  // for messages
};

struct Pass {
    std::string name;
    std::vector<ResourceUse> uses;
    bool sideEffect = false;
    StageId stage = kNoStage;
    std::shared_ptr<void> data;
    std::function<void(PassContext&)> exec;
    const ResourceUse* find(uint32_t resource) const {
        for (const ResourceUse& u : uses)
            if (u.resource == resource) return &u;
        return nullptr;
    }
};

struct FrameGraph::Impl {
    std::vector<Resource> resources;
    std::vector<Pass> passes;
    std::vector<std::pair<uint32_t, uint32_t>> outputs;  // (resource, version)
    std::unordered_map<const void*, uint32_t> persistentIds;

    CompiledPlan plan;
    bool compiled = false;
    bool executed = false;
    // Filled by compile(): per resource, whether a kept pass uses it, the usage it needs, and its state
    // at the end of the frame (written back to persistent resources by execute()).
    std::vector<bool> used;
    std::vector<VkImageUsageFlags> imageUsage;
    std::vector<VkBufferUsageFlags> bufferUsage;
    std::vector<SyncState> endState;
    // Filled by execute(): the physical resource behind each id this frame.
    std::vector<PhysicalImage> images;
    std::vector<PhysicalBuffer> buffers;

    std::string describe(uint32_t id) const {
        const Resource& r = resources[id];
        return std::string(r.isImage ? "image '" : "buffer '") + r.name + "'";
    }
    uint32_t addResource(Resource r) {
        compiled = false;
        resources.push_back(std::move(r));
        return static_cast<uint32_t>(resources.size() - 1);
    }
    void compile();
};

}  // namespace tavs::graph
