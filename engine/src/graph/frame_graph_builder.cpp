// Declaration side of the frame graph: passes, resources, versioned reads and writes, outputs.
#include <utility>

#include "graph/graph_impl.h"

namespace tavs::graph {

namespace {

// Read-write accesses whose earlier contents matter: the write also depends on the version before it.
bool keepsContents(Access a) {
    return a == Access::ColorReadWrite || a == Access::ComputeStorageReadWrite || a == Access::DepthStencilReadWrite;
}

std::string accessStr(Access a) { return std::string("Access::") + accessName(a); }

uint32_t declare(FrameGraph::Impl& g, uint32_t passIndex, uint32_t id, uint32_t version, Access a, bool isImage,
                 bool write) {
    Pass& pass = g.passes[passIndex];
    auto fail = [&](const std::string& message) { throw GraphError("pass '" + pass.name + "': " + message); };
    const char* call = write ? "write()" : "read()";
    if (id >= g.resources.size() || g.resources[id].isImage != isImage)
        fail(std::string(call) + " of an invalid " + (isImage ? "image" : "buffer") + " handle");
    Resource& r = g.resources[id];
    const std::string what = g.describe(id);

    const AccessInfo info = accessInfo(a);
    if (a >= Access::Count || !(isImage ? info.image : info.buffer))
        fail(accessStr(a) + " is not valid for an " + (isImage ? "image" : "buffer") + " (" + what + ")");
    if (write && !info.writes)
        fail(std::string(call) + " of " + what + " with " + accessStr(a) + ", which only reads (use read())");
    if (!write && info.writes)
        fail(std::string(call) + " of " + what + " with " + accessStr(a) + ", which writes (use write())");

    ResourceUse* existing = nullptr;
    for (ResourceUse& u : pass.uses)
        if (u.resource == id) existing = &u;
    // Checked before staleness: after its own write the pass's old handle is stale, which would hide
    // the real mistake.
    if (existing && existing->writes)
        fail(write ? "writes " + what + " twice (declare one read-write access instead)"
                   : "reads " + what + " after writing it in the same pass (use a read-write access)");
    if (version != r.version())
        fail("stale handle for " + what + ": handle version " + std::to_string(version) + ", current version " +
             std::to_string(r.version()));
    const bool reads = !write || keepsContents(a);
    if (reads && r.kind == ResourceKind::Transient && version == 0)
        fail(std::string(write ? "keeps the contents of " : "reads ") + what + " (" + accessStr(a) +
             ") but no earlier pass wrote it");
    if (existing && isImage && existing->layout != info.layout)
        fail("uses " + what + " as " + accessStr(existing->firstAccess) + " and " + accessStr(a) +
             ", which need different layouts");

    if (!existing) {
        pass.uses.push_back(ResourceUse{});
        existing = &pass.uses.back();
        existing->resource = id;
        existing->inVersion = version;
        existing->layout = isImage ? info.layout : VK_IMAGE_LAYOUT_UNDEFINED;
        existing->firstAccess = a;
    }
    existing->dependsOnInput |= reads;
    existing->writes |= write;
    existing->stages |= info.stages;
    existing->access |= info.access;
    existing->imageUsage |= info.imageUsage;
    existing->bufferUsage |= info.bufferUsage;
    g.compiled = false;
    if (!write) return version;
    r.writerOf.push_back(passIndex);
    return r.version();
}

void checkHandle(const FrameGraph::Impl& g, uint32_t id, bool isImage, const char* call) {
    if (id >= g.resources.size() || g.resources[id].isImage != isImage)
        throw GraphError(std::string(call) + ": invalid " + (isImage ? "image" : "buffer") + " handle");
}

}  // namespace

// ---- PassBuilder ----

ImageHandle PassBuilder::createImage(const std::string& name, const ImageDesc& desc) {
    FrameGraph::Impl& g = *graph_.impl_;
    if (desc.format == VK_FORMAT_UNDEFINED || desc.width == 0 || desc.height == 0)
        throw GraphError("pass '" + g.passes[pass_].name + "': createImage('" + name +
                         "') needs a format and a non-zero size");
    Resource r;
    r.name = name;
    r.imageDesc = desc;
    return {g.addResource(std::move(r)), 0};
}

BufferHandle PassBuilder::createBuffer(const std::string& name, const BufferDesc& desc) {
    FrameGraph::Impl& g = *graph_.impl_;
    if (desc.size == 0)
        throw GraphError("pass '" + g.passes[pass_].name + "': createBuffer('" + name + "') needs a non-zero size");
    Resource r;
    r.name = name;
    r.isImage = false;
    r.bufferDesc = desc;
    return {g.addResource(std::move(r)), 0};
}

ImageHandle PassBuilder::read(ImageHandle h, Access a) {
    return {h.id, declare(*graph_.impl_, pass_, h.id, h.version, a, true, false)};
}
ImageHandle PassBuilder::write(ImageHandle h, Access a) {
    return {h.id, declare(*graph_.impl_, pass_, h.id, h.version, a, true, true)};
}
BufferHandle PassBuilder::read(BufferHandle h, Access a) {
    return {h.id, declare(*graph_.impl_, pass_, h.id, h.version, a, false, false)};
}
BufferHandle PassBuilder::write(BufferHandle h, Access a) {
    return {h.id, declare(*graph_.impl_, pass_, h.id, h.version, a, false, true)};
}
void PassBuilder::sideEffect() {
    graph_.impl_->passes[pass_].sideEffect = true;
    graph_.impl_->compiled = false;
}
void PassBuilder::stage(StageId id) {
    if (id == kNoStage) throw GraphError("pass '" + graph_.impl_->passes[pass_].name + "': invalid stage id");
    graph_.impl_->passes[pass_].stage = id;
    graph_.impl_->compiled = false;
}

// ---- FrameGraph: declaration ----

FrameGraph::FrameGraph() : impl_(std::make_unique<Impl>()) {}
FrameGraph::~FrameGraph() = default;

uint32_t FrameGraph::beginPass(const std::string& name) {
    impl_->compiled = false;
    impl_->passes.push_back(Pass{});
    impl_->passes.back().name = name;
    return static_cast<uint32_t>(impl_->passes.size() - 1);
}

void FrameGraph::endPass(uint32_t index, std::shared_ptr<void> data, std::function<void(PassContext&)> exec) {
    impl_->passes[index].data = std::move(data);
    impl_->passes[index].exec = std::move(exec);
}

ImageHandle FrameGraph::importImage(const std::string& name, const PhysicalImage& image, ImageState current,
                                    ImageState final) {
    if (image.image == VK_NULL_HANDLE) throw GraphError("importImage('" + name + "'): null VkImage");
    // The barrier's aspect mask comes from the format, so it must be known.
    if (image.desc.format == VK_FORMAT_UNDEFINED)
        throw GraphError("importImage('" + name + "'): desc.format must be set");
    Resource r;
    r.name = name;
    r.kind = ResourceKind::Imported;
    r.imageDesc = image.desc;
    r.importedImage = image;
    r.initial = SyncState::fromExternal(current.layout, current.stages, current.access);
    r.hasFinal = final.layout != VK_IMAGE_LAYOUT_UNDEFINED;
    r.final = final;
    return {impl_->addResource(std::move(r)), 0};
}

BufferHandle FrameGraph::importBuffer(const std::string& name, const PhysicalBuffer& buffer,
                                      VkPipelineStageFlags2 stages, VkAccessFlags2 access,
                                      VkPipelineStageFlags2 finalStages, VkAccessFlags2 finalAccess) {
    if (buffer.buffer == VK_NULL_HANDLE) throw GraphError("importBuffer('" + name + "'): null VkBuffer");
    Resource r;
    r.name = name;
    r.isImage = false;
    r.kind = ResourceKind::Imported;
    r.bufferDesc = {buffer.size};
    r.importedBuffer = buffer;
    r.initial = SyncState::fromExternal(VK_IMAGE_LAYOUT_UNDEFINED, stages, access);
    r.hasFinal = finalStages != VK_PIPELINE_STAGE_2_NONE || finalAccess != VK_ACCESS_2_NONE;
    r.final = {VK_IMAGE_LAYOUT_UNDEFINED, finalStages, finalAccess};
    return {impl_->addResource(std::move(r)), 0};
}

ImageHandle FrameGraph::usePersistent(PersistentImage& image) {
    if (!image.exists())
        throw GraphError("usePersistent: persistent image '" + image.name() + "' does not exist (call ensure() first)");
    // Using the same persistent image again returns its current version (setup code may look it up twice).
    if (auto it = impl_->persistentIds.find(&image); it != impl_->persistentIds.end())
        return {it->second, impl_->resources[it->second].version()};
    Resource r;
    r.name = image.name();
    r.kind = ResourceKind::Persistent;
    r.imageDesc = image.physical().desc;
    r.persistentImage = &image;
    r.initial = SyncState::fromExternal(image.state().layout, image.state().stages, image.state().access);
    uint32_t id = impl_->addResource(std::move(r));
    impl_->persistentIds.emplace(&image, id);
    return {id, 0};
}

BufferHandle FrameGraph::usePersistent(PersistentBuffer& buffer) {
    if (buffer.physical().buffer == VK_NULL_HANDLE)
        throw GraphError("usePersistent: persistent buffer '" + buffer.name() +
                         "' does not exist (call ensure() first)");
    if (auto it = impl_->persistentIds.find(&buffer); it != impl_->persistentIds.end())
        return {it->second, impl_->resources[it->second].version()};
    Resource r;
    r.name = buffer.name();
    r.isImage = false;
    r.kind = ResourceKind::Persistent;
    r.bufferDesc = {buffer.physical().size};
    r.persistentBuffer = &buffer;
    r.initial = SyncState::fromExternal(VK_IMAGE_LAYOUT_UNDEFINED, buffer.stages(), buffer.access());
    uint32_t id = impl_->addResource(std::move(r));
    impl_->persistentIds.emplace(&buffer, id);
    return {id, 0};
}

void FrameGraph::markOutput(ImageHandle h) {
    checkHandle(*impl_, h.id, true, "markOutput");
    impl_->outputs.emplace_back(h.id, h.version);
    impl_->compiled = false;
}
void FrameGraph::markOutput(BufferHandle h) {
    checkHandle(*impl_, h.id, false, "markOutput");
    impl_->outputs.emplace_back(h.id, h.version);
    impl_->compiled = false;
}

const std::string& FrameGraph::resourceName(uint32_t id) const {
    if (id >= impl_->resources.size()) throw GraphError("resourceName: no resource " + std::to_string(id));
    return impl_->resources[id].name;
}
size_t FrameGraph::passCount() const { return impl_->passes.size(); }

const CompiledPlan& FrameGraph::plan() const {
    if (!impl_->compiled) throw GraphError("plan() before compile()");
    return impl_->plan;
}
void FrameGraph::compile() { impl_->compile(); }

}  // namespace tavs::graph
