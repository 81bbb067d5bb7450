#version 450
#extension GL_GOOGLE_include_directive : require
// The surface term tavs's own surface pass computes (shaders/surface.frag), from the viewer's own shadow
// map: Lp * exp(-sigma_t * dp), Lp = one-sided Lambert under the light (spot cone, range window, 1/d^2, the light's
// path attenuated by exp(-sigma_t * d_light), PCF shadow) plus a constant ambient. Linear radiance; the
// compose pass adds tavs's scatter and tonemaps.
#include "view_push.glsl"
layout(location = 0) in vec3 vWorld;
layout(location = 1) in vec3 vNormal;
layout(location = 0) out vec4 outRadiance;
layout(set = 0, binding = 0) uniform sampler2DShadow shadowMap;

// KHR_lights_punctual's recommended spot falloff, squared (as tavs's spotConeFactor).
float spotConeFactor(vec3 toPoint) {
    if (frame.lightPos.w > 0.5) return 1.0;
    float cd = dot(frame.lightDir.xyz, toPoint);
    float cosOuter = frame.lightDir.w, cosInner = frame.lightRadiance.w;
    float scale = 1.0 / max(0.001, cosInner - cosOuter);
    float a = clamp(cd * scale - cosOuter * scale, 0.0, 1.0);
    return a * a;
}

// KHR_lights_punctual range window at distance d (lightPlane.w = range, 0: infinite; as tavs's rangeWindow).
float rangeWindow(float d) {
    if (!(frame.lightPlane.w > 0.0)) return 1.0;
    float x = d / frame.lightPlane.w;
    float a = clamp(1.0 - x * x * x * x, 0.0, 1.0);
    return a * a;
}

// PCF visibility from the light: (2r+1)^2 bilinear comparisons; outside the map and beyond its far
// plane = lit (as tavs's shadowVisibility).
float shadowVisibility(vec3 p) {
    vec4 c = frame.lightViewProj * vec4(p, 1.0);
    if (c.w <= 0.0) return 1.0;
    vec3 ndc = c.xyz / c.w;
    if (frame.shadowParams.w > 0.5 ? ndc.z <= 0.0 : ndc.z >= 1.0) return 1.0;
    vec2 uv = ndc.xy * 0.5 + 0.5;
    int r = int(frame.shadowParams.y);
    float texel = frame.shadowParams.x;
    float sum = 0.0;
    for (int y = -r; y <= r; ++y)
        for (int x = -r; x <= r; ++x) sum += texture(shadowMap, vec3(uv + vec2(x, y) * texel, ndc.z));
    return sum / float((2 * r + 1) * (2 * r + 1));
}

void main() {
    vec3 toCamera = frame.cameraPos.xyz - vWorld;
    float dp = length(toCamera);
    vec3 n = normalize(vNormal);
    if (dot(n, toCamera) < 0.0) n = -n;  // either side may face the camera (rooms are seen from inside)
    vec3 albedo = pc.baseColor.rgb;
    vec3 sigmaT = frame.sigmaT.xyz;
    vec3 direct = vec3(0.0);
    if (frame.shadowParams.z > 0.5) {
        vec3 l;
        float falloff, lightPath;
        if (frame.lightPos.w > 0.5) {
            l = -frame.lightDir.xyz;
            falloff = 1.0;
            lightPath = max(0.0, dot(vWorld - frame.lightPlane.xyz, frame.lightDir.xyz));
        } else {
            vec3 d = vWorld - frame.lightPos.xyz;
            float dist = max(length(d), frame.sigmaT.w);
            l = -d / dist;
            falloff = spotConeFactor(d / dist) * rangeWindow(dist) / (dist * dist);
            lightPath = dist;
        }
        float ndl = max(0.0, dot(n, l));  // one-sided: a face turned away from the light gets no direct light
        if (ndl > 0.0 && falloff > 0.0)
            direct = albedo * (1.0 / 3.14159265358979) * frame.lightRadiance.rgb * ndl * falloff *
                     shadowVisibility(vWorld) * exp(-sigmaT * lightPath);
    }
    vec3 lp = direct + albedo * frame.ambient.rgb;
    outRadiance = vec4(lp * exp(-sigmaT * dp), 1.0);
}
