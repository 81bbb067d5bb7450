// Back-face culling of closed meshes seen from outside (passes/face_culling.h): when the decision says cull,
// the surface pass draws only the front faces, and every image must be the one drawing every face gives.
// The decision itself on the CPU: which meshes and views qualify, and which winding is in front.
#include <cstring>

#include <glm/gtc/matrix_transform.hpp>

#include "passes/face_culling.h"
#include "support/gpu_test.h"
#include "support/image_diff.h"
#include "temporal/temporal_scenes.h"

namespace tavs::test {
namespace {

frame::GpuMesh closedBox(bool outward) {
    frame::GpuMesh m;
    m.closed = true;
    m.outward = outward;
    m.boundsMin = glm::vec3(-0.5f);
    m.boundsMax = glm::vec3(0.5f);
    return m;
}

frame::CameraState cameraAt(glm::vec3 eye, glm::vec3 target) {
    scene::Camera c;
    c.cameraToWorld = lookAtCameraToWorld(eye, target);
    c.yfov = 1.0f;
    c.znear = 0.05f;
    c.zfar = 50.0f;
    return frame::cameraState(c, 1.0f);
}

TEST(FaceCullingDecision, ClosedOutwardMeshSeenFromOutsideCullsItsBackFaces) {
    const passes::DrawView view = passes::cameraDrawView(cameraAt({0.0f, 1.0f, 4.0f}, {0.0f, 0.0f, 0.0f}));
    const passes::FaceCulling c = passes::hiddenFaceCulling(closedBox(true), glm::mat4(1.0f), view);
    EXPECT_EQ(c.mode, VkCullModeFlags(VK_CULL_MODE_BACK_BIT));
    EXPECT_EQ(c.front, view.facing);
}

TEST(FaceCullingDecision, AMirroringTransformSwapsTheFrontWinding) {
    const passes::DrawView view = passes::cameraDrawView(cameraAt({0.0f, 1.0f, 4.0f}, {0.0f, 0.0f, 0.0f}));
    const glm::mat4 mirror = glm::scale(glm::mat4(1.0f), glm::vec3(-1.0f, 1.0f, 1.0f));
    const passes::FaceCulling c = passes::hiddenFaceCulling(closedBox(true), mirror, view);
    EXPECT_EQ(c.mode, VkCullModeFlags(VK_CULL_MODE_BACK_BIT));
    EXPECT_NE(c.front, view.facing);
}

TEST(FaceCullingDecision, EveryFaceIsDrawnWhereTheBackFacesCanShow) {
    const passes::DrawView outside = passes::cameraDrawView(cameraAt({0.0f, 1.0f, 4.0f}, {0.0f, 0.0f, 0.0f}));
    EXPECT_EQ(passes::hiddenFaceCulling(closedBox(false), glm::mat4(1.0f), outside), passes::FaceCulling{})
        << "an inside-out mesh (a room seen from inside)";
    frame::GpuMesh open = closedBox(true);
    open.outward = false;
    open.closed = false;
    EXPECT_EQ(passes::hiddenFaceCulling(open, glm::mat4(1.0f), outside), passes::FaceCulling{}) << "an open mesh";
    frame::GpuMesh cutout = closedBox(true);
    cutout.alphaCutoff = 0.5f;
    EXPECT_EQ(passes::hiddenFaceCulling(cutout, glm::mat4(1.0f), outside), passes::FaceCulling{})
        << "an alpha-masked mesh (its holes show its inside)";
    const passes::DrawView inside = passes::cameraDrawView(cameraAt({0.1f, 0.2f, 0.3f}, {0.0f, 0.0f, -1.0f}));
    EXPECT_EQ(passes::hiddenFaceCulling(closedBox(true), glm::mat4(1.0f), inside), passes::FaceCulling{})
        << "a camera inside the bounds";
    const glm::mat4 moved = glm::translate(glm::mat4(1.0f), glm::vec3(0.0f, 1.0f, 4.0f));
    EXPECT_EQ(passes::hiddenFaceCulling(closedBox(true), moved, outside), passes::FaceCulling{})
        << "a camera inside the transformed bounds";
}

// The Translation scene (a moving box, a pedestal, a room seen from inside) with more closed meshes seen
// from outside: a sphere, a mirrored sphere (negative x scale) and a mirrored box, all casting.
scene::Scene cullingScene(scene::LightType light) {
    scene::Scene s = light == scene::LightType::Point ? threeLightScene() : temporalScene(Motion::Translation);
    addMesh(s, sphereMesh("ball", 0.3f, 10, 14));
    s.nodes.back().trs.translation = {-1.2f, 1.0f, 0.6f};
    addMesh(s, sphereMesh("mirrored ball", 0.25f, 9, 12));
    s.nodes.back().trs.translation = {0.2f, 1.5f, 0.9f};
    s.nodes.back().trs.scale = {-1.0f, 0.8f, 1.0f};
    addMesh(s, boxMesh("mirrored box", {-0.2f, -0.4f, -0.1f}, {0.3f, 0.2f, 0.25f}, {0.4f, 0.6f, 0.4f}));
    s.nodes.back().trs.translation = {-0.4f, 0.7f, -0.8f};
    s.nodes.back().trs.rotation = glm::angleAxis(0.7f, glm::normalize(glm::vec3(0.3f, 1.0f, 0.1f)));
    s.nodes.back().trs.scale = {1.0f, 1.0f, -1.2f};
    if (light == scene::LightType::Directional) {
        s.lights[0].type = scene::LightType::Directional;
        s.lights[0].direction = glm::normalize(glm::vec3(0.3f, -1.0f, 0.2f));
        s.lights[0].intensity = 2.0f;
    }
    scene::computeBounds(s);
    return s;
}

render::RendererSettings cullingSettings(frame::ScatterMethod method, bool cull) {
    render::RendererSettings r;
    r.width = r.height = 80;
    r.method = method;
    r.steps = 12;
    r.shadow.size = 256;
    r.cullHiddenFaces = cull;
    return r;
}

struct CullingCase {
    const char* name;
    scene::LightType light;
    frame::ScatterMethod method;
};
void PrintTo(const CullingCase& c, std::ostream* os) { *os << c.name; }

class FaceCullingImages : public GpuTest, public ::testing::WithParamInterface<CullingCase> {};

// Frames 0-3 of the animation with culling on and off (the temporal method's masked frames redraw the
// masked surface, culled too): the beauty, the scatter and the camera depth are the same bits.
TEST_P(FaceCullingImages, AreTheImagesOfDrawingEveryFace) {
    const CullingCase c = GetParam();
    const scene::Scene s = cullingScene(c.light);
    TestRenderer culled(s, cullingSettings(c.method, true)), every(s, cullingSettings(c.method, false));
    const std::vector<render::Aov> aovs = {render::Aov::Beauty, render::Aov::Scatter, render::Aov::Depth};
    for (int k = 0; k < 4; ++k) {
        const render::FrameRequest req = animationFrame(k, 30.0, aovs);
        culled.frame(uint64_t(k), req);
        every.frame(uint64_t(k), req);
        for (render::Aov aov : aovs) {
            const auto a = culled.renderer().readAov(aov, uint64_t(k));
            const auto b = every.renderer().readAov(aov, uint64_t(k));
            const ImageDiff d = diffAgainst(a, b);
            EXPECT_TRUE(sameBits(a, b)) << render::aovName(aov) << " frame " << k << ": worst " << d.worst
                                        << " of peak " << d.peak << " at pixel " << d.worstPixel;
            EXPECT_GT(rgbPeak(b), 0.0f) << render::aovName(aov) << " frame " << k;
        }
    }
}

INSTANTIATE_TEST_SUITE_P(
    Lights, FaceCullingImages,
    ::testing::Values(CullingCase{"SpotHybrid", scene::LightType::Spot, frame::ScatterMethod::Hybrid},
                      CullingCase{"SpotTemporal", scene::LightType::Spot, frame::ScatterMethod::Temporal},
                      CullingCase{"DirectionalHybrid", scene::LightType::Directional, frame::ScatterMethod::Hybrid},
                      CullingCase{"ThreeLightsWithPointTemporal", scene::LightType::Point,
                                  frame::ScatterMethod::Temporal}),
    [](const ::testing::TestParamInfo<CullingCase>& p) { return std::string(p.param.name); });

}  // namespace
}  // namespace tavs::test
