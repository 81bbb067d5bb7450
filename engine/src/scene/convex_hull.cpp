#include "scene/convex_hull.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <unordered_map>

#include "scene/adjacency.h"

namespace tavs::scene {
namespace {

using glm::dvec3;

struct Face {
    std::array<int, 3> v;  // counter-clockwise seen from outside
    dvec3 n;               // unit outward normal
    double d;              // plane: dot(n, x) = d
    std::vector<int> outside;
    bool alive = true;
};

uint64_t edgeKey(int a, int b) { return (uint64_t(uint32_t(a)) << 32) | uint32_t(b); }

class Quickhull {
public:
    Quickhull(const std::vector<dvec3>& p, double eps) : p_(p), eps_(eps) {}

    bool run() {
        if (!initialSimplex()) return false;
        for (size_t f = 0; f < faces_.size(); ++f) queue_.push_back(int(f));
        while (!queue_.empty()) {
            const int f = queue_.back();
            queue_.pop_back();
            if (!faces_[size_t(f)].alive || faces_[size_t(f)].outside.empty()) continue;
            addPoint(f);
        }
        return true;
    }

    std::vector<std::array<int, 3>> triangles() const {
        std::vector<std::array<int, 3>> out;
        for (const Face& f : faces_)
            if (f.alive) out.push_back(f.v);
        return out;
    }

private:
    double distance(const Face& f, int i) const { return glm::dot(f.n, p_[size_t(i)]) - f.d; }

    // A new face (a, b, c); its normal points away from `inside`.
    int makeFace(int a, int b, int c) {
        Face f;
        f.v = {a, b, c};
        const dvec3 n = glm::cross(p_[size_t(b)] - p_[size_t(a)], p_[size_t(c)] - p_[size_t(a)]);
        const double len = glm::length(n);
        f.n = len > 0.0 ? n / len : dvec3(0.0);
        f.d = glm::dot(f.n, p_[size_t(a)]);
        faces_.push_back(std::move(f));
        const int id = int(faces_.size() - 1);
        for (int e = 0; e < 3; ++e)
            edges_[edgeKey(faces_.back().v[size_t(e)], faces_.back().v[size_t((e + 1) % 3)])] = id;
        return id;
    }

    bool initialSimplex() {
        // The two most distant of the six axis extremes, the point farthest from their line, the
        // point farthest from that plane.
        std::array<int, 6> ext{};
        for (int i = 0; i < int(p_.size()); ++i)
            for (int a = 0; a < 3; ++a) {
                if (p_[size_t(i)][a] < p_[size_t(ext[size_t(2 * a)])][a]) ext[size_t(2 * a)] = i;
                if (p_[size_t(i)][a] > p_[size_t(ext[size_t(2 * a + 1)])][a]) ext[size_t(2 * a + 1)] = i;
            }
        int i0 = ext[0], i1 = ext[1];
        double best = -1.0;
        for (int a : ext)
            for (int b : ext)
                if (glm::length(p_[size_t(a)] - p_[size_t(b)]) > best)
                    best = glm::length(p_[size_t(a)] - p_[size_t(b)]), i0 = a, i1 = b;
        if (!(best > eps_)) return false;
        const dvec3 dir = glm::normalize(p_[size_t(i1)] - p_[size_t(i0)]);
        int i2 = -1;
        best = eps_;
        for (int i = 0; i < int(p_.size()); ++i) {
            const dvec3 r = p_[size_t(i)] - p_[size_t(i0)];
            const double dl = glm::length(r - dir * glm::dot(r, dir));
            if (dl > best) best = dl, i2 = i;
        }
        if (i2 < 0) return false;
        const dvec3 n = glm::normalize(glm::cross(p_[size_t(i1)] - p_[size_t(i0)], p_[size_t(i2)] - p_[size_t(i0)]));
        int i3 = -1;
        best = eps_;
        for (int i = 0; i < int(p_.size()); ++i) {
            const double dp = std::abs(glm::dot(p_[size_t(i)] - p_[size_t(i0)], n));
            if (dp > best) best = dp, i3 = i;
        }
        if (i3 < 0) return false;
        // Orient so that i3 is behind face (i0, i1, i2).
        if (glm::dot(p_[size_t(i3)] - p_[size_t(i0)], n) > 0.0) std::swap(i1, i2);
        makeFace(i0, i1, i2);
        makeFace(i0, i3, i1);
        makeFace(i1, i3, i2);
        makeFace(i2, i3, i0);
        for (int i = 0; i < int(p_.size()); ++i) assign(i, 0, 4);
        return true;
    }

    // Puts point i in the outside set of the face among [first, last) it is farthest outside of.
    void assign(int i, size_t first, size_t last) {
        int bestFace = -1;
        double best = eps_;
        for (size_t f = first; f < last; ++f) {
            if (!faces_[f].alive) continue;
            const double dist = distance(faces_[f], i);
            if (dist > best) best = dist, bestFace = int(f);
        }
        if (bestFace >= 0) faces_[size_t(bestFace)].outside.push_back(i);
    }

    void addPoint(int start) {
        Face& sf = faces_[size_t(start)];
        const int apex = *std::max_element(sf.outside.begin(), sf.outside.end(),
                                           [&](int a, int b) { return distance(sf, a) < distance(sf, b); });
        // The faces the apex sees, connected to `start` (flood fill across shared edges).
        std::vector<int> visible{start}, stack{start};
        std::vector<char> seen(faces_.size(), 0);
        seen[size_t(start)] = 1;
        while (!stack.empty()) {
            const Face& f = faces_[size_t(stack.back())];
            stack.pop_back();
            for (int e = 0; e < 3; ++e) {
                auto it = edges_.find(edgeKey(f.v[size_t((e + 1) % 3)], f.v[size_t(e)]));
                if (it == edges_.end()) continue;
                const int g = it->second;
                if (seen[size_t(g)] || !faces_[size_t(g)].alive) continue;
                seen[size_t(g)] = 1;
                if (distance(faces_[size_t(g)], apex) > eps_) {
                    visible.push_back(g);
                    stack.push_back(g);
                }
            }
        }
        std::vector<char> isVisible(faces_.size(), 0);
        for (int f : visible) isVisible[size_t(f)] = 1;
        // Horizon: edges of visible faces whose twin belongs to a face the apex does not see.
        std::vector<std::pair<int, int>> horizon;
        for (int f : visible)
            for (int e = 0; e < 3; ++e) {
                const int a = faces_[size_t(f)].v[size_t(e)], b = faces_[size_t(f)].v[size_t((e + 1) % 3)];
                auto it = edges_.find(edgeKey(b, a));
                if (it == edges_.end() || !isVisible[size_t(it->second)]) horizon.push_back({a, b});
            }
        std::vector<int> orphans;
        for (int f : visible) {
            Face& face = faces_[size_t(f)];
            face.alive = false;
            for (int e = 0; e < 3; ++e) edges_.erase(edgeKey(face.v[size_t(e)], face.v[size_t((e + 1) % 3)]));
            for (int i : face.outside)
                if (i != apex) orphans.push_back(i);
            face.outside.clear();
            face.outside.shrink_to_fit();
        }
        const size_t first = faces_.size();
        for (auto [a, b] : horizon) makeFace(a, b, apex);
        for (int i : orphans) assign(i, first, faces_.size());
        for (size_t f = first; f < faces_.size(); ++f) queue_.push_back(int(f));
    }

    const std::vector<dvec3>& p_;
    double eps_;
    std::vector<Face> faces_;
    std::unordered_map<uint64_t, int> edges_;  // directed edge -> the face it belongs to
    std::vector<int> queue_;
};

}  // namespace

std::optional<Mesh> convexHull(const std::vector<glm::vec3>& points) {
    if (points.size() < 4) return std::nullopt;
    std::vector<dvec3> p(points.begin(), points.end());
    dvec3 lo(p[0]), hi(p[0]);
    for (const dvec3& x : p) {
        if (!std::isfinite(x.x) || !std::isfinite(x.y) || !std::isfinite(x.z)) return std::nullopt;
        lo = glm::min(lo, x);
        hi = glm::max(hi, x);
    }
    const double extent = glm::length(hi - lo);
    if (!(extent > 0.0)) return std::nullopt;
    Quickhull qh(p, 1e-9 * extent);
    if (!qh.run()) return std::nullopt;
    const auto tris = qh.triangles();
    // Compact the hull's vertices and enlarge about their centroid (inside a convex hull).
    std::unordered_map<int, uint32_t> remap;
    std::vector<int> used;
    for (const auto& t : tris)
        for (int v : t)
            if (remap.emplace(v, uint32_t(used.size())).second) used.push_back(v);
    dvec3 centroid(0.0);
    for (int v : used) centroid += p[size_t(v)];
    centroid /= double(used.size());
    Mesh m;
    m.name = "convex_hull";
    for (int v : used) {
        const dvec3 r = p[size_t(v)] - centroid;
        const double len = glm::length(r);
        const dvec3 out = centroid + r * (1.0 + 1e-5) + (len > 0.0 ? r / len : dvec3(0.0)) * (1e-7 * extent);
        m.positions.push_back(glm::vec3(out));
    }
    for (const auto& t : tris)
        for (int v : t) m.indices.push_back(remap[v]);
    m.normals.assign(m.positions.size(), glm::vec3(0.0f, 1.0f, 0.0f));
    buildAdjacency(m);
    if (!m.closed) return std::nullopt;  // numerical trouble: the caller falls back to the box
    return m;
}

std::optional<Mesh> latticeHull(const std::vector<glm::vec3>& points, int cells) {
    if (points.empty() || cells < 1) return std::nullopt;
    glm::dvec3 lo(points[0]), hi(points[0]);
    for (const glm::vec3& p : points) {
        if (!std::isfinite(p.x) || !std::isfinite(p.y) || !std::isfinite(p.z)) return std::nullopt;
        lo = glm::min(lo, glm::dvec3(p));
        hi = glm::max(hi, glm::dvec3(p));
    }
    const glm::dvec3 cell = glm::max((hi - lo) / double(cells), glm::dvec3(1e-30));
    // A cell's lower corner rounded down to float and its upper one up, so the float corners still hold every
    // point of the cell: lattice plane q on an axis is 2q (rounded down) or 2q + 1 (rounded up) in the key.
    const auto n = 2 * (int64_t(cells) + 1);
    std::vector<int64_t> keys;
    keys.reserve(points.size() * 8);
    for (const glm::vec3& p : points) {
        const glm::ivec3 c = glm::clamp(glm::ivec3(glm::floor((glm::dvec3(p) - lo) / cell)), 0, cells - 1);
        for (int k = 0; k < 8; ++k) {
            const glm::ivec3 up(k & 1, (k >> 1) & 1, (k >> 2) & 1);
            const glm::ivec3 q = 2 * (c + up) + up;
            keys.push_back((int64_t(q.z) * n + q.y) * n + q.x);
        }
    }
    std::sort(keys.begin(), keys.end());
    keys.erase(std::unique(keys.begin(), keys.end()), keys.end());
    auto coordinate = [&](int64_t q, int axis) {
        const double x = lo[axis] + double(q / 2) * cell[axis];
        const float f = float(x);
        if (q % 2 == 0) return double(f) <= x ? f : std::nextafter(f, -INFINITY);
        return double(f) >= x ? f : std::nextafter(f, INFINITY);
    };
    std::vector<glm::vec3> corners;
    corners.reserve(keys.size());
    for (int64_t key : keys)
        corners.emplace_back(coordinate(key % n, 0), coordinate(key / n % n, 1), coordinate(key / (n * n), 2));
    return convexHull(corners);
}

}  // namespace tavs::scene
