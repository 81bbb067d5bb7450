// Mask pyramids (passes/mask_pyramid.h): the one polytope the motion mask draws for a convex mover must
// hold every slab the geometry shader would emit around its silhouette edges (the slab corners of
// common/silhouette.glsl, from the slabs' start to far away) and the mover's own shadow, for spot and
// directional lights; and it must not be given where it cannot be bounded.
#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <random>
#include <vector>

#include <glm/glm.hpp>

#include "passes/mask_pyramid.h"

namespace tavs::test {
namespace {

// common/silhouette.glsl's slabCorners for edge a -> b, as the shader computes them.
std::array<glm::vec3, 4> slabCorners(const frame::LightState& light, glm::vec3 a, glm::vec3 b, float delta) {
    const bool directional = light.type == scene::LightType::Directional;
    const glm::vec3 L = light.position, ld = light.direction;
    glm::vec3 n = glm::normalize(directional ? glm::cross(b - a, ld) : glm::cross(a - L, b - L));
    const glm::vec3 ua = directional ? ld : glm::normalize(a - L), ub = directional ? ld : glm::normalize(b - L);
    glm::vec3 ea = glm::normalize(glm::cross(n, ua)), eb = glm::normalize(glm::cross(n, ub));
    if (glm::dot(ea, b - a) < 0.0f) ea = -ea;
    if (glm::dot(eb, b - a) < 0.0f) eb = -eb;
    const float ra = directional ? 1.0f : glm::length(a - L), rb = directional ? 1.0f : glm::length(b - L);
    return {a + ra * delta * (-n - ea), a + ra * delta * (n - ea), b + rb * delta * (-n + eb),
            b + rb * delta * (n + eb)};
}

frame::LightState spotLight() {
    frame::LightState l;
    l.type = scene::LightType::Spot;
    l.position = {0.3f, 4.0f, -0.2f};
    l.direction = glm::normalize(glm::vec3(0.1f, -1.0f, 0.05f));
    l.fov = 1.2f;
    return l;
}

frame::LightState directionalLight() {
    frame::LightState l;
    l.type = scene::LightType::Directional;
    l.direction = glm::normalize(glm::vec3(0.3f, -1.0f, 0.2f));
    l.planePoint = {0.0f, 6.0f, 0.0f};
    return l;
}

// A random convex-ish cloud: points on an ellipsoid about `centre`.
std::vector<glm::vec3> cloud(std::mt19937& rng, glm::vec3 centre, glm::vec3 radii, int count) {
    std::normal_distribution<float> g(0.0f, 1.0f);
    std::vector<glm::vec3> points;
    for (int i = 0; i < count; ++i)
        points.push_back(centre + radii * glm::normalize(glm::vec3(g(rng), g(rng), g(rng))));
    return points;
}

// Where the slabs start for these points: no nearer the light than any of them (as passes::slabStart,
// which takes the bounding sphere's nearest distance times cos(fov / 2), or the nearest depth past the plane).
float startOf(const frame::LightState& light, const std::vector<glm::vec3>& points) {
    float s = 3e38f;
    for (const glm::vec3& p : points)
        s = std::min(s, light.type == scene::LightType::Directional
                            ? glm::dot(p - light.planePoint, light.direction)
                            : glm::length(p - light.position) * std::cos(0.5f * light.fov));
    return s;
}

void expectHoldsSlabsAndShadow(const frame::LightState& light, float delta, uint32_t seed) {
    std::mt19937 rng(seed);
    std::uniform_real_distribution<float> u(0.0f, 1.0f);
    const bool directional = light.type == scene::LightType::Directional;
    for (int trial = 0; trial < 20; ++trial) {
        const glm::vec3 centre(u(rng) * 2.0f - 1.0f, 0.5f + u(rng), u(rng) * 2.0f - 1.0f);
        const auto points = cloud(rng, centre, glm::vec3(0.1f + 0.4f * u(rng), 0.05f + 0.3f * u(rng), 0.2f), 40);
        const float start = startOf(light, points);
        const auto pyramid = passes::maskPyramid(light, points, delta, start);
        ASSERT_TRUE(pyramid.has_value());
        int checked = 0;
        for (size_t i = 0; i < points.size(); ++i)
            for (size_t j = i + 1; j < points.size(); j += 3) {
                const auto corner = slabCorners(light, points[i], points[j], delta);
                for (const glm::vec3& c : corner) {
                    const glm::vec3 d = directional ? light.direction : glm::normalize(c - light.position);
                    // The slab's near corner (motion_mask.geom), and its ray on to far away.
                    const glm::vec3 nearC =
                        directional ? c - light.direction * (glm::dot(c - light.planePoint, light.direction) - start)
                                    : light.position + d * start;
                    for (const float t : {0.0f, 0.5f, 3.0f, 40.0f}) {
                        EXPECT_TRUE(pyramid->contains(nearC + t * d, 0.0))
                            << "trial " << trial << " edge " << i << "-" << j;
                        ++checked;
                    }
                }
            }
        // The mover's own shadow: every point behind one of its points.
        for (const glm::vec3& p : points) {
            const glm::vec3 d = directional ? light.direction : glm::normalize(p - light.position);
            for (const float t : {0.0f, 1.0f, 25.0f}) EXPECT_TRUE(pyramid->contains(p + t * d, 0.0));
        }
        EXPECT_GT(checked, 1000);
        // And it is not everything: the light itself (spot) and a point well beside the mover are outside.
        const glm::vec3 beside = centre + glm::vec3(3.0f, 0.0f, 0.0f);
        EXPECT_FALSE(pyramid->contains(beside, 1e-3));
        if (!directional) {
            EXPECT_FALSE(pyramid->contains(light.position, 1e-3));
        }
    }
}

TEST(MaskPyramid, SpotPyramidHoldsEverySlabAndTheShadow) {
    for (const float delta : {0.003f, 0.05f}) expectHoldsSlabsAndShadow(spotLight(), delta, 7u);
}

TEST(MaskPyramid, DirectionalPyramidHoldsEverySlabAndTheShadow) {
    for (const float delta : {0.004f, 0.08f}) expectHoldsSlabsAndShadow(directionalLight(), delta, 11u);
}

// Between the light and the mover, inside the pyramid's cone past its cap: the camera rule needs to know.
TEST(MaskPyramid, APointBetweenTheCapAndTheMoverIsInside) {
    const frame::LightState light = spotLight();
    std::mt19937 rng(3u);
    const auto points = cloud(rng, light.position + 3.0f * light.direction, glm::vec3(0.3f), 30);
    const auto pyramid = passes::maskPyramid(light, points, 0.003f, startOf(light, points));
    ASSERT_TRUE(pyramid.has_value());
    EXPECT_TRUE(pyramid->contains(light.position + 2.6f * light.direction, 0.0));
    EXPECT_FALSE(pyramid->contains(light.position + 1.0f * light.direction, 0.0));  // nearer than the cap
}

TEST(MaskPyramid, NoneWhereItCannotBeBounded) {
    frame::LightState point = spotLight();
    point.type = scene::LightType::Point;
    const std::vector<glm::vec3> some{{0.0f, 1.0f, 0.0f}, {0.2f, 1.0f, 0.0f}, {0.0f, 1.2f, 0.1f}};
    EXPECT_FALSE(passes::maskPyramid(point, some, 0.003f, 1.0f).has_value());
    EXPECT_FALSE(passes::maskPyramid(spotLight(), {}, 0.003f, 1.0f).has_value());
    // A point behind the spot light's plane, and one 85 degrees off its axis.
    const frame::LightState spot = spotLight();
    EXPECT_FALSE(
        passes::maskPyramid(spot, {spot.position - spot.direction, spot.position + spot.direction}, 0.003f, 0.5f)
            .has_value());
    glm::vec3 side = glm::normalize(glm::cross(spot.direction, glm::vec3(1.0f, 0.0f, 0.0f)));
    const glm::vec3 wide = spot.position + std::cos(1.4835f) * spot.direction + std::sin(1.4835f) * side;
    EXPECT_FALSE(passes::maskPyramid(spot, {wide, spot.position + spot.direction}, 0.003f, 0.5f).has_value());
}

// A single point and a segment (a degenerate hull) still give a pyramid that holds their slabs.
TEST(MaskPyramid, DegenerateHullsAreGrownToo) {
    const frame::LightState light = spotLight();
    const glm::vec3 a = light.position + 3.0f * light.direction;
    for (const std::vector<glm::vec3>& points :
         {std::vector<glm::vec3>{a}, std::vector<glm::vec3>{a, a + glm::vec3(0.3f, 0.0f, 0.0f)}}) {
        const auto pyramid = passes::maskPyramid(light, points, 0.01f, 2.0f);
        ASSERT_TRUE(pyramid.has_value());
        const auto corner = slabCorners(light, points.front(), points.back() + glm::vec3(0.0f, 0.0f, 1e-4f), 0.01f);
        for (const glm::vec3& c : corner) EXPECT_TRUE(pyramid->contains(c + 2.0f * (c - light.position), 0.0));
    }
}

}  // namespace
}  // namespace tavs::test
