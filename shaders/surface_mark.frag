#version 460
// The surface mark (passes/surface_mark_pass.h): sets kSurfaceBit at the masked pixels whose kept surface
// point a light's changed shadow-map texels can shade. Outside the movers' footprints a pixel keeps its
// visible point, and its radiance changes only if a PCF tap of some light reads a texel the movers covered
// at either pose: then the point's light clip position lies in that light's change region (the movers'
// bounds projected, widened by the taps' reach, behind their nearest depth key). The point is rebuilt from
// the kept distance along the pixel's ray; the region's half-texel slack holds the difference from the
// rasterised position. Pixels this discards keep their surface. Stencil only (the pipeline's REPLACE).
#extension GL_GOOGLE_include_directive : require
#include "common/frame.glsl"

layout(set = 0, binding = kBindingSceneDepth) uniform sampler2D keptDistance;
layout(push_constant) uniform Push { SurfaceMarkPush mark; };

void main() {
    ivec2 p = ivec2(gl_FragCoord.xy);
    float d = texelFetch(keptDistance, p, 0).r;
    if (!(d < frame.cameraPos.w)) discard;  // no surface there: nothing the lights shade
    if (mark.bounded == 0u) return;
    vec3 o, w;
    cameraRay(vec2(p), o, w);
    vec4 c = frame.lightViewProj * vec4(o + d * w, 1.0);
    if (!(c.w > 0.0)) discard;  // behind a spot light's plane: lit in both maps
    vec3 n = c.xyz / c.w;
    if (n.x < mark.changeX0 || n.x > mark.changeX1 || n.y < mark.changeY0 || n.y > mark.changeY1 ||
        n.z < mark.changeNearZ)
        discard;
}
