// The rectangles that bound the pixels a masked draw is issued over (passes/screen_rects.*): a union cut
// into disjoint rectangles covers exactly the union, each pixel once; a box's screen rectangle holds the
// pixel of every point of the box, and is unbounded for a box reaching behind the camera; a convex region's
// rectangle holds the pixel of every point of the region.
#include <random>

#include <glm/gtc/matrix_transform.hpp>
#include <gtest/gtest.h>

#include "passes/screen_rects.h"

namespace tavs::test {
namespace {

bool inside(const VkRect2D& r, int x, int y) {
    return x >= r.offset.x && y >= r.offset.y && x < r.offset.x + int(r.extent.width) &&
           y < r.offset.y + int(r.extent.height);
}

// A camera 4 m from the origin looking at it, 60 degrees vertical field of view, Vulkan's y: world -> clip.
glm::mat4 testCameraClip(uint32_t w, uint32_t h) {
    glm::mat4 proj = glm::perspective(glm::radians(60.0f), float(w) / float(h), 0.1f, 50.0f);
    proj[1][1] *= -1.0f;
    return proj * glm::lookAt(glm::vec3(0.0f, 1.0f, 4.0f), glm::vec3(0.0f), glm::vec3(0, 1, 0));
}

TEST(ScreenRects, DisjointUnionCoversEachPixelOfTheUnionOnce) {
    std::mt19937 rng(7);
    std::uniform_int_distribution<int> pos(0, 40), len(0, 25);
    for (int trial = 0; trial < 200; ++trial) {
        std::vector<VkRect2D> rects(1 + trial % 6);
        for (VkRect2D& r : rects) r = {{pos(rng), pos(rng)}, {uint32_t(len(rng)), uint32_t(len(rng))}};
        const std::vector<VkRect2D> pieces = passes::disjointUnion(rects);
        for (int y = 0; y < 70; ++y)
            for (int x = 0; x < 70; ++x) {
                bool inUnion = false;
                for (const VkRect2D& r : rects) inUnion = inUnion || inside(r, x, y);
                int covered = 0;
                for (const VkRect2D& p : pieces) covered += inside(p, x, y);
                ASSERT_EQ(covered, inUnion ? 1 : 0) << "trial " << trial << " pixel (" << x << ", " << y << ")";
            }
        for (const VkRect2D& p : pieces) EXPECT_TRUE(p.extent.width > 0 && p.extent.height > 0);
    }
}

// The masked surface pass skips an item whose box cannot reach its rectangle: never one with a point whose
// pixel lies in the rectangle, and it does skip boxes well away from it.
TEST(ScreenRects, BoxMayCoverRectNeverMissesAPixelOfTheRect) {
    const uint32_t w = 160, h = 100;
    const glm::mat4 clip = testCameraClip(w, h);
    std::mt19937 rng(11);
    std::uniform_real_distribution<float> u(0.0f, 1.0f), c(-2.5f, 2.5f), e(0.05f, 0.8f);
    std::uniform_int_distribution<int> pos(0, 150), len(1, 40);
    int skipped = 0;
    for (int trial = 0; trial < 400; ++trial) {
        const glm::vec3 lo(c(rng), c(rng), c(rng));
        const std::pair<glm::vec3, glm::vec3> box{lo, lo + glm::vec3(e(rng), e(rng), e(rng))};
        const VkRect2D rect{{pos(rng), pos(rng) % int(h)}, {uint32_t(len(rng)), uint32_t(len(rng))}};
        if (passes::boxMayCoverRect(clip, box, rect, w, h)) continue;
        ++skipped;
        for (int i = 0; i < 2000; ++i) {
            const glm::vec3 p = box.first + (box.second - box.first) * glm::vec3(u(rng), u(rng), u(rng));
            const glm::vec4 q = clip * glm::vec4(p, 1.0f);
            ASSERT_GT(q.w, 0.0f) << "a box reaching behind the camera was skipped";
            const glm::vec2 px = (glm::vec2(q) / q.w * 0.5f + 0.5f) * glm::vec2(float(w), float(h));
            ASSERT_FALSE(inside(rect, int(std::floor(px.x)), int(std::floor(px.y))))
                << "trial " << trial << ": point (" << p.x << ", " << p.y << ", " << p.z << ") lies in the rectangle";
        }
    }
    EXPECT_GT(skipped, 100);  // most random boxes miss a small rectangle
    // Behind the camera: never skipped.
    EXPECT_TRUE(passes::boxMayCoverRect(clip, {{-1.0f, 0.0f, 3.0f}, {1.0f, 1.0f, 6.0f}}, {{0, 0}, {1, 1}}, w, h));
}

TEST(ScreenRects, BoxRectangleHoldsEveryPointsPixel) {
    const uint32_t w = 320, h = 200;
    const glm::mat4 clip = testCameraClip(w, h);
    std::mt19937 rng(3);
    std::uniform_real_distribution<float> u(0.0f, 1.0f);
    const std::vector<std::pair<glm::vec3, glm::vec3>> boxes = {{{-0.6f, -0.2f, -0.5f}, {0.1f, 0.7f, 0.3f}},
                                                                {{0.8f, 0.0f, 0.4f}, {1.1f, 0.4f, 0.6f}}};
    const auto rect = passes::screenRectOfBoxes(clip, boxes, w, h);
    ASSERT_TRUE(rect.has_value());
    ASSERT_GT(rect->extent.width, 0u);
    EXPECT_LT(uint64_t(rect->extent.width) * rect->extent.height, uint64_t(w) * h / 2);  // a bound, not the screen
    for (int i = 0; i < 20000; ++i) {
        const auto& [mn, mx] = boxes[size_t(i) % boxes.size()];
        const glm::vec3 p = mn + (mx - mn) * glm::vec3(u(rng), u(rng), u(rng));
        const glm::vec4 q = clip * glm::vec4(p, 1.0f);
        const glm::vec2 px = (glm::vec2(q) / q.w * 0.5f + 0.5f) * glm::vec2(float(w), float(h));
        ASSERT_TRUE(inside(*rect, int(std::floor(px.x)), int(std::floor(px.y))))
            << "point (" << p.x << ", " << p.y << ", " << p.z << ") at pixel (" << px.x << ", " << px.y << ")";
    }
    // Behind the camera: unbounded. Off to the side: nothing on screen.
    EXPECT_FALSE(passes::screenRectOfBoxes(clip, {{{-0.5f, 0.0f, 3.0f}, {0.5f, 1.0f, 6.0f}}}, w, h).has_value());
    const auto away = passes::screenRectOfBoxes(clip, {{{40.0f, 0.0f, -1.0f}, {41.0f, 1.0f, 0.0f}}}, w, h);
    ASSERT_TRUE(away.has_value());
    EXPECT_EQ(uint64_t(away->extent.width) * away->extent.height, 0u);
}

// A region cut from a box by two planes: every point of it (rejection-sampled in the box) lands in the
// rectangle, which lies inside the box's and is smaller; a region behind the camera has none.
TEST(ScreenRects, RegionRectangleHoldsEveryPointsPixel) {
    const uint32_t w = 256, h = 192;
    glm::mat4 proj = glm::perspective(glm::radians(70.0f), float(w) / float(h), 0.1f, 50.0f);
    proj[1][1] *= -1.0f;
    const glm::mat4 clip = proj * glm::lookAt(glm::vec3(0.5f, 1.5f, 5.0f), glm::vec3(0.0f), glm::vec3(0, 1, 0));
    const glm::vec3 mn(-2.0f, -1.0f, -2.0f), mx(2.0f, 2.0f, 1.5f);
    std::vector<glm::dvec4> halfSpaces = {{1, 0, 0, -mn.x}, {-1, 0, 0, mx.x}, {0, 1, 0, -mn.y},
                                          {0, -1, 0, mx.y}, {0, 0, 1, -mn.z}, {0, 0, -1, mx.z}};
    const std::vector<glm::dvec4> cuts = {{1.0, 1.0, 0.0, -1.2}, {-0.3, 0.2, 1.0, 0.1}};  // x + y >= 1.2, ...
    halfSpaces.insert(halfSpaces.end(), cuts.begin(), cuts.end());
    const auto rect = passes::screenRectOfRegion(clip, halfSpaces, w, h);
    ASSERT_TRUE(rect.has_value());
    const auto whole = passes::screenRectOfBoxes(clip, {{mn, mx}}, w, h);
    ASSERT_TRUE(whole.has_value());
    EXPECT_LT(uint64_t(rect->extent.width) * rect->extent.height,
              uint64_t(whole->extent.width) * whole->extent.height);  // the cuts tighten it
    EXPECT_GE(rect->offset.x, whole->offset.x);
    EXPECT_GE(rect->offset.y, whole->offset.y);
    std::mt19937 rng(11);
    std::uniform_real_distribution<float> u(0.0f, 1.0f);
    int inRegion = 0;
    for (int i = 0; i < 200000 && inRegion < 20000; ++i) {
        const glm::vec3 p = mn + (mx - mn) * glm::vec3(u(rng), u(rng), u(rng));
        bool kept = true;
        for (const glm::dvec4& c : cuts) kept = kept && glm::dot(glm::dvec3(c), glm::dvec3(p)) + c.w >= 0.0;
        if (!kept) continue;
        ++inRegion;
        const glm::vec4 q = clip * glm::vec4(p, 1.0f);
        const glm::vec2 px = (glm::vec2(q) / q.w * 0.5f + 0.5f) * glm::vec2(float(w), float(h));
        ASSERT_TRUE(inside(*rect, int(std::floor(px.x)), int(std::floor(px.y))))
            << "point (" << p.x << ", " << p.y << ", " << p.z << ") at pixel (" << px.x << ", " << px.y << ")";
    }
    EXPECT_GT(inRegion, 1000);
    // Cut by a plane no point of the box satisfies: no vertex, so no bound (the caller takes the screen).
    std::vector<glm::dvec4> none = halfSpaces;
    none.push_back({1.0, 0.0, 0.0, -10.0});
    EXPECT_FALSE(passes::screenRectOfRegion(clip, none, w, h).has_value());
}

TEST(ScreenRects, BoundingRectHoldsEveryRectangle) {
    const VkRect2D b = passes::boundingRect({{{5, 7}, {3, 2}}, {{0, 0}, {0, 9}}, {{1, 10}, {2, 4}}});
    EXPECT_EQ(b.offset.x, 1);
    EXPECT_EQ(b.offset.y, 7);
    EXPECT_EQ(b.extent.width, 7u);   // 1 .. 8
    EXPECT_EQ(b.extent.height, 7u);  // 7 .. 14
    EXPECT_EQ(passes::boundingRect({}).extent.width, 0u);
}

}  // namespace
}  // namespace tavs::test
