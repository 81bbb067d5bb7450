#version 450
#extension GL_GOOGLE_include_directive : require
#include "view_push.glsl"
layout(location = 0) in vec3 position;
layout(location = 1) in vec3 normal;
layout(location = 0) out vec3 vWorld;
layout(location = 1) out vec3 vNormal;
void main() {
    // precise and the example host's depth pre-pass expression (host_depth.vert): equal depths, so the
    // LESS_OR_EQUAL test against the pre-pass never fights.
    precise vec4 world = pc.model * vec4(position, 1.0);
    precise vec4 clip = frame.viewProj * world;
    vWorld = world.xyz;
    vNormal = transpose(inverse(mat3(pc.model))) * normal;  // as tavs's surface.vert
    gl_Position = clip;
}
