// Upload: copies staged data into the meshes' device-local buffers and the textures' images
// (frame::StagedUploads), first in the frame, then makes the copies visible to vertex, index and
// shader reads of every later pass (textures: in SHADER_READ_ONLY_OPTIMAL). Mesh buffers and textures
// are not graph resources (every mesh pass binds them directly), so this pass states its own barriers
// and is kept as a side effect.
#pragma once
#include <vector>

#include "frame/staged_uploads.h"
#include "graph/frame_graph.h"
#include "passes/pass_frame.h"

namespace tavs::passes {

void addUploadPass(graph::FrameGraph& graph, const PassFrame& frame, frame::UploadBatch copies);

}  // namespace tavs::passes
