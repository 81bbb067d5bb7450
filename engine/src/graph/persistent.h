// Resources that survive across frames: history images (the previous frame's scattering), stencil
// attachments, readback buffers. They own their physical resource and its sync state, are recreated
// when their description changes (resize; the contents are then invalid), and are never aliased.
#pragma once
#include <string>

#include "graph/backend.h"
#include "graph/frame_graph.h"

namespace tavs::graph {

// Creates and destroys persistent physical resources (implemented by the Vulkan backend and the null one).
class PersistentAllocator {
public:
    virtual ~PersistentAllocator() = default;
    virtual PhysicalImage createImage(const ImageDesc& desc, VkImageUsageFlags usage, const std::string& name) = 0;
    virtual void destroyImage(PhysicalImage& image) = 0;
    virtual PhysicalBuffer createBuffer(const BufferDesc& desc, VkBufferUsageFlags usage, bool hostVisible,
                                        const std::string& name) = 0;
    virtual void destroyBuffer(PhysicalBuffer& buffer) = 0;
};

class PersistentImage {
public:
    PersistentImage(std::string name, VkImageUsageFlags usage) : name_(std::move(name)), usage_(usage) {}
    ~PersistentImage();  // destroys through the allocator that created it, if any
    PersistentImage(const PersistentImage&) = delete;
    PersistentImage& operator=(const PersistentImage&) = delete;

    // Creates the image on first use and recreates it when desc differs (its contents are then
    // invalid: valid() becomes false and the state is reset to UNDEFINED).
    void ensure(PersistentAllocator& alloc, const ImageDesc& desc);
    void release();
    bool exists() const { return image_.image != VK_NULL_HANDLE; }
    // Whether the contents hold meaningful data from an earlier frame.
    bool valid() const { return valid_; }
    void setValid(bool v) { valid_ = v; }
    const PhysicalImage& physical() const { return image_; }
    const std::string& name() const { return name_; }
    ImageState& state() { return state_; }
    const ImageState& state() const { return state_; }

private:
    std::string name_;
    VkImageUsageFlags usage_;
    PhysicalImage image_{};
    PersistentAllocator* alloc_ = nullptr;
    ImageState state_{};
    bool valid_ = false;
};

class PersistentBuffer {
public:
    PersistentBuffer(std::string name, VkBufferUsageFlags usage, bool hostVisible)
        : name_(std::move(name)), usage_(usage), hostVisible_(hostVisible) {}
    ~PersistentBuffer();
    PersistentBuffer(const PersistentBuffer&) = delete;
    PersistentBuffer& operator=(const PersistentBuffer&) = delete;
    void ensure(PersistentAllocator& alloc, const BufferDesc& desc);
    void release();
    const PhysicalBuffer& physical() const { return buffer_; }
    const std::string& name() const { return name_; }
    VkPipelineStageFlags2& stages() { return stages_; }
    VkAccessFlags2& access() { return access_; }
    bool valid() const { return valid_; }
    void setValid(bool v) { valid_ = v; }

private:
    std::string name_;
    VkBufferUsageFlags usage_;
    bool hostVisible_;
    PhysicalBuffer buffer_{};
    PersistentAllocator* alloc_ = nullptr;
    VkPipelineStageFlags2 stages_ = VK_PIPELINE_STAGE_2_NONE;
    VkAccessFlags2 access_ = VK_ACCESS_2_NONE;
    bool valid_ = false;
};

}  // namespace tavs::graph
