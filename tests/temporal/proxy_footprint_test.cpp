// Proxy footprints (passes/proxy_footprint.h): a high-polygon mover's footprint drawn from its proxy with
// the projection scaled about an interior point must hold the mesh's projection with a margin of pixels, and
// its rectangle must hold the scaled projection.
#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include <glm/gtc/matrix_transform.hpp>

#include "frame/casters.h"
#include "passes/proxy_footprint.h"

namespace tavs::test {
namespace {

constexpr uint32_t kWidth = 320, kHeight = 240;

// A mesh of `triangles` triangles whose outline is an ellipsoid's points and whose proxy is their box.
frame::GpuMesh ellipsoid(glm::vec3 radii, uint32_t triangles) {
    frame::GpuMesh m;
    m.indexCount = 3 * triangles;
    for (int i = 0; i < 24; ++i)
        for (int j = 0; j <= 12; ++j) {
            const float ph = 6.2831853f * float(i) / 24.0f, th = 3.1415927f * float(j) / 12.0f;
            m.outline.push_back(radii *
                                glm::vec3(std::sin(th) * std::cos(ph), std::cos(th), std::sin(th) * std::sin(ph)));
        }
    m.maskProxy = std::make_unique<frame::GpuMesh>();
    m.maskProxy->boundsMin = -radii * 1.00001f;
    m.maskProxy->boundsMax = radii * 1.00001f;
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

// Whether q lies in the convex hull of `points` (on the left of, or on, every counter-clockwise edge).
bool inHull(std::vector<glm::dvec2> points, glm::dvec2 q) {
    const std::vector<glm::dvec2> h = passes::convexHull2d(std::move(points));
    for (size_t i = 0; i < h.size(); ++i) {
        const glm::dvec2 a = h[i], b = h[(i + 1) % h.size()];
        if ((b.x - a.x) * (q.y - a.y) - (b.y - a.y) * (q.x - a.x) < 0.0) return false;
    }
    return true;
}

TEST(ProxyFootprint, HoldsTheMeshWithItsMargin) {
    const frame::GpuMesh mesh = ellipsoid({0.5f, 0.2f, 0.3f}, 40000);
    const glm::mat4 clip = camera({1.2f, 0.9f, 2.0f}, {0.0f, 0.0f, 0.0f});
    for (const float angle : {0.0f, 0.7f, 2.1f}) {
        const glm::mat4 model = glm::rotate(glm::translate(glm::mat4(1.0f), glm::vec3(0.1f, 0.0f, -0.2f)), angle,
                                            glm::normalize(glm::vec3(1.0f, 2.0f, 0.5f)));
        const auto f = passes::proxyFootprint(clip, mesh, model, kWidth, kHeight);
        ASSERT_TRUE(f) << "angle " << angle;
        EXPECT_GT(f->scale, 1.0f);
        // The drawn footprint: the proxy box's projection scaled about the centre.
        const glm::dvec2 centre = (glm::dvec2(f->centre) * 0.5 + 0.5) * glm::dvec2(kWidth, kHeight);
        std::vector<glm::dvec2> scaled;
        const glm::vec3 lo = mesh.maskProxy->boundsMin, hi = mesh.maskProxy->boundsMax;
        for (const glm::vec3& corner : frame::boxCorners(lo, hi)) {
            const glm::dvec2 q = centre + (pixels(clip * model, corner) - centre) * double(f->scale);
            scaled.push_back(q);
            EXPECT_GE(q.x, double(f->rect.offset.x));
            EXPECT_GE(q.y, double(f->rect.offset.y));
            EXPECT_LE(q.x, double(f->rect.offset.x + f->rect.extent.width));
            EXPECT_LE(q.y, double(f->rect.offset.y + f->rect.extent.height));
        }
        // Every point of the mesh, moved by just under the margin in any direction, is still covered.
        const double reach = passes::kProxyFootprintMarginPixels * 0.99;
        for (const glm::vec3& p : mesh.outline)
            for (int d = 0; d < 16; ++d) {
                const double a = 6.2831853 * d / 16.0;
                const glm::dvec2 q = pixels(clip * model, p) + reach * glm::dvec2(std::cos(a), std::sin(a));
                ASSERT_TRUE(inHull(scaled, q)) << "angle " << angle << ": a point of the mesh at the margin";
            }
    }
}

// A box-shaped mesh is its own proxy: its projection touches the proxy's all along the boundary, so the
// margin is met with nothing to spare at the edge nearest the centre.
TEST(ProxyFootprint, HoldsABoxWithItsMarginAtEveryEdge) {
    frame::GpuMesh mesh;
    mesh.indexCount = 3 * 30000;
    const glm::vec3 half(0.4f, 0.15f, 0.25f);
    for (const glm::vec3& c : frame::boxCorners(-half, half)) mesh.outline.push_back(c);
    mesh.maskProxy = std::make_unique<frame::GpuMesh>();
    mesh.maskProxy->boundsMin = -half;
    mesh.maskProxy->boundsMax = half;
    const glm::mat4 clip = camera({1.5f, 0.6f, 1.8f}, {0.0f, 0.0f, 0.0f});
    const glm::mat4 model = glm::rotate(glm::mat4(1.0f), 0.4f, glm::vec3(0.0f, 1.0f, 0.0f));
    const auto f = passes::proxyFootprint(clip, mesh, model, kWidth, kHeight);
    ASSERT_TRUE(f);
    const glm::dvec2 centre = (glm::dvec2(f->centre) * 0.5 + 0.5) * glm::dvec2(kWidth, kHeight);
    std::vector<glm::dvec2> corners, scaled;
    for (const glm::vec3& p : mesh.outline) {
        corners.push_back(pixels(clip * model, p));
        scaled.push_back(centre + (corners.back() - centre) * double(f->scale));
    }
    // Every point on a segment between two corners (the boundary among them), moved by just under the
    // margin in any direction.
    const double reach = passes::kProxyFootprintMarginPixels * 0.99;
    for (const glm::dvec2& a : corners)
        for (const glm::dvec2& b : corners)
            for (double t = 0.0; t <= 1.0; t += 0.125)
                for (int d = 0; d < 16; ++d) {
                    const double angle = 6.2831853 * d / 16.0;
                    const glm::dvec2 q = a + (b - a) * t + reach * glm::dvec2(std::cos(angle), std::sin(angle));
                    ASSERT_TRUE(inHull(scaled, q)) << "a point of the box's outline at the margin";
                }
}

TEST(ProxyFootprint, OnlyForHighPolygonMeshesInFrontOfTheCamera) {
    const glm::mat4 clip = camera({1.2f, 0.9f, 2.0f}, {0.0f, 0.0f, 0.0f});
    const glm::mat4 model(1.0f);
    EXPECT_FALSE(passes::proxyFootprint(clip, ellipsoid({0.5f, 0.2f, 0.3f}, 1000), model, kWidth, kHeight))
        << "few triangles: its own footprint";
    frame::GpuMesh bare = ellipsoid({0.5f, 0.2f, 0.3f}, 40000);
    bare.maskProxy.reset();
    EXPECT_FALSE(passes::proxyFootprint(clip, bare, model, kWidth, kHeight)) << "no proxy";
    const glm::mat4 around = camera({0.0f, 0.0f, 0.1f}, {0.0f, 0.0f, -1.0f});  // the eye inside the box
    EXPECT_FALSE(passes::proxyFootprint(around, ellipsoid({0.5f, 0.2f, 0.3f}, 40000), model, kWidth, kHeight));
    // Seen edge on from far away: a projection only a few pixels thick would more than double.
    const glm::mat4 far = camera({0.0f, 0.0f, 40.0f}, {0.0f, 0.0f, 0.0f});
    EXPECT_FALSE(passes::proxyFootprint(far, ellipsoid({0.02f, 0.0005f, 0.0005f}, 40000), model, kWidth, kHeight));
}

}  // namespace
}  // namespace tavs::test
