// The scene's meshes on the GPU: one interleaved vertex buffer (position, normal), a triangle index
// buffer and a triangles-with-adjacency index buffer (for the shadow-volume geometry shader) per mesh,
// in device-local memory, filled through staging buffers by the next frame's upload pass. Textured
// meshes also get their texture coordinates as a storage buffer (read by index in the vertex shaders
// that need them, so the depth-only passes keep the 24-byte vertex stream), and the scene's images
// become R8G8B8A8_SRGB textures with mip chains (sampling decodes sRGB to linear).
#pragma once
#include <memory>
#include <vector>

#include "frame/staged_uploads.h"
#include "scene/scene.h"
#include "vk/pipeline.h"
#include "vk/resources.h"

namespace tavs::frame {

struct GpuMesh {
    vk::Buffer vertices;   // 24 bytes per vertex: vec3 position, vec3 normal
    vk::Buffer indices;    // uint32 triangle list
    vk::Buffer adjacency;  // uint32, 6 per triangle
    uint32_t indexCount = 0;
    uint32_t adjacencyCount = 0;
    glm::vec4 baseColor{1.0f};
    vk::Buffer texcoords;      // vec2 per vertex (storage buffer), through the texture's KHR_texture_transform
    uint32_t texture = 0;      // index into GpuScene::textures(); 0: none (white)
    float alphaCutoff = 0.0f;  // alpha-masked: fragments with alpha < alphaCutoff are discarded; 0: opaque
    bool masked() const { return alphaCutoff > 0.0f; }
    bool closed = false;   // closed 2-manifold: only its light-facing side needs silhouettes
    bool outward = false;  // closed and wound counter-clockwise seen from outside (scene::Mesh::outward)
    glm::vec3 boundsMin{0.0f}, boundsMax{0.0f};  // local space
    float longestEdge = 0.0f;                    // local space: the shadow volumes cut long edges' slabs
    // Meshes with many triangles also get a closed proxy that contains them: their convex hull (or, where
    // that has more than kMaskHullMaxTriangles, the coarser scene::latticeHull over it) when it has at most
    // a quarter of the triangles and kMaskHullMaxTriangles, else (above kMaskProxyTriangles) their bounding
    // box. The motion mask rasterises the proxy instead (still conservative: it contains
    // the mesh, its footprint and its shadow), trading a larger mask for far fewer silhouette edges in
    // the mask's geometry shader.
    std::unique_ptr<GpuMesh> maskProxy;
    // Meshes that some moving item draws: a few local points whose convex hull contains the mesh (its
    // convex hull's vertices, its own vertices when they are few, else its bounding box's corners), so the
    // temporal method bounds a mover's screen footprint by projecting them rather than its box.
    std::vector<glm::vec3> outline;
    // Moving meshes whose mask geometry (their proxy, else themselves) is convex, or whose own slabs are
    // dear (more than kMaskHullTriangles triangles, no proxy): points whose convex hull holds that geometry
    // (the proxy's vertices, the mesh's, or its hull's). The motion mask then draws one pyramid from the
    // light over them instead of a slab per silhouette edge (passes/mask_pyramid.h); empty: the slabs.
    std::vector<glm::vec3> maskPoints;
};

// A base-colour texture as a draw binds it.
struct GpuTexture {
    VkImageView view = VK_NULL_HANDLE;
    VkSampler sampler = VK_NULL_HANDLE;
};

class GpuScene {
public:
    GpuScene(vk::ResourceAllocator& alloc, const scene::Scene& scene);
    ~GpuScene();
    GpuScene(const GpuScene&) = delete;
    GpuScene& operator=(const GpuScene&) = delete;
    // textures()[0] is a white 1x1 texture for meshes without one.
    const std::vector<GpuTexture>& textures() const { return textures_; }
    // Bound as the texture coordinates of meshes without any (never read: the draw says so).
    VkBuffer noTexcoords() const { return noTexcoords_.handle(); }
    const std::vector<GpuMesh>& meshes() const { return meshes_; }
    const std::vector<scene::DrawItem>& items() const { return items_; }
    bool hasMaskedMeshes() const { return maskedMeshes_ > 0; }
    // One more mesh (index meshes().size()); only its buffers are uploaded. No item draws it yet. A
    // base-colour texture refers to the images of the scene the GpuScene was built from.
    void addMesh(const scene::Mesh& mesh);
    // The staged copies the next frame must record before any pass reads a mesh.
    StagedUploads& uploads() { return uploads_; }
    // Host-supplied instances (scene: the one the GpuScene was built from); builds mask proxies for
    // meshes that become moving.
    void setItems(std::vector<scene::DrawItem> items, const scene::Scene& scene);
    static constexpr uint32_t kVertexStride = 24;
    static constexpr size_t kMaskHullTriangles = 1024;     // above this the mask may use the convex hull
    static constexpr size_t kMaskHullMaxTriangles = 2048;  // ... if the hull has at most this many
    static constexpr int kLatticeHullCells = 24;           // a larger hull: scene::latticeHull on this lattice
    static constexpr size_t kMaskProxyTriangles = 20000;   // above this, without a small hull, the bounding box
    static constexpr size_t kOutlineMaxPoints = 4096;      // GpuMesh::outline: at most this many points

private:
    // Mask proxies (convex hull or box) are built only for meshes that some moving item draws: the
    // hull costs ~1 ms per 1,000 vertices, wasted on static geometry.
    void buildMaskProxies(const scene::Scene& scene);
    // GpuMesh::outline for mesh m; hull: its convex hull's vertices, where they were computed.
    static void setOutline(GpuMesh& g, const scene::Mesh& m, const std::vector<glm::vec3>* hull);
    // Whether the closed mesh m is convex: every face lies in a supporting plane of its vertices.
    static bool isConvex(const scene::Mesh& m);
    void addImage(const scene::Image& image);
    uint32_t textureFor(uint32_t image, const scene::Sampler& sampler);  // image: index into images_
    vk::ResourceAllocator& alloc_;
    StagedUploads uploads_;
    std::vector<graph::PhysicalImage> images_;  // textures_[0]'s white image first, then the scene's
    std::vector<std::pair<scene::Sampler, vk::Sampler>> samplers_;
    std::vector<std::pair<uint32_t, size_t>> textureKeys_;  // per texture: (image, sampler)
    std::vector<GpuTexture> textures_;
    vk::Buffer noTexcoords_;
    std::vector<GpuMesh> meshes_;
    size_t maskedMeshes_ = 0;
    std::vector<bool> proxyConsidered_;
    std::vector<scene::DrawItem> items_;
};

}  // namespace tavs::frame
