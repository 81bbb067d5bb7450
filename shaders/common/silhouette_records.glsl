// What the silhouette extraction (shadow_silhouettes.comp) leaves for the shadow-volume pass: two buffers
// that each start with an indirect draw command (vertexCount, instanceCount, firstVertex, firstInstance)
// and a count of the slots handed out, then one record per instance.
//   - volume records: the volumes' polygons (silhouette quads extruded to infinity, near caps), drawn by
//     shadow_volume.vert with shadow_volume.frag;
//   - slab records: the slabs that widen the bounds (shadow_volume_slab.vert/.frag). Record 0 is kept for
//     overflow: the reset makes it draw nothing, and an extraction that finds either buffer full makes it
//     the whole screen for the whole ray (every pixel then marches its whole ray: still exact, only slower).
#ifndef TAVS_SILHOUETTE_RECORDS_GLSL
#define TAVS_SILHOUETTE_RECORDS_GLSL

const uint kVolumeQuad = 0u;  // VolumeRecord::info.x: a silhouette quad (tag 0 of shadow_volume.frag)
const uint kVolumeCap = 1u;   // a near cap on the caster's surface (tag 1)
const uint kVolumeFreeCap = 2u;  // a near cap in front of the caster (a flattened bounds proxy's): a crossing like a quad's
const uint kVolumeVerticesPerInstance = 6u;  // two triangles (a cap: one, and a collapsed one)

struct VolumeRecord {
    vec4 plane;   // outward unit normal, offset dot(n, x) for x on the polygon (world)
    vec4 p[4];    // the corners, homogeneous world points (w = 0: extruded to infinity), in strip order
    uvec4 info;   // x: kVolumeQuad or kVolumeCap, y: corners (4 or 3)
};

const uint kSlabFaces = 0u;        // SlabRecord::info.x: draw the faces in info.y (bits 0-3 sides, 4 near cap, 5 far cap)
const uint kSlabWholeScreen = 1u;  // one triangle over the whole screen (the camera inside, or the whole ray)
const uint kSlabVerticesPerInstance = 18u;  // at most three faces of two triangles each

struct SlabRecord {
    // Inward unit normal and offset dot(n, p - eye) for a point p on the plane, relative to the camera: a
    // point eye + t w is inside where t dot(n, w) >= offset for all six. The whole ray: (0, 0, 0, -1).
    vec4 plane[6];
    vec4 nearP[4];  // the corners at the near cap (xyz, world), in cross-section order 0, 1, 3, 2
    vec4 farP[4];   // and at the far cap
    uvec4 info;     // x: kSlabFaces or kSlabWholeScreen, y: the faces to draw
};

#define SLAB_BUFFER(qualifiers)                                              \
    layout(set = 0, binding = kBindingSlabs, std430) qualifiers buffer Slabs { \
        uint slabHeader[8];                                                  \
        SlabRecord slab[];                                                   \
    };
#define VOLUME_BUFFER(qualifiers)                                                    \
    layout(set = 0, binding = kBindingVolumeRecords, std430) qualifiers buffer Volumes { \
        uint volumeHeader[8];                                                        \
        VolumeRecord volume[];                                                       \
    };
#endif
