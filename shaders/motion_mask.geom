#version 460
// Motion mask, stage 2 (Lin et al. 2013, Sec. 3, made conservative): for one pose of a moving object,
// emit (a) the triangle itself, so every pixel whose visible surface may change is covered, and (b) for
// every silhouette edge (the rule of common/shadow_volume_gs.glsl), a slab around the extruded quad,
// dilated by the angle (spot, point) or distance (directional) of `dilation` shadow-map texels on every side and
// past both edge ends, with a near cap at the edge. Every medium point whose shadow-map lookup can read a
// texel this object covers lies inside the union of the slabs and the undilated volume, so every view ray
// that can see a changed visibility (or a changed volume crossing) crosses one of the emitted polygons.
// The mask is stencil-only with depth test off and depth clamp on (no near-plane clipping).
#extension GL_GOOGLE_include_directive : require
#include "common/frame.glsl"

layout(triangles_adjacency) in;
layout(triangle_strip, max_vertices = 63) out;
layout(push_constant) uniform Push { DrawPush draw; };
layout(location = 0) in vec3 worldPos[];

bool facesLight(vec3 a, vec3 b, vec3 c) {
    vec3 n = cross(b - a, c - a);
    vec3 toLight = frame.lightPos.w == float(kLightDirectional) ? -frame.lightDir.xyz : frame.lightPos.xyz - a;
    return dot(n, toLight) > 0.0;
}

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
    vec3 n = directional ? cross(b - a, ld) : cross(a - L, b - L);
    float len = length(n);
    if (!(len > 0.0)) return;
    n /= len;
    float delta = frame.mask.x;  // slab half-width: radians (spot, point) or scene units (directional)
    vec3 ua = directional ? ld : normalize(a - L);
    vec3 ub = directional ? ld : normalize(b - L);
    vec3 ea = normalize(cross(n, ua));
    if (dot(ea, b - a) < 0.0) ea = -ea;
    vec3 eb = normalize(cross(n, ub));
    if (dot(eb, b - a) < 0.0) eb = -eb;
    float ra = directional ? 1.0 : length(a - L);
    float rb = directional ? 1.0 : length(b - L);
    vec3 corner[4];
    corner[0] = a + ra * delta * (-n - ea);
    corner[1] = a + ra * delta * (n - ea);
    corner[2] = b + rb * delta * (-n + eb);
    corner[3] = b + rb * delta * (n + eb);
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
    // (a) the object's own footprint, with the vertex shader's invariant positions.
    gl_Position = gl_in[0].gl_Position;
    EmitVertex();
    gl_Position = gl_in[2].gl_Position;
    EmitVertex();
    gl_Position = gl_in[4].gl_Position;
    EmitVertex();
    EndPrimitive();
    if (frame.lightMode.x == kLightAbsent) return;  // no light: only the footprint matters
    if ((draw.flags.x & 2u) != 0u) return;           // casts nothing this light's values see: footprint only
    if (length(cross(v2 - v0, v4 - v0)) == 0.0) return;
    bool closedMesh = (draw.flags.x & 1u) != 0u;
    bool lit = facesLight(v0, v2, v4);
    if (!lit && closedMesh) return;
    bool n0 = facesLight(v0, v1, v2);
    bool n1 = facesLight(v2, v3, v4);
    bool n2 = facesLight(v4, v5, v0);
    if (n0 != lit) {
        if (lit) slab(v0, v2); else slab(v2, v0);
    }
    if (n1 != lit) {
        if (lit) slab(v2, v4); else slab(v4, v2);
    }
    if (n2 != lit) {
        if (lit) slab(v4, v0); else slab(v0, v4);
    }
}
