#version 460
// scatter_sum.comp's sum for the motion mask's pixels only (stencil-tested before the shader runs): every
// other pixel keeps the sum of the frame before, whose light images it still has.
#extension GL_GOOGLE_include_directive : require
#include "common/scatter_sum.glsl"

layout(early_fragment_tests) in;
layout(push_constant) uniform Push { uvec4 params; };  // x = light count
layout(location = 0) out vec4 sum;

void main() { sum = scatterSumAt(ivec2(gl_FragCoord.xy), params.x); }
