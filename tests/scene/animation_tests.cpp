// Animation sampling (STEP, LINEAR, CUBICSPLINE, slerp), looping, motion flags.
#include <cmath>

#include "gltf_builder.h"
#include "scene/animation.h"
#include "scene/gltf_loader.h"

namespace tavs::scene::test {
namespace {

constexpr float kEps = 1e-5f;

// Quad on node 0 with an animation of `path` on node `target` (node 1 = a child of node 0 with the mesh,
// node 2 = an unrelated sibling root).
GltfBuilder animated(const char* path, const char* interpolation, const std::vector<float>& times,
                     const std::vector<glm::vec4>& values, int target = 0) {
    GltfBuilder b = quadScene();
    b.j["nodes"][0]["children"] = {1};
    b.addNode({{"mesh", 0}});
    b.addNode({{"mesh", 0}, {"translation", {5, 0, 0}}});
    b.setScene({0, 2});
    const int in = b.addScalars(times);
    int out;
    if (std::string(path) == "rotation") {
        out = b.addVec4(values);
    } else {
        std::vector<glm::vec3> v3;
        for (const glm::vec4& v : values) v3.emplace_back(v);
        out = b.addVec3(v3);
    }
    b.j["animations"] =
        json::array({{{"samplers", json::array({{{"input", in}, {"output", out}, {"interpolation", interpolation}}})},
                      {"channels", json::array({{{"sampler", 0}, {"target", {{"node", target}, {"path", path}}}}})}}});
    return b;
}

glm::vec3 originAt(const Scene& s, double t, uint32_t node = 0) { return glm::vec3(s.worldTransforms(t)[node][3]); }

TEST(SceneAnimation, LinearTranslation) {
    const Scene s =
        loadScene(animated("translation", "LINEAR", {0, 2}, {{0, 0, 0, 0}, {2, 4, 6, 0}}).write(testDir(), "lin.gltf"));
    ASSERT_EQ(s.animations.size(), 1u);
    EXPECT_FLOAT_EQ(s.animations[0].duration, 2.0f);
    const glm::vec3 p = originAt(s, 0.5);
    EXPECT_NEAR(p.x, 0.5f, kEps);
    EXPECT_NEAR(p.y, 1.0f, kEps);
    EXPECT_NEAR(p.z, 1.5f, kEps);
    // Loops over the duration: t = 2.5 is t = 0.5.
    EXPECT_NEAR(originAt(s, 2.5).z, 1.5f, kEps);
    // t < 0 clamps to 0.
    EXPECT_NEAR(originAt(s, -3.0).x, 0.0f, kEps);
}

TEST(SceneAnimation, StepTranslation) {
    const Scene s = loadScene(animated("translation", "STEP", {0, 1, 2}, {{1, 0, 0, 0}, {2, 0, 0, 0}, {3, 0, 0, 0}})
                                  .write(testDir(), "s.gltf"));
    EXPECT_NEAR(originAt(s, 0.0).x, 1.0f, kEps);
    EXPECT_NEAR(originAt(s, 0.99).x, 1.0f, kEps);
    EXPECT_NEAR(originAt(s, 1.0).x, 2.0f, kEps);
    EXPECT_NEAR(originAt(s, 1.5).x, 2.0f, kEps);
}

TEST(SceneAnimation, CubicSplineHermite) {
    // One component: v0 = 0, out-tangent b0 = 1, in-tangent a1 = 0, v1 = 1, over td = 2 s.
    // At s = 0.5: h00 = 0.5, h10 = 0.125, h01 = 0.5, h11 = -0.125, tangents scaled by td:
    //   p = 0.5*0 + 2*0.125*1 + 0.5*1 + 2*(-0.125)*0 = 0.75.
    // At s = 0.25: h10 = 0.140625, h01 = 0.15625 -> p = 2*0.140625 + 0.15625 = 0.4375.
    const Scene s =
        loadScene(animated("translation", "CUBICSPLINE", {0, 2},
                           {{9, 0, 0, 0}, {0, 0, 0, 0}, {1, 0, 0, 0}, {0, 0, 0, 0}, {1, 0, 0, 0}, {9, 0, 0, 0}})
                      .write(testDir(), "c.gltf"));
    EXPECT_NEAR(originAt(s, 1.0).x, 0.75f, kEps);
    EXPECT_NEAR(originAt(s, 0.5).x, 0.4375f, kEps);
    EXPECT_NEAR(originAt(s, 0.0).x, 0.0f, kEps);  // the in-tangent (9) of key 0 is not a value
}

TEST(SceneAnimation, LinearRotationSlerpsShortestPath) {
    // Identity to 90 degrees about Z, but the second key is given as -q (same rotation): shortest path
    // means t = 0.5 is +45 degrees, not -135.
    const float h = std::sqrt(0.5f);
    const Scene s =
        loadScene(animated("rotation", "LINEAR", {0, 1}, {{0, 0, 0, 1}, {0, 0, -h, -h}}).write(testDir(), "r.gltf"));
    const glm::mat4 w = s.worldTransforms(0.5)[0];
    const float c = std::cos(float(M_PI) / 4);
    EXPECT_NEAR(w[0][0], c, kEps);
    EXPECT_NEAR(w[0][1], c, kEps);  // +X rotated 45 deg towards +Y
}

TEST(SceneAnimation, CubicSplineRotationIsNormalized) {
    // Values (in, value, out) with non-unit values: the result must be a pure rotation (unit columns).
    const Scene s =
        loadScene(animated("rotation", "CUBICSPLINE", {0, 1},
                           {{0, 0, 0, 0}, {0, 0, 0, 2}, {0, 0, 1, 0}, {0, 0, 1, 0}, {0, 0, 3, 3}, {0, 0, 0, 0}})
                      .write(testDir(), "cr.gltf"));
    const glm::mat4 w = s.worldTransforms(0.5)[0];
    EXPECT_NEAR(glm::length(glm::vec3(w[0])), 1.0f, kEps);
    EXPECT_NEAR(glm::length(glm::vec3(w[1])), 1.0f, kEps);
}

TEST(SceneAnimation, SampleChannelDirect) {
    Channel ch;
    ch.path = Path::Scale;
    ch.interpolation = Interpolation::Linear;
    ch.times = {1, 3};
    ch.values = {{1, 1, 1, 0}, {3, 5, 7, 0}};
    EXPECT_FLOAT_EQ(sampleChannel(ch, 0.0f).y, 1.0f);  // before the first key
    EXPECT_FLOAT_EQ(sampleChannel(ch, 2.0f).z, 4.0f);
    EXPECT_FLOAT_EQ(sampleChannel(ch, 9.0f).y, 5.0f);  // after the last key
}

// Between two equal keys the value is the key itself, bit for bit, at every time: something that stops
// moving compares equal from frame to frame.
TEST(SceneAnimation, LinearHoldIsExactlyTheKey) {
    for (Path path : {Path::Translation, Path::Rotation}) {
        Channel ch;
        ch.path = path;
        ch.interpolation = Interpolation::Linear;
        ch.times = {0.0f, 0.2f, 1.0f};
        const glm::vec4 held =
            path == Path::Rotation ? glm::vec4(0.1f, 0.7f, 0.3f, 0.6f) : glm::vec4(1.6f, 0.3f, 2.7f, 0);
        ch.values = {{0, 0, 0, 1}, held, held};
        const glm::vec4 first = sampleChannel(ch, 0.2f);
        for (int i = 1; i < 100; ++i) {
            const glm::vec4 v = sampleChannel(ch, 0.2f + 0.008f * float(i));
            EXPECT_EQ(v, first) << "t = " << 0.2f + 0.008f * float(i);
        }
        EXPECT_EQ(sampleChannel(ch, 1.0f), first);
    }
}

TEST(SceneAnimation, MovingFlagsPropagateToChildren) {
    const Scene s =
        loadScene(animated("translation", "LINEAR", {0, 1}, {{0, 0, 0, 0}, {1, 0, 0, 0}}).write(testDir(), "m.gltf"));
    ASSERT_EQ(s.nodes.size(), 3u);
    EXPECT_TRUE(s.nodes[0].animated);
    EXPECT_TRUE(s.nodes[0].moving);
    EXPECT_FALSE(s.nodes[1].animated);
    EXPECT_TRUE(s.nodes[1].moving);  // child of an animated node
    EXPECT_FALSE(s.nodes[2].moving);
    EXPECT_TRUE(s.hasMotion());
    const std::vector<DrawItem> items = drawItems(s);
    ASSERT_EQ(items.size(), 3u);
    EXPECT_EQ(items[0].node, 0u);
    EXPECT_TRUE(items[0].moving);
    EXPECT_EQ(items[1].node, 1u);
    EXPECT_TRUE(items[1].moving);
    EXPECT_EQ(items[2].node, 2u);
    EXPECT_FALSE(items[2].moving);
    // The child follows its parent.
    EXPECT_NEAR(originAt(s, 0.5, 1).x, 0.5f, kEps);
}

TEST(SceneAnimation, WeightsChannelIsIgnored) {
    GltfBuilder b = animated("translation", "LINEAR", {0, 1}, {{0, 0, 0, 0}, {1, 0, 0, 0}});
    b.j["animations"][0]["channels"][0]["target"]["path"] = "weights";
    const Scene s = loadScene(b.write(testDir(), "w.gltf"));
    EXPECT_FALSE(s.hasMotion());
    EXPECT_TRUE(s.animations.at(0).channels.empty());
}

TEST(SceneAnimation, StaticSceneHasNoMotion) {
    const Scene s = loadScene(quadScene().write(testDir(), "static.gltf"));
    EXPECT_FALSE(s.hasMotion());
    EXPECT_FALSE(drawItems(s).at(0).moving);
}

}  // namespace
}  // namespace tavs::scene::test
