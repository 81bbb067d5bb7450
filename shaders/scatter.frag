#version 460
// The in-scatter term of the paper's Eq. 1 for the view ray through this pixel (the `scatter` AOV):
//   L = integral_0^t_hit sigma_s p(theta) I color A(x) V(x) exp(-sigma_t (d(x) + t)) / d(x)^2 dt
// (common/scatter_math.glsl defines every factor). Two methods:
//   full   (push.method = kScatterFull): march [0, t_hit], clipped to the light's cone / frustum, in push.steps cells;
//   hybrid (push.method = kScatterBounded): Wyman & Ramsey 2008: only the cells that overlap [front, back] from the
//           shadow-volume pass are marched; the ray outside them is integrated in closed form / quadrature.
// One discretization (docs/scattering.md): both methods split the lit part [c0, c1] into push.steps cells of
// equal length anchored at c0. Each cell adds the exact unshadowed integral over the cell times the
// shadow-map visibility at its midpoint (docs/design.md, "The method", step 4). The volume bounds are
// widened until every cell hybrid does not march is lit in the comparison too (shadow_volume_slab.*), so
// hybrid's sum is full's up to the rounding of the closed form.
// Specialization constant 0 (kMarchMode) picks how the marched cells are visited: plain samples each one;
// minmax decides runs of cells lit or dark through the shadow map's min/max pyramid and samples only the
// undecided cells (docs/scattering.md, "The min/max hierarchy"), which gives the same sum up to rounding.
// early_fragment_tests: the temporal method's stencil mask rejects unchanged pixels before shading.
#extension GL_GOOGLE_include_directive : require
#include "common/scatter_ray.glsl"
#include "common/shadow_minmax.glsl"

layout(early_fragment_tests) in;
layout(constant_id = 0) const uint kMarchMode = kMarchPlain;
layout(set = 0, binding = kBindingVolumeBounds) uniform sampler2D volumeBounds;  // RG: (-front, back)
layout(set = 0, binding = kBindingVolumeCount) uniform sampler2D volumeCount;   // R: entries - exits before t_hit
layout(set = 0, binding = kBindingPyramid) uniform sampler2D pyramid;           // RG: (min, max) depth keys

// Pieces of the ray left to the segment quadrature, integrated after the marching in one loop with one
// call site of it: the parts of the ray hybrid does not mark, the lit stretches the walk finds (weight 1,
// adjacent ones merge) and the sampled cells the cheap rule does not cover (z = -visibility: a cell keeps
// its own grid, so it is integrated as cellLight would, never merged).
const int kMaxPieces = 16;
const int kPieceLimit = kMaxPieces - 1;  // the marching leaves one slot for hybrid's tail
vec3 piece[kMaxPieces];                  // (ta, tb, z)
int pieces = 0;

// False when the list holds `limit` pieces already (the marching then stops; the cells from there on are
// integrated with the pieces).
bool addStretch(float ta, float tb, int limit) {
    if (!(tb > ta)) return true;
    if (pieces > 0 && piece[pieces - 1].z == 1.0 && piece[pieces - 1].y == ta) {
        piece[pieces - 1].y = tb;
        return true;
    }
    if (pieces >= limit) return false;
    piece[pieces++] = vec3(ta, tb, 1.0);
    return true;
}

// The cells to sample, in ray order within each part: the walk's undecided cells listed[0 .. listedCount),
// then the cells [from, r.end) it did not reach (all of [first, end) without the walk).
const int kMaxListed = 16;
int listed[kMaxListed];
int listedCount = 0;
int sequenceCell(int k, int from) { return k < listedCount ? listed[k] : from + (k - listedCount); }

// Samples the sequence by the cheap rule into sum; a cell the rule does not cover becomes a piece. Returns
// where it stopped: the sequence's length, or the first cell that found the piece list full.
int sampleSequence(Ray r, int from, inout vec3 sum) {
    int n = listedCount + (r.end - from);
    int k = 0;
    for (; k < n; ++k) {
        int i = sequenceCell(k, from);
        float ta = cellStart(r, i), tb = cellStart(r, i + 1);
        float v = cellVisibility(r, ta, tb);
        if (!(v > 0.0)) continue;
        bool benign = false;
        vec3 c = cellRule(r, ta, tb, benign);
        if (benign) {
            sum += c * v;
        } else {
            if (pieces >= kPieceLimit) break;
            piece[pieces++] = vec3(ta, tb, -v);
        }
    }
    return k;
}

// The pieces, then the sequence's cells from k0 on (those sampleSequence did not reach): every cell gets
// cellLight(cell) * V(mid(cell)), every stretch its quadrature.
vec3 integratePieces(Ray r, int from, int k0) {
    int n = pieces + (listedCount + (r.end - from) - k0);
    vec3 sum = vec3(0.0);
    for (int j = 0; j < n; ++j) {
        bool isPiece = j < pieces;
        float ta, tb, w;
        bool isCell;
        if (isPiece) {
            ta = piece[j].x;
            tb = piece[j].y;
            w = abs(piece[j].z);
            isCell = piece[j].z < 0.0;
        } else {
            int i = sequenceCell(k0 + (j - pieces), from);
            ta = cellStart(r, i);
            tb = cellStart(r, i + 1);
            w = cellVisibility(r, ta, tb);
            isCell = true;
        }
        if (w > 0.0) sum += cellOrStretchLight(r, ta, tb, isCell) * w;
    }
    return sum;
}

// ------------------------------------------------------------------------- deciding runs of cells
const int kRunUndecided = 0, kRunLit = 1, kRunDark = 2;
// Margins that keep a decision true for the sampler's own arithmetic: the midpoints between the run's ends
// are projected separately (a few ulps off the segment between the ends), and the sampler computes its tap
// coordinates and the reference depth in float too.
const float kFootprintMargin = 1.0 / 64.0;  // texels
const float kDepthMargin = 1.0e-6;

// Whether every cell midpoint of the run between midpoints tA and tB is lit (all four taps of every
// midpoint pass the comparison), dark (all fail) or undecided. The midpoints lie on one segment in
// light clip space (a perspective or orthographic projection maps lines to lines, and depth is monotonic
// along it while w > 0), so their taps lie in the footprints of the segment's bounding box, and their
// depths between the ends' depths.
int runState(Ray r, float tA, float tB) {
    vec4 a = r.clipO + tA * r.clipW;
    vec4 b = r.clipO + tB * r.clipW;
    if (!(a.w > 0.0) || !(b.w > 0.0)) return kRunUndecided;  // the sampler's w <= 0 rule applies per cell
    vec3 na = a.xyz / a.w, nb = b.xyz / b.w;
    if (beyondShadowFar(na.z) || beyondShadowFar(nb.z)) return kRunUndecided;  // so does beyond-far
    vec2 size = vec2(textureSize(shadowMap, 0));
    vec2 sa = (na.xy * 0.5 + 0.5) * size - 0.5, sb = (nb.xy * 0.5 + 0.5) * size - 0.5;
    if (any(isnan(sa)) || any(isnan(sb))) return kRunUndecided;
    vec2 mm = minmaxOverBox(pyramid, ivec2(size), min(sa, sb), max(sa, sb), kFootprintMargin);
    float sign = frame.shadowParams.w > 0.5 ? -1.0 : 1.0;
    float za = sign * na.z, zb = sign * nb.z;
    if (max(za, zb) + kDepthMargin <= mm.x) return kRunLit;
    if (min(za, zb) - kDepthMargin > mm.y) return kRunDark;
    return kRunUndecided;
}

// The ray's cells through the pyramid: try the longest run first, halve until decided, grow again after a
// decided run; a single undecided cell is listed and sampled after the walk. The walk's loop holds only the
// decisions: a SIMD rasteriser runs every branch of a loop body for every lane, so a sample or a quadrature
// in it would cost every iteration. When either list is full the walk stops; the cells from there on are
// sampled. Returns where it stopped. Every cell gets what sampling it would give it.
int walkCells(Ray r) {
    int i = r.first;
    int n = r.end - r.first;
    while (i < r.end && listedCount < kMaxListed) {
        n = min(n, r.end - i);
        int state = runState(r, cellMid(r, i), cellMid(r, i + n - 1));
        if (state == kRunLit) {
            if (!addStretch(cellStart(r, i), cellStart(r, i + n), kPieceLimit)) break;
        } else if (state == kRunUndecided) {
            if (n > 1) {
                n = (n + 1) / 2;
                continue;
            }
            listed[listedCount++] = i;
        }
        i += n;
        n *= 2;
    }
    return i;
}

// The walk pays where a ray has long runs of cells away from shadow boundaries. A short marked stretch
// (hybrid's cells next to a boundary) is mostly undecidable, and there the walk's queries cost more than
// the samples they save: such stretches are sampled, which gives every cell the same value.
const int kWalkMinCells = 16;

void main() {
    ivec2 p = marchedPixel();
    float tHit = texelFetch(sceneDistance, p, 0).r;
    Ray r;
    if (!setupRay(p, tHit, r)) {
        outScatter = vec4(0.0);
        return;
    }
    float c0 = r.c0, c1 = r.c1;
    bool bounded = push.method == kScatterBounded;
    if (bounded) {
        float front = 3.0e38, back = -3.0e38;
        if (push.hasVolumes != 0u) {
            vec2 b = texelFetch(volumeBounds, p, 0).rg;
            front = -b.r;
            back = b.g;
            if (push.cameraVolumeCount > 0u) front = 0.0;                                              // camera starts in shadow
            if (float(push.cameraVolumeCount) + texelFetch(volumeCount, p, 0).r > 0.5) back = tHit;  // surface point in shadow
        }
        markedRange(r, clamp(front, c0, c1), clamp(back, c0, c1));
        addStretch(c0, cellStart(r, r.first), kPieceLimit);  // the unmarked cells are lit: quadrature
    }
    bool walk = kMarchMode == kMarchMinmax && r.end - r.first >= kWalkMinCells;
    int from = walk ? walkCells(r) : r.first;
    vec3 L = vec3(0.0);
    int k0 = sampleSequence(r, from, L);
    if (bounded) addStretch(cellStart(r, r.end), c1, kMaxPieces);
    L += integratePieces(r, from, k0);
    if (any(isnan(L)) || any(isinf(L))) L = vec3(0.0);  // never let a NaN into an image or the history
    outScatter = vec4(max(L, vec3(0.0)), 1.0);
}
