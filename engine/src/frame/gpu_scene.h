// The scene's meshes on the GPU: one interleaved vertex buffer (position, normal), a triangle index
// buffer and a triangles-with-adjacency index buffer (for the shadow-volume geometry shader) per mesh,
// in device-local memory, filled through staging buffers by the next frame's upload pass.
#pragma once
#include <memory>
#include <vector>

#include "frame/staged_uploads.h"
#include "scene/scene.h"
#include "vk/resources.h"

namespace tavs::frame {

struct GpuMesh {
    vk::Buffer vertices;   // 24 bytes per vertex: vec3 position, vec3 normal
    vk::Buffer indices;    // uint32 triangle list
    vk::Buffer adjacency;  // uint32, 6 per triangle
    uint32_t indexCount = 0;
    uint32_t adjacencyCount = 0;
    glm::vec4 baseColor{1.0f};
    bool closed = false;                         // closed 2-manifold: only its light-facing side needs silhouettes
    glm::vec3 boundsMin{0.0f}, boundsMax{0.0f};  // local space
    // Meshes with many triangles also get a closed proxy that contains them: their convex hull when it
    // has at most a quarter of the triangles and kMaskHullMaxTriangles, else (above kMaskProxyTriangles)
    // their bounding box. The motion mask rasterises the proxy instead (still conservative: it contains
    // the mesh, its footprint and its shadow), trading a larger mask for far fewer silhouette edges in
    // the mask's geometry shader.
    std::unique_ptr<GpuMesh> maskProxy;
};

class GpuScene {
public:
    GpuScene(vk::ResourceAllocator& alloc, const scene::Scene& scene);
    const std::vector<GpuMesh>& meshes() const { return meshes_; }
    const std::vector<scene::DrawItem>& items() const { return items_; }
    // One more mesh (index meshes().size()); only its buffers are uploaded. No item draws it yet.
    void addMesh(const scene::Mesh& mesh);
    // The staged copies the next frame must record before any pass reads a mesh.
    StagedUploads& uploads() { return uploads_; }
    // Host-supplied instances (scene: the one the GpuScene was built from); builds mask proxies for
    // meshes that become moving.
    void setItems(std::vector<scene::DrawItem> items, const scene::Scene& scene);
    static constexpr uint32_t kVertexStride = 24;
    static constexpr size_t kMaskHullTriangles = 1024;     // above this the mask may use the convex hull
    static constexpr size_t kMaskHullMaxTriangles = 2048;  // ... if the hull has at most this many
    static constexpr size_t kMaskProxyTriangles = 20000;   // above this, without a small hull, the bounding box

private:
    // Mask proxies (convex hull or box) are built only for meshes that some moving item draws: the
    // hull costs ~1 ms per 1,000 vertices, wasted on static geometry.
    void buildMaskProxies(const scene::Scene& scene);
    StagedUploads uploads_;
    std::vector<GpuMesh> meshes_;
    std::vector<bool> proxyConsidered_;
    std::vector<scene::DrawItem> items_;
};

}  // namespace tavs::frame
