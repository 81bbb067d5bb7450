// Declarations shared by the C++ engine and the GLSL shaders: binding numbers, the per-frame uniform
// block and push-constant blocks. Uniform members are vec4/mat4/uvec4 only and push blocks add plain
// 32-bit scalars in groups of four, so std140 / std430 layouts equal the C++ layout (checked with
// static_asserts in engine/src/frame/frame_setup.cpp).
#ifndef TAVS_SHARED_TYPES_H
#define TAVS_SHARED_TYPES_H

#ifdef __cplusplus
#include <cstdint>
#include <glm/glm.hpp>
namespace tavs::gpu {
using vec4 = glm::vec4;
using mat4 = glm::mat4;
using uvec4 = glm::uvec4;
using uint = uint32_t;
#define TAVS_CONST constexpr uint32_t
#define TAVS_CONST_FLOAT constexpr float
#else
#define TAVS_CONST const uint
#define TAVS_CONST_FLOAT const float
#endif

// Descriptor bindings (set 0, push descriptors).
TAVS_CONST kBindingFrame = 0;        // FrameUniforms
TAVS_CONST kBindingShadowMap = 1;    // sampler2DShadow (comparison) of the light's depth
TAVS_CONST kBindingShadowDepth = 2;  // sampler2D of the same depth (raw values)
TAVS_CONST kBindingSceneDepth = 3;   // the camera's distance-to-hit image
// Pass-specific bindings (4 and up), named for what they hold.
TAVS_CONST kBindingVolumeBounds = 4;       // scatter: the shadow-volume pass's (-front, back)
TAVS_CONST kBindingVolumeCount = 5;        // scatter: volumes entered minus left before the surface
TAVS_CONST kBindingPyramid = 6;            // scatter: the shadow map's min/max pyramid (common/shadow_minmax.glsl)
TAVS_CONST kBindingPreviousShadowMap = 7;  // scatter delta: sampler2DShadow of the map the history was marched with
TAVS_CONST kBindingLowresScatter = 4;      // upsample, refine cells: the in-scatter marched at reduced resolution
TAVS_CONST kBindingDistanceMinMax = 5;     // refine cells: per block of the reduced grid, the (min, max) distance
TAVS_CONST kBindingLowresMean = 6;         // refine cells: the mean of the reduced grid's samples (1 x 1)
TAVS_CONST kBindingLowresCurvature = 4;    // refine cells: per sample, (second difference, largest channel)
TAVS_CONST kBindingRefineCells = 4;        // refine classify: 1 per footprint to march again (refine_cells.comp)
TAVS_CONST kBindingPreviousRefineCells = 5;  // refine classify (temporal): the cells the history was refined by
TAVS_CONST kBindingUpsampleRefineCells = 6;  // upsample: the refine cells' weights (refine_cells.comp)
TAVS_CONST kBindingRefinedScatter = 5;       // upsample: the refined pixels' full-resolution march
TAVS_CONST kBindingMotionMask = 6;           // lowres mask, refine history: the motion mask's stencil aspect (usampler2D)
TAVS_CONST kBindingSurfaceImage = 4;       // combine: the surface radiance
TAVS_CONST kBindingScatterImage = 5;       // combine: the in-scatter
TAVS_CONST kBindingOutput = 7;             // a compute pass's output image
TAVS_CONST kBindingLightScatter = 8;       // scatter sum: light i's in-scatter at binding 8 + i (kMaxLights of them)
TAVS_CONST kBindingTexcoords = 4;  // surface, masked shadow map: the mesh's texture coordinates (vec2 per vertex)
TAVS_CONST kBindingBaseColorTexture = 5;  // surface, masked shadow map: the mesh's base-colour texture (sRGB)
TAVS_CONST kBindingMeshVertices = 4;   // silhouette extraction: the caster's vertices (24 bytes each, position first)
TAVS_CONST kBindingMeshAdjacency = 5;  // silhouette extraction: its triangles with adjacency (6 indices each)
// Silhouette extraction (written), the shadow-volume pass's draws (read): common/silhouette_records.glsl.
TAVS_CONST kBindingSlabs = 7;
TAVS_CONST kBindingVolumeRecords = 8;
TAVS_CONST kBindingKeptVolumes = 9;  // silhouette extraction: the static casters' kept volume records
TAVS_CONST kBindingKeptPieces = 10;  // ... and their kept slab pieces
TAVS_CONST kBindingSilhouetteEdges = 11;  // silhouette extraction: the edges found, for the edge job

TAVS_CONST kMaxLights = 8;  // lights per scene (scene::kMaxLights); each has its own uniform slice

TAVS_CONST kLightSpot = 0;
TAVS_CONST kLightDirectional = 1;
TAVS_CONST kLightPoint = 2;        // shadow map: the six cube faces as tiles of one atlas (lightFaceProjFromLight)
TAVS_CONST kPointFaceColumns = 3;  // the atlas is 3 x 2 faces of shadowMapSize^2 texels each
TAVS_CONST kPointFaceRows = 2;

// FrameUniforms::lightMode.x: whether the light is there, and whether anything can shadow the view.
TAVS_CONST kLightAbsent = 0;      // no light (zero intensity or colour): surfaces get ambient only
TAVS_CONST kLightShadowed = 1;    // lit through the shadow map
TAVS_CONST kLightUnshadowed = 2;  // lit, but no caster can shadow the view: the shadow map was not rendered

// std140 uniform block, one per frame in flight.
struct FrameUniforms {
    mat4 viewProj;  // world -> camera clip (Vulkan clip space, y down, depth 0..1)
    // inverse(proj * mat4(mat3(view))): camera clip -> world offset from cameraPos. Without the camera's
    // translation, points near the eye unproject to small fp32 coordinates that keep their precision.
    mat4 invViewProjFromEye;
    mat4 lightViewProj;  // world -> light clip (the shadow map's projection)
    mat4 invLightViewProj;
    vec4 cameraPos;      // xyz; w = far distance (rays that hit nothing stop there)
    vec4 lightPos;       // xyz (spot, point); w = light type
    vec4 lightDir;       // xyz: unit direction light travels; w = cos(outer cone) (point: -1)
    vec4 lightRadiance;  // rgb = colour * intensity; w = cos(inner cone)
    vec4 sigmaS;         // rgb scattering per unit length; w = HG g
    vec4 sigmaT;         // rgb extinction per unit length; w = light radius (the 1/d^2 clamp)
    vec4 shadowParams;   // x = 1/shadow-map size, y = PCF radius in texels, z = light near, w = 1: reversed-Z map
    vec4 screen;         // x = width, y = height, z = 1/width, w = 1/height
    vec4 ambient;        // rgb ambient radiance on surfaces
    vec4 lightPlane;     // directional: xyz point on the light's bounding plane; spot, point: w = range (0: infinite)
    vec4 mask;           // slab half-widths (radians for spot and point, scene units for directional): x = motion mask,
                         // y = shadow-volume bounds
    uvec4 lightMode;     // x = kLightAbsent / kLightShadowed / kLightUnshadowed
    // Point light: offset from lightPos -> clip of cube face f (+X, -X, +Y, -Y, +Z, -Z).
    mat4 lightFaceProjFromLight[6];
};

// Per-draw push constants for mesh passes (112 bytes: within the 128 every device guarantees).
// Passes that need an object at its previous transform draw it again with that model matrix.
struct DrawPush {
    mat4 model;
    vec4 baseColor;
    uvec4 flags;  // x: pass-specific mode; z: shadow map, the point light's cube face drawn
    // x: alpha cutoff (alpha-masked meshes: fragments with alpha < x are discarded; 0: opaque);
    // y: 1 when the texcoord binding holds this mesh's texture coordinates, 0 when it has none
    vec4 material;
};

// Push constants of the silhouette extraction (shaders/shadow_silhouettes.comp), one dispatch per caster.
struct SilhouettePush {
    mat4 model;
    uvec4 mesh;  // x: triangles, y: bit 0 closed mesh, bit 1 near caps, kSilhouetteFlattened; z: the caster's
                 // slab start (float bits, point light); w: pieces per edge
    uvec4 mode;  // x: silhouette edge records; y: slab records (slot 0 included); z: volume records; w: the
                 // dispatch's first triangle
    uvec4 kept;  // x: kept volume records, y: kept slab pieces (the kept buffers' capacities)
    uvec4 flatten;  // x: with kSilhouetteFlattened, the shadow-map depth its vertices slide to (float bits)
};
// SilhouettePush::mesh.y: the mesh is a bounds proxy whose volume is flattened (passes/bounds_proxy.h).
TAVS_CONST kSilhouetteFlattened = 4;

// The silhouette pipelines' specialization constant 0 (constant 1: also keep, for reset and extract). Reset: empty
// record buffers (and, keeping, the kept ones); extract: one invocation per triangle of a caster, its near cap
// and its silhouette edges into the edge buffer (keeping: the cap also into the kept buffers, the edges marked
// kept); edges: one invocation per silhouette edge, its quad and slabs; replay: one invocation per kept volume
// record (copied) or kept slab piece (its slab derived for this frame).
TAVS_CONST kSilhouetteReset = 0;
TAVS_CONST kSilhouetteExtract = 1;
TAVS_CONST kSilhouetteReplayVolumes = 2;
TAVS_CONST kSilhouetteReplayPieces = 3;
TAVS_CONST kSilhouetteEdges = 4;

// ScatterPush::method: the scatter shader's two modes.
TAVS_CONST kScatterFull = 0;     // march the whole lit part of the ray
TAVS_CONST kScatterBounded = 1;  // march only between the shadow-volume bounds (hybrid and temporal)

// The scatter shader's specialization constant 0: how the marcher visits the cells it marches.
TAVS_CONST kMarchPlain = 0;   // every cell sampled
TAVS_CONST kMarchMinmax = 1;  // runs of cells decided lit or dark through the min/max pyramid, the rest sampled

// Push constants of the scatter pass (64 bytes, scalars in groups of four: std430 packs them as C++ does).
struct ScatterPush {
    uint method;             // kScatterFull / kScatterBounded
    uint steps;              // full: cells over the lit part of the ray
    uint hasVolumes;         // 1: the volume bindings hold this frame's bounds; 0: no caster can shadow the view
    uint cameraVolumeCount;  // shadow volumes the camera starts in
    // Reduced-resolution marching (common/lowres.glsl): fragment b marches full-resolution pixel
    // lowresSamplePixel(b, pixelScale); 1 marches the fragment's own pixel.
    uint pixelScale;
    uint pad0;
    uint pad1;
    uint pad2;
    // Differential re-marching (shaders/scatter_delta.frag): the region of light clip space where the
    // movers can have changed a lookup, as (x0, y0, x1, y1) NDC bounds on x/w and y/w, and the least depth
    // key they can have written (changeNearZ; -3e38: no bound).
    float changeX0;
    float changeY0;
    float changeX1;
    float changeY1;
    float changeNearZ;
    float pad3;
    float pad4;
    float pad5;
};

// Push constants of one quad of a mask pyramid (shaders/motion_mask_quad.vert, passes/mask_pyramid.h, 64
// bytes): its corners in world space, w = 0 for a corner at infinity; drawn as triangles 0 1 2 and 1 3 2.
struct MaskQuadPush {
    vec4 corner[4];
};

// Push constants of the surface mark (shaders/surface_mark.frag, 32 bytes): the region of light clip space
// where the movers can have changed a surface point's PCF lookups (passes::ShadowChangeRegion).
struct SurfaceMarkPush {
    float changeX0;  // bounds on x/w and y/w
    float changeY0;
    float changeX1;
    float changeY1;
    float changeNearZ;  // the least depth key; -3e38: no bound
    uint bounded;       // 0: every masked pixel with a surface
    uint pad0;
    uint pad1;
};

// Push constants of the motion mask's refresh band (shaders/motion_mask_rows.vert, 16 bytes).
struct MaskRowsPush {
    uint first;  // the refresh band: rows first .. first + count - 1
    uint count;
    uint pad0;
    uint pad1;
};

// Shadow-volume slabs: an edge whose projection is longer than kSlabPieceTexels shadow-map texels gets its
// slab cut into pieces, one per kSlabPieceTexels, at most kSlabPiecesPerEdge (shaders/shadow_silhouettes.comp).
TAVS_CONST_FLOAT kSlabPieceTexels = 64.0;
TAVS_CONST kSlabPiecesPerEdge = 32;

// LowresPush::mode of the temporal method's refine marks against its history (refine_history.frag,
// docs/temporal.md "At a reduced march scale"); "whole": the pixel's motion mask has one of the footprint
// bits (LowresPush::bits >> 8).
TAVS_CONST kRefineMarkNewCells = 0;  // marked now, not in the kept cells, not (moved and whole): marched with full
TAVS_CONST kRefineMarkUnkept = 1;    // not (marked now and (kept or whole)): cleared from the moved ones

// Push constants of the reduced-resolution passes (distance min/max, upsample, refine classify; 32 bytes).
struct LowresPush {
    uint scale;  // full-resolution pixels per reduced pixel, per axis
    uint width;  // the full resolution
    uint height;
    uint mode;             // refine history: kRefineMark*; lowres mask: the light's bit
    float depthTolerance;  // refine where the footprint's max / min distance exceeds 1 + this
    float valueTolerance;  // refine where the samples' second difference exceeds this x their level
    float blendBand;       // refine where it exceeds (1 - this) x that tolerance, blended (frame::RefineRule)
    uint bits;             // refine history: this light's mask bit | the footprint bits << 8
};

// Push constants of the min/max pyramid pass (16 bytes).
struct MinMaxPush {
    uint level;      // the level this dispatch writes
    uint reversedZ;  // 1: a reversed-Z map (GREATER_OR_EQUAL comparison, border 0)
    uint pad0;
    uint pad1;
    uint firstX;  // the level's texels this dispatch writes: first .. last (inclusive, in the level)
    uint firstY;
    uint lastX;
    uint lastY;
};

#ifdef __cplusplus
}  // namespace tavs::gpu
#endif
#undef TAVS_CONST
#endif
