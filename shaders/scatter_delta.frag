#version 460
// Differential re-marching (the temporal method's masked frames, docs/temporal.md): a masked pixel whose
// surface did not change keeps its ray, and so its cell grid; only the visibility of some cells changed,
// because the movers changed some shadow-map texels. Its kept value is the sum over cells of
// seg(cell) * V_old(mid(cell)) against the map the history was marched with (previousShadowMap); this
// frame's is the same sum with V_new. So the pass adds, through additive blending into the kept value,
//   delta = sum over cells of seg(cell) * (V_new - V_old),
// where only cells whose lookup can differ contribute: those whose midpoint lies in the region of light
// clip space the movers could write at either pose (their bounds' projection dilated by the lookup's
// reach, behind their nearest depth key: passes/shadow_change_region.h), one interval of the ray. Those
// cells are looked up in both maps, and the ones whose two values differ add their term. (Skipping the
// cells whose lookups read no changed texel, per cell or in runs, costs more than the lookups it saves on
// lavapipe: docs/temporal.md.)
// The terms are summed with compensation (Kahan), so one update adds about one rounding of the pixel's
// value; the temporal method bounds how many updates a pixel takes between whole marches (docs/temporal.md,
// "Differential re-marching").
// early_fragment_tests: the stencil selects this light's masked pixels outside the movers' footprints.
#extension GL_GOOGLE_include_directive : require
#include "common/scatter_ray.glsl"

layout(early_fragment_tests) in;
layout(set = 0, binding = kBindingPreviousShadowMap) uniform sampler2DShadow previousShadowMap;

// Clips [t0, t1] to the change region: w > 0, x0 <= x/w <= x1, y0 <= y/w <= y1 and z/w >= nearZ for the
// ray's point in light clip space, each constraint linear in t (a + b t >= 0).
bool clipToChangeRegion(Ray r, inout float t0, inout float t1) {
    vec4 a = r.clipO, b = r.clipW;
    float f[6], g[6];
    f[0] = a.w;
    g[0] = b.w;
    f[1] = a.x - push.changeX0 * a.w;
    g[1] = b.x - push.changeX0 * b.w;
    f[2] = push.changeX1 * a.w - a.x;
    g[2] = push.changeX1 * b.w - b.x;
    f[3] = a.y - push.changeY0 * a.w;
    g[3] = b.y - push.changeY0 * b.w;
    f[4] = push.changeY1 * a.w - a.y;
    g[4] = push.changeY1 * b.w - b.y;
    bool nearBound = push.changeNearZ > -1.0e38;
    f[5] = nearBound ? a.z - push.changeNearZ * a.w : 1.0;
    g[5] = nearBound ? b.z - push.changeNearZ * b.w : 0.0;
    for (int k = 0; k < 6; ++k) {
        if (abs(g[k]) < 1e-30) {
            if (f[k] < 0.0) return false;
            continue;
        }
        float t = -f[k] / g[k];
        if (g[k] > 0.0) t0 = max(t0, t);
        else t1 = min(t1, t);
    }
    return t1 >= t0;
}

// The cells whose two lookups differ, listed by the lookup loop and integrated after it: on a SIMD
// rasteriser every lane runs every branch any lane takes, so an integral inside the lookup loop would be
// evaluated for every cell of every ray. The list is integrated by the cheap rule (cellRule), and the cells
// it does not cover go to a last loop, the one call site of the quadrature. A ray with more changed cells
// than the list holds sums them all in that last loop. Either way each term is cellLight(cell) * (V_new -
// V_old); only the order they are summed in differs.
const int kMaxChangedCells = 32;

// Compensated (Kahan) summation: sum + carry holds the terms added so far to about one rounding.
void addTerm(inout vec3 sum, inout vec3 carry, vec3 t) {
    precise vec3 term = t - carry;
    precise vec3 next = sum + term;
    precise vec3 lost = (next - sum) - term;
    carry = lost;
    sum = next;
}

vec3 deltaCells(inout Ray r) {
    float t0 = r.c0, t1 = r.c1;
    if (!clipToChangeRegion(r, t0, t1)) return vec3(0.0);
    markedRange(r, t0, t1);  // every cell the interval reaches into: a superset of those whose midpoint it holds
    vec3 changed[kMaxChangedCells];  // (cell start, cell end, V_new - V_old)
    int count = 0;
    bool overflow = false;
    for (int i = r.first; i < r.end; ++i) {
        float ta = cellStart(r, i), tb = cellStart(r, i + 1);
        precise float tm = 0.5 * (ta + tb);
        vec4 c = cellClip(r, tm);
        float vNew = visibilityIn(shadowMap, c), vOld = visibilityIn(previousShadowMap, c);
        if (vNew == vOld) continue;
        if (count < kMaxChangedCells) changed[count++] = vec3(ta, tb, vNew - vOld);
        else overflow = true;
    }
    if (overflow) count = 0;  // every cell goes to the last loop
    vec3 sum = vec3(0.0), carry = vec3(0.0);
    int slow = 0;             // the listed cells the rule does not cover, moved to the list's front
    for (int k = 0; k < count; ++k) {
        bool benign = false;
        vec3 c = cellRule(r, changed[k].x, changed[k].y, benign);
        if (benign) addTerm(sum, carry, c * changed[k].z);
        else changed[slow++] = changed[k];
    }
    int n = slow + (overflow ? r.end - r.first : 0);
    for (int j = 0; j < n; ++j) {
        bool listedCell = j < slow;
        float ta, tb, dv;
        if (listedCell) {
            ta = changed[j].x;
            tb = changed[j].y;
            dv = changed[j].z;
        } else {
            int i = r.first + (j - slow);
            ta = cellStart(r, i);
            tb = cellStart(r, i + 1);
            precise float tm = 0.5 * (ta + tb);
            vec4 c = cellClip(r, tm);
            dv = visibilityIn(shadowMap, c) - visibilityIn(previousShadowMap, c);
        }
        // A listed cell is one the rule does not cover: its value is the quadrature's.
        if (dv != 0.0) addTerm(sum, carry, cellOrStretchLight(r, ta, tb, !listedCell) * dv);
    }
    return sum;
}

void main() {
    ivec2 p = marchedPixel();  // at a reduced march scale, the sample's pixel
    Ray r;
    vec3 delta = setupRay(p, texelFetch(sceneDistance, p, 0).r, r) ? deltaCells(r) : vec3(0.0);
    if (any(isnan(delta)) || any(isinf(delta))) delta = vec3(0.0);  // never let a NaN into the history
    outScatter = vec4(delta, 0.0);
}
