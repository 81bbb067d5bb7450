// Per-frame camera and light state derived from the scene: view/projection matrices (Vulkan clip space:
// y down, depth 0..1, so image row 0 is the top), the light's shadow-map projection fitted to the scene,
// and the FrameUniforms block the shaders read.
#pragma once
#include <array>

#include <glm/glm.hpp>

#include "frame/settings.h"
#include "scene/scene.h"
#include "shaders/common/shared_types.h"

namespace tavs::frame {

struct CameraState {
    glm::mat4 view{1.0f};
    glm::mat4 proj{1.0f};
    glm::vec3 position{0.0f};
    float znear = 0.05f, zfar = 100.0f;
    friend bool operator==(const CameraState&, const CameraState&) = default;
};

struct LightState {
    bool present = true;
    scene::LightType type = scene::LightType::Spot;
    glm::vec3 position{0.0f};
    glm::vec3 direction{0.0f, -1.0f, 0.0f};
    glm::vec3 radiance{1.0f};  // colour * intensity
    float cosInner = 1.0f, cosOuter = 0.7f;
    glm::mat4 viewProj{1.0f};  // world -> light clip (point: the +X face's)
    // Point light: offset from the light (x - position) -> clip of the six cube faces (+X, -X, +Y, -Y,
    // +Z, -Z), 90-degree perspective projections; the shadow map holds them as tiles of one atlas
    // (gpu::kPointFaceColumns x gpu::kPointFaceRows faces, face f at column f % columns, row f / columns).
    // Relative to the light, so a face's depth does not carry the rounding of the light's world position
    // (with it, surfaces facing a face squarely, where the slope bias is 0, showed acne).
    std::array<glm::mat4, 6> faceProjFromLight{};
    float znear = 0.05f, zfar = 100.0f;
    glm::vec3 planePoint{0.0f};   // directional: where light enters the scene bounds
    float radius = 1e-4f;         // clamps 1/d^2 near the light
    float range = 0.0f;           // spot, point: KHR_lights_punctual range (its window), 0 = infinite
    float fov = 0.0f;             // spot: the shadow map's square field of view (point: a face's, pi/2)
    float orthoHalfWidth = 0.0f;  // directional: half the shadow map's width in scene units
    // The shadow map's texel (spot, point: the largest angle one subtends; directional: its width), set by the
    // renderer for the map in use (its own or the host's), and the map's depth convention.
    float shadowTexel = 0.0f;
    bool shadowReversedZ = false;
    glm::uvec2 shadowExtent{0, 0};
    friend bool operator==(const LightState&, const LightState&) = default;
};

CameraState cameraState(const scene::Camera& camera, float imageAspect);
// boundsMin/Max: world bounds of everything that can cast or receive (all frames of the animation).
LightState lightState(const scene::Light& light, glm::vec3 boundsMin, glm::vec3 boundsMax);

// Half-width of the slabs that widen the shadow-volume bounds (common/silhouette.glsl): the angle
// (spot, point) or distance (directional) of the texels one medium comparison can read around its point.
float volumeSlabHalfWidth(const LightState& light);

// The light's kind as the shaders name it (gpu::kLightSpot, kLightDirectional, kLightPoint): FrameUniforms'
// lightPos.w, and the scatter shaders' specialization constant.
uint32_t gpuLightKind(scene::LightType type);

gpu::FrameUniforms frameUniforms(const CameraState& cam, const LightState& light, const scene::Medium& medium,
                                 const SurfaceSettings& surface, uint32_t width, uint32_t height);

}  // namespace tavs::frame
