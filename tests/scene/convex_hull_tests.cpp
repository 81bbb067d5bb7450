// scene::convexHull, the motion mask's proxy for high-polygon movers: closed, outward, containing every
// input point (the mask's conservativeness rests on it), minimal on simple shapes, refusing flat input.
#include <cmath>
#include <random>

#include <gtest/gtest.h>

#include "scene/convex_hull.h"

namespace tavs::scene {
namespace {

// Every point is inside or on every face plane (outward normals), and the mesh is a closed sphere-like
// surface: V - E + F = 2.
void expectContainsAll(const Mesh& hull, const std::vector<glm::vec3>& points) {
    ASSERT_TRUE(hull.closed);
    ASSERT_EQ(hull.indices.size() % 3, 0u);
    const size_t faces = hull.indices.size() / 3;
    EXPECT_EQ(int(hull.positions.size()) - int(faces * 3 / 2) + int(faces), 2) << "Euler characteristic";
    glm::dvec3 centroid(0.0);
    for (const auto& p : hull.positions) centroid += glm::dvec3(p);
    centroid /= double(hull.positions.size());
    for (size_t f = 0; f < faces; ++f) {
        const glm::dvec3 a(hull.positions[hull.indices[3 * f]]), b(hull.positions[hull.indices[3 * f + 1]]),
            c(hull.positions[hull.indices[3 * f + 2]]);
        const glm::dvec3 n = glm::normalize(glm::cross(b - a, c - a));
        EXPECT_LT(glm::dot(n, centroid - a), 0.0) << "face " << f << " is not outward";
        double worst = -1e300;
        for (const auto& p : points) worst = std::max(worst, glm::dot(n, glm::dvec3(p) - a));
        EXPECT_LE(worst, 0.0) << "face " << f << " leaves a point outside by " << worst;
    }
}

TEST(ConvexHull, CubeWithInteriorAndFacePointsIsItsCorners) {
    std::vector<glm::vec3> pts;
    for (int c = 0; c < 8; ++c) pts.push_back({(c & 1) ? 1.0f : -1.0f, (c & 2) ? 2.0f : -2.0f, (c & 4) ? 0.5f : -0.5f});
    std::mt19937 rng(7);
    std::uniform_real_distribution<float> u(-1.0f, 1.0f);
    for (int i = 0; i < 500; ++i) pts.push_back({u(rng), 2.0f * u(rng), 0.5f * u(rng)});  // inside
    for (int i = 0; i < 200; ++i) pts.push_back({1.0f, 2.0f * u(rng), 0.5f * u(rng)});    // on a face
    for (int i = 0; i < 8; ++i) pts.push_back(pts[size_t(i)]);                            // duplicates
    const auto hull = convexHull(pts);
    ASSERT_TRUE(hull);
    EXPECT_EQ(hull->positions.size(), 8u);
    EXPECT_EQ(hull->indices.size(), 36u);
    expectContainsAll(*hull, pts);
}

TEST(ConvexHull, PointsOnASphereAreAllHullVertices) {
    std::vector<glm::vec3> pts;
    const int n = 400;
    for (int i = 0; i < n; ++i) {  // Fibonacci sphere
        const float y = 1.0f - 2.0f * (float(i) + 0.5f) / float(n), r = std::sqrt(1.0f - y * y),
                    phi = 2.39996323f * float(i);
        pts.push_back(glm::vec3(r * std::cos(phi), y, r * std::sin(phi)) * 3.0f + glm::vec3(10.0f, -4.0f, 2.0f));
    }
    const auto hull = convexHull(pts);
    ASSERT_TRUE(hull);
    EXPECT_EQ(hull->positions.size(), size_t(n));
    EXPECT_EQ(hull->indices.size() / 3, size_t(2 * n - 4));
    expectContainsAll(*hull, pts);
}

TEST(ConvexHull, RandomCloudsAreContained) {
    std::mt19937 rng(11);
    std::normal_distribution<float> g(0.0f, 1.0f);
    for (float scale : {1e-3f, 1.0f, 1e4f}) {
        std::vector<glm::vec3> pts;
        for (int i = 0; i < 3000; ++i) pts.push_back(glm::vec3(g(rng), 0.3f * g(rng), 2.0f * g(rng)) * scale);
        const auto hull = convexHull(pts);
        ASSERT_TRUE(hull) << scale;
        expectContainsAll(*hull, pts);
    }
}

// A (2, 3) torus knot tube as the benchmark's knot has it: tens of thousands of hull vertices.
std::vector<glm::vec3> knotPoints(glm::vec3 offset) {
    std::vector<glm::vec3> pts;
    const int segments = 1024, ring = 48;
    for (int i = 0; i < segments; ++i) {
        const double t = 6.283185307179586 * i / segments;
        const glm::dvec3 c((0.3 + 0.12 * std::cos(3 * t)) * std::cos(2 * t),
                           (0.3 + 0.12 * std::cos(3 * t)) * std::sin(2 * t), 0.12 * std::sin(3 * t));
        for (int j = 0; j < ring; ++j) {
            const double a = 6.283185307179586 * j / ring;
            pts.push_back(glm::vec3(c + 0.045 * glm::dvec3(std::cos(a) * std::cos(2 * t), std::cos(a) * std::sin(2 * t),
                                                           std::sin(a))) +
                          offset);
        }
    }
    return pts;
}

TEST(ConvexHull, LatticeHullHoldsThePointsWithFewVertices) {
    for (const glm::vec3 offset : {glm::vec3(0.0f), glm::vec3(1000.0f, -300.0f, 20.0f)}) {
        const std::vector<glm::vec3> pts = knotPoints(offset);
        const auto exact = convexHull(pts);
        ASSERT_TRUE(exact);
        const auto coarse = latticeHull(exact->positions, 24);
        ASSERT_TRUE(coarse);
        expectContainsAll(*coarse, pts);
        EXPECT_LT(coarse->positions.size(), exact->positions.size() / 4)
            << exact->positions.size() << " hull vertices, " << coarse->positions.size() << " lattice hull vertices";
        // Within a cell's diagonal of the points: every lattice hull vertex is that close to the bounds.
        glm::vec3 lo = pts[0], hi = pts[0];
        for (const glm::vec3& p : pts) lo = glm::min(lo, p), hi = glm::max(hi, p);
        const float diagonal = glm::length(hi - lo) / 24.0f;
        for (const glm::vec3& v : coarse->positions) {
            EXPECT_LE(glm::length(glm::max(glm::max(lo - v, v - hi), glm::vec3(0.0f))), diagonal * 1.01f);
        }
    }
    EXPECT_FALSE(latticeHull({}, 24));
    EXPECT_FALSE(latticeHull({{0, 0, 0}, {1, 1, 1}}, 0));
}

TEST(ConvexHull, FlatOrTooFewPointsHaveNoHull) {
    EXPECT_FALSE(convexHull({}));
    EXPECT_FALSE(convexHull({{0, 0, 0}, {1, 0, 0}, {0, 1, 0}}));
    EXPECT_FALSE(convexHull({{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {1, 1, 0}, {0.5f, 0.2f, 0}}));  // coplanar
    EXPECT_FALSE(convexHull({{0, 0, 0}, {1, 1, 1}, {2, 2, 2}, {3, 3, 3}}));                   // collinear
    EXPECT_FALSE(convexHull({{1, 1, 1}, {1, 1, 1}, {1, 1, 1}, {1, 1, 1}}));
    EXPECT_FALSE(convexHull({{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {0, 0, std::nanf("")}}));
}

}  // namespace
}  // namespace tavs::scene
