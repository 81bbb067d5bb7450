// A moving caster's shadow-volume bounds from its mask proxy (frame::GpuMesh::maskProxy: its convex hull,
// or its bounding box) instead of its own triangles: far fewer silhouette edges, so far fewer polygons and
// slabs to rasterise, for bounds that are only somewhat wider (docs/scattering.md, "Bounds proxies").
//
// The proxy's volume is flattened: every vertex slides along its light ray to the shadow-map depth
// `capDepth`, at most the least depth of any point of the mesh. Sliding along light rays keeps each
// vertex's place in the map, so the silhouette, the slabs around it and every triangle's facing are the
// proxy's; the volume becomes the prism over the proxy's projection, from that depth away from the light.
// Every point the mesh can darken lies in it or in the slabs of its silhouette: its comparison reads a
// texel the mesh covers, whose depth is at least capDepth, within one texel of its own projection.
#pragma once
#include <optional>
#include <vector>

#include <glm/glm.hpp>

#include "frame/frame_setup.h"
#include "frame/gpu_scene.h"

namespace tavs::passes {

// The depth (light clip z / w) to flatten the proxy of `mesh` (placed by `model`) to, or nullopt where the
// proxy cannot stand in for the mesh this frame: no proxy or no outline, a point light (no one depth) or a
// reversed-Z map, a proxy reaching to or past the map's near plane, or the camera's rays starting within
// reach of the prism (its near plane within nearReach of the eye), which the counts the camera starts
// with (frame::CasterAnalysis, from the mesh) would miss.
std::optional<float> proxyCapDepth(const frame::LightState& light, const frame::GpuMesh& mesh, const glm::mat4& model,
                                   const frame::CameraState* camera, float nearReach);

}  // namespace tavs::passes
