#version 450
// The example host's depth pre-pass: positions only. precise and the same expression as tavs-view's
// forward pass (view_forward.vert), so passes that depth-test against this buffer get equal depths.
layout(location = 0) in vec3 position;
layout(push_constant) uniform Push { mat4 viewProj; mat4 model; } pc;
void main() {
    precise vec4 world = pc.model * vec4(position, 1.0);
    precise vec4 clip = pc.viewProj * world;
    gl_Position = clip;
}
