#version 460
// Shadow volumes, stage 2: silhouette extrusion (common/shadow_volume_gs.glsl).
#extension GL_GOOGLE_include_directive : require
#include "common/frame.glsl"

layout(triangles_adjacency) in;
layout(triangle_strip, max_vertices = 15) out;
layout(push_constant) uniform Push { DrawPush draw; };
layout(location = 0) in vec3 worldPos[];
layout(location = 0) flat out vec4 svPlane;
layout(location = 1) flat out uint svTag;

#include "common/shadow_volume_gs.glsl"

void main() {
    emitShadowVolume(worldPos[0], worldPos[1], worldPos[2], worldPos[3], worldPos[4], worldPos[5], (draw.flags.x & 1u) != 0u, 0u);
}
