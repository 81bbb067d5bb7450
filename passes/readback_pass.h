// Readback: copies an image into a host-visible persistent buffer so the tools can write it to disk
// after the frame's fence. Only the owned-device tools use it; a host engine keeps images on the GPU.
#pragma once
#include <string>

#include "graph/frame_graph.h"
#include "graph/persistent.h"
#include "passes/pass_frame.h"

namespace tavs::passes {

void addReadbackPass(graph::FrameGraph& graph, const PassFrame& frame, const std::string& name,
                     graph::ImageHandle image, graph::PersistentBuffer& target);

// For an AOV whose pass did not run this frame (a culled scatter, a frame without a mask): fills the
// readback buffer with the 32-bit `pattern` on the GPU, in order with the frame's other readbacks.
void addReadbackFillPass(graph::FrameGraph& graph, const PassFrame& frame, const std::string& name, uint32_t pattern,
                         graph::PersistentBuffer& target);

}  // namespace tavs::passes
