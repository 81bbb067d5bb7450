#version 460
// The surface term of the paper's Eq. 1: Lp * exp(-sigma_t * dp). Lp is Lambert under the light
// (spot cone, range window, 1/d^2, the light's own path attenuated by exp(-sigma_t * d_light), PCF shadow) plus a
// constant ambient, with the albedo baseColorFactor * baseColorTexture; alpha-masked meshes discard
// the fragments below their cutoff. Also writes the ray distance dp (the scatter passes integrate up to it).
#extension GL_GOOGLE_include_directive : require
#include "common/frame.glsl"
#include "common/light_kind.glsl"
#include "common/material.glsl"

layout(set = 0, binding = kBindingShadowMap) uniform sampler2DShadow shadowMap;
layout(push_constant) uniform Push { DrawPush draw; };
layout(location = 0) in vec3 worldPos;
layout(location = 1) in vec3 worldNormal;
layout(location = 2) in vec2 uv;
layout(location = 0) out vec4 outRadiance;
layout(location = 1) out float outDistance;

void main() {
    vec4 base = baseColor(draw, uv);  // before any discard: the implicit derivatives need the whole quad
    if (alphaMasked(draw, base.a)) discard;
    vec3 toCamera = frame.cameraPos.xyz - worldPos;
    float dp = length(toCamera);
    if (dp > frame.cameraPos.w) discard;  // past the far distance (depth clamp keeps the far plane from clipping)
    vec3 n = normalize(worldNormal);
    if (dot(n, toCamera) < 0.0) n = -n;  // two-sided: rooms are seen from inside
    vec3 albedo = base.rgb;
    vec3 sigmaT = frame.sigmaT.xyz;

    vec3 direct = vec3(0.0);
    if (frame.lightMode.x != kLightAbsent) {
        vec3 l;
        float falloff;
        float lightPath;
        if (kLightKind == kLightDirectional) {
            l = -frame.lightDir.xyz;
            falloff = 1.0;
            lightPath = max(0.0, dot(worldPos - frame.lightPlane.xyz, frame.lightDir.xyz));
        } else {
            vec3 d = worldPos - frame.lightPos.xyz;
            float dist = max(length(d), frame.sigmaT.w);
            l = -d / dist;
            falloff = spotConeFactor(d / dist) * rangeWindow(dist) / (dist * dist);
            lightPath = dist;
        }
        float ndl = max(0.0, dot(n, l));
        if (ndl > 0.0 && falloff > 0.0) {
            // No caster can shadow the view: the shadow map was not rendered.
            float v = frame.lightMode.x == kLightUnshadowed ? 1.0 : shadowVisibility(shadowMap, worldPos, kLightKind == kLightPoint);
            direct = albedo * (1.0 / 3.14159265358979) * frame.lightRadiance.rgb * ndl * falloff * v * exp(-sigmaT * lightPath);
        }
    }
    vec3 lp = direct + albedo * frame.ambient.rgb;
    outRadiance = vec4(lp * exp(-sigmaT * dp), 1.0);
    outDistance = dp;
}
