// Declarations shared by the C++ engine and the GLSL shaders: binding numbers, the per-frame uniform
// block and push-constant blocks. Only vec4/mat4/uvec4 members, so std140 / std430 layouts equal the
// C++ layout (checked with static_asserts in engine/src/render/frame_uniforms.h).
#ifndef TAVS_SHARED_TYPES_H
#define TAVS_SHARED_TYPES_H

#ifdef __cplusplus
#include <cstdint>
#include <glm/glm.hpp>
namespace tavs::gpu {
using vec4 = glm::vec4;
using mat4 = glm::mat4;
using uvec4 = glm::uvec4;
#define TAVS_CONST constexpr uint32_t
#else
#define TAVS_CONST const uint
#endif

// Descriptor bindings (set 0, push descriptors).
TAVS_CONST kBindingFrame = 0;         // FrameUniforms
TAVS_CONST kBindingShadowMap = 1;     // sampler2DShadow (comparison) of the light's depth
TAVS_CONST kBindingShadowDepth = 2;   // sampler2D of the same depth (raw values)
TAVS_CONST kBindingSceneDepth = 3;    // the camera's distance-to-hit image
TAVS_CONST kBindingInputA = 4;        // pass-specific inputs / outputs
TAVS_CONST kBindingInputB = 5;
TAVS_CONST kBindingInputC = 6;
TAVS_CONST kBindingOutput = 7;

TAVS_CONST kLightSpot = 0;
TAVS_CONST kLightDirectional = 1;

// std140 uniform block, one per frame in flight.
struct FrameUniforms {
    mat4 viewProj;        // world -> camera clip (Vulkan clip space, y down, depth 0..1)
    mat4 invViewProj;
    mat4 lightViewProj;   // world -> light clip (the shadow map's projection)
    mat4 invLightViewProj;
    vec4 cameraPos;       // xyz; w = far distance (rays that hit nothing stop there)
    vec4 lightPos;        // xyz (spot); w = light type
    vec4 lightDir;        // xyz: unit direction light travels; w = cos(outer cone)
    vec4 lightRadiance;   // rgb = colour * intensity; w = cos(inner cone)
    vec4 sigmaS;          // rgb scattering per unit length; w = HG g
    vec4 sigmaT;          // rgb extinction per unit length; w = light radius (the 1/d^2 clamp)
    vec4 shadowParams;    // x = 1/shadow-map size, y = PCF radius in texels, z = light near, w = 1: reversed-Z map
    vec4 screen;          // x = width, y = height, z = 1/width, w = 1/height
    vec4 ambient;         // rgb ambient radiance on surfaces; w = motion-mask slab half-width (radians for spot,
                          //   scene units for directional)
    vec4 lightPlane;      // directional: xyz point on the light's bounding plane; w = 1 when the light is present
};

// Per-draw push constants for mesh passes (96 bytes: within the 128 every device guarantees).
// Passes that need an object at its previous transform draw it again with that model matrix.
struct DrawPush {
    mat4 model;
    vec4 baseColor;
    uvec4 flags;          // x: pass-specific mode
};

#ifdef __cplusplus
}  // namespace tavs::gpu
#endif
#undef TAVS_CONST
#endif
