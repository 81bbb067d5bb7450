#version 460
// Reduced-resolution marching: the full-resolution in-scatter from the reduced grid's samples (each the
// exact value of its sample pixel, common/lowres.glsl) and the refined pixels' march. Nearest-depth
// upsampling: bilinear between the pixel's 2 x 2 samples when all of them lie within the depth tolerance of
// the pixel's own distance, otherwise the value of the sample nearest in depth, so no pixel takes a value
// from the other side of a depth edge. Where the refine cells give the pixel a weight w > 0
// (refine_cells.comp) the march_refine value m is blended in: w m + (1 - w) upsample (exactly m at w = 1).
#extension GL_GOOGLE_include_directive : require
#include "common/shared_types.h"
#include "common/lowres.glsl"

layout(local_size_x = 8, local_size_y = 8) in;
layout(set = 0, binding = kBindingSceneDepth) uniform sampler2D sceneDistance;
layout(set = 0, binding = kBindingLowresScatter) uniform sampler2D lowresScatter;
layout(set = 0, binding = kBindingRefinedScatter) uniform sampler2D refinedScatter;
layout(set = 0, binding = kBindingUpsampleRefineCells) uniform sampler2D refineCells;
layout(set = 0, binding = kBindingOutput, rgba32f) uniform writeonly image2D scatterImage;
layout(push_constant) uniform Push { LowresPush push; };

void main() {
    ivec2 p = ivec2(gl_GlobalInvocationID.xy);
    ivec2 size = ivec2(push.width, push.height);
    if (p.x >= size.x || p.y >= size.y) return;
    int s = int(push.scale);
    float d = texelFetch(sceneDistance, p, 0).r;
    LowresFootprint fp = lowresFootprint(p, s, size);
    vec3 bilinear = vec3(0.0), nearest = vec3(0.0);
    float nearestGap = 3.0e38;
    bool sameDepth = true;
    for (int k = 0; k < 4; ++k) {
        vec3 v = texelFetch(lowresScatter, fp.b[k], 0).rgb;
        float ds = texelFetch(sceneDistance, lowresSamplePixel(fp.b[k], s, size), 0).r;
        bilinear += fp.w[k] * v;
        sameDepth = sameDepth && lowresSameDepth(min(d, ds), max(d, ds), push.depthTolerance);
        float gap = abs(ds - d);
        if (gap < nearestGap) {
            nearestGap = gap;
            nearest = v;
        }
    }
    vec3 value = sameDepth ? bilinear : nearest;
    float w = texelFetch(refineCells, fp.b[0] + fp.b[3], 0).r;
    if (w > 0.0) value = w * texelFetch(refinedScatter, p, 0).rgb + (1.0 - w) * value;
    imageStore(scatterImage, p, vec4(value, 1.0));
}
