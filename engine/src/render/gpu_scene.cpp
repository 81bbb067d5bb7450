#include "render/gpu_scene.h"

#include <vector>

namespace tavs::render {

GpuScene::GpuScene(vk::ResourceAllocator& alloc, const scene::Scene& scene) : items_(scene::drawItems(scene)) {
    for (const auto& m : scene.meshes) {
        GpuMesh g;
        g.baseColor = m.baseColor;
        g.closed = m.closed;
        g.boundsMin = m.boundsMin;
        g.boundsMax = m.boundsMax;
        if (m.positions.empty() || m.indices.empty()) {
            meshes_.push_back(std::move(g));
            continue;
        }
        std::vector<float> interleaved;
        interleaved.reserve(m.positions.size() * 6);
        for (size_t i = 0; i < m.positions.size(); ++i) {
            const glm::vec3& p = m.positions[i];
            const glm::vec3 n = i < m.normals.size() ? m.normals[i] : glm::vec3(0, 1, 0);
            interleaved.insert(interleaved.end(), {p.x, p.y, p.z, n.x, n.y, n.z});
        }
        const std::string name = m.name.empty() ? "mesh" : m.name;
        g.vertices = vk::Buffer(alloc, interleaved.size() * sizeof(float), VK_BUFFER_USAGE_VERTEX_BUFFER_BIT, true, name + ".vertices");
        g.vertices.upload(interleaved.data(), interleaved.size() * sizeof(float));
        g.indices = vk::Buffer(alloc, m.indices.size() * sizeof(uint32_t), VK_BUFFER_USAGE_INDEX_BUFFER_BIT, true, name + ".indices");
        g.indices.upload(m.indices.data(), m.indices.size() * sizeof(uint32_t));
        g.indexCount = uint32_t(m.indices.size());
        if (!m.adjacency.empty()) {
            g.adjacency = vk::Buffer(alloc, m.adjacency.size() * sizeof(uint32_t), VK_BUFFER_USAGE_INDEX_BUFFER_BIT, true,
                                     name + ".adjacency");
            g.adjacency.upload(m.adjacency.data(), m.adjacency.size() * sizeof(uint32_t));
            g.adjacencyCount = uint32_t(m.adjacency.size());
        }
        meshes_.push_back(std::move(g));
    }
}

}  // namespace tavs::render
