#version 450
// The viewer's picture: what tavs-render's combine and PNG writer make of its AOVs. In place in the
// radiance image (the forward pass's surface term, 0 where nothing was drawn): surface + tavs's scatter
// (or one of them, per view mode), linear. Into the display image: that, exposure-scaled, through the
// ACES fit and sRGB encode of tavs-render's PNGs (engine/src/io/image_io.cpp, tonemapChannel), the
// pixels tavs marched this frame tinted when asked.
layout(local_size_x = 8, local_size_y = 8) in;
layout(set = 0, binding = 0, rgba32f) uniform image2D radianceImage;
layout(set = 0, binding = 1, rgba8) uniform writeonly image2D displayImage;
layout(set = 0, binding = 2) uniform sampler2D scatterImage;  // tavs's RGBA32F scatter
layout(set = 0, binding = 3) uniform sampler2D maskImage;     // R8: 1 where tavs marched this frame
layout(push_constant) uniform Push {
    uvec4 params;   // x: width, y: height, z: view mode (0 surface + scatter, 1 scatter, 2 surface), w: tint the mask
    vec4 exposure;  // x
} pc;

vec3 tonemap(vec3 linear) {
    vec3 x = max(vec3(0.0), linear * pc.exposure.x);
    vec3 y = clamp((x * (2.51 * x + 0.03)) / (x * (2.43 * x + 0.59) + 0.14), 0.0, 1.0);
    return mix(1.055 * pow(y, vec3(1.0 / 2.4)) - 0.055, 12.92 * y, lessThanEqual(y, vec3(0.0031308)));
}

void main() {
    ivec2 p = ivec2(gl_GlobalInvocationID.xy);
    if (p.x >= int(pc.params.x) || p.y >= int(pc.params.y)) return;
    vec3 surface = imageLoad(radianceImage, p).rgb;
    vec3 scatter = texelFetch(scatterImage, p, 0).rgb;
    vec3 c = pc.params.z == 1u ? scatter : pc.params.z == 2u ? surface : surface + scatter;
    if (any(isnan(c)) || any(isinf(c))) c = vec3(0.0);
    imageStore(radianceImage, p, vec4(c, 1.0));
    vec3 shown = tonemap(c);
    if (pc.params.w != 0u) shown = mix(shown, vec3(1.0, 0.1, 0.1), 0.45 * texelFetch(maskImage, p, 0).r);
    imageStore(displayImage, p, vec4(shown, 1.0));
}
