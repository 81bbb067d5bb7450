// A whole-image copy (vkCmdCopyImage) of one aspect between two images of the same format and size: the
// temporal method's per-frame copy of the motion mask it edits, and its kept copy of a frame's refine cells.
#pragma once
#include <string>

#include "graph/frame_graph.h"
#include "passes/pass_frame.h"

namespace tavs::passes {

// Copies `aspect` of `src` into `dst` (invalid: a new transient image of `desc`); returns the written image.
graph::ImageHandle addImageCopyPass(graph::FrameGraph& graph, const PassFrame& frame, const std::string& name,
                                    FrameStage stage, graph::ImageHandle src, graph::ImageHandle dst,
                                    const graph::ImageDesc& desc, VkImageAspectFlags aspect);

}  // namespace tavs::passes
