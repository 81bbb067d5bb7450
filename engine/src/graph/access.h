// The one table that maps an abstract resource access to (pipeline stage, access mask, image layout).
// Every barrier and layout transition in the frame graph is derived from it (vuk-style).
#pragma once
#include <cstdint>
#include <vulkan/vulkan.h>

namespace tavs::graph {

enum class Access : uint8_t {
    None,  // not accessed yet / contents undefined
    VertexShaderSampled,
    GeometryShaderSampled,
    FragmentSampled,  // texture read in a fragment shader
    ComputeSampled,
    FragmentStorageRead,  // storage image / buffer read in a fragment shader
    ComputeStorageRead,
    ComputeStorageWrite,
    ComputeStorageReadWrite,
    ColorWrite,               // colour attachment, written (load op clear/dont-care or blending off)
    ColorReadWrite,           // colour attachment with load or blending
    DepthStencilWrite,        // depth/stencil attachment written (clear + test + write)
    DepthStencilRead,         // depth/stencil attachment tested, never written
    DepthStencilReadWrite,    // tested and written (e.g. stencil increment while depth tested)
    DepthStencilSampledRead,  // DEPTH_STENCIL_READ_ONLY layout: attachment test and sampling at once
    TransferSrc,
    TransferDst,
    IndirectRead,
    IndirectDrawStorageRead,  // a buffer holding a draw's indirect command and the storage its vertex and fragment shaders read
    IndirectDispatchStorageRead,  // a buffer holding a dispatch's indirect command and the storage its compute shader reads
    // A buffer a pass's compute shaders fill and the same pass then dispatches from (its indirect command
    // and the storage that dispatch reads); the pass orders the two with its own barrier.
    IndirectDispatchStorageWrite,
    VertexBufferRead,
    IndexBufferRead,
    UniformRead,    // uniform buffer read by any graphics or compute stage
    HostRead,       // read back by the CPU after the frame's fence
    ShaderSampled,  // sampled by any vertex, fragment or compute shader (an output handed to a host)
    Count
};

struct AccessInfo {
    VkPipelineStageFlags2 stages;
    VkAccessFlags2 access;
    VkImageLayout layout;  // for images; VK_IMAGE_LAYOUT_UNDEFINED for buffer-only accesses
    bool writes;
    bool image;   // meaningful for images
    bool buffer;  // meaningful for buffers
    VkImageUsageFlags imageUsage;
    VkBufferUsageFlags bufferUsage;
};

// constexpr so the table is checked at compile time and unit-tested without a device.
constexpr AccessInfo accessInfo(Access a);

const char* accessName(Access a);

}  // namespace tavs::graph

#include "graph/access_table.inl"
