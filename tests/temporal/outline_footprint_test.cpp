// Outline footprints (passes/outline_footprint.h): a high-polygon mover's footprint drawn as the convex
// polygon of its outline's projection, grown, must hold the mesh's projection with a margin of pixels (and no
// more than a little beyond it), and its rectangle must hold the polygon.
#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include <glm/gtc/matrix_transform.hpp>

#include "passes/outline_footprint.h"

namespace tavs::test {
namespace {

constexpr uint32_t kWidth = 320, kHeight = 240;

// A mesh of `triangles` triangles whose outline is an ellipsoid's points.
frame::GpuMesh ellipsoid(glm::vec3 radii, uint32_t triangles) {
    frame::GpuMesh m;
    m.indexCount = 3 * triangles;
    for (int i = 0; i < 24; ++i)
        for (int j = 0; j <= 12; ++j) {
            const float ph = 6.2831853f * float(i) / 24.0f, th = 3.1415927f * float(j) / 12.0f;
            m.outline.push_back(radii *
                                glm::vec3(std::sin(th) * std::cos(ph), std::cos(th), std::sin(th) * std::sin(ph)));
        }
    return m;
}

glm::mat4 camera(glm::vec3 eye, glm::vec3 at) {
    glm::mat4 proj = glm::perspective(0.9f, float(kWidth) / float(kHeight), 0.05f, 50.0f);
    proj[1][1] *= -1.0f;  // Vulkan's y
    return proj * glm::lookAt(eye, at, {0.0f, 1.0f, 0.0f});
}

glm::dvec2 pixels(const glm::mat4& clip, glm::vec3 p) {
    const glm::vec4 q = clip * glm::vec4(p, 1.0f);
    return (glm::dvec2(q.x, q.y) / double(q.w) * 0.5 + 0.5) * glm::dvec2(kWidth, kHeight);
}

// The polygon in pixels.
std::vector<glm::dvec2> polygonPixels(const passes::OutlineFootprint& f) {
    std::vector<glm::dvec2> p;
    for (const glm::vec2& q : f.polygon) p.push_back((glm::dvec2(q) * 0.5 + 0.5) * glm::dvec2(kWidth, kHeight));
    return p;
}

// The distance from q to the convex polygon h's boundary, negative outside.
double insideBy(const std::vector<glm::dvec2>& h, glm::dvec2 q) {
    double d = 1e300;
    for (size_t i = 0; i < h.size(); ++i) {
        const glm::dvec2 a = h[i], b = h[(i + 1) % h.size()];
        d = std::min(d, ((b.x - a.x) * (q.y - a.y) - (b.y - a.y) * (q.x - a.x)) / glm::length(b - a));
    }
    return d;
}

TEST(OutlineFootprint, HoldsTheMeshWithItsMargin) {
    const frame::GpuMesh mesh = ellipsoid({0.5f, 0.2f, 0.3f}, 40000);
    const glm::mat4 clip = camera({1.2f, 0.9f, 2.0f}, {0.0f, 0.0f, 0.0f});
    for (const float angle : {0.0f, 0.7f, 2.1f}) {
        const glm::mat4 model = glm::rotate(glm::translate(glm::mat4(1.0f), glm::vec3(0.1f, 0.0f, -0.2f)), angle,
                                            glm::normalize(glm::vec3(1.0f, 2.0f, 0.5f)));
        const auto f = passes::outlineFootprint(clip, mesh, model, kWidth, kHeight);
        ASSERT_TRUE(f) << "angle " << angle;
        const std::vector<glm::dvec2> polygon = polygonPixels(*f);
        ASSERT_GE(polygon.size(), 3u);
        EXPECT_EQ(passes::convexHull2d(polygon).size(), polygon.size()) << "convex, no collinear corners";
        for (const glm::dvec2& q : polygon) {
            EXPECT_GE(q.x, double(f->rect.offset.x));
            EXPECT_GE(q.y, double(f->rect.offset.y));
            EXPECT_LE(q.x, double(f->rect.offset.x + f->rect.extent.width));
            EXPECT_LE(q.y, double(f->rect.offset.y + f->rect.extent.height));
        }
        // Every point of the mesh, moved by just under the margin in any direction, is still covered, and the
        // polygon reaches no farther than the octagon's corners beyond the points.
        const double reach = passes::kOutlineFootprintMarginPixels * 0.99;
        std::vector<glm::dvec2> points;
        for (const glm::vec3& p : mesh.outline) {
            points.push_back(pixels(clip * model, p));
            for (int d = 0; d < 16; ++d) {
                const double a = 6.2831853 * d / 16.0;
                const glm::dvec2 q = points.back() + reach * glm::dvec2(std::cos(a), std::sin(a));
                ASSERT_GT(insideBy(polygon, q), 0.0) << "angle " << angle << ": a point of the mesh at the margin";
            }
        }
        const std::vector<glm::dvec2> hull = passes::convexHull2d(points);
        for (const glm::dvec2& q : polygon)
            EXPECT_GT(insideBy(hull, q), -passes::kOutlineFootprintMarginPixels * 1.09) << "angle " << angle;
    }
}

// Seen edge on from far away, a projection a fraction of a pixel thick: the polygon is the margin's band
// around it, still holding every point.
TEST(OutlineFootprint, HoldsAThinProjection) {
    const glm::mat4 far = camera({0.0f, 0.0f, 40.0f}, {0.0f, 0.0f, 0.0f});
    const frame::GpuMesh mesh = ellipsoid({0.02f, 0.0005f, 0.0005f}, 40000);
    const auto f = passes::outlineFootprint(far, mesh, glm::mat4(1.0f), kWidth, kHeight);
    ASSERT_TRUE(f);
    const std::vector<glm::dvec2> polygon = polygonPixels(*f);
    for (const glm::vec3& p : mesh.outline)
        for (int d = 0; d < 16; ++d) {
            const double a = 6.2831853 * d / 16.0;
            const glm::dvec2 q =
                pixels(far, p) + passes::kOutlineFootprintMarginPixels * 0.99 * glm::dvec2(std::cos(a), std::sin(a));
            ASSERT_GT(insideBy(polygon, q), 0.0);
        }
}

TEST(OutlineFootprint, OnlyForHighPolygonMeshesInFrontOfTheCamera) {
    const glm::mat4 clip = camera({1.2f, 0.9f, 2.0f}, {0.0f, 0.0f, 0.0f});
    const glm::mat4 model(1.0f);
    EXPECT_FALSE(passes::outlineFootprint(clip, ellipsoid({0.5f, 0.2f, 0.3f}, 1000), model, kWidth, kHeight))
        << "few triangles: its own footprint";
    frame::GpuMesh bare = ellipsoid({0.5f, 0.2f, 0.3f}, 40000);
    bare.outline.clear();
    EXPECT_FALSE(passes::outlineFootprint(clip, bare, model, kWidth, kHeight)) << "no outline";
    const glm::mat4 around = camera({0.0f, 0.0f, 0.1f}, {0.0f, 0.0f, -1.0f});  // the eye inside the outline
    EXPECT_FALSE(passes::outlineFootprint(around, ellipsoid({0.5f, 0.2f, 0.3f}, 40000), model, kWidth, kHeight));
}

}  // namespace
}  // namespace tavs::test
