#include "frame/frame_setup.h"

#include <algorithm>
#include <cmath>

#include <glm/gtc/matrix_transform.hpp>

namespace tavs::frame {
namespace {

static_assert(sizeof(gpu::FrameUniforms) == 4 * 64 + 12 * 16 + 6 * 64, "FrameUniforms must match its std140 layout");
static_assert(sizeof(gpu::DrawPush) == 64 + 3 * 16, "DrawPush must match its std430 layout");
static_assert(sizeof(gpu::ScatterPush) == 64, "ScatterPush must match its std430 layout");
static_assert(sizeof(gpu::LowresPush) == 32, "LowresPush must match its std430 layout");
static_assert(sizeof(gpu::MinMaxPush) == 32, "MinMaxPush must match its std430 layout");
static_assert(sizeof(gpu::MaskRowsPush) == 16, "MaskRowsPush must match its std430 layout");
static_assert(sizeof(gpu::SilhouettePush) == 64 + 4 * 16, "SilhouettePush must match its std430 layout");
static_assert(gpu::kMaxLights == scene::kMaxLights, "the shaders' light count must be the scene's");

// Vulkan clip space has y pointing down; flipping the projection keeps world +Y up on screen.
glm::mat4 vulkanPerspective(float fovy, float aspect, float znear, float zfar) {
    glm::mat4 p = glm::perspectiveRH_ZO(fovy, aspect, znear, zfar);
    p[1][1] *= -1.0f;
    return p;
}

glm::vec3 anyPerpendicular(glm::vec3 d) { return std::abs(d.y) < 0.99f ? glm::vec3(0, 1, 0) : glm::vec3(1, 0, 0); }

// The six cube faces of a point light: +X, -X, +Y, -Y, +Z, -Z, each a 90-degree square perspective
// along its axis, mapping the offset from the light (not the world position) to clip space. Together
// the faces cover every direction, and a direction's face is its major axis (the shaders'
// pointLightFace), so the point projects inside that face's [-1, 1]^2.
std::array<glm::mat4, 6> cubeFaceProjFromLight(float znear, float zfar) {
    const glm::vec3 axes[6] = {{1, 0, 0}, {-1, 0, 0}, {0, 1, 0}, {0, -1, 0}, {0, 0, 1}, {0, 0, -1}};
    const glm::vec3 ups[6] = {{0, -1, 0}, {0, -1, 0}, {0, 0, 1}, {0, 0, -1}, {0, -1, 0}, {0, -1, 0}};
    const glm::mat4 proj = vulkanPerspective(glm::half_pi<float>(), 1.0f, znear, zfar);
    std::array<glm::mat4, 6> faces;
    for (int f = 0; f < 6; ++f) faces[f] = proj * glm::lookAtRH(glm::vec3(0.0f), axes[f], ups[f]);
    return faces;
}

}  // namespace

CameraState cameraState(const scene::Camera& camera, float imageAspect) {
    CameraState s;
    s.position = glm::vec3(camera.cameraToWorld[3]);
    s.view = glm::inverse(camera.cameraToWorld);
    // The output image's aspect wins over the file's aspectRatio, so pixels stay square at any --size.
    const float aspect = imageAspect;
    s.znear = camera.znear;
    s.zfar = camera.zfar;
    s.proj = vulkanPerspective(camera.yfov, aspect, s.znear, s.zfar);
    return s;
}

LightState lightState(const scene::Light& light, glm::vec3 bmin, glm::vec3 bmax) {
    LightState s;
    s.type = light.type;
    s.position = light.position;
    s.direction = glm::normalize(light.direction);
    s.radiance = light.color * light.intensity;
    s.range = light.type == scene::LightType::Directional ? 0.0f : std::max(light.range, 0.0f);
    s.cosInner = std::cos(light.innerConeAngle);
    s.cosOuter = std::cos(light.outerConeAngle);
    const glm::vec3 centre = 0.5f * (bmin + bmax);
    const float radius = std::max(0.5f * glm::length(bmax - bmin), 1e-6f);
    s.radius = 1e-4f * radius;
    if (light.type == scene::LightType::Point) {
        s.cosOuter = -1.0f;  // no cone (scatter_math.glsl: cosOuter < 0 is a point light)
        s.cosInner = 1.0f;
        s.zfar = std::max((glm::length(centre - s.position) + radius) * 1.01f, 1e-5f);
        s.znear = std::max(s.zfar * 2e-3f, 1e-6f);  // the spot light's depth-precision rule, per face
        s.faceProjFromLight = cubeFaceProjFromLight(s.znear, s.zfar);
        s.viewProj = s.faceProjFromLight[0] * glm::translate(glm::mat4(1.0f), -s.position);
        s.fov = glm::half_pi<float>();
        s.planePoint = s.position;
    } else if (light.type == scene::LightType::Spot) {
        glm::mat4 view = glm::lookAtRH(s.position, s.position + s.direction, anyPerpendicular(s.direction));
        float farthest = glm::length(centre - s.position) + radius;
        s.zfar = std::max(farthest * 1.01f, 1e-5f);
        // The near plane sets the shadow map's depth precision far from the light: with 1e-4 * far a floor
        // 4 m away resolved only ~1 mm and showed acne speckles; 2e-3 * far resolves ~0.1 mm there.
        // Geometry nearer the light than that (2 cm for a 10 m far distance) casts no shadow.
        s.znear = std::max(s.zfar * 2e-3f, 1e-6f);
        // A square frustum containing the outer cone (fov = 2 * outer), with a little margin for PCF.
        float fov = std::min(2.0f * light.outerConeAngle * 1.05f + 0.02f, glm::radians(170.0f));
        s.viewProj = vulkanPerspective(fov, 1.0f, s.znear, s.zfar) * view;
        s.fov = fov;
        s.planePoint = s.position;
    } else {
        glm::vec3 eye = centre - s.direction * (radius * 2.0f);
        glm::mat4 view = glm::lookAtRH(eye, centre, anyPerpendicular(s.direction));
        glm::mat4 ortho = glm::orthoRH_ZO(-radius, radius, -radius, radius, radius * 0.5f, radius * 3.5f);
        ortho[1][1] *= -1.0f;
        s.viewProj = ortho * view;
        s.orthoHalfWidth = radius;
        s.znear = radius * 0.5f;
        s.zfar = radius * 3.5f;
        s.planePoint = centre - s.direction * radius;  // light enters the scene's bounding sphere here
        s.position = eye;
    }
    return s;
}

float volumeSlabHalfWidth(const LightState& light) {
    // One bilinear comparison reads texels up to one texel away per axis, sqrt(2) in all; a point light's
    // taps are also clamped up to half a texel (+ 1/64) inside their face: (1 + 0.52) sqrt(2). The
    // rest is margin for the filter's fixed-point coordinates.
    const float texels = light.type == scene::LightType::Point ? 2.25f : 1.5f;
    return texels * light.shadowTexel;
}

uint32_t gpuLightKind(scene::LightType type) {
    return type == scene::LightType::Directional ? gpu::kLightDirectional
           : type == scene::LightType::Point     ? gpu::kLightPoint
                                                 : gpu::kLightSpot;
}

gpu::FrameUniforms frameUniforms(const CameraState& cam, const LightState& light, const scene::Medium& medium,
                                 const SurfaceSettings& surface, uint32_t width, uint32_t height) {
    gpu::FrameUniforms u{};
    u.viewProj = cam.proj * cam.view;
    u.invViewProjFromEye = glm::inverse(cam.proj * glm::mat4(glm::mat3(cam.view)));
    u.lightViewProj = light.viewProj;
    u.invLightViewProj = glm::inverse(light.viewProj);
    u.cameraPos = glm::vec4(cam.position, cam.zfar);
    u.lightPos = glm::vec4(light.position, float(gpuLightKind(light.type)));
    u.lightDir = glm::vec4(light.direction, light.cosOuter);
    u.lightRadiance = glm::vec4(light.present ? light.radiance : glm::vec3(0.0f), light.cosInner);
    u.sigmaS = glm::vec4(medium.sigmaS, medium.g);
    u.sigmaT = glm::vec4(medium.sigmaT(), light.radius);
    u.shadowParams = glm::vec4(1.0f / float(surface.shadowMapSize), float(surface.pcfRadius), light.znear,
                               light.shadowReversedZ ? 1.0f : 0.0f);
    u.screen = glm::vec4(float(width), float(height), 1.0f / float(width), 1.0f / float(height));
    u.ambient = glm::vec4(surface.ambient, 0.0f);
    u.lightPlane = glm::vec4(light.planePoint, light.range);
    u.mask.y = volumeSlabHalfWidth(light);
    u.lightMode = glm::uvec4(light.present ? gpu::kLightShadowed : gpu::kLightAbsent, 0u, 0u, 0u);
    for (int f = 0; f < 6; ++f) u.lightFaceProjFromLight[f] = light.faceProjFromLight[f];
    return u;
}

}  // namespace tavs::frame
