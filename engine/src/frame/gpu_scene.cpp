#include "frame/gpu_scene.h"

#include <vector>

#include "scene/adjacency.h"
#include "scene/convex_hull.h"

namespace tavs::frame {
namespace {

void upload(StagedUploads& staging, const scene::Mesh& m, GpuMesh& g) {
    std::vector<float> interleaved;
    interleaved.reserve(m.positions.size() * 6);
    for (size_t i = 0; i < m.positions.size(); ++i) {
        const glm::vec3& p = m.positions[i];
        const glm::vec3 n = i < m.normals.size() ? m.normals[i] : glm::vec3(0, 1, 0);
        interleaved.insert(interleaved.end(), {p.x, p.y, p.z, n.x, n.y, n.z});
    }
    const std::string name = m.name.empty() ? "mesh" : m.name;
    g.vertices = staging.upload(interleaved.data(), interleaved.size() * sizeof(float),
                                VK_BUFFER_USAGE_VERTEX_BUFFER_BIT, name + ".vertices");
    g.indices = staging.upload(m.indices.data(), m.indices.size() * sizeof(uint32_t), VK_BUFFER_USAGE_INDEX_BUFFER_BIT,
                               name + ".indices");
    g.indexCount = uint32_t(m.indices.size());
    if (!m.adjacency.empty()) {
        g.adjacency = staging.upload(m.adjacency.data(), m.adjacency.size() * sizeof(uint32_t),
                                     VK_BUFFER_USAGE_INDEX_BUFFER_BIT, name + ".adjacency");
        g.adjacencyCount = uint32_t(m.adjacency.size());
    }
}

// The closed box [lo, hi] (outward winding), with adjacency.
scene::Mesh boxProxy(const std::string& name, glm::vec3 lo, glm::vec3 hi) {
    scene::Mesh m;
    m.name = name + ".mask_proxy";
    for (int c = 0; c < 8; ++c)
        m.positions.push_back({(c & 1) ? hi.x : lo.x, (c & 2) ? hi.y : lo.y, (c & 4) ? hi.z : lo.z});
    // Two triangles per face, counter-clockwise seen from outside (corner index bits: x = 1, y = 2, z = 4).
    m.indices = {0, 4, 6, 0, 6, 2, 1, 3, 7, 1, 7, 5, 0, 1, 5, 0, 5, 4,
                 2, 6, 7, 2, 7, 3, 0, 2, 3, 0, 3, 1, 4, 5, 7, 4, 7, 6};
    scene::buildAdjacency(m);
    return m;
}

}  // namespace

GpuScene::GpuScene(vk::ResourceAllocator& alloc, const scene::Scene& scene)
    : uploads_(alloc), items_(scene::drawItems(scene)) {
    for (const auto& m : scene.meshes) addMesh(m);
    buildMaskProxies(scene);
}

void GpuScene::addMesh(const scene::Mesh& m) {
    GpuMesh g;
    g.baseColor = m.baseColor;
    g.closed = m.closed;
    g.boundsMin = m.boundsMin;
    g.boundsMax = m.boundsMax;
    if (!m.positions.empty() && !m.indices.empty()) {
        const size_t staged = uploads_.pendingCount();
        try {
            upload(uploads_, m, g);
        } catch (...) {
            uploads_.dropPending(staged);  // the copies into this mesh's buffers, which go with g
            throw;
        }
    }
    meshes_.push_back(std::move(g));
    proxyConsidered_.push_back(false);
}

void GpuScene::setItems(std::vector<scene::DrawItem> items, const scene::Scene& scene) {
    items_ = std::move(items);
    buildMaskProxies(scene);
}

void GpuScene::buildMaskProxies(const scene::Scene& scene) {
    for (const auto& item : items_) {
        if (!item.moving || item.mesh >= meshes_.size() || proxyConsidered_[item.mesh]) continue;
        proxyConsidered_[item.mesh] = true;
        const scene::Mesh& m = scene.meshes[item.mesh];
        GpuMesh& g = meshes_[item.mesh];
        const size_t triangles = m.indices.size() / 3;
        if (triangles <= kMaskHullTriangles || m.positions.empty() || !(m.boundsMin.x <= m.boundsMax.x)) continue;
        // The mask draws a conservative proxy with far fewer silhouette edges: the convex hull when it
        // is small (at most a quarter of the mesh and kMaskHullMaxTriangles), else (very large meshes)
        // the bounding box.
        std::optional<scene::Mesh> hull = scene::convexHull(m.positions);
        if (hull && hull->indices.size() / 3 * 4 <= triangles && hull->indices.size() / 3 <= kMaskHullMaxTriangles) {
            g.maskProxy = std::make_unique<GpuMesh>();
            upload(uploads_, *hull, *g.maskProxy);
            g.maskProxy->closed = true;
            g.maskProxy->boundsMin = hull->boundsMin;
            g.maskProxy->boundsMax = hull->boundsMax;
        } else if (triangles > kMaskProxyTriangles) {
            // Pad by a relative epsilon: the box must contain every vertex after rounding.
            const glm::vec3 pad = 1e-5f * (m.boundsMax - m.boundsMin) + 1e-7f;
            g.maskProxy = std::make_unique<GpuMesh>();
            upload(uploads_, boxProxy(m.name, m.boundsMin - pad, m.boundsMax + pad), *g.maskProxy);
            g.maskProxy->closed = true;
            g.maskProxy->boundsMin = m.boundsMin - pad;
            g.maskProxy->boundsMax = m.boundsMax + pad;
        }
    }
}

}  // namespace tavs::frame
