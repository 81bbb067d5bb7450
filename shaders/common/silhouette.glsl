// Silhouette edges of a caster triangle as the light sees it, and the dilated slab around an edge's
// extruded quad. Shared by the shadow-volume passes and the motion mask (needs common/frame.glsl).
//
// Input of silhouetteEdges: a triangle with adjacency (GL_TRIANGLES_ADJACENCY: 0, 2, 4 are the triangle,
// 1, 3, 5 the vertices opposite edges 0-2, 2-4, 4-0; scene/adjacency.cpp stores the triangle's own third
// vertex for a boundary edge, which makes the neighbour the reversed triangle, so boundary edges always
// count as silhouettes). An edge is a silhouette where this triangle and its neighbour face the light
// differently. Closed meshes (closedMesh) process only light-facing triangles; open meshes process both
// sides, each in the winding that faces the light, so every edge a -> b comes out in that winding.
#ifndef TAVS_SILHOUETTE_GLSL
#define TAVS_SILHOUETTE_GLSL

bool vertexBefore(vec3 p, vec3 q) { return p.x < q.x || (p.x == q.x && (p.y < q.y || (p.y == q.y && p.z < q.z))); }

// Whether triangle a, b, c (in that winding) faces the light. Every invocation that looks at a triangle
// (as its own or as a neighbour) must get the same answer, or an edge can end up with no quad (both sides
// think the other one emits it) and the volume leaks: so the sign is computed from the vertices in one
// canonical order, whatever vertex the winding starts at, with the permutation's parity applied.
bool facesLight(vec3 a, vec3 b, vec3 c) {
    bool flip = false;
    vec3 t;
    if (vertexBefore(b, a)) { t = a; a = b; b = t; flip = !flip; }
    if (vertexBefore(c, b)) { t = b; b = c; c = t; flip = !flip; }
    if (vertexBefore(b, a)) { t = a; a = b; b = t; flip = !flip; }
    vec3 n = cross(b - a, c - a);
    vec3 toLight = frame.lightPos.w == float(kLightDirectional) ? -frame.lightDir.xyz : frame.lightPos.xyz - a;
    float side = dot(n, toLight);
    return flip ? side < 0.0 : side > 0.0;
}

// The silhouette edges of triangle (v0, v2, v4) as from[k] -> to[k]; returns how many (0..3), or -1 when
// the triangle is not processed at all (degenerate, or facing away in a closed mesh). `lit`: whether it
// faces the light (a processed triangle that does not is taken in the reversed winding).
int silhouetteEdges(vec3 v0, vec3 v1, vec3 v2, vec3 v3, vec3 v4, vec3 v5, bool closedMesh, out vec3 from[3],
                    out vec3 to[3], out bool lit) {
    int count = 0;
    lit = false;
    if (length(cross(v2 - v0, v4 - v0)) == 0.0) return -1;  // degenerate triangle: no volume
    lit = facesLight(v0, v2, v4);
    if (!lit && closedMesh) return -1;
    // Neighbour across edge 0-2 is (0, 1, 2), across 2-4 is (2, 3, 4), across 4-0 is (4, 5, 0), in the
    // winding consistent with ours. A degenerate neighbour (collinear) counts as not facing.
    vec3 ea[3] = vec3[3](v0, v2, v4), eb[3] = vec3[3](v2, v4, v0);
    bool facing[3] = bool[3](facesLight(v0, v1, v2), facesLight(v2, v3, v4), facesLight(v4, v5, v0));
    for (int k = 0; k < 3; ++k) {
        if (facing[k] == lit) continue;
        from[count] = lit ? ea[k] : eb[k];
        to[count] = lit ? eb[k] : ea[k];
        ++count;
    }
    return count;
}

// The four corners of the slab of silhouette edge a -> b: the region within `delta` (radians for spot and
// point lights, scene units for directional) of the extruded quad's plane on both sides and past both
// edge ends, cut across at the edge. Corners 0, 1 lie past a (on the -n and +n side), 2, 3 past b; the
// cross-section 0, 1, 3, 2 is convex. Returns false for an edge whose quad has no plane (a, b and the
// light on one line).
bool slabCorners(vec3 a, vec3 b, float delta, out vec3 corner[4], out vec3 n) {
    bool directional = frame.lightPos.w == float(kLightDirectional);
    vec3 L = frame.lightPos.xyz;
    vec3 ld = frame.lightDir.xyz;
    n = directional ? cross(b - a, ld) : cross(a - L, b - L);
    float len = length(n);
    if (!(len > 0.0)) return false;
    n /= len;
    vec3 ua = directional ? ld : normalize(a - L);
    vec3 ub = directional ? ld : normalize(b - L);
    vec3 ea = normalize(cross(n, ua));
    if (dot(ea, b - a) < 0.0) ea = -ea;
    vec3 eb = normalize(cross(n, ub));
    if (dot(eb, b - a) < 0.0) eb = -eb;
    float ra = directional ? 1.0 : length(a - L);
    float rb = directional ? 1.0 : length(b - L);
    corner[0] = a + ra * delta * (-n - ea);
    corner[1] = a + ra * delta * (n - ea);
    corner[2] = b + rb * delta * (-n + eb);
    corner[3] = b + rb * delta * (n + eb);
    return true;
}

// The slab as a closed convex polytope, for the shadow-volume bounds: the four side planes of the
// cross-section (spot, point: through the light; directional: along its direction) and two caps, given as
// world planes (inside where dot(cap.xyz, x) + cap.w >= 0) that every corner ray crosses inwards (near) and
// outwards (far). Planes are kept as an inward normal and a point on them: distances are taken from a
// nearby point, not as a difference of two large dot products. `valid` is false where a corner ray does
// not cross the caps that way: then the slab is every ray.
struct SlabPolytope {
    vec3 normal[6], point[6];
    vec3 nearP[4], farP[4];
    bool valid;
};

// Spot and directional lights: caps where the shadow map's depth is `nearKey` and at its far plane, from
// the rows of lightViewProj (perspective and orthographic projections map planes of constant depth to
// planes). Keys as in common/shadow_minmax.glsl: sign * depth, which grows away from the light in both
// depth conventions, so the slab is where nearKey <= sign * z <= the far plane's key.
// Point lights: their six faces have no one depth; the caps are taken across the corners' mean direction
// `axis`, at radial distance nearKey (as the point light's `start`) and at slabReach().
void slabCaps(vec3 corner[4], float nearKey, float reach, out vec4 nearCap, out vec4 farCap) {
    if (frame.lightPos.w == float(kLightPoint)) {
        vec3 L = frame.lightPos.xyz;
        vec3 axis = vec3(0.0);
        for (int i = 0; i < 4; ++i) axis += normalize(corner[i] - L);
        axis = normalize(axis);
        float minDot = 1.0;
        for (int i = 0; i < 4; ++i) minDot = min(minDot, dot(normalize(corner[i] - L), axis));
        // Every point at distance >= nearKey within the corners' wedge lies beyond this plane.
        nearCap = vec4(axis, -(dot(axis, L) + nearKey * max(minDot, 0.0)));
        farCap = vec4(-axis, dot(axis, L) + reach);
        return;
    }
    mat4 m = transpose(frame.lightViewProj);  // m[i] = row i of the projection
    float sign = frame.shadowParams.w > 0.5 ? -1.0 : 1.0;
    float farKey = sign * (frame.shadowParams.w > 0.5 ? 0.0 : 1.0);
    nearCap = sign * m[2] - nearKey * m[3];  // sign * clip.z - nearKey * clip.w >= 0
    farCap = farKey * m[3] - sign * m[2];    // sign * clip.z <= farKey * clip.w
}

// The polytope of the slab with these corners (slabCorners), its caps at nearKey and reach (slabCaps).
SlabPolytope slabPolytope(vec3 corner[4], float nearKey, float reach) {
    SlabPolytope s;
    s.valid = false;
    vec4 nearCap, farCap;
    slabCaps(corner, nearKey, reach, nearCap, farCap);
    bool directional = frame.lightPos.w == float(kLightDirectional);
    vec3 L = frame.lightPos.xyz;
    vec3 centre = vec3(0.0);
    for (int i = 0; i < 4; ++i) {
        // The corner's ray (from the light, or along the light's direction) meets the caps.
        vec3 p = directional ? corner[i] : L;
        vec3 u = directional ? frame.lightDir.xyz : normalize(corner[i] - L);
        float inN = dot(nearCap.xyz, u), inF = dot(farCap.xyz, u);
        if (!(inN > 0.0) || !(inF < 0.0)) return s;
        float sN = -(dot(nearCap.xyz, p) + nearCap.w) / inN, sF = -(dot(farCap.xyz, p) + farCap.w) / inF;
        if (!(sF > sN) || (!directional && !(sN >= 0.0))) return s;
        s.nearP[i] = p + u * sN;
        s.farP[i] = p + u * sF;
        centre += s.nearP[i] + s.farP[i];
    }
    centre *= 0.125;
    const int cycle[5] = int[5](0, 1, 3, 2, 0);
    for (int k = 0; k < 4; ++k) {
        vec3 p = s.nearP[cycle[k]], q = s.nearP[cycle[k + 1]], f = s.farP[cycle[k]];
        vec3 m = normalize(cross(q - p, f - p));
        if (dot(m, centre - p) < 0.0) m = -m;
        s.normal[k] = m;
        s.point[k] = p;
    }
    s.normal[4] = normalize(nearCap.xyz);
    s.point[4] = s.nearP[0];
    s.normal[5] = normalize(farCap.xyz);
    s.point[5] = s.farP[0];
    s.valid = true;
    return s;
}

// Whether x lies inside the polytope or within `rel` x its distance from a face's point outside it (so a
// point on a face, or rounding off it, counts as inside).
bool slabContains(SlabPolytope s, vec3 x, float rel) {
    for (int k = 0; k < 6; ++k)
        if (dot(s.normal[k], x - s.point[k]) < -rel * length(x - s.point[k])) return false;
    return true;
}

// How far past the point light a camera ray can reach: beyond the camera's distance from the light by four
// far distances (a ray stops at the far distance; depth-clamped surfaces a little past it).
float slabReach() { return length(frame.cameraPos.xyz - frame.lightPos.xyz) + 4.0 * frame.cameraPos.w; }
#endif
