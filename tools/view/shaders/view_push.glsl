// tavs-view's forward pass parameters: per frame in a uniform buffer, per draw in push constants (80
// bytes: lavapipe guarantees 128).
layout(set = 0, binding = 1, std140) uniform Frame {
    mat4 viewProj;
    vec4 lightPos;     // w: 0 spot, 1 directional
    vec4 lightDir;     // the direction light travels; w: cos(outer cone)
    vec4 lightColor;   // colour * intensity; w: cos(inner cone)
    vec4 sigmaT;       // xyz: extinction per unit length; w: exposure
    vec4 cameraPos;    // xyz; w: view mode (0 lit + scatter, 1 scatter only, 2 lit + scatter with the mask tinted)
} frame;
layout(push_constant) uniform Push {
    mat4 model;
    vec4 baseColor;
} pc;
