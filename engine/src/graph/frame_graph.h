// The frame graph: passes declare what they read and write with typed, versioned handles; compile()
// culls passes whose results nothing uses, checks that the rest run in declaration order and derives
// every layout transition and memory barrier from the access table (access.h); execute() records into
// a command buffer through a Backend (Vulkan, or a null backend in the unit tests). Built anew every
// frame (Filament-style); persistent resources (persistent.h) carry images and their sync state across
// frames.
#pragma once
#include <cstdint>
#include <functional>
#include <memory>
#include <string>
#include <vector>

#include <vulkan/vulkan.h>

#include "core/error.h"
#include "graph/access.h"
#include "graph/backend.h"

namespace tavs::graph {

struct ImageTag {};
struct BufferTag {};

// A handle names one *version* of a resource. write() returns the next version; using an old
// version after it was superseded is an error (GraphError names the pass and the resource).
template <class Tag>
struct Handle {
    uint32_t id = UINT32_MAX;
    uint32_t version = 0;
    bool valid() const { return id != UINT32_MAX; }
    friend bool operator==(const Handle&, const Handle&) = default;
};
using ImageHandle = Handle<ImageTag>;
using BufferHandle = Handle<BufferTag>;

class GraphError : public Error {
public:
    explicit GraphError(const std::string& m) : Error(ErrorKind::Runtime, m) {}
};

class PersistentImage;
class PersistentBuffer;

class PassBuilder {
public:
    ImageHandle createImage(const std::string& name, const ImageDesc& desc);  // transient, one frame
    BufferHandle createBuffer(const std::string& name, const BufferDesc& desc);
    ImageHandle read(ImageHandle h, Access a);
    ImageHandle write(ImageHandle h, Access a);  // returns the new version; read-write accesses too
    BufferHandle read(BufferHandle h, Access a);
    BufferHandle write(BufferHandle h, Access a);
    void sideEffect();       // never culled (e.g. a readback)
    void stage(StageId id);  // required: compile() fails on a pass that declares none

private:
    friend class FrameGraph;
    PassBuilder(class FrameGraph& g, uint32_t pass) : graph_(g), pass_(pass) {}
    class FrameGraph& graph_;
    uint32_t pass_;
};

// What a pass's record function sees: the command buffer and the physical resources behind handles.
class PassContext {
public:
    VkCommandBuffer cmd() const { return cmd_; }
    const PhysicalImage& image(ImageHandle h) const;
    const PhysicalBuffer& buffer(BufferHandle h) const;
    uint64_t frameNumber() const { return frame_; }

private:
    friend class FrameGraph;
    PassContext(const class FrameGraph& g, VkCommandBuffer cmd, uint64_t frame, uint32_t pass)
        : graph_(g), cmd_(cmd), frame_(frame), pass_(pass) {}
    const class FrameGraph& graph_;
    VkCommandBuffer cmd_;
    uint64_t frame_;
    uint32_t pass_;  // the declared pass being recorded: only its declared resources may be looked up
};

// One barrier batch emitted before a pass (or at the end of the frame for exported resources).
struct ImageBarrier {
    uint32_t resource;  // graph resource id
    VkPipelineStageFlags2 srcStages, dstStages;
    VkAccessFlags2 srcAccess, dstAccess;
    VkImageLayout oldLayout, newLayout;
};
struct BufferBarrier {
    uint32_t resource;
    VkPipelineStageFlags2 srcStages, dstStages;
    VkAccessFlags2 srcAccess, dstAccess;
};
struct CompiledPass {
    uint32_t pass;  // index into the declared passes
    std::string name;
    StageId stage = kNoStage;
    std::vector<ImageBarrier> imageBarriers;
    std::vector<BufferBarrier> bufferBarriers;
};
struct CompiledPlan {
    std::vector<CompiledPass> passes;              // execution order, culled passes absent
    std::vector<std::string> culled;               // names of culled passes
    std::vector<ImageBarrier> finalImageBarriers;  // bring imported images into their requested final state
    std::vector<BufferBarrier> finalBufferBarriers;
};

// The state an imported image arrives in and the state it must be left in.
struct ImageState {
    VkImageLayout layout = VK_IMAGE_LAYOUT_UNDEFINED;
    VkPipelineStageFlags2 stages = VK_PIPELINE_STAGE_2_NONE;
    VkAccessFlags2 access = VK_ACCESS_2_NONE;
};

class FrameGraph {
public:
    FrameGraph();
    ~FrameGraph();
    FrameGraph(const FrameGraph&) = delete;
    FrameGraph& operator=(const FrameGraph&) = delete;

    // setup(builder, data) declares; exec(ctx, data) records. Data lives as long as the graph.
    template <class Data, class Setup, class Exec>
    const Data& addPass(const std::string& name, Setup&& setup, Exec&& exec) {
        auto holder = std::make_shared<Data>();
        uint32_t index = beginPass(name);
        PassBuilder b(*this, index);
        setup(b, *holder);
        Data* raw = holder.get();
        endPass(index, holder, [raw, e = std::forward<Exec>(exec)](PassContext& ctx) { e(ctx, *raw); });
        return *raw;
    }

    // An image the host owns: it arrives in `current` and is left in `final` (the graph emits the
    // transition at the end of the frame; final.layout UNDEFINED = leave it as the last pass used it).
    ImageHandle importImage(const std::string& name, const PhysicalImage& image, ImageState current, ImageState final);
    // A host buffer: it arrives after (stages, access) and, when a final stage or access is given, is
    // left visible to it (e.g. HOST / HOST_READ for a readback after the frame's fence).
    BufferHandle importBuffer(const std::string& name, const PhysicalBuffer& buffer, VkPipelineStageFlags2 stages,
                              VkAccessFlags2 access, VkPipelineStageFlags2 finalStages = VK_PIPELINE_STAGE_2_NONE,
                              VkAccessFlags2 finalAccess = VK_ACCESS_2_NONE);
    // A persistent image: its physical image and sync state survive the frame; written versions are
    // never culled (the next frame may read them). Its state is updated in place by execute().
    ImageHandle usePersistent(PersistentImage& image);
    BufferHandle usePersistent(PersistentBuffer& buffer);

    // Mark a resource version as an output of the frame: passes contributing to it are kept.
    void markOutput(ImageHandle h);
    void markOutput(BufferHandle h);

    void compile();                    // throws GraphError (also for a pass without a stage)
    const CompiledPlan& plan() const;  // valid after compile()
    // Creates transient physical resources (from the backend's pool), records every kept pass with its
    // barriers, timestamps and debug label, and updates persistent and imported resource states.
    void execute(Backend& backend, VkCommandBuffer cmd, uint64_t frameNumber);

    const std::string& resourceName(uint32_t id) const;
    size_t passCount() const;

    struct Impl;

private:
    friend class PassBuilder;
    friend class PassContext;
    uint32_t beginPass(const std::string& name);
    void endPass(uint32_t index, std::shared_ptr<void> data, std::function<void(PassContext&)> exec);
    std::unique_ptr<Impl> impl_;
};

}  // namespace tavs::graph
