#version 450
#extension GL_GOOGLE_include_directive : require
// Lambert with the light (no shadows: tavs's own shadow map stays inside tavs), attenuated by the medium,
// plus tavs's in-scatter at this pixel, tonemapped for display.
#include "view_push.glsl"
layout(location = 0) in vec3 vWorld;
layout(location = 1) in vec3 vNormal;
layout(location = 0) out vec4 outColor;
layout(set = 0, binding = 0) uniform sampler2D scatterImage;
layout(set = 0, binding = 2) uniform sampler2D maskImage;  // R8: 1 where tavs marched this frame

void main() {
    vec3 n = normalize(vNormal);
    vec3 l;
    float falloff;
    float lightDistance;
    if (frame.lightPos.w < 0.5) {
        vec3 toLight = frame.lightPos.xyz - vWorld;
        lightDistance = length(toLight);
        l = toLight / max(lightDistance, 1e-6);
        float cd = dot(-l, normalize(frame.lightDir.xyz));
        float spot = clamp((cd - frame.lightDir.w) / max(frame.lightColor.w - frame.lightDir.w, 1e-4), 0.0, 1.0);
        falloff = spot * spot / max(lightDistance * lightDistance, 1e-6);
    } else {
        l = -normalize(frame.lightDir.xyz);
        lightDistance = 0.0;
        falloff = 1.0;
    }
    float ndl = abs(dot(n, l));  // two-sided, like tavs's surface pass
    vec3 albedo = pc.baseColor.rgb;
    vec3 lp = albedo / 3.14159265 * frame.lightColor.rgb * ndl * falloff * exp(-frame.sigmaT.xyz * lightDistance) + albedo * 0.02;
    float dp = length(vWorld - frame.cameraPos.xyz);
    vec3 surface = lp * exp(-frame.sigmaT.xyz * dp);
    vec3 scatter = texelFetch(scatterImage, ivec2(gl_FragCoord.xy), 0).rgb;
    vec3 c = (frame.cameraPos.w > 0.5 && frame.cameraPos.w < 1.5 ? scatter : surface + scatter) * frame.sigmaT.w;
    c = vec3(1.0) - exp(-c);          // soft tonemap
    if (frame.cameraPos.w > 1.5) c = mix(c, vec3(1.0, 0.1, 0.1), 0.45 * texelFetch(maskImage, ivec2(gl_FragCoord.xy), 0).r);
    outColor = vec4(pow(c, vec3(1.0 / 2.2)), 1.0);
}
