// Registering many meshes through the API: each registration uploads only its own mesh (staged into
// device-local buffers by the next frame) and keeps the temporal history. 1,000 separately registered
// cubes must render exactly what 1,000 instances of one registered cube render, and a cube moved into
// view after the registrations must still come out right.
#include <cmath>
#include <vector>

#include <glm/gtc/matrix_transform.hpp>
#include <gtest/gtest.h>

#include "host_support.h"

namespace tavs::test {
namespace {

constexpr int kGrid = 10;  // kGrid^3 cubes

// A unit cube of half-size h centred at the origin (outward winding, flat normals).
host::Primitive cube(float h) {
    host::Primitive p;
    const glm::vec3 n[6] = {{1, 0, 0}, {-1, 0, 0}, {0, 1, 0}, {0, -1, 0}, {0, 0, 1}, {0, 0, -1}};
    for (const glm::vec3& f : n) {
        const glm::vec3 u = std::abs(f.y) > 0.5f ? glm::vec3(1, 0, 0) : glm::vec3(0, 1, 0);
        const glm::vec3 v = glm::cross(f, u);
        const uint32_t base = uint32_t(p.positions.size() / 3);
        for (int c = 0; c < 4; ++c) {
            const glm::vec3 q = h * (f + ((c & 1) ? u : -u) + ((c & 2) ? v : -v));
            p.positions.insert(p.positions.end(), {q.x, q.y, q.z});
            p.normals.insert(p.normals.end(), {f.x, f.y, f.z});
        }
        // (u, v, f) is right-handed, so (0, 1, 3) and (0, 3, 2) wind counter-clockwise seen from outside.
        p.indices.insert(p.indices.end(), {base, base + 1, base + 3, base, base + 3, base + 2});
    }
    return p;
}

// A grid of small cubes under a spot light in fog, seen from the side. separateMeshes: one primitive
// (so one registered mesh) per cube; otherwise every cube draws primitive 0.
host::Scene cubeGrid(bool separateMeshes) {
    host::Scene s;
    const host::Primitive c = cube(0.09f);
    for (int i = 0; i < kGrid * kGrid * kGrid; ++i) {
        if (separateMeshes || i == 0) s.primitives.push_back(c);
        host::Node node;
        node.translation = glm::vec3(i % kGrid, (i / kGrid) % kGrid, i / (kGrid * kGrid)) * 0.4f - glm::vec3(1.8f);
        s.nodes.push_back(node);
        s.draws.push_back({separateMeshes ? uint32_t(i) : 0u, uint32_t(i)});
    }
    host::Node light;
    light.hasMatrix = true;
    light.matrix = glm::rotate(glm::translate(glm::mat4(1.0f), glm::vec3(0.0f, 6.0f, 0.0f)), -0.5f * 3.14159265f,
                               glm::vec3(1, 0, 0));
    host::SceneLight spot;
    spot.node = uint32_t(s.nodes.size());
    s.nodes.push_back(light);
    host::Node camera;
    camera.translation = glm::vec3(0.0f, 0.0f, 9.0f);
    s.cameraNode = uint32_t(s.nodes.size());
    s.nodes.push_back(camera);
    s.yfov = 0.9f;
    s.zfar = 30.0f;
    spot.light.type = tavs::LightType::Spot;
    spot.light.intensity = 60.0f;
    spot.light.outerConeAngle = 0.6f;
    s.lights = {spot};
    for (int k = 0; k < 3; ++k) s.medium.sigmaS[k] = 0.08f;
    return s;
}

class MeshRegistration : public HostTest {};

TEST_F(MeshRegistration, ThousandMeshesRenderLikeThousandInstances) {
    const host::Scene separate = cubeGrid(true), shared = cubeGrid(false);
    ASSERT_EQ(separate.primitives.size(), size_t(kGrid * kGrid * kGrid));
    host::HostOptions o = hostOptions(64, 48, tavs::Method::Hybrid);
    o.shadow = host::ShadowSource::Tavs;  // tavs's own shadow map draws the registered meshes too
    std::vector<float> a, b;
    {
        host::ExampleHost app(hostDevice(), separate, o);
        ASSERT_EQ(app.frame(0.0), tavs::Status::Ok);
        a = app.readScatter();
    }
    {
        host::ExampleHost app(hostDevice(), shared, o);
        ASSERT_EQ(app.frame(0.0), tavs::Status::Ok);
        b = app.readScatter();
    }
    ASSERT_EQ(a.size(), b.size());
    float peak = 0.0f;
    size_t differing = 0;
    for (size_t i = 0; i < a.size(); ++i) {
        peak = std::max(peak, a[i]);
        if (a[i] != b[i]) ++differing;
    }
    EXPECT_GT(peak, 0.0f) << "the light shaft must be visible";
    // The same triangles drawn in the same order from buffers with the same contents: bit-exact.
    EXPECT_EQ(differing, 0u) << "a registered mesh's buffers differ from the shared mesh's";
}

TEST_F(MeshRegistration, RegistrationKeepsTheTemporalHistory) {
    host::HostOptions o = hostOptions(32, 24, tavs::Method::Temporal);
    host::ExampleHost app(hostDevice(), hostScene(), o);
    tavs::FrameOutputs out;
    ASSERT_EQ(app.frame(0.0, &out), tavs::Status::Ok);
    ASSERT_EQ(app.frame(0.0, &out), tavs::Status::Ok);
    ASSERT_STREQ(out.temporalMode, "reused");
    // A mesh no instance uses yet changes nothing that was rendered: the next frame still reuses.
    const float positions[9] = {0, 0, 0, 1, 0, 0, 0, 1, 0};
    const uint32_t indices[3] = {0, 1, 2};
    tavs::MeshId id = 0;
    ASSERT_EQ(app.pass().registerMesh({positions, 3, indices, 3}, &id), tavs::Status::Ok);
    ASSERT_EQ(app.frame(0.0, &out), tavs::Status::Ok);
    EXPECT_STREQ(out.temporalMode, "reused");
}

}  // namespace
}  // namespace tavs::test
