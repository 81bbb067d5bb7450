// Shadow volumes, the bounds' widening (shadow_volume_slab*.geom): around every silhouette edge's extruded
// quad, the slab of points whose one bilinear shadow-map comparison can read a texel the caster covers
// (common/silhouette.glsl), a closed convex polytope. Its faces the camera sees from outside are drawn (at
// most three: of the two sides, the two ends and the two caps, at most one of each pair faces a point
// outside), each fragment carrying all six planes, so every view ray through the slab gets one fragment,
// which clips the ray against the planes (shadow_volume_slab.frag). With the camera inside (or a slab
// that is no polytope) the whole screen is drawn.
//
// Where a slab starts: a point nearer the light than every texel its comparison reads is lit, so for spot
// and directional lights the slab starts at the least depth key of the map around the slab's projection
// (the min/max pyramid, common/shadow_minmax.glsl): the projection of a slab, whose side planes pass
// through the light (or along its direction), is that of its cross-section, and a comparison at a point in
// it reads texels up to one texel further. Long edges are cut into pieces (SLAB_PIECES invocations), each
// starting at the least depth around its own piece, so one near texel does not pull the start of a whole
// edge's slab. A point light's six faces have no one depth: its slabs start at the distance the CPU bounds
// for the whole caster (DrawPush::flags.y).
//
// Needs: SLAB_PIECES defined, common/frame.glsl, common/shadow_minmax.glsl, common/silhouette.glsl.
#ifndef TAVS_SHADOW_VOLUME_SLAB_GS_GLSL
#define TAVS_SHADOW_VOLUME_SLAB_GS_GLSL

layout(triangles_adjacency, invocations = SLAB_PIECES) in;
layout(triangle_strip, max_vertices = 36) out;  // three slabs of at most three faces
layout(set = 0, binding = kBindingShadowMap) uniform sampler2DShadow shadowMap;
layout(set = 0, binding = kBindingPyramid) uniform sampler2D pyramid;
layout(push_constant) uniform Push { DrawPush draw; };
layout(location = 0) in vec3 worldPos[];
// The six planes, relative to the camera: inward unit normal n and offset dot(n, p - eye) for a point p on
// the plane, so a point eye + t w is inside where t dot(n, w) >= offset for all six. The whole ray: six
// planes (0, 0, 0, -1), which hold everywhere.
layout(location = 0) flat out vec4 slabPlane[6];
out gl_PerVertex { vec4 gl_Position; };  // nothing else: 36 x 28 components fit the 1024 every device has

const float kPieceTexels = 64.0;  // the length in shadow-map texels above which an edge is cut
const float kKeyMargin = 2.0e-6;  // depth keys: the slab's cap sits this much nearer than the least key
const float kInsideMargin = 1e-4;  // "the camera is inside" counts rounding off a face as inside: when in doubt, yes

vec4 planes[6];

void emitVertex(vec4 clip) {
    for (int k = 0; k < 6; ++k) slabPlane[k] = planes[k];
    gl_Position = clip;
    EmitVertex();
}

void emitFace(vec3 p0, vec3 p1, vec3 p2, vec3 p3) {
    emitVertex(frame.viewProj * vec4(p0, 1.0));
    emitVertex(frame.viewProj * vec4(p1, 1.0));
    emitVertex(frame.viewProj * vec4(p2, 1.0));
    emitVertex(frame.viewProj * vec4(p3, 1.0));
    EndPrimitive();
}

// The whole screen, with the planes set (the camera inside the slab), or for the whole ray.
void emitWholeScreen(bool wholeRay) {
    if (wholeRay)
        for (int k = 0; k < 6; ++k) planes[k] = vec4(0.0, 0.0, 0.0, -1.0);
    const vec2 tri[3] = vec2[3](vec2(-1.0, -1.0), vec2(3.0, -1.0), vec2(-1.0, 3.0));
    for (int i = 0; i < 3; ++i) emitVertex(vec4(tri[i], 0.5, 1.0));
    EndPrimitive();
}

// The least depth key around the slab with these corners (spot, directional), or +inf where no texel of the
// map can darken it; -inf where its projection is unbounded (a corner at or behind the light's plane).
float slabNearKey(vec3 corner[4]) {
    vec2 size = vec2(textureSize(shadowMap, 0));
    vec2 lo = vec2(3.0e38), hi = vec2(-3.0e38);
    for (int i = 0; i < 4; ++i) {
        vec4 c = frame.lightViewProj * vec4(corner[i], 1.0);
        if (!(c.w > 0.0)) return -3.0e38;
        vec2 st = (c.xy / c.w * 0.5 + 0.5) * size - 0.5;
        lo = min(lo, st);
        hi = max(hi, st);
    }
    if (any(isnan(lo)) || any(isnan(hi))) return -3.0e38;
    // Wholly outside the map (past its footprints' border ring): every comparison there reads the border.
    if (any(greaterThan(lo, size + 1.0)) || any(lessThan(hi, vec2(-2.0)))) return 3.0e38;
    return minmaxOverBox(pyramid, ivec2(size), lo, hi, 1.0 / 64.0).x;
}

// Clips edge a -> b to the far side of the shadow map's near plane (spot, directional): a point nearer the
// light than that plane compares lit (its depth is below the map's range), and so is its whole quad, which
// only recedes from the near plane. False when nothing is left.
bool clipToShadowNear(inout vec3 a, inout vec3 b) {
    vec4 ca = frame.lightViewProj * vec4(a, 1.0), cb = frame.lightViewProj * vec4(b, 1.0);
    bool reversed = frame.shadowParams.w > 0.5;
    float fa = reversed ? ca.w - ca.z : ca.z, fb = reversed ? cb.w - cb.z : cb.z;  // >= 0: at or past the near plane
    if (!(fa >= 0.0) && !(fb >= 0.0)) return false;
    vec3 a0 = a;
    if (!(fa >= 0.0)) a = mix(a0, b, fa / (fa - fb));
    if (!(fb >= 0.0)) b = mix(a0, b, fa / (fa - fb));
    return true;
}

// How many pieces edge a -> b is cut into (after clipping): one per kPieceTexels of its projection.
int pieceCount(vec3 a, vec3 b) {
    vec2 size = vec2(textureSize(shadowMap, 0));
    vec4 ca = frame.lightViewProj * vec4(a, 1.0), cb = frame.lightViewProj * vec4(b, 1.0);
    if (!(ca.w > 0.0) || !(cb.w > 0.0)) return 1;
    float texels = length((ca.xy / ca.w - cb.xy / cb.w) * 0.5 * size);
    return isnan(texels) ? 1 : clamp(int(ceil(texels / kPieceTexels)), 1, SLAB_PIECES);
}

void emitSlab(vec3 a, vec3 b, float start, float reach) {
    float nearKey = start;
    bool point = frame.lightPos.w == float(kLightPoint);
    if (point) {
        if (gl_InvocationID != 0) return;
    } else {
        if (!clipToShadowNear(a, b)) return;
        int pieces = pieceCount(a, b);
        if (gl_InvocationID >= pieces) return;
        vec3 a0 = a, d = b - a;
        a = a0 + d * (float(gl_InvocationID) / float(pieces));
        b = gl_InvocationID + 1 == pieces ? b : a0 + d * (float(gl_InvocationID + 1) / float(pieces));
    }
    // An edge whose quad has no plane (a sliver triangle's edge, pointing at the light in float) extrudes no
    // volume polygon either (common/shadow_volume_gs.glsl): it bounds nothing, and its neighbours' slabs
    // reach past their ends over it.
    vec3 corner[4];
    vec3 n;
    if (!slabCorners(a, b, frame.mask.y, corner, n)) return;
    if (!point) {
        // Beyond the far plane (or outside the map) everything is lit: no slab.
        float key = slabNearKey(corner);
        if (key < -1.0e30) {
            emitWholeScreen(true);
            return;
        }
        if (!(key < (frame.shadowParams.w > 0.5 ? 0.0 : 1.0))) return;
        nearKey = key - kKeyMargin;
    }
    SlabPolytope s = slabPolytope(corner, nearKey, reach);
    if (!s.valid) {
        emitWholeScreen(true);
        return;
    }
    vec3 eye = frame.cameraPos.xyz;
    for (int k = 0; k < 6; ++k) planes[k] = vec4(s.normal[k], dot(s.normal[k], s.point[k] - eye));
    if (slabContains(s, eye, kInsideMargin)) {
        emitWholeScreen(false);
        return;
    }
    // The faces seen from outside: the four sides (cycle 0, 1, 3, 2 of the cross-section), the caps.
    const int cycle[5] = int[5](0, 1, 3, 2, 0);
    for (int k = 0; k < 4; ++k) {
        if (dot(s.normal[k], eye - s.point[k]) >= 0.0) continue;
        int i = cycle[k], j = cycle[k + 1];
        emitFace(s.nearP[i], s.nearP[j], s.farP[i], s.farP[j]);
    }
    if (dot(s.normal[4], eye - s.point[4]) < 0.0) emitFace(s.nearP[0], s.nearP[1], s.nearP[2], s.nearP[3]);
    if (dot(s.normal[5], eye - s.point[5]) < 0.0) emitFace(s.farP[0], s.farP[1], s.farP[2], s.farP[3]);
}

void main() {
    vec3 from[3], to[3];
    bool lit;
    int edges = silhouetteEdges(worldPos[0], worldPos[1], worldPos[2], worldPos[3], worldPos[4], worldPos[5],
                                (draw.flags.x & 1u) != 0u, from, to, lit);
    float start = uintBitsToFloat(draw.flags.y);
    float reach = slabReach();
    for (int k = 0; k < edges; ++k) emitSlab(from[k], to[k], start, reach);
}
#endif
