#version 460
// Shadow volumes, the bounds' widening, stage 2: one instance per slab record (common/silhouette_records.glsl),
// kSlabVerticesPerInstance vertices: the k-th pair of triangles is the record's k-th face to draw, the
// rest collapse to a point (no fragments). A whole-screen record is one screen-covering triangle.
#extension GL_GOOGLE_include_directive : require
#include "common/frame.glsl"
#include "common/silhouette_records.glsl"

SLAB_BUFFER(readonly)
// The slab's six planes, flat: on a SIMD rasteriser a storage-buffer read in the fragment shader is a
// gather per lane and plane, a flat input one value per triangle.
layout(location = 0) flat out vec4 slabPlane[6];

void main() {
    uint s = uint(gl_InstanceIndex);
    uint v = uint(gl_VertexIndex);
    for (int k = 0; k < 6; ++k) slabPlane[k] = slab[s].plane[k];
    uvec4 info = slab[s].info;
    gl_Position = vec4(0.0, 0.0, 0.0, 1.0);  // collapsed
    if (info.x == kSlabWholeScreen) {
        // At depth 0: in front of every surface, so a depth test never drops it.
        const vec2 tri[3] = vec2[3](vec2(-1.0, -1.0), vec2(3.0, -1.0), vec2(-1.0, 3.0));
        if (v < 3u) gl_Position = vec4(tri[v], 0.0, 1.0);
        return;
    }
    // The slot-th face in `faces`, if there is one.
    uint slot = v / 6u, faces = info.y, face = 6u;
    for (uint k = 0u; k < 6u; ++k) {
        if ((faces & (1u << k)) == 0u) continue;
        if (slot == 0u) {
            face = k;
            break;
        }
        --slot;
    }
    if (face == 6u) return;
    // The face's corners in strip order (the triangles are 0 1 2 and 1 2 3); sides follow the
    // cross-section's cycle 0, 1, 3, 2.
    const uint cycle[5] = uint[5](0u, 1u, 3u, 2u, 0u);
    const uint strip[6] = uint[6](0u, 1u, 2u, 1u, 2u, 3u);
    uint c = strip[v % 6u];
    vec3 p;
    if (face < 4u) {
        uint i = cycle[face], j = cycle[face + 1u];
        p = c == 0u ? slab[s].nearP[i].xyz : c == 1u ? slab[s].nearP[j].xyz : c == 2u ? slab[s].farP[i].xyz : slab[s].farP[j].xyz;
    } else {
        p = face == 4u ? slab[s].nearP[c].xyz : slab[s].farP[c].xyz;
    }
    gl_Position = frame.viewProj * vec4(p, 1.0);
}
