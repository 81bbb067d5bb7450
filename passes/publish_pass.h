// Host-path bookkeeping passes: an image cleared to zero (the scatter output when nothing scatters), and
// a "publish" pass that only declares a shader read, so the graph leaves the image readable by the
// host's shaders (the barrier comes from the declaration) and never culls the pass that wrote it.
#pragma once
#include <string>

#include "graph/frame_graph.h"
#include "passes/pass_frame.h"

namespace tavs::passes {

// Clears the colour image `target` to zero; returns its new version.
graph::ImageHandle addClearPass(graph::FrameGraph& graph, const PassFrame& frame, const std::string& name,
                                graph::ImageHandle target);

// Leaves `image` in SHADER_READ_ONLY_OPTIMAL, its writes visible to sampled reads.
void addPublishPass(graph::FrameGraph& graph, const std::string& name, graph::ImageHandle image);

}  // namespace tavs::passes
