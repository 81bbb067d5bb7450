// Triangle adjacency: closed cube with split normals, open quad, degenerate and non-manifold input.

#include "gltf_builder.h"
#include "scene/adjacency.h"
#include "scene/defaults.h"
#include "scene/gltf_loader.h"

namespace tavs::scene::test {
namespace {

// A unit cube with 24 vertices (4 per face, as exporters write it for hard normals), outward winding.
Mesh cube() {
    Mesh m;
    const glm::vec3 n[6] = {{1, 0, 0}, {-1, 0, 0}, {0, 1, 0}, {0, -1, 0}, {0, 0, 1}, {0, 0, -1}};
    for (const glm::vec3& normal : n) {
        // Two axes spanning the face, ordered so that u x v = normal (counter-clockwise from outside).
        const glm::vec3 u = std::abs(normal.x) > 0 ? glm::vec3(0, 1, 0) : glm::vec3(1, 0, 0);
        const glm::vec3 v = glm::cross(normal, u);
        const uint32_t base = static_cast<uint32_t>(m.positions.size());
        for (const glm::vec2 c : {glm::vec2(-1, -1), glm::vec2(1, -1), glm::vec2(1, 1), glm::vec2(-1, 1)}) {
            m.positions.push_back(0.5f * (normal + c.x * u + c.y * v));
            m.normals.push_back(normal);
        }
        m.indices.insert(m.indices.end(), {base, base + 1, base + 2, base, base + 2, base + 3});
    }
    return m;
}

// For every triangle edge, the adjacency vertex must be the third vertex of the one other triangle
// that shares the edge's positions (or the triangle's own opposite vertex on a boundary).
void checkAdjacencyByBruteForce(const Mesh& m, bool expectBoundary) {
    const size_t tris = m.indices.size() / 3;
    ASSERT_EQ(m.adjacency.size(), tris * 6);
    for (size_t t = 0; t < tris; ++t) {
        for (int e = 0; e < 3; ++e) {
            const uint32_t a = m.indices[3 * t + e], b = m.indices[3 * t + (e + 1) % 3];
            const uint32_t own = m.indices[3 * t + (e + 2) % 3];
            EXPECT_EQ(m.adjacency[6 * t + 2 * e], a);
            const glm::vec3 pa = m.positions[a], pb = m.positions[b];
            std::vector<uint32_t> thirds;
            for (size_t u = 0; u < tris; ++u) {
                if (u == t) continue;
                int hits = 0;
                uint32_t third = 0;
                for (int k = 0; k < 3; ++k) {
                    const glm::vec3 p = m.positions[m.indices[3 * u + k]];
                    if (p == pa || p == pb)
                        ++hits;
                    else
                        third = m.indices[3 * u + k];
                }
                if (hits == 2) thirds.push_back(third);
            }
            const uint32_t adj = m.adjacency[6 * t + 2 * e + 1];
            if (thirds.empty()) {
                EXPECT_TRUE(expectBoundary) << "triangle " << t << " edge " << e;
                EXPECT_EQ(adj, own) << "boundary edge must store the triangle's own opposite vertex";
            } else {
                ASSERT_EQ(thirds.size(), 1u);
                EXPECT_EQ(m.positions[adj], m.positions[thirds[0]]) << "triangle " << t << " edge " << e;
            }
        }
    }
}

TEST(SceneAdjacency, ClosedCubeWithSplitNormals) {
    Mesh m = cube();
    buildAdjacency(m);
    EXPECT_TRUE(m.closed);
    checkAdjacencyByBruteForce(m, false);
    EXPECT_EQ(m.boundsMin, glm::vec3(-0.5f));
    EXPECT_EQ(m.boundsMax, glm::vec3(0.5f));
}

// Outward: every connected piece winds counter-clockwise seen from outside (positive volume).
Mesh flipped(Mesh m) {
    for (size_t t = 0; t + 2 < m.indices.size(); t += 3) std::swap(m.indices[t + 1], m.indices[t + 2]);
    return m;
}
Mesh joined(Mesh a, const Mesh& b, glm::vec3 offset) {
    const auto base = static_cast<uint32_t>(a.positions.size());
    for (const glm::vec3& p : b.positions) a.positions.push_back(p + offset);
    a.normals.insert(a.normals.end(), b.normals.begin(), b.normals.end());
    for (uint32_t i : b.indices) a.indices.push_back(base + i);
    return a;
}

TEST(SceneAdjacency, OutwardNeedsEveryPieceToEncloseVolume) {
    Mesh out = cube();
    buildAdjacency(out);
    EXPECT_TRUE(out.outward);
    Mesh in = flipped(cube());  // a room seen from inside
    buildAdjacency(in);
    EXPECT_TRUE(in.closed);
    EXPECT_FALSE(in.outward);
    Mesh two = joined(cube(), cube(), {3.0f, 0.0f, 0.0f});
    buildAdjacency(two);
    EXPECT_TRUE(two.outward);
    // One piece inside out (as a hollow's inner wall is): still closed, not outward.
    Mesh mixed = joined(cube(), flipped(cube()), {3.0f, 0.0f, 0.0f});
    buildAdjacency(mixed);
    EXPECT_TRUE(mixed.closed);
    EXPECT_FALSE(mixed.outward);
    Mesh hollow = joined(cube(), flipped(cube()), {0.0f, 0.0f, 0.0f});
    for (size_t i = 24; i < hollow.positions.size(); ++i) hollow.positions[i] *= 0.5f;
    buildAdjacency(hollow);
    EXPECT_TRUE(hollow.closed);
    EXPECT_FALSE(hollow.outward);
    // A flat closed piece (a triangle and its back face) encloses nothing.
    Mesh flat;
    flat.positions = {{0, 0, 0}, {1, 0, 0}, {1, 1, 0}};
    flat.indices = {0, 1, 2, 0, 2, 1};
    buildAdjacency(flat);
    EXPECT_TRUE(flat.closed);
    EXPECT_FALSE(flat.outward);
    Mesh quad;
    quad.positions = {{0, 0, 0}, {1, 0, 0}, {1, 1, 0}, {0, 1, 0}};
    quad.indices = {0, 1, 2, 0, 2, 3};
    buildAdjacency(quad);
    EXPECT_FALSE(quad.outward);
}

TEST(SceneAdjacency, CubeLoadedFromFileIsClosed) {
    const Mesh c = cube();
    GltfBuilder b;
    const int pos = b.addVec3(c.positions);
    const int nrm = b.addVec3(c.normals);
    const int idx = b.addIndices<uint16_t>(std::vector<uint16_t>(c.indices.begin(), c.indices.end()));
    b.addMesh(pos, idx, nrm);
    b.addNode({{"mesh", 0}});
    b.setScene({0});
    const Scene s = loadScene(b.write(testDir(), "cube.glb", Container::Glb));
    EXPECT_TRUE(s.meshes.at(0).closed);
    checkAdjacencyByBruteForce(s.meshes[0], false);
}

TEST(SceneAdjacency, OpenQuadHasBoundaryEdges) {
    Mesh m;
    m.positions = {{0, 0, 0}, {1, 0, 0}, {1, 1, 0}, {0, 1, 0}};
    m.indices = {0, 1, 2, 0, 2, 3};
    buildAdjacency(m);
    EXPECT_FALSE(m.closed);
    // Triangle 0 (0,1,2): edges 01 and 12 are boundary (own opposite 2 and 0), edge 20 borders
    // triangle 1, whose vertex opposite the diagonal is 3. Triangle 1 (0,2,3): edge 02 -> 1.
    EXPECT_EQ(m.adjacency, (std::vector<uint32_t>{0, 2, 1, 0, 2, 3, 0, 1, 2, 0, 3, 2}));
    checkAdjacencyByBruteForce(m, true);
}

TEST(SceneAdjacency, DegenerateTrianglesAreSkippedAsNeighbours) {
    Mesh m = cube();
    const uint32_t n = static_cast<uint32_t>(m.positions.size());
    // A repeated-vertex triangle and a collinear one lying on a cube edge (0.5,-0.5,-0.5)-(0.5,0.5,-0.5).
    m.positions.push_back({0.5f, -0.5f, -0.5f});
    m.positions.push_back({0.5f, 0.0f, -0.5f});
    m.positions.push_back({0.5f, 0.5f, -0.5f});
    m.indices.insert(m.indices.end(), {0, 0, 1});
    m.indices.insert(m.indices.end(), {n, n + 1, n + 2});
    m.normals.resize(m.positions.size(), glm::vec3(0, 1, 0));
    buildAdjacency(m);
    EXPECT_TRUE(m.closed) << "degenerate triangles must not open a closed mesh";
    const size_t d0 = 12, d1 = 13;
    EXPECT_EQ(std::vector<uint32_t>(m.adjacency.begin() + 6 * d0, m.adjacency.begin() + 6 * d0 + 6),
              (std::vector<uint32_t>{0, 1, 0, 0, 1, 0}));
    EXPECT_EQ(std::vector<uint32_t>(m.adjacency.begin() + 6 * d1, m.adjacency.begin() + 6 * d1 + 6),
              (std::vector<uint32_t>{n, n + 2, n + 1, n, n + 2, n + 1}));
    // The real triangles still see each other, never the degenerate ones.
    for (size_t t = 0; t < 12; ++t)
        for (int e = 0; e < 3; ++e) EXPECT_LT(m.adjacency[6 * t + 2 * e + 1], n);
}

TEST(SceneAdjacency, NonManifoldEdgePairsFirstTwo) {
    // Three triangles share the edge (0,1): the first two pair up, the third sees a boundary.
    Mesh m;
    m.positions = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {0, -1, 0}, {0, 0, 1}};
    m.indices = {0, 1, 2, 1, 0, 3, 0, 1, 4};
    buildAdjacency(m);
    EXPECT_FALSE(m.closed);
    EXPECT_EQ(m.adjacency[1], 3u);       // triangle 0, edge 01 -> triangle 1's opposite
    EXPECT_EQ(m.adjacency[6 + 1], 2u);   // triangle 1, edge 10 -> triangle 0's opposite
    EXPECT_EQ(m.adjacency[12 + 1], 4u);  // triangle 2 stays boundary (own opposite vertex)
}

TEST(SceneAdjacency, EmptyMeshIsSafe) {
    Mesh m;
    buildAdjacency(m);
    EXPECT_FALSE(m.closed);
    EXPECT_TRUE(m.adjacency.empty());
}

// Correctness at scale; the speed (~0.3 s for 1M triangles) is measured by benchmarks, not asserted here.
TEST(SceneAdjacency, OneMillionTriangles) {
    // A 708 x 708 grid of quads = 1,002,528 triangles with shared vertices.
    const uint32_t n = 708;
    Mesh m;
    for (uint32_t y = 0; y <= n; ++y)
        for (uint32_t x = 0; x <= n; ++x) m.positions.push_back({float(x), float(y), float((x * 7 + y * 3) % 5)});
    for (uint32_t y = 0; y < n; ++y)
        for (uint32_t x = 0; x < n; ++x) {
            const uint32_t i = y * (n + 1) + x;
            m.indices.insert(m.indices.end(), {i, i + 1, i + n + 2, i, i + n + 2, i + n + 1});
        }
    buildAdjacency(m);
    EXPECT_FALSE(m.closed);
    // An interior quad's diagonal: triangle 0 of quad (1,1), edge 2 (i+n+2 -> i) borders triangle 1.
    const uint32_t q = 1 * n + 1, i = 1 * (n + 1) + 1;
    EXPECT_EQ(m.adjacency[6 * (2 * q) + 5], i + n + 1);
}

TEST(SceneDefaults, EmptySceneGetsUnitCubeAndFiniteDefaults) {
    Scene s;
    applyDefaults(s);
    EXPECT_EQ(s.boundsMin, glm::vec3(-0.5f));
    EXPECT_EQ(s.boundsMax, glm::vec3(0.5f));
    EXPECT_FALSE(s.camera.fromFile);
    EXPECT_GT(s.camera.znear, 0.0f);
    EXPECT_GT(s.camera.zfar, s.camera.znear);
    for (int c = 0; c < 4; ++c)
        for (int r = 0; r < 4; ++r) EXPECT_TRUE(std::isfinite(s.camera.cameraToWorld[c][r]));
    EXPECT_TRUE(std::isfinite(s.lights[0].intensity));
    EXPECT_TRUE(std::isfinite(s.medium.sigmaS.x));
}

TEST(SceneDefaults, CameraLightAndFogFrameTheScene) {
    Scene s;
    Mesh m = cube();
    buildAdjacency(m);
    s.meshes.push_back(m);
    Node node;
    node.trs.translation = {10, 0, 0};
    node.meshes = {0};
    s.nodes.push_back(node);
    s.roots = {0};
    applyDefaults(s);
    const glm::vec3 centre(10, 0, 0);
    EXPECT_EQ(s.boundsMin, glm::vec3(9.5f, -0.5f, -0.5f));
    // Camera: in front (+Z) and above, looking at the centre (down its -Z).
    const glm::vec3 eye(s.camera.cameraToWorld[3]);
    EXPECT_GT(eye.z, centre.z);
    EXPECT_GT(eye.y, centre.y);
    const glm::vec3 forward = -glm::vec3(s.camera.cameraToWorld[2]);
    EXPECT_NEAR(glm::dot(forward, glm::normalize(centre - eye)), 1.0f, 1e-5f);
    EXPECT_FLOAT_EQ(s.camera.yfov, 0.8f);
    const float radius = 0.5f * glm::length(s.boundsMax - s.boundsMin);
    EXPECT_LT(s.camera.znear, glm::length(centre - eye) - radius);
    EXPECT_GT(s.camera.zfar, glm::length(centre - eye) + radius);
    // Light: above the centre, aimed at it, cone wide enough for the bounding sphere.
    EXPECT_EQ(s.lights[0].type, LightType::Spot);
    EXPECT_NEAR(s.lights[0].position.x, 10.0f, 1e-5f);
    EXPECT_GT(s.lights[0].position.y, s.boundsMax.y);
    EXPECT_NEAR(s.lights[0].direction.y, -1.0f, 1e-6f);
    const float h = s.lights[0].position.y - centre.y;
    EXPECT_GE(s.lights[0].outerConeAngle, std::asin(radius / h));
    EXPECT_NEAR(s.lights[0].intensity / (h * h), 1.0f, 1e-5f);
    // Fog: optical depth across the diagonal ~0.3.
    EXPECT_NEAR(s.medium.sigmaT().x * 2.0f * radius, 0.3f, 1e-5f);
    EXPECT_NEAR(s.medium.sigmaA.x, 0.1f * s.medium.sigmaS.x, 1e-7f);
    EXPECT_EQ(s.medium.g, 0.0f);
}

}  // namespace
}  // namespace tavs::scene::test
