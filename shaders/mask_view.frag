#version 460
// Mask view: 1 where the stencil test passed (the pixel was marched again this frame).
layout(early_fragment_tests) in;
layout(location = 0) out float outMask;
void main() { outMask = 1.0; }
