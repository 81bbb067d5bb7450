// tavs-view's forward pass parameters: per frame in a uniform buffer (forward_pass.cpp fills it with the
// values tavs's own surface pass uses), per draw in push constants (80 bytes: lavapipe guarantees 128).
layout(set = 0, binding = 1, std140) uniform Frame {
    mat4 viewProj;
    mat4 lightViewProj;  // world -> the viewer's shadow map's clip space
    vec4 lightPos;       // xyz; w: 0 spot, 1 directional
    vec4 lightDir;       // the direction light travels (unit); w: cos(outer cone)
    vec4 lightRadiance;  // colour * intensity; w: cos(inner cone)
    vec4 sigmaT;         // xyz: extinction per unit length; w: light radius (the 1/d^2 clamp)
    vec4 cameraPos;      // xyz
    vec4 shadowParams;   // x: 1 / shadow-map size, y: PCF radius in texels, z: 1 light present, w: 1 reversed-Z map
    vec4 ambient;        // rgb: ambient radiance on surfaces
    vec4 lightPlane;     // directional: xyz, where the light enters the scene's bounds; w: spot range (0: infinite)
} frame;
layout(push_constant) uniform Push {
    mat4 model;
    vec4 baseColor;
} pc;
