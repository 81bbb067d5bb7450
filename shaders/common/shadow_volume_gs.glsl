// Silhouette extrusion of the shadow-volume pass (shadow_volume.geom, plain and masked).
//
// For every silhouette edge (common/silhouette.glsl) the edge is extruded away from the light to
// infinity (w = 0: point light (v - L, 0); directional (dir, 0)), which the camera's far plane clips.
// Triangles facing away from the light are processed too for open meshes (a single plane casts a shadow
// from either side); for closed meshes (flags.x & 1) the lit side's silhouettes already bound the volume.
// Each processed triangle is also emitted as its volume's near cap (tag 1): normally the view ray ends on
// that very surface (the cap is then ignored, see shadow_volume.frag), but where the surface is not in
// the depth buffer (clipped by the camera's near plane, or the camera inside an object) the ray enters
// the volume through the cap. The far cap is at infinity, beyond every ray. Each quad carries its plane
// (flat), so fragments compute the exact ray/plane distance.
// Orientation: every processed triangle is taken in the winding that faces the light, so each quad's
// plane normal points out of its volume; a view ray entering a volume has dot(n, w) < 0. Counting
// entries minus exits in front of the surface (plus the volumes the camera starts in) tells exactly
// whether the visible surface point lies in shadow (z-pass counting with depth clamp, so the near plane
// never clips a quad away).
#ifndef TAVS_SHADOW_VOLUME_GS_GLSL
#define TAVS_SHADOW_VOLUME_GS_GLSL
#include "silhouette.glsl"

// Emits the extruded quad of edge a -> b (in the light-facing winding) with its outward plane.
void emitSilhouetteQuad(vec3 a, vec3 b, uint tag) {
    bool directional = frame.lightPos.w == float(kLightDirectional);
    vec3 L = frame.lightPos.xyz;
    vec3 da = directional ? frame.lightDir.xyz : a - L;
    vec3 db = directional ? frame.lightDir.xyz : b - L;
    // Outward normal. Directional: the limit of the spot's cross(a - L, b - L) for L = a - s dir, s -> inf,
    // which is s cross(dir, b - a) (cross(b - a, dir) would point INTO the volume and flip the counts).
    vec3 n = directional ? cross(frame.lightDir.xyz, b - a) : cross(a - L, b - L);
    float len = length(n);
    if (!(len > 0.0)) return;
    vec4 plane = vec4(n / len, dot(n / len, a));
    svPlane = plane;
    svTag = tag;
    gl_Position = frame.viewProj * vec4(a, 1.0);
    EmitVertex();
    svPlane = plane;
    svTag = tag;
    gl_Position = frame.viewProj * vec4(b, 1.0);
    EmitVertex();
    svPlane = plane;
    svTag = tag;
    gl_Position = frame.viewProj * vec4(da, 0.0);
    EmitVertex();
    svPlane = plane;
    svTag = tag;
    gl_Position = frame.viewProj * vec4(db, 0.0);
    EmitVertex();
    EndPrimitive();
}

void emitShadowVolume(vec3 v0, vec3 v1, vec3 v2, vec3 v3, vec3 v4, vec3 v5, bool closedMesh, uint tag) {
    vec3 from[3], to[3];
    bool lit;
    int edges = silhouetteEdges(v0, v1, v2, v3, v4, v5, closedMesh, from, to, lit);
    if (edges < 0) return;
    for (int k = 0; k < edges; ++k) emitSilhouetteQuad(from[k], to[k], tag);
    // Near cap, in the light-facing winding: its plane's normal points towards the light, out of the volume.
    vec3 c0 = v0, c1 = lit ? v2 : v4, c2 = lit ? v4 : v2;
    vec3 cn = normalize(cross(c1 - c0, c2 - c0));
    vec4 capPlane = vec4(cn, dot(cn, c0));
    svPlane = capPlane;
    svTag = 1u;
    gl_Position = frame.viewProj * vec4(c0, 1.0);
    EmitVertex();
    svPlane = capPlane;
    svTag = 1u;
    gl_Position = frame.viewProj * vec4(c1, 1.0);
    EmitVertex();
    svPlane = capPlane;
    svTag = 1u;
    gl_Position = frame.viewProj * vec4(c2, 1.0);
    EmitVertex();
    EndPrimitive();
}
#endif
