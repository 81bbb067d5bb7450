// Upload: copies staged data into the meshes' device-local buffers (frame::StagedUploads), first in the
// frame, then makes the copies visible to vertex and index reads of every later pass. The mesh buffers
// are not graph resources (every mesh pass binds them directly), so this pass states its own barrier
// and is kept as a side effect.
#pragma once
#include <vector>

#include "frame/staged_uploads.h"
#include "graph/frame_graph.h"
#include "passes/pass_frame.h"

namespace tavs::passes {

void addUploadPass(graph::FrameGraph& graph, const PassFrame& frame, std::vector<frame::BufferCopy> copies);

}  // namespace tavs::passes
