#version 460
// Shadow volumes, stage 2: one instance per volume record (common/silhouette_records.glsl), two triangles
// each (a cap's second one collapses to a point), with the polygon's plane and tag for shadow_volume.frag.
#extension GL_GOOGLE_include_directive : require
#include "common/frame.glsl"
#include "common/silhouette_records.glsl"

VOLUME_BUFFER(readonly)
layout(location = 0) flat out vec4 svPlane;
layout(location = 1) flat out uint svTag;

void main() {
    uint s = uint(gl_InstanceIndex);
    uint v = uint(gl_VertexIndex);
    svPlane = volume[s].plane;
    uvec4 info = volume[s].info;
    svTag = info.x;
    if (info.y == 3u && v >= 3u) {
        gl_Position = vec4(0.0, 0.0, 0.5, 1.0);  // collapsed
        return;
    }
    const uint strip[6] = uint[6](0u, 1u, 2u, 1u, 2u, 3u);  // the strip's triangles 0 1 2 and 1 2 3
    gl_Position = frame.viewProj * volume[s].p[strip[v]];
}
