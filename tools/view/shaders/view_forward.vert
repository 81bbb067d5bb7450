#version 450
#extension GL_GOOGLE_include_directive : require
#include "view_push.glsl"
layout(location = 0) in vec3 position;
layout(location = 1) in vec3 normal;
layout(location = 0) out vec3 vWorld;
layout(location = 1) out vec3 vNormal;
void main() {
    vWorld = vec3(pc.model * vec4(position, 1.0));
    vNormal = mat3(pc.model) * normal;  // the scene's transforms are rigid + uniform scale
    gl_Position = frame.viewProj * vec4(vWorld, 1.0);
}
