#include "graph/access.h"

namespace tavs::graph {

const char* accessName(Access a) {
    switch (a) {
        case Access::None: return "None";
        case Access::VertexShaderSampled: return "VertexShaderSampled";
        case Access::GeometryShaderSampled: return "GeometryShaderSampled";
        case Access::FragmentSampled: return "FragmentSampled";
        case Access::ComputeSampled: return "ComputeSampled";
        case Access::ShaderSampled: return "ShaderSampled";
        case Access::FragmentStorageRead: return "FragmentStorageRead";
        case Access::ComputeStorageRead: return "ComputeStorageRead";
        case Access::ComputeStorageWrite: return "ComputeStorageWrite";
        case Access::ComputeStorageReadWrite: return "ComputeStorageReadWrite";
        case Access::ColorWrite: return "ColorWrite";
        case Access::ColorReadWrite: return "ColorReadWrite";
        case Access::DepthStencilWrite: return "DepthStencilWrite";
        case Access::DepthStencilRead: return "DepthStencilRead";
        case Access::DepthStencilReadWrite: return "DepthStencilReadWrite";
        case Access::DepthStencilSampledRead: return "DepthStencilSampledRead";
        case Access::TransferSrc: return "TransferSrc";
        case Access::TransferDst: return "TransferDst";
        case Access::IndirectRead: return "IndirectRead";
        case Access::IndirectDrawStorageRead: return "IndirectDrawStorageRead";
        case Access::IndirectDispatchStorageRead: return "IndirectDispatchStorageRead";
        case Access::IndirectDispatchStorageWrite: return "IndirectDispatchStorageWrite";
        case Access::VertexBufferRead: return "VertexBufferRead";
        case Access::IndexBufferRead: return "IndexBufferRead";
        case Access::UniformRead: return "UniformRead";
        case Access::HostRead: return "HostRead";
        case Access::Count: break;
    }
    return "<invalid Access>";
}

}  // namespace tavs::graph
