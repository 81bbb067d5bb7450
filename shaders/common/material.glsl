// The base-colour material of a mesh draw (layout in common/shared_types.h): texture coordinates read by
// vertex index from a storage buffer (so depth-only passes keep a position-only vertex stream), and the
// base-colour texture, an sRGB image whose sampling returns linear colour.
#ifndef TAVS_MATERIAL_GLSL
#define TAVS_MATERIAL_GLSL
#include "common/shared_types.h"

#ifdef TAVS_MATERIAL_VERTEX
layout(std430, set = 0, binding = kBindingTexcoords) readonly buffer Texcoords {
    vec2 texcoords[];
};

// The vertex's texture coordinates (KHR_texture_transform already applied); 0 for meshes without any.
vec2 vertexTexcoord(DrawPush draw) {
    return draw.material.y != 0.0 ? texcoords[gl_VertexIndex] : vec2(0.0);
}
#else
layout(set = 0, binding = kBindingBaseColorTexture) uniform sampler2D baseColorTexture;

// baseColorFactor * baseColorTexture (a white texture for meshes without one).
vec4 baseColor(DrawPush draw, vec2 uv) {
    return draw.baseColor * texture(baseColorTexture, uv);
}

// Alpha-masked meshes drop the fragments below the cutoff (0 for the others: nothing is dropped).
bool alphaMasked(DrawPush draw, float alpha) {
    return alpha < draw.material.x;
}
#endif
#endif
