#version 460
// Motion mask, stage 2 (Lin et al. 2013, Sec. 3, made conservative): for one pose of a moving object (or
// its mask proxy), emit for every silhouette edge (common/silhouette.glsl) a slab around the extruded quad,
// dilated by the angle (spot, point) or distance (directional) of `dilation` shadow-map texels on every side and
// past both edge ends, with a near cap at the edge. Every medium point whose shadow-map lookup can read a
// texel this object covers lies inside the union of the slabs and the undilated volume, so every view ray
// that can see a changed visibility (or a changed volume crossing) crosses one of the emitted polygons.
// The mask is stencil-only with depth test off and depth clamp on (no near-plane clipping).
#extension GL_GOOGLE_include_directive : require
#include "common/frame.glsl"
#include "common/silhouette.glsl"

layout(triangles_adjacency) in;
layout(triangle_strip, max_vertices = 60) out;  // up to three silhouette edges, five quads each
layout(push_constant) uniform Push { DrawPush draw; };
layout(location = 0) in vec3 worldPos[];

void emitQuad(vec4 p0, vec4 p1, vec4 p2, vec4 p3) {
    gl_Position = p0;
    EmitVertex();
    gl_Position = p1;
    EmitVertex();
    gl_Position = p2;
    EmitVertex();
    gl_Position = p3;
    EmitVertex();
    EndPrimitive();
}

// The slab of silhouette edge a -> b: the region within `delta` of the extruded quad's plane (and past the
// edge ends), from `start` (draw.flags.y: a distance from the light, or past the directional light's
// plane, no nearer than any depth this object puts into the shadow map; computed on the CPU) to infinity.
// It does not start at the edge, because a bilinear shadow-map lookup beside a curved occluder can read
// a texel whose depth is the occluder's front, nearer the light than its silhouette edge.
void slab(vec3 a, vec3 b) {
    bool directional = frame.lightPos.w == float(kLightDirectional);
    vec3 L = frame.lightPos.xyz;
    vec3 ld = frame.lightDir.xyz;
    vec3 corner[4];
    vec3 n;
    if (!slabCorners(a, b, frame.mask.x, corner, n)) return;  // mask.x: the slab half-width
    vec4 nearC[4], farC[4];
    float r0 = uintBitsToFloat(draw.flags.y);
    for (int i = 0; i < 4; ++i) {
        vec3 d = directional ? ld : corner[i] - L;
        vec3 start = directional ? corner[i] - ld * (dot(corner[i] - frame.lightPlane.xyz, ld) - r0) : L + normalize(d) * r0;
        nearC[i] = frame.viewProj * vec4(start, 1.0);
        farC[i] = frame.viewProj * vec4(d, 0.0);
    }
    emitQuad(nearC[0], nearC[1], nearC[2], nearC[3]);  // cap at the light
    emitQuad(nearC[1], nearC[3], farC[1], farC[3]);    // outer side (+n)
    emitQuad(nearC[0], nearC[2], farC[0], farC[2]);    // inner side (-n)
    emitQuad(nearC[0], nearC[1], farC[0], farC[1]);    // end past a
    emitQuad(nearC[2], nearC[3], farC[2], farC[3]);    // end past b
}

void main() {
    vec3 v0 = worldPos[0], v1 = worldPos[1], v2 = worldPos[2], v3 = worldPos[3], v4 = worldPos[4], v5 = worldPos[5];
    // (The footprint is drawn from the object's own triangles by the pass, not here: see motion_mask_pass.cpp.)
    if (frame.lightMode.x == kLightAbsent) return;  // no light: only the footprint matters
    vec3 from[3], to[3];
    bool lit;
    int edges = silhouetteEdges(v0, v1, v2, v3, v4, v5, (draw.flags.x & 1u) != 0u, from, to, lit);
    for (int k = 0; k < edges; ++k) slab(from[k], to[k]);
}
