// Double-precision CPU reference for the `scatter` AOV (single scattering of one light in a homogeneous
// medium), with ANALYTIC geometry and visibility. The truth the float/GLSL maths and the renderer are
// tested against (DESIGN.md: "a double-precision CPU integrator is the truth our tests compare to").
//
//   L_scatter(ray) = int_0^t_hit sigma_s p(cos theta) I color A(x) V(x) exp(-sigma_t (d(x) + t)) / d(x)^2 dt
//
// with the same conventions as shaders/common/scatter_math.glsl:
//   * cos theta = dot((x - Lpos) / d, -w): forward scattering (g > 0) brightens a view towards the light;
//   * A = KHR_lights_punctual falloff a^2, a = clamp((cd - cosOuter) / max(0.001, cosInner - cosOuter), 0, 1),
//     cd = dot(spotDir, (x - Lpos) / d); a point light (LightType::Point, or a spot with cosOuter < 0) has
//     A = 1 and no cone clip;
//   * the light is never closer than Light::radius to a view ray's line (h = max(|q x w|, radius)) for
//     1/d^2, extinction and the phase angle; the cone factor A uses the true light position;
//   * directional lights: no 1/d^2, A = 1, d(x) = max(0, dot(x - planePoint, direction)).
//
// Method. The ray is split at every point where V can change (found analytically: the shadow cone of a
// sphere (apex at the light, half-angle asin(R / |C - L|)) or cylinder (directional), the planes through
// the light and each box / rectangle edge, each rectangle's own plane; plus a safety net of 16 visibility
// samples per piece with bisection to 1e-13 relative), clipped to the spot cone, split at the cone's kink,
// and integrated in t with globally adaptive Gauss-Kronrod 7/15 (QUADPACK QAG strategy) to a relative
// error estimate of Options::relTol per channel. The initial partition is graded geometrically around the
// closest approach (t_c +- h 2^k, so the 1/d^2 peak and the HG peaks are never missed) and from each
// piece start in optical units (2^k / sigma_t, so a dense medium's boundary layer is never missed).
// The integrand is evaluated from the definition via x - Lpos = (t - t_c) w - h n (exact decomposition,
// well conditioned when the light is close to the ray), not via the substitution the float code uses.
#pragma once

#include <glm/glm.hpp>

#include <optional>
#include <utility>
#include <vector>

namespace tavs::ref {

using dvec3 = glm::dvec3;

struct Medium {
    dvec3 sigmaS{0.0};  // scattering per unit length, RGB
    dvec3 sigmaT{0.0};  // extinction per unit length, RGB
    double g = 0.0;     // HG asymmetry
};

enum class LightType { Spot, Directional, Point };

struct Light {
    LightType type = LightType::Spot;
    dvec3 position{0.0};              // spot / point (point: V is the segment x -> position, as for spot)
    dvec3 direction{0.0, -1.0, 0.0};  // unit: spot axis, or the directional light's travel direction
    double cosInner = 1.0;            // spot: cos(inner angle)
    double cosOuter = -1.0;           // spot: cos(outer angle) in [0, 1); < 0: point light (no cone)
    double intensity = 1.0;
    dvec3 color{1.0};
    double radius =
        0.0;  // spot: the light's physical radius (the 1/d^2 clamp); > 0 if a ray may pass through the light
    dvec3 planePoint{0.0};  // directional: a point of the bounding plane where the light enters
    // spot / point: KHR_lights_punctual range, 0 = infinite; 1/d^2 is multiplied by
    // clamp(1 - (d / range)^4, 0, 1)^2 (d with the radius clamp, as 1/d^2)
    double range = 0.0;
};

struct Sphere {  // solid
    dvec3 center{0.0};
    double radius = 1.0;
};

struct Box {  // solid, axis-aligned
    dvec3 min{0.0};
    dvec3 max{1.0};
};

// Rectangle: centre + u + v, |s|, |t| <= 1 for points centre + s halfU + t halfV (halfU, halfV
// perpendicular). Normal n = normalize(cross(halfU, halfV)). One-sided (twoSided = false) behaves like a
// back-face-culled triangle pair in both the camera and the shadow-map pass: view rays hit it only from
// the front (dot(w, n) < 0), and it shadows only if the light reaches its front (light on the n side;
// directional: dot(direction, n) < 0).
struct Rect {
    dvec3 center{0.0};
    dvec3 halfU{1.0, 0.0, 0.0};
    dvec3 halfV{0.0, 1.0, 0.0};
    bool twoSided = true;
};

struct Scene {
    Light light;
    Medium medium;
    std::vector<Sphere> spheres;
    std::vector<Box> boxes;
    std::vector<Rect> rects;
    // A room: six one-sided walls facing inwards (the light is inside). View rays from inside end at the
    // walls; from outside they pass the outer (back) faces. Walls shadow like one-sided rectangles, so with
    // the light inside, exactly the points outside the room are in shadow.
    std::optional<Box> room;
    double farDistance = 1.0e6;  // t_hit of a ray that hits nothing
};

struct Ray {
    dvec3 origin{0.0};
    dvec3 dir{0.0, 0.0, -1.0};  // unit
};

struct Options {
    double relTol = 1e-9;      // per channel, on the GK error estimate (itself pessimistic)
    int maxIntervals = 20000;  // safety cap of the adaptive subdivision (per smooth piece)
};

// The six inward-facing walls of a room, as one-sided rectangles.
std::vector<Rect> roomWalls(const Box& room);

// Nearest hit of the view ray (t > 0) with spheres, boxes, rects and room walls; farDistance if none.
double hitDistance(const Scene& scene, const Ray& ray);

// V(x): 1 if the light reaches x (segment x -> light, or ray towards -direction), else 0. The spot cone
// is not part of V (it is A).
bool visible(const Scene& scene, const dvec3& x);

// Every t in (t0, t1) where V may change along the ray (analytic candidates), sorted, unique.
std::vector<double> shadowCandidates(const Scene& scene, const Ray& ray, double t0, double t1);

// Maximal sub-intervals of [t0, t1] where V = 1 (candidates + a 16-sample safety net with bisection).
std::vector<std::pair<double, double>> litIntervals(const Scene& scene, const Ray& ray, double t0, double t1);

// Spot: the part of [t0, t1] inside the cone {x : dot(x - apex, axis) >= cosA |x - apex|}, cosA >= 0.
std::optional<std::pair<double, double>> clipToCone(const Ray& ray, const dvec3& apex, const dvec3& axis, double cosA,
                                                    double t0, double t1);

// The integrand at t without V (radiance per unit length), from the definition.
dvec3 integrand(const Scene& scene, const Ray& ray, double t);

// HG phase function, double, the textbook formula.
double hgPhase(double cosTheta, double g);

// int_t0^t1 of the integrand with V = 1 (the occluders are ignored; the spot cone is not).
dvec3 scatterUnshadowed(const Scene& scene, const Ray& ray, double t0, double t1, const Options& options = {});

// int_t0^t1 of the integrand with V from the analytic occluders.
dvec3 scatter(const Scene& scene, const Ray& ray, double t0, double t1, const Options& options = {});

// The scatter AOV of a view ray: scatter(scene, ray, 0, hitDistance(scene, ray)).
dvec3 scatter(const Scene& scene, const Ray& ray, const Options& options = {});

// Pinhole camera. CONVENTION: the camera looks down its local -Z, +Y is up, +X right; `right`, `up`, `back`
// are its local +X, +Y, +Z in world space (orthonormal, right-handed). verticalFov is the full vertical
// field of view in radians, aspect = width / height. Pixel (px, py), row py = 0 at the TOP, is sampled at
// its centre: ndc = ((px + 0.5) / width * 2 - 1, 1 - (py + 0.5) / height * 2), and the ray is
// normalize(ndc.x tan(fov/2) aspect right + ndc.y tan(fov/2) up - back) from `position`.
// (The same ray as frame.glsl's cameraRay() through a Vulkan projection, whose clip-space y points down.)
struct Camera {
    dvec3 position{0.0};
    dvec3 right{1.0, 0.0, 0.0};
    dvec3 up{0.0, 1.0, 0.0};
    dvec3 back{0.0, 0.0, 1.0};
    double verticalFov = 1.0;

    static Camera lookAt(const dvec3& eye, const dvec3& target, const dvec3& worldUp, double verticalFov);
    Ray pixelRay(int px, int py, int width, int height) const;
};

// The scatter AOV of a whole image, row-major, row 0 at the top: image[py * width + px].
std::vector<dvec3> renderReference(const Camera& camera, int width, int height, const Scene& scene,
                                   const Options& options = {});

}  // namespace tavs::ref
