#include "scene/adjacency.h"

#include <algorithm>
#include <bit>
#include <cstdint>
#include <numeric>
#include <vector>

namespace tavs::scene {
namespace {

// Bit pattern of a coordinate with -0.0 folded onto +0.0 (they compare equal, so they must weld).
uint32_t coordKey(float v) { return v == 0.0f ? 0u : std::bit_cast<uint32_t>(v); }

// canon[v] = the smallest vertex index with exactly the same position as v.
std::vector<uint32_t> weldByPosition(const std::vector<glm::vec3>& p) {
    const auto n = static_cast<uint32_t>(p.size());
    struct Key {
        uint32_t x, y, z, v;
    };
    std::vector<Key> keys(n);
    for (uint32_t i = 0; i < n; ++i) keys[i] = {coordKey(p[i].x), coordKey(p[i].y), coordKey(p[i].z), i};
    std::sort(keys.begin(), keys.end(), [](const Key& a, const Key& b) {
        if (a.x != b.x) return a.x < b.x;
        if (a.y != b.y) return a.y < b.y;
        if (a.z != b.z) return a.z < b.z;
        return a.v < b.v;
    });
    std::vector<uint32_t> canon(n);
    for (uint32_t i = 0; i < n;) {
        uint32_t j = i;
        while (j < n && keys[j].x == keys[i].x && keys[j].y == keys[i].y && keys[j].z == keys[i].z) {
            canon[keys[j].v] = keys[i].v;  // keys[i] has the smallest index of its group
            ++j;
        }
        i = j;
    }
    return canon;
}

bool collinear(const glm::vec3& a, const glm::vec3& b, const glm::vec3& c) {
    // In double the float differences and their products are (nearly) exact, so this only catches
    // truly zero-area triangles, not thin but valid slivers.
    const glm::dvec3 e1 = glm::dvec3(b) - glm::dvec3(a), e2 = glm::dvec3(c) - glm::dvec3(a);
    const glm::dvec3 cr = glm::cross(e1, e2);
    const double area2 = glm::dot(cr, cr);
    return area2 <= 1e-24 * glm::dot(e1, e1) * glm::dot(e2, e2);
}

// Whether each connected piece of a closed mesh (triangles joined through the paired half-edges, sorted by
// key) encloses a positive signed volume, sum over its triangles of v0 . (v1 x v2) / 6: its triangles wind
// counter-clockwise seen from outside (glTF's front faces face out). A piece of (nearly) zero volume, or an
// inverted one (a hollow's inner wall), makes the answer no.
template <class HalfEdges>
bool everyComponentEnclosesVolume(const Mesh& mesh, const HalfEdges& edges) {
    const size_t triCount = mesh.indices.size() / 3;
    std::vector<uint32_t> parent(triCount);
    std::iota(parent.begin(), parent.end(), 0u);
    auto root = [&](uint32_t t) {
        while (parent[t] != t) t = parent[t] = parent[parent[t]];
        return t;
    };
    for (size_t i = 0; i + 1 < edges.size(); i += 2) parent[root(edges[i].slot / 3)] = root(edges[i + 1].slot / 3);
    // Relative to the mesh's extent: cancellation leaves ~1e-7 of it in a flat piece's sum.
    const glm::dvec3 extent = glm::dvec3(mesh.boundsMax) - glm::dvec3(mesh.boundsMin);
    const double size = std::max({extent.x, extent.y, extent.z});
    const double minVolume = 1e-9 * size * size * size;
    std::vector<double> volume(triCount, 0.0);
    const glm::dvec3 origin = 0.5 * (glm::dvec3(mesh.boundsMin) + glm::dvec3(mesh.boundsMax));
    std::vector<bool> solid(triCount, false);
    for (size_t i = 0; i < edges.size(); ++i) solid[edges[i].slot / 3] = true;
    for (size_t t = 0; t < triCount; ++t) {
        if (!solid[t]) continue;  // degenerate: no area, no volume
        const uint32_t* v = &mesh.indices[3 * t];
        const glm::dvec3 a = glm::dvec3(mesh.positions[v[0]]) - origin, b = glm::dvec3(mesh.positions[v[1]]) - origin,
                         c = glm::dvec3(mesh.positions[v[2]]) - origin;
        volume[root(uint32_t(t))] += glm::dot(a, glm::cross(b, c)) / 6.0;
    }
    for (size_t t = 0; t < triCount; ++t)
        if (solid[t] && root(uint32_t(t)) == t && !(volume[t] > minVolume)) return false;
    return true;
}

}  // namespace

void buildAdjacency(Mesh& mesh) {
    const std::vector<glm::vec3>& pos = mesh.positions;
    const std::vector<uint32_t>& idx = mesh.indices;

    if (pos.empty()) {
        mesh.boundsMin = mesh.boundsMax = glm::vec3(0.0f);
    } else {
        mesh.boundsMin = mesh.boundsMax = pos[0];
        for (const glm::vec3& p : pos) {
            mesh.boundsMin = glm::min(mesh.boundsMin, p);
            mesh.boundsMax = glm::max(mesh.boundsMax, p);
        }
    }

    const size_t triCount = idx.size() / 3;
    mesh.adjacency.assign(triCount * 6, 0u);
    // Start with every edge a boundary: adj(edge) = the triangle's own opposite vertex.
    for (size_t t = 0; t < triCount; ++t) {
        const uint32_t v0 = idx[3 * t], v1 = idx[3 * t + 1], v2 = idx[3 * t + 2];
        uint32_t* a = &mesh.adjacency[6 * t];
        a[0] = v0, a[1] = v2, a[2] = v1, a[3] = v0, a[4] = v2, a[5] = v1;
    }

    const std::vector<uint32_t> canon = weldByPosition(pos);
    struct HalfEdge {
        uint64_t key;   // (min canonical vertex, max canonical vertex)
        uint32_t slot;  // 3 * triangle + edge (edge e runs from corner e to corner e+1)
        bool forward;   // runs from the smaller to the larger canonical vertex
    };
    std::vector<HalfEdge> edges;
    edges.reserve(triCount * 3);
    size_t solidTriangles = 0;
    for (size_t t = 0; t < triCount; ++t) {
        const uint32_t* v = &idx[3 * t];
        if (v[0] >= pos.size() || v[1] >= pos.size() || v[2] >= pos.size()) continue;  // malformed: no topology
        const uint32_t c[3] = {canon[v[0]], canon[v[1]], canon[v[2]]};
        if (c[0] == c[1] || c[1] == c[2] || c[2] == c[0] || collinear(pos[v[0]], pos[v[1]], pos[v[2]])) continue;
        ++solidTriangles;
        for (uint32_t e = 0; e < 3; ++e) {
            const uint32_t a = c[e], b = c[(e + 1) % 3];
            edges.push_back({(uint64_t(std::min(a, b)) << 32) | std::max(a, b), uint32_t(3 * t + e), a < b});
        }
    }
    std::sort(edges.begin(), edges.end(),
              [](const HalfEdge& a, const HalfEdge& b) { return a.key != b.key ? a.key < b.key : a.slot < b.slot; });

    // Opposite corner of edge e in triangle t is corner e+2.
    auto opposite = [&](uint32_t slot) { return idx[slot - slot % 3 + (slot % 3 + 2) % 3]; };
    auto adjSlot = [](uint32_t slot) { return (slot / 3) * 6 + (slot % 3) * 2 + 1; };

    bool closed = solidTriangles > 0;
    for (size_t i = 0; i < edges.size();) {
        size_t j = i + 1;
        while (j < edges.size() && edges[j].key == edges[i].key) ++j;
        const size_t sharing = j - i;
        if (sharing >= 2) {
            const HalfEdge& a = edges[i];
            const HalfEdge& b = edges[i + 1];
            mesh.adjacency[adjSlot(a.slot)] = opposite(b.slot);
            mesh.adjacency[adjSlot(b.slot)] = opposite(a.slot);
            if (sharing > 2 || a.forward == b.forward) closed = false;  // non-manifold or flipped winding
        } else {
            closed = false;
        }
        i = j;
    }
    mesh.closed = closed;
    mesh.outward = closed && everyComponentEnclosesVolume(mesh, edges);
}

}  // namespace tavs::scene
