// Double-precision reference integrator; method in reference_integrator.h.
#include "support/reference_integrator.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <queue>

namespace tavs::ref {
namespace {

constexpr double kPi = 3.14159265358979323846;
constexpr double kInf = std::numeric_limits<double>::infinity();

// ------------------------------------------------------------------------------------------ geometry
// Real roots of a t^2 + 2 b t + c = 0 (cancellation-free), appended to `out`.
void quadraticRoots(double a, double b, double c, std::vector<double>& out) {
    if (a != 0.0) {
        double disc = b * b - a * c;
        if (disc < 0.0) return;
        double sq = std::sqrt(disc);
        double q = -(b + (b >= 0.0 ? sq : -sq));
        if (q != 0.0) {
            out.push_back(q / a);
            out.push_back(c / q);
        } else {
            out.push_back(0.0);
        }
    } else if (b != 0.0) {
        out.push_back(-0.5 * c / b);
    }
}

// Ray/segment parameter interval inside a sphere (s in [s0, s1]); false if missed.
bool sphereInterval(const dvec3& org, const dvec3& dir, const Sphere& s, double& s0, double& s1) {
    dvec3 p = org - s.center;
    double a = glm::dot(dir, dir);
    double b = glm::dot(p, dir);
    double c = glm::dot(p, p) - s.radius * s.radius;
    double disc = b * b - a * c;
    if (a <= 0.0 || disc < 0.0) return false;
    double sq = std::sqrt(disc);
    double q = -(b + (b >= 0.0 ? sq : -sq));
    double r0 = q / a;
    double r1 = q != 0.0 ? c / q : r0;
    s0 = std::min(r0, r1);
    s1 = std::max(r0, r1);
    return true;
}

// Slab test: parameter interval inside the box.
bool boxInterval(const dvec3& org, const dvec3& dir, const Box& box, double& s0, double& s1) {
    s0 = -kInf;
    s1 = kInf;
    for (int i = 0; i < 3; ++i) {
        if (dir[i] == 0.0) {
            if (org[i] < box.min[i] || org[i] > box.max[i]) return false;
            continue;
        }
        double inv = 1.0 / dir[i];
        double a = (box.min[i] - org[i]) * inv;
        double b = (box.max[i] - org[i]) * inv;
        s0 = std::max(s0, std::min(a, b));
        s1 = std::min(s1, std::max(a, b));
    }
    return s1 >= s0;
}

dvec3 rectNormal(const Rect& r) { return glm::normalize(glm::cross(r.halfU, r.halfV)); }

// Parameter where org + s dir crosses the rectangle (inside its bounds), or nullopt.
std::optional<double> rectCrossing(const dvec3& org, const dvec3& dir, const Rect& r) {
    dvec3 n = rectNormal(r);
    double dn = glm::dot(dir, n);
    if (dn == 0.0) return std::nullopt;
    double s = glm::dot(r.center - org, n) / dn;
    dvec3 rel = org + s * dir - r.center;
    double cu = glm::dot(rel, r.halfU) / glm::dot(r.halfU, r.halfU);
    double cv = glm::dot(rel, r.halfV) / glm::dot(r.halfV, r.halfV);
    if (std::abs(cu) > 1.0 || std::abs(cv) > 1.0) return std::nullopt;
    return s;
}

std::array<dvec3, 4> rectCorners(const Rect& r) {
    return {r.center - r.halfU - r.halfV, r.center + r.halfU - r.halfV, r.center + r.halfU + r.halfV,
            r.center - r.halfU + r.halfV};
}

std::vector<Rect> allRects(const Scene& scene) {
    std::vector<Rect> rects = scene.rects;
    if (scene.room) {
        std::vector<Rect> walls = roomWalls(*scene.room);
        rects.insert(rects.end(), walls.begin(), walls.end());
    }
    return rects;
}

// Does the light reach the front of the rect (the one-sided shadow condition)?
bool lightHitsFront(const Scene& scene, const Rect& r) {
    if (r.twoSided) return true;
    dvec3 n = rectNormal(r);
    if (scene.light.type == LightType::Directional) return glm::dot(scene.light.direction, n) < 0.0;
    return glm::dot(scene.light.position - r.center, n) > 0.0;
}

// Is the open segment org + s dir, s in (sMin, sMax), blocked by anything?
bool blocked(const Scene& scene, const dvec3& org, const dvec3& dir, double sMin, double sMax) {
    double s0 = 0.0;
    double s1 = 0.0;
    for (const Sphere& sp : scene.spheres)
        if (sphereInterval(org, dir, sp, s0, s1) && s1 > sMin && s0 < sMax) return true;
    for (const Box& b : scene.boxes)
        if (boxInterval(org, dir, b, s0, s1) && s1 > sMin && s0 < sMax) return true;
    for (const Rect& r : allRects(scene)) {
        if (!lightHitsFront(scene, r)) continue;
        std::optional<double> s = rectCrossing(org, dir, r);
        if (s && *s > sMin && *s < sMax) return true;
    }
    return false;
}

// Spot geometry of a ray: closest approach, distance (clamped to the radius), unit n towards the light.
struct SpotGeom {
    double tc;
    double h;      // max(|q x w|, radius)
    double hTrue;  // |q x w|
    dvec3 n;
};

SpotGeom spotGeom(const Scene& scene, const Ray& ray) {
    dvec3 q = scene.light.position - ray.origin;
    SpotGeom g;
    g.tc = glm::dot(q, ray.dir);
    dvec3 c = glm::cross(q, ray.dir);
    double hTrue = glm::length(c);
    if (hTrue > 0.0) {
        g.n = glm::normalize(glm::cross(ray.dir, c));
    } else {  // same fallback as the float code (Duff et al. 2017)
        const dvec3& w = ray.dir;
        double s = w.z >= 0.0 ? 1.0 : -1.0;
        double a = -1.0 / (s + w.z);
        double b = w.x * w.y * a;
        g.n = dvec3(1.0 + s * w.x * w.x * a, s * b, -s * w.x);
    }
    g.h = std::max(hTrue, scene.light.radius);
    g.hTrue = hTrue;
    return g;
}

// ----------------------------------------------------------------------------- adaptive Gauss-Kronrod
// QUADPACK qk15 abscissae and weights.
constexpr std::array<double, 8> kXgk = {0.991455371120812639206854697526329, 0.949107912342758524526189684047851,
                                        0.864864423359769072789712788640926, 0.741531185599394439863864773280788,
                                        0.586087235467691130294144845693013, 0.405845151377397166906606412076961,
                                        0.207784955007898467600689403773245, 0.0};
constexpr std::array<double, 8> kWgk = {0.022935322010529224963732008058970, 0.063092092629978553290700663189204,
                                        0.104790010322250183839876322541518, 0.140653259715525918745189590510238,
                                        0.169004726639267902826583426598550, 0.190350578064785409913256402421014,
                                        0.204432940075298892414161999234649, 0.209482141084727828012999174891714};
constexpr std::array<double, 4> kWg = {0.129484966168869693270611432679082, 0.279705391489276667901467771423780,
                                       0.381830050505118944950369775488975, 0.417959183673469387755102040816327};

struct Panel {
    double a, b;
    dvec3 value;
    dvec3 error;
    double priority;
    bool operator<(const Panel& o) const { return priority < o.priority; }
};

template <class F>
Panel gk15(const F& f, double a, double b) {
    double c = 0.5 * (a + b);
    double hl = 0.5 * (b - a);
    dvec3 fc = f(c);
    dvec3 resK = fc * kWgk[7];
    dvec3 resG = fc * kWg[3];
    for (int j = 0; j < 7; ++j) {
        double dx = hl * kXgk[j];
        dvec3 f1 = f(c - dx);
        dvec3 f2 = f(c + dx);
        resK += (f1 + f2) * kWgk[j];
        if (j % 2 == 1) resG += (f1 + f2) * kWg[j / 2];
    }
    Panel p;
    p.a = a;
    p.b = b;
    p.value = resK * hl;
    p.error = glm::abs((resK - resG) * hl);
    p.priority = 0.0;
    return p;
}

// Globally adaptive integration over the partition `points` (sorted): bisect the panel with the largest
// normalised error until sum(err_c) <= relTol |sum_c| for every channel.
template <class F>
dvec3 integrateAdaptive(const F& f, const std::vector<double>& points, const Options& opt) {
    std::vector<Panel> panels;
    dvec3 total(0.0);
    dvec3 err(0.0);
    for (size_t i = 0; i + 1 < points.size(); ++i) {
        if (!(points[i + 1] > points[i])) continue;
        panels.push_back(gk15(f, points[i], points[i + 1]));
        total += panels.back().value;
        err += panels.back().error;
    }
    auto tolerance = [&](const dvec3& tot) { return glm::abs(tot) * opt.relTol + dvec3(1e-300); };
    auto priorityOf = [&](const Panel& p, const dvec3& tol) {
        dvec3 r = p.error / tol;
        return std::max(r.x, std::max(r.y, r.z));
    };
    dvec3 tol = tolerance(total);
    std::priority_queue<Panel> heap;
    for (Panel& p : panels) {
        p.priority = priorityOf(p, tol);
        heap.push(p);
    }
    int count = static_cast<int>(panels.size());
    int sinceReprioritise = 0;
    while (!heap.empty() && count < opt.maxIntervals) {
        if (err.x <= tol.x && err.y <= tol.y && err.z <= tol.z) break;
        Panel worst = heap.top();
        heap.pop();
        double mid = 0.5 * (worst.a + worst.b);
        if (!(mid > worst.a && mid < worst.b)) {  // cannot split further: keep it, stop
            heap.push(worst);
            break;
        }
        Panel l = gk15(f, worst.a, mid);
        Panel r = gk15(f, mid, worst.b);
        total += l.value + r.value - worst.value;
        err += l.error + r.error - worst.error;
        l.priority = priorityOf(l, tol);
        r.priority = priorityOf(r, tol);
        heap.push(l);
        heap.push(r);
        ++count;
        if (++sinceReprioritise == 512) {  // the tolerance moved with the total: re-rank, and re-sum exactly
            sinceReprioritise = 0;
            tol = tolerance(total);
            std::vector<Panel> all;
            total = dvec3(0.0);
            err = dvec3(0.0);
            while (!heap.empty()) {
                all.push_back(heap.top());
                heap.pop();
            }
            for (Panel& p : all) {
                total += p.value;
                err += p.error;
                p.priority = priorityOf(p, tol);
                heap.push(p);
            }
        }
        tol = tolerance(total);
    }
    dvec3 sum(0.0);
    while (!heap.empty()) {
        sum += heap.top().value;
        heap.pop();
    }
    return sum;
}

void addGraded(std::vector<double>& pts, double centre, double scale, double lo, double hi, int sign) {
    if (!(scale > 0.0) || !std::isfinite(scale)) return;
    for (int k = -3; k < 200; ++k) {
        double t = centre + sign * scale * std::ldexp(1.0, k);
        if (sign > 0 ? t >= hi : t <= lo) break;
        if (t > lo && t < hi) pts.push_back(t);
    }
}

// The unshadowed integral over [t0, t1] (already inside the cone, no cone kink inside for the spot).
dvec3 integratePiece(const Scene& scene, const Ray& ray, double t0, double t1, const Options& opt) {
    if (!(t1 > t0)) return dvec3(0.0);
    std::vector<double> pts = {t0, t1};
    const dvec3& st = scene.medium.sigmaT;
    double sigMax = std::max(st.x, std::max(st.y, st.z));
    double sigMin = std::min(st.x, std::min(st.y, st.z));
    for (double sig : {sigMax, sigMin})
        if (sig > 0.0) addGraded(pts, t0, 1.0 / sig, t0, t1, +1);
    if (scene.light.type != LightType::Directional) {
        SpotGeom g = spotGeom(scene, ray);
        if (g.tc > t0 && g.tc < t1) pts.push_back(g.tc);
        addGraded(pts, g.tc, g.h, t0, t1, +1);
        addGraded(pts, g.tc, g.h, t0, t1, -1);
    } else {
        double k = glm::dot(ray.dir, scene.light.direction);
        double d0 = glm::dot(ray.origin - scene.light.planePoint, scene.light.direction);
        if (k != 0.0) {
            double tp = -d0 / k;
            if (tp > t0 && tp < t1) pts.push_back(tp);
        }
    }
    std::sort(pts.begin(), pts.end());
    pts.erase(std::unique(pts.begin(), pts.end()), pts.end());
    return integrateAdaptive([&](double t) { return integrand(scene, ray, t); }, pts, opt);
}

}  // namespace

// ------------------------------------------------------------------------------------------ public
std::vector<Rect> roomWalls(const Box& room) {
    dvec3 c = 0.5 * (room.min + room.max);
    dvec3 e = 0.5 * (room.max - room.min);
    dvec3 X(e.x, 0, 0), Y(0, e.y, 0), Z(0, 0, e.z);
    // cross(halfU, halfV) points into the room.
    return {Rect{dvec3(room.min.x, c.y, c.z), Y, Z, false}, Rect{dvec3(room.max.x, c.y, c.z), Z, Y, false},
            Rect{dvec3(c.x, room.min.y, c.z), Z, X, false}, Rect{dvec3(c.x, room.max.y, c.z), X, Z, false},
            Rect{dvec3(c.x, c.y, room.min.z), X, Y, false}, Rect{dvec3(c.x, c.y, room.max.z), Y, X, false}};
}

double hitDistance(const Scene& scene, const Ray& ray) {
    double best = scene.farDistance;
    double s0 = 0.0;
    double s1 = 0.0;
    for (const Sphere& sp : scene.spheres)
        if (sphereInterval(ray.origin, ray.dir, sp, s0, s1) && s1 > 0.0) best = std::min(best, std::max(s0, 0.0));
    for (const Box& b : scene.boxes)
        if (boxInterval(ray.origin, ray.dir, b, s0, s1) && s1 > 0.0) best = std::min(best, std::max(s0, 0.0));
    for (const Rect& r : allRects(scene)) {
        if (!r.twoSided && glm::dot(ray.dir, rectNormal(r)) >= 0.0) continue;  // back face: culled
        std::optional<double> s = rectCrossing(ray.origin, ray.dir, r);
        if (s && *s > 0.0) best = std::min(best, *s);
    }
    return best;
}

bool visible(const Scene& scene, const dvec3& x) {
    constexpr double eps = 1e-12;
    if (scene.light.type == LightType::Directional) return !blocked(scene, x, -scene.light.direction, eps, kInf);
    return !blocked(scene, x, scene.light.position - x, eps, 1.0 - eps);
}

std::vector<double> shadowCandidates(const Scene& scene, const Ray& ray, double t0, double t1) {
    std::vector<double> c;
    const Light& L = scene.light;
    const dvec3& o = ray.origin;
    const dvec3& w = ray.dir;
    bool dir = L.type == LightType::Directional;
    // Plane through an edge PQ and the light (point: through Lpos; directional: containing its direction).
    auto edgePlane = [&](const dvec3& P, const dvec3& Q) {
        dvec3 nrm = dir ? glm::cross(Q - P, L.direction) : glm::cross(P - L.position, Q - L.position);
        double dn = glm::dot(w, nrm);
        if (dn != 0.0 && glm::dot(nrm, nrm) > 0.0) c.push_back(glm::dot(P - o, nrm) / dn);
    };
    for (const Sphere& s : scene.spheres) {
        if (dir) {  // shadow cylinder |(x - C) x l| = R
            dvec3 a = glm::cross(w, L.direction);
            dvec3 b = glm::cross(o - s.center, L.direction);
            quadraticRoots(glm::dot(a, a), glm::dot(a, b), glm::dot(b, b) - s.radius * s.radius, c);
        } else {  // shadow cone, apex at the light: (v.ax)^2 = cos^2 |v|^2, v = o - Lpos + t w
            dvec3 toC = s.center - L.position;
            double D = glm::length(toC);
            if (D <= s.radius) continue;  // light inside the sphere: no transitions outside it
            dvec3 ax = toC / D;
            double cos2 = 1.0 - (s.radius / D) * (s.radius / D);
            dvec3 p = o - L.position;
            double ws = glm::dot(w, ax);
            double ps = glm::dot(p, ax);
            quadraticRoots(ws * ws - cos2, ws * ps - cos2 * glm::dot(w, p), ps * ps - cos2 * glm::dot(p, p), c);
        }
    }
    for (const Box& b : scene.boxes) {
        for (int axis = 0; axis < 3; ++axis) {
            int u = (axis + 1) % 3;
            int v = (axis + 2) % 3;
            for (int i = 0; i < 4; ++i) {  // 4 edges parallel to `axis`
                dvec3 P = b.min;
                P[u] = (i & 1) ? b.max[u] : b.min[u];
                P[v] = (i & 2) ? b.max[v] : b.min[v];
                dvec3 Q = P;
                Q[axis] = b.max[axis];
                edgePlane(P, Q);
            }
        }
    }
    for (const Rect& r : allRects(scene)) {
        std::array<dvec3, 4> k = rectCorners(r);
        for (int i = 0; i < 4; ++i) edgePlane(k[i], k[(i + 1) % 4]);
        dvec3 n = rectNormal(r);
        double dn = glm::dot(w, n);
        if (dn != 0.0) c.push_back(glm::dot(r.center - o, n) / dn);
    }
    std::vector<double> out;
    for (double t : c)
        if (std::isfinite(t) && t > t0 && t < t1) out.push_back(t);
    std::sort(out.begin(), out.end());
    out.erase(std::unique(out.begin(), out.end()), out.end());
    return out;
}

std::vector<std::pair<double, double>> litIntervals(const Scene& scene, const Ray& ray, double t0, double t1) {
    std::vector<std::pair<double, double>> lit;
    if (!(t1 > t0)) return lit;
    auto V = [&](double t) { return visible(scene, ray.origin + t * ray.dir); };
    std::vector<double> pts = shadowCandidates(scene, ray, t0, t1);
    pts.insert(pts.begin(), t0);
    pts.push_back(t1);
    // Safety net: 16 samples per piece; a change between samples is bisected and becomes a breakpoint.
    std::vector<double> refined;
    constexpr int kSamples = 16;
    for (size_t i = 0; i + 1 < pts.size(); ++i) {
        refined.push_back(pts[i]);
        double a = pts[i];
        double b = pts[i + 1];
        double prevT = a + (b - a) * 0.5 / kSamples;
        bool prevV = V(prevT);
        for (int k = 1; k < kSamples; ++k) {
            double t = a + (b - a) * (k + 0.5) / kSamples;
            bool v = V(t);
            if (v != prevV) {
                double lo = prevT;
                double hi = t;
                while (hi - lo > 1e-13 * std::max(1.0, std::abs(hi))) {
                    double mid = 0.5 * (lo + hi);
                    if (V(mid) == prevV)
                        lo = mid;
                    else
                        hi = mid;
                }
                refined.push_back(0.5 * (lo + hi));
            }
            prevT = t;
            prevV = v;
        }
    }
    refined.push_back(t1);
    for (size_t i = 0; i + 1 < refined.size(); ++i) {
        double a = refined[i];
        double b = refined[i + 1];
        if (!(b > a) || !V(0.5 * (a + b))) continue;
        if (!lit.empty() && lit.back().second >= a)
            lit.back().second = b;
        else
            lit.emplace_back(a, b);
    }
    return lit;
}

std::optional<std::pair<double, double>> clipToCone(const Ray& ray, const dvec3& apex, const dvec3& axis, double cosA,
                                                    double t0, double t1) {
    if (!(t1 > t0)) return std::nullopt;
    // Around the line's closest point to the apex (t = tp + s), so the quadric's coefficients are O(|p|).
    const dvec3& w = ray.dir;
    double tp = glm::dot(apex - ray.origin, w);
    dvec3 p = glm::cross(w, glm::cross(ray.origin - apex, w));
    double ws = glm::dot(w, axis);
    double ps = glm::dot(p, axis);
    double c2 = cosA * cosA;
    std::vector<double> roots;
    quadraticRoots(ws * ws - c2, ws * ps - c2 * glm::dot(w, p), ps * ps - c2 * glm::dot(p, p), roots);
    p -= tp * w;  // back to o - apex for the midpoint tests below (v = p + t w)
    std::vector<double> pts = {t0};
    for (double r : roots)
        if (tp + r > t0 && tp + r < t1) pts.push_back(tp + r);
    pts.push_back(t1);
    std::sort(pts.begin(), pts.end());
    double lo = kInf;
    double hi = -kInf;
    for (size_t i = 0; i + 1 < pts.size(); ++i) {
        if (!(pts[i + 1] > pts[i])) continue;
        dvec3 v = p + 0.5 * (pts[i] + pts[i + 1]) * w;
        if (glm::dot(v, axis) >= cosA * glm::length(v)) {
            lo = std::min(lo, pts[i]);
            hi = std::max(hi, pts[i + 1]);
        }
    }
    if (!(hi > lo)) return std::nullopt;
    return std::make_pair(lo, hi);
}

double hgPhase(double cosTheta, double g) {
    return (1.0 - g * g) / (4.0 * kPi * std::pow(1.0 + g * g - 2.0 * g * cosTheta, 1.5));
}

dvec3 integrand(const Scene& scene, const Ray& ray, double t) {
    const Light& L = scene.light;
    const Medium& m = scene.medium;
    if (L.type == LightType::Directional) {
        double d = std::max(0.0, glm::dot(ray.origin + t * ray.dir - L.planePoint, L.direction));
        double phase = hgPhase(glm::dot(L.direction, -ray.dir), m.g);
        return m.sigmaS * L.color * L.intensity * phase * glm::exp(-m.sigmaT * (d + t));
    }
    SpotGeom g = spotGeom(scene, ray);
    // x - Lpos for 1/d^2, extinction and phase: the light at distance h = max(|q x w|, radius) from the line.
    dvec3 v = (t - g.tc) * ray.dir - g.h * g.n;
    double d = glm::length(v);
    dvec3 l = v / d;
    double A = 1.0;
    if (L.type == LightType::Spot &&
        L.cosOuter >= 0.0) {  // the cone uses the true light position (same model as scatter_math.glsl)
        dvec3 vTrue = (t - g.tc) * ray.dir - g.hTrue * g.n;
        double dTrue = glm::length(vTrue);
        double cd = dTrue > 0.0 ? glm::dot(L.direction, vTrue) / dTrue : 0.0;
        double scale = 1.0 / std::max(0.001, L.cosInner - L.cosOuter);
        double a = std::clamp(cd * scale - L.cosOuter * scale, 0.0, 1.0);
        A = a * a;
    }
    if (L.range > 0.0) {  // KHR_lights_punctual's recommended window, clamp(1 - (d / range)^4, 0, 1)^2
        const double x = d / L.range;
        const double a = std::clamp(1.0 - std::pow(x, 4.0), 0.0, 1.0);
        A *= a * a;
    }
    double phase = hgPhase(glm::dot(l, -ray.dir), m.g);
    return m.sigmaS * L.color * (L.intensity * phase * A / (d * d)) * glm::exp(-m.sigmaT * (d + t));
}

namespace {
// Splits [t0, t1] by the spot cone (outer clip, kink split) and integrates each smooth piece; a light
// with a range first clips [t0, t1] to the sphere d = range, where its window reaches 0.
dvec3 integrateLit(const Scene& scene, const Ray& ray, double t0, double t1, const Options& opt) {
    const Light& L = scene.light;
    if (L.type != LightType::Directional && L.range > 0.0) {
        const SpotGeom g = spotGeom(scene, ray);
        if (!(g.h < L.range)) return dvec3(0.0);
        const double half = std::sqrt(L.range * L.range - g.h * g.h);
        t0 = std::max(t0, g.tc - half);
        t1 = std::min(t1, g.tc + half);
        if (!(t1 > t0)) return dvec3(0.0);
    }
    if (L.type != LightType::Spot || L.cosOuter < 0.0) return integratePiece(scene, ray, t0, t1, opt);
    std::optional<std::pair<double, double>> outer = clipToCone(ray, L.position, L.direction, L.cosOuter, t0, t1);
    if (!outer) return dvec3(0.0);
    double a = outer->first;
    double b = outer->second;
    double cosKink = L.cosOuter + std::max(0.001, L.cosInner - L.cosOuter);
    std::vector<double> pts = {a, b};
    if (cosKink < 1.0) {
        if (auto inner = clipToCone(ray, L.position, L.direction, cosKink, a, b)) {
            pts.push_back(inner->first);
            pts.push_back(inner->second);
        }
    }
    std::sort(pts.begin(), pts.end());
    dvec3 sum(0.0);
    for (size_t i = 0; i + 1 < pts.size(); ++i) sum += integratePiece(scene, ray, pts[i], pts[i + 1], opt);
    return sum;
}
}  // namespace

dvec3 scatterUnshadowed(const Scene& scene, const Ray& ray, double t0, double t1, const Options& options) {
    return integrateLit(scene, ray, t0, t1, options);
}

dvec3 scatter(const Scene& scene, const Ray& ray, double t0, double t1, const Options& options) {
    dvec3 sum(0.0);
    for (const auto& [a, b] : litIntervals(scene, ray, t0, t1)) sum += integrateLit(scene, ray, a, b, options);
    return sum;
}

dvec3 scatter(const Scene& scene, const Ray& ray, const Options& options) {
    return scatter(scene, ray, 0.0, hitDistance(scene, ray), options);
}

Camera Camera::lookAt(const dvec3& eye, const dvec3& target, const dvec3& worldUp, double verticalFov) {
    Camera c;
    c.position = eye;
    c.back = glm::normalize(eye - target);
    c.right = glm::normalize(glm::cross(worldUp, c.back));
    c.up = glm::cross(c.back, c.right);
    c.verticalFov = verticalFov;
    return c;
}

Ray Camera::pixelRay(int px, int py, int width, int height) const {
    double tanHalf = std::tan(0.5 * verticalFov);
    double aspect = static_cast<double>(width) / static_cast<double>(height);
    double nx = (px + 0.5) / width * 2.0 - 1.0;
    double ny = 1.0 - (py + 0.5) / height * 2.0;
    Ray r;
    r.origin = position;
    r.dir = glm::normalize(nx * tanHalf * aspect * right + ny * tanHalf * up - back);
    return r;
}

std::vector<dvec3> renderReference(const Camera& camera, int width, int height, const Scene& scene,
                                   const Options& options) {
    std::vector<dvec3> image(static_cast<size_t>(width) * static_cast<size_t>(height), dvec3(0.0));
    for (int py = 0; py < height; ++py)
        for (int px = 0; px < width; ++px)
            image[static_cast<size_t>(py) * width + px] =
                scatter(scene, camera.pixelRay(px, py, width, height), options);
    return image;
}

}  // namespace tavs::ref
