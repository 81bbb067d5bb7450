#version 460
// Shadow volumes, stage 1: the volumes' polygons and the slabs around them, as records for the
// shadow-volume pass's two indirect draws (common/silhouette_records.glsl). One dispatch per caster, one
// invocation per triangle, finds its silhouette edges and appends them to the edge buffer; then one
// indirect dispatch, one invocation per edge, builds their quads and slabs (kSilhouetteEdges). Extracting
// once per triangle and drawing plain instances costs a fraction of emitting the same polygons from a
// geometry shader on a software rasteriser, and the per-edge job keeps the triangles without an edge (most
// of them) from paying for the slab code their SIMD lanes would run masked.
//
// The volumes (Wyman & Ramsey 2008). Every silhouette edge (common/silhouette.glsl) is extruded away from
// the light to infinity (w = 0: point light (v - L, 0); directional (dir, 0)), which the camera's far plane
// clips. Triangles facing away from the light are processed too for open meshes (a single plane casts a
// shadow from either side); for closed meshes the lit side's silhouettes already bound the volume. Each
// processed triangle is also its volume's near cap: normally the view ray ends on that very surface (the
// cap is then ignored, see shadow_volume.frag), but where the surface is not in the depth buffer (clipped
// by the camera's near plane, or the camera inside an object) the ray enters the volume through the cap.
// Casters for which that cannot happen get no caps (SilhouettePush::mesh.y bit 1; needsCaps in passes/shadow_volume_pass.cpp).
// The far cap is at infinity, beyond every ray. Each polygon carries its plane, so fragments compute the
// exact ray/plane distance. Orientation: every processed triangle is taken in the winding that faces the
// light, so each quad's plane normal points out of its volume; a view ray entering a volume has
// dot(n, w) < 0. Counting entries minus exits in front of the surface (plus the volumes the camera starts
// in) tells exactly whether the visible surface point lies in shadow (z-pass counting with depth clamp, so
// the near plane never clips a quad away).
//
// The slabs: around every silhouette edge's extruded quad, the slab of points whose one bilinear shadow-map comparison can read a texel the caster
// covers (common/silhouette.glsl), a closed convex polytope, written with the faces the camera sees from outside (at most three: of the two sides,
// the two ends and the two caps, at most one of each pair faces a point outside). The draw
// (shadow_volume_slab.vert/.frag) rasterises those faces, and each fragment clips its view ray against
// the six planes. With the camera inside (or a slab that is no polytope) the whole screen is drawn.
//
// Where a slab starts: a point nearer the light than every texel its comparison reads is lit, so for spot
// and directional lights the slab starts at the least depth key of the map around the slab's projection
// (the min/max pyramid, common/shadow_minmax.glsl): the projection of a slab, whose side planes pass
// through the light (or along its direction), is that of its cross-section, and a comparison at a point in
// it reads texels up to one texel further. Long edges are cut into pieces (at most SilhouettePush::mesh.w
// per edge), each starting at the least depth around its own piece, so one near texel does not pull
// the start of a whole edge's slab. A point light's six faces have no one depth: its slabs start at the
// distance the CPU bounds for the whole caster (SilhouettePush::mesh.z).
//
// Kept silhouettes (passes/kept_silhouettes.h): a static caster's volume polygons and its slabs' edge
// pieces depend only on the light and the caster, so with kKeep they are also written to the kept
// buffers, and later frames replay them: the polygons copied, each piece's slab derived again, since where a
// slab starts (the pyramid) and which of its faces the camera sees change with the movers and the camera.
// A kept buffer that ran out of room makes the replaying frame's slab record 0 the whole ray, like a full
// record buffer.
#extension GL_GOOGLE_include_directive : require
#include "common/frame.glsl"
#include "common/shadow_minmax.glsl"
#include "common/silhouette.glsl"
#include "common/silhouette_records.glsl"

layout(local_size_x = 64) in;  // kGroupSize
layout(set = 0, binding = kBindingShadowMap) uniform sampler2DShadow shadowMap;
layout(set = 0, binding = kBindingPyramid) uniform sampler2D pyramid;
layout(set = 0, binding = kBindingMeshVertices, std430) readonly buffer Vertices { float vertexData[]; };
layout(set = 0, binding = kBindingMeshAdjacency, std430) readonly buffer Adjacency { uint adjacency[]; };
SLAB_BUFFER(coherent)
VOLUME_BUFFER(coherent)
// The kept buffers' headers: [0..2] the replay's indirect dispatch (groups, 1, 1), [3] records handed out,
// [4] 1 once one did not fit.
layout(set = 0, binding = kBindingKeptVolumes, std430) coherent buffer KeptVolumes {
    uint keptVolumeHeader[8];
    VolumeRecord keptVolume[];
};
layout(set = 0, binding = kBindingKeptPieces, std430) coherent buffer KeptPieces {
    uint keptPieceHeader[8];
    vec4 keptPiece[];  // two per piece: (a, start), (b, 0)
};
// The silhouette edges the extraction found, for the edge job: [0..2] its indirect dispatch (groups, 1, 1),
// [3] edges handed out, [4] 1 once one did not fit.
layout(set = 0, binding = kBindingSilhouetteEdges, std430) coherent buffer Edges {
    uint edgeHeader[8];
    vec4 edge[];  // two per edge: (a, the caster's slab start), (b, uintBitsToFloat(pieces | kEdgeKept))
};
layout(push_constant) uniform Push { SilhouettePush push; };
// Which job this pipeline does (kSilhouetteReset..kSilhouetteEdges) and whether it also fills the kept
// buffers (reset and extract; the edge job reads that from each edge's kEdgeKept): specialization
// constants, so each pipeline holds only its own code. A software rasteriser runs both sides of every
// branch its lanes take, masked, and pays for the code a branch skips.
layout(constant_id = 0) const uint kMode = kSilhouetteExtract;
layout(constant_id = 1) const bool kKeep = false;

const uint kGroupSize = 64u;  // local_size_x
const uint kEdgeKept = 0x10000u;  // an edge record's flag: its caster's polygons and pieces are kept too
const uint kEdgeFlattened = 0x20000u;  // an edge record's flag: a flattened bounds proxy's edge

const float kKeyMargin = 2.0e-6;   // depth keys: the slab's cap sits this much nearer than the least key
const float kInsideMargin = 1e-4;  // "the camera is inside" counts rounding off a face as inside: when in doubt, yes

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

// How many pieces edge a -> b is cut into (after clipping): one per kSlabPieceTexels of its projection.
int pieceCount(vec3 a, vec3 b, int maxPieces) {
    vec2 size = vec2(textureSize(shadowMap, 0));
    vec4 ca = frame.lightViewProj * vec4(a, 1.0), cb = frame.lightViewProj * vec4(b, 1.0);
    if (!(ca.w > 0.0) || !(cb.w > 0.0)) return 1;
    float texels = length((ca.xy / ca.w - cb.xy / cb.w) * 0.5 * size);
    return isnan(texels) ? 1 : clamp(int(ceil(texels / kSlabPieceTexels)), 1, maxPieces);
}

SlabRecord wholeRay() {
    SlabRecord r;
    for (int k = 0; k < 6; ++k) r.plane[k] = vec4(0.0, 0.0, 0.0, -1.0);
    for (int i = 0; i < 4; ++i) r.nearP[i] = r.farP[i] = vec4(0.0);
    r.info = uvec4(kSlabWholeScreen, 0u, 0u, 0u);
    return r;
}

// A free slot for one record; when a buffer is full, slab record 0 becomes the whole ray for every pixel.
void storeVolume(VolumeRecord r) {
    uint slot = atomicAdd(volumeHeader[4], 1u);
    if (slot < push.mode.z) {
        volume[slot] = r;
        atomicMax(volumeHeader[1], slot + 1u);
    } else {
        slab[0] = wholeRay();
    }
}

void keepVolume(VolumeRecord r) {
    uint slot = atomicAdd(keptVolumeHeader[3], 1u);
    if (slot < push.kept.x) {
        keptVolume[slot] = r;
        atomicMax(keptVolumeHeader[0], slot / kGroupSize + 1u);
    } else {
        keptVolumeHeader[4] = 1u;
    }
}

void keepPiece(vec3 a, vec3 b, float start) {
    uint slot = atomicAdd(keptPieceHeader[3], 1u);
    if (slot < push.kept.y) {
        keptPiece[2u * slot] = vec4(a, start);
        keptPiece[2u * slot + 1u] = vec4(b, 0.0);
        atomicMax(keptPieceHeader[0], slot / kGroupSize + 1u);
    } else {
        keptPieceHeader[4] = 1u;
    }
}

void store(SlabRecord r) {
    uint slot = atomicAdd(slabHeader[4], 1u) + 1u;
    if (slot < push.mode.y) {
        slab[slot] = r;
        atomicMax(slabHeader[1], slot + 1u);
    } else {
        slab[0] = wholeRay();
    }
}

// The extruded quad of edge a -> b (in the light-facing winding) with its outward plane.
void extractQuad(vec3 a, vec3 b, bool keep) {
    bool directional = frame.lightPos.w == float(kLightDirectional);
    vec3 L = frame.lightPos.xyz;
    vec3 da = directional ? frame.lightDir.xyz : a - L;
    vec3 db = directional ? frame.lightDir.xyz : b - L;
    // Outward normal. Directional: the limit of the spot's cross(a - L, b - L) for L = a - s dir, s -> inf,
    // which is s cross(dir, b - a) (cross(b - a, dir) would point INTO the volume and flip the counts).
    vec3 n = directional ? cross(frame.lightDir.xyz, b - a) : cross(a - L, b - L);
    float len = length(n);
    if (!(len > 0.0)) return;
    VolumeRecord r;
    r.plane = vec4(n / len, dot(n / len, a));
    r.p[0] = vec4(a, 1.0);
    r.p[1] = vec4(b, 1.0);
    r.p[2] = vec4(da, 0.0);
    r.p[3] = vec4(db, 0.0);
    r.info = uvec4(kVolumeQuad, 4u, 0u, 0u);
    storeVolume(r);
    if (keep) keepVolume(r);
}

// The near cap: the triangle in the light-facing winding, its plane's normal towards the light (out of
// the volume). tag: kVolumeCap (on the caster's surface), or kVolumeFreeCap (a flattened proxy's).
void extractCap(vec3 c0, vec3 c1, vec3 c2, uint tag) {
    vec3 cn = normalize(cross(c1 - c0, c2 - c0));
    VolumeRecord r;
    r.plane = vec4(cn, dot(cn, c0));
    r.p[0] = vec4(c0, 1.0);
    r.p[1] = vec4(c1, 1.0);
    r.p[2] = r.p[3] = vec4(c2, 1.0);
    r.info = uvec4(tag, 3u, 0u, 0u);
    storeVolume(r);
    if (kKeep) keepVolume(r);
}

// The slab of one piece a -> b of a silhouette edge.
void extractPiece(vec3 a, vec3 b, float start, float reach) {
    float nearKey = start;
    bool point = frame.lightPos.w == float(kLightPoint);
    // An edge whose quad has no plane (a sliver triangle's edge, pointing at the light in float) extrudes no
    // volume polygon either (extractQuad): it bounds nothing, and its neighbours' slabs
    // reach past their ends over it.
    vec3 corner[4];
    vec3 n;
    if (!slabCorners(a, b, frame.mask.y, corner, n)) return;
    if (!point) {
        // Beyond the far plane (or outside the map) everything is lit: no slab.
        float key = slabNearKey(corner);
        if (key < -1.0e30) {
            store(wholeRay());
            return;
        }
        if (!(key < (frame.shadowParams.w > 0.5 ? 0.0 : 1.0))) return;
        nearKey = key - kKeyMargin;
    }
    SlabPolytope s = slabPolytope(corner, nearKey, reach);
    if (!s.valid) {
        store(wholeRay());
        return;
    }
    SlabRecord r;
    vec3 eye = frame.cameraPos.xyz;
    for (int k = 0; k < 6; ++k) r.plane[k] = vec4(s.normal[k], dot(s.normal[k], s.point[k] - eye));
    for (int i = 0; i < 4; ++i) {
        r.nearP[i] = vec4(s.nearP[i], 1.0);
        r.farP[i] = vec4(s.farP[i], 1.0);
    }
    if (slabContains(s, eye, kInsideMargin)) {
        r.info = uvec4(kSlabWholeScreen, 0u, 0u, 0u);
    } else {
        uint faces = 0u;
        for (int k = 0; k < 6; ++k)
            if (dot(s.normal[k], eye - s.point[k]) < 0.0) faces |= 1u << uint(k);
        r.info = uvec4(kSlabFaces, faces, 0u, 0u);
    }
    store(r);
}

// The slabs of silhouette edge a -> b: one piece for a point light, else as many as its clipped length in
// the map asks for (at most maxPieces).
void extractSlabs(vec3 a, vec3 b, float start, float reach, int maxPieces, bool keep) {
    if (frame.lightPos.w == float(kLightPoint)) {
        if (keep) keepPiece(a, b, start);
        extractPiece(a, b, start, reach);
        return;
    }
    if (!clipToShadowNear(a, b)) return;
    int pieces = pieceCount(a, b, maxPieces);
    vec3 d = b - a;
    for (int piece = 0; piece < pieces; ++piece) {
        vec3 pa = a + d * (float(piece) / float(pieces));
        vec3 pb = piece + 1 == pieces ? b : a + d * (float(piece + 1) / float(pieces));
        if (keep) keepPiece(pa, pb, start);
        extractPiece(pa, pb, start, reach);
    }
}

// Point p slid along its light ray to shadow-map depth z (light clip z / w): where a flattened bounds
// proxy's caps and quads lie (passes/bounds_proxy.h). The ray keeps p's place in the map.
vec3 atShadowDepth(vec3 p, float z) {
    mat4 m = frame.lightViewProj;
    vec4 plane = vec4(m[0][2], m[1][2], m[2][2], m[3][2]) - z * vec4(m[0][3], m[1][3], m[2][3], m[3][3]);
    vec3 d = frame.lightPos.w == float(kLightDirectional) ? frame.lightDir.xyz : p - frame.lightPos.xyz;
    return p - d * (dot(plane, vec4(p, 1.0)) / dot(plane.xyz, d));
}

vec3 worldVertex(uint index) {
    uint o = index * 6u;  // frame::GpuScene::kVertexStride / 4
    // The same expression as shadow_volume.vert, so the silhouette is the volume pass's.
    return (push.model * vec4(vertexData[o], vertexData[o + 1u], vertexData[o + 2u], 1.0)).xyz;
}

void main() {
    if (kMode == kSilhouetteReset) {  // no volume polygon, and slab record 0 alone, which draws nothing
        volumeHeader[0] = kVolumeVerticesPerInstance;
        slabHeader[0] = kSlabVerticesPerInstance;
        volumeHeader[1] = 0u;
        slabHeader[1] = 1u;
        for (uint k = 2u; k < 5u; ++k) volumeHeader[k] = slabHeader[k] = 0u;
        slab[0].info = uvec4(kSlabFaces, 0u, 0u, 0u);
        for (uint k = 0u; k < 5u; ++k) edgeHeader[k] = k == 1u || k == 2u ? 1u : 0u;
        if (kKeep) {
            for (uint k = 0u; k < 5u; ++k) keptVolumeHeader[k] = keptPieceHeader[k] = k == 1u || k == 2u ? 1u : 0u;
        }
        return;
    }
    if (kMode == kSilhouetteReplayVolumes || kMode == kSilhouetteReplayPieces) {
        bool volumes = kMode == kSilhouetteReplayVolumes;
        uint i = gl_GlobalInvocationID.x;
        if (i == 0u && (volumes ? keptVolumeHeader[4] : keptPieceHeader[4]) != 0u) slab[0] = wholeRay();
        if (volumes) {
            if (i < min(keptVolumeHeader[3], push.kept.x)) storeVolume(keptVolume[i]);
        } else if (i < min(keptPieceHeader[3], push.kept.y)) {
            vec4 a = keptPiece[2u * i], b = keptPiece[2u * i + 1u];
            extractPiece(a.xyz, b.xyz, a.w, slabReach());
        }
        return;
    }
    if (kMode == kSilhouetteEdges) {
        uint i = gl_GlobalInvocationID.x;
        if (i == 0u && edgeHeader[4] != 0u) slab[0] = wholeRay();
        if (i >= min(edgeHeader[3], push.mode.x)) return;
        vec4 a = edge[2u * i], b = edge[2u * i + 1u];
        uint info = floatBitsToUint(b.w);
        bool keep = (info & kEdgeKept) != 0u;
        // A flattened proxy's quad starts at its caps' depth (a.w); its slabs are the edge's, which the
        // slide along light rays leaves as they are.
        if ((info & kEdgeFlattened) != 0u)
            extractQuad(atShadowDepth(a.xyz, a.w), atShadowDepth(b.xyz, a.w), keep);
        else
            extractQuad(a.xyz, b.xyz, keep);
        extractSlabs(a.xyz, b.xyz, a.w, slabReach(), int(info & 0xffffu), keep);
        return;
    }
    uint tri = push.mode.w + gl_GlobalInvocationID.x;  // a dispatch covers at most 65,535 groups
    if (tri >= push.mesh.x) return;
    vec3 v[6];
    for (uint k = 0u; k < 6u; ++k) v[k] = worldVertex(adjacency[tri * 6u + k]);
    vec3 from[3], to[3];
    bool lit;
    int edges = silhouetteEdges(v[0], v[1], v[2], v[3], v[4], v[5], (push.mesh.y & 1u) != 0u, from, to, lit);
    if (edges < 0) return;  // not processed: no volume
    bool flattened = (push.mesh.y & kSilhouetteFlattened) != 0u;
    float capDepth = uintBitsToFloat(push.flatten.x);
    if ((push.mesh.y & 2u) != 0u) {
        vec3 c0 = v[0], c1 = lit ? v[2] : v[4], c2 = lit ? v[4] : v[2];
        if (flattened)
            extractCap(atShadowDepth(c0, capDepth), atShadowDepth(c1, capDepth), atShadowDepth(c2, capDepth),
                       kVolumeFreeCap);
        else
            extractCap(c0, c1, c2, kVolumeCap);
    }
    // The edges go to the edge job: only a few triangles have one, and here every lane would pay for the
    // longest one's quad and slabs. A flattened proxy's edge carries its caps' depth in place of the slab
    // start, which only a point light's slabs read (and a point light's casters are never flattened).
    uint info = push.mesh.w | (kKeep ? kEdgeKept : 0u) | (flattened ? kEdgeFlattened : 0u);
    for (int k = 0; k < edges; ++k) {
        uint slot = atomicAdd(edgeHeader[3], 1u);
        if (slot < push.mode.x) {
            edge[2u * slot] = vec4(from[k], flattened ? capDepth : uintBitsToFloat(push.mesh.z));
            edge[2u * slot + 1u] = vec4(to[k], uintBitsToFloat(info));
            atomicMax(edgeHeader[0], slot / kGroupSize + 1u);
        } else {
            edgeHeader[4] = 1u;
        }
    }
}
