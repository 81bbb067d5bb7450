// Shared by the scatter-accuracy, skip and stress tests: analytic scenes built twice (engine meshes via
// support/scene_builder.h and the double reference's analytic shapes), a render helper that returns the
// scatter / beauty / surface AOVs with the pass plan and the timing report, the engine->reference
// conversion of the light (taken from the renderer's own LightState, so the reference sees exactly the
// clamp radius and bounding plane the GPU used), and error norms with a shadow-edge mask.
#pragma once
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "io/image_io.h"
#include "support/gpu_test.h"
#include "support/image_diff.h"
#include "support/reference_integrator.h"
#include "support/scene_builder.h"
#include "temporal/temporal_scenes.h"

namespace tavs::test::scatter {

using glm::dvec3;

// One scene in both representations.
struct TestScene {
    std::string name;
    scene::Scene engine;
    ref::Scene ref;  // geometry and medium; the light is filled in from the renderer's LightState
};

// The reference's solids get the engine meshes too.
inline void addBox(TestScene& s, glm::vec3 lo, glm::vec3 hi, glm::vec3 color = {0.5f, 0.6f, 0.7f}) {
    addMesh(s.engine, boxMesh("box", lo, hi, color));
    s.ref.boxes.push_back({dvec3(lo), dvec3(hi)});
}
inline void addRoom(TestScene& s, glm::vec3 lo, glm::vec3 hi) {
    addMesh(s.engine, roomMesh(lo, hi));
    s.ref.room = ref::Box{dvec3(lo), dvec3(hi)};
}
// Horizontal rectangle (open mesh), twoSided in the reference (nothing is culled in the engine).
inline void addFloor(TestScene& s, float x0, float x1, float z0, float z1, float y) {
    addMesh(s.engine, floorMesh("floor", x0, x1, z0, z1, y, {0.7f, 0.6f, 0.5f}));
    ref::Rect r;
    r.center = dvec3(0.5 * (x0 + x1), y, 0.5 * (z0 + z1));
    r.halfU = dvec3(0.5 * (x1 - x0), 0, 0);
    r.halfV = dvec3(0, 0, 0.5 * (z1 - z0));
    r.twoSided = true;
    s.ref.rects.push_back(r);
}
// Finely tessellated UV sphere: the mesh is inscribed in the analytic sphere; the reference gets the
// radius of the sphere of equal volume-ish fit (mid-way between the inscribed and circumscribed radii
// of a facet), which leaves a silhouette mismatch of ~R (1 - cos(pi / segments)) / 2.
inline void addSphere(TestScene& s, glm::vec3 c, float radius, int rings, int segments) {
    scene::Mesh m = sphereMesh("ball", radius, rings, segments);
    for (auto& p : m.positions) p += c;
    m.boundsMin += c;
    m.boundsMax += c;
    addMesh(s.engine, std::move(m));
    const double shrink = 0.5 * (1.0 + std::cos(3.14159265358979 / double(segments)));
    s.ref.spheres.push_back({dvec3(c), double(radius) * shrink});
}

inline void setCamera(TestScene& s, glm::vec3 eye, glm::vec3 target, float yfov, float zfar = 60.0f) {
    s.engine.camera.cameraToWorld = lookAtCameraToWorld(eye, target);
    s.engine.camera.yfov = yfov;
    s.engine.camera.znear = 0.02f;
    s.engine.camera.zfar = zfar;
}

inline void setMedium(TestScene& s, glm::vec3 sigmaA, glm::vec3 sigmaS, float g) {
    s.engine.medium.sigmaA = sigmaA;
    s.engine.medium.sigmaS = sigmaS;
    s.engine.medium.g = g;
}

// Light `index` of the scene (added when the scene has fewer).
inline scene::Light& lightSlot(TestScene& s, size_t index) {
    if (s.engine.lights.size() <= index) s.engine.lights.resize(index + 1);
    return s.engine.lights[index];
}

inline void setSpot(TestScene& s, glm::vec3 pos, glm::vec3 dir, float inner, float outer, float intensity,
                    size_t index = 0) {
    auto& l = lightSlot(s, index);
    l.type = scene::LightType::Spot;
    l.position = pos;
    l.direction = glm::normalize(dir);
    l.innerConeAngle = inner;
    l.outerConeAngle = outer;
    l.intensity = intensity;
    l.color = {1.0f, 0.9f, 0.8f};
}

inline void setPoint(TestScene& s, glm::vec3 pos, float intensity, size_t index = 0) {
    auto& l = lightSlot(s, index);
    l.type = scene::LightType::Point;
    l.position = pos;
    l.intensity = intensity;
    l.color = {1.0f, 0.9f, 0.8f};
}

inline void setDirectional(TestScene& s, glm::vec3 dir, float intensity, size_t index = 0) {
    auto& l = lightSlot(s, index);
    l.type = scene::LightType::Directional;
    l.direction = glm::normalize(dir);
    l.intensity = intensity;
    l.color = {1.0f, 0.9f, 0.8f};
}

// The reference scene for what the renderer drew: the light and medium exactly as the GPU saw them.
inline ref::Scene refScene(const TestScene& s, const frame::LightState& light, const frame::CameraState& cam) {
    ref::Scene r = s.ref;
    const auto& m = s.engine.medium;
    r.medium.sigmaS = dvec3(m.sigmaS);
    r.medium.sigmaT = dvec3(m.sigmaT());
    r.medium.g = std::clamp(double(m.g), -0.999, 0.999);
    r.light.type = light.type == scene::LightType::Spot    ? ref::LightType::Spot
                   : light.type == scene::LightType::Point ? ref::LightType::Point
                                                           : ref::LightType::Directional;
    r.light.position = dvec3(light.position);
    r.light.direction = glm::normalize(dvec3(light.direction));
    r.light.cosInner = light.cosInner;
    r.light.cosOuter = light.cosOuter;
    r.light.intensity = 1.0;
    r.light.color = light.present ? dvec3(light.radiance) : dvec3(0.0);
    r.light.radius = light.radius;
    r.light.range = light.range;
    r.light.planePoint = dvec3(light.planePoint);
    r.farDistance = cam.zfar;  // a ray that hits nothing runs to the camera's far distance (surface pass)
    return r;
}

inline ref::Camera refCamera(const scene::Camera& c) {
    ref::Camera rc;
    rc.right = glm::normalize(dvec3(glm::vec3(c.cameraToWorld[0])));
    rc.up = glm::normalize(dvec3(glm::vec3(c.cameraToWorld[1])));
    rc.back = glm::normalize(dvec3(glm::vec3(c.cameraToWorld[2])));
    rc.position = dvec3(glm::vec3(c.cameraToWorld[3]));
    rc.verticalFov = c.yfov;
    return rc;
}

struct Frame {
    std::vector<float> scatter, beauty, surface;  // RGBA, row 0 at the top
    uint32_t width = 0, height = 0;
    std::vector<std::string> plan;          // passes that ran (Renderer::lastPlan)
    std::vector<std::string> timed;         // passes in the timing report of the last frame
    std::vector<double> scatterMs;          // per frame (from frame 1 on): GPU time of the scatter pass(es)
    frame::LightState light;                // the first light
    std::vector<frame::LightState> lights;  // every light
    frame::CameraState camera;
    bool scatterActive = false;
};

inline bool contains(const std::vector<std::string>& v, const std::string& name) {
    return std::find(v.begin(), v.end(), name) != v.end();
}

// Renders `frames` frames of a static scene and returns the last one's AOVs, plan and timings.
inline Frame render(const scene::Scene& sc, render::RendererSettings settings, int frames = 1) {
    TestRenderer run(sc, settings);
    render::Renderer& renderer = run.renderer();
    Frame f;
    f.width = settings.width;
    f.height = settings.height;
    for (int k = 0; k < frames; ++k) {
        render::FrameRequest req;
        if (k == frames - 1) req.readback = {render::Aov::Scatter, render::Aov::Beauty, render::Aov::Surface};
        run.frame(uint64_t(k), req);
        if (auto t = renderer.lastTimings()) {
            if (t->frame == uint64_t(k)) {
                f.timed.clear();
                double ms = 0.0;
                for (const auto& p : t->passes) {
                    f.timed.push_back(p.name);
                    if (p.name.rfind("scatter", 0) == 0 || p.name == "shadow_volumes") ms += p.ms();
                }
                if (k > 0) f.scatterMs.push_back(ms);
            }
        }
    }
    const uint64_t last = uint64_t(frames - 1);
    f.scatter = renderer.readAov(render::Aov::Scatter, last);
    f.beauty = renderer.readAov(render::Aov::Beauty, last);
    f.surface = renderer.readAov(render::Aov::Surface, last);
    for (const auto& p : renderer.lastPlan().passes) f.plan.push_back(p.name);
    f.light = renderer.light();
    f.lights = renderer.lights();
    f.camera = renderer.camera();
    f.scatterActive = renderer.scatterActive();
    return f;
}

inline render::RendererSettings settingsFor(uint32_t size, frame::ScatterMethod method, uint32_t steps,
                                            uint32_t shadowSize = 1024) {
    render::RendererSettings s;
    s.width = s.height = size;
    s.method = method;
    s.steps = steps;
    s.shadow.size = shadowSize;
    return s;
}

inline const char* methodName(frame::ScatterMethod m) {
    return m == frame::ScatterMethod::Full ? "Full" : m == frame::ScatterMethod::Hybrid ? "Hybrid" : "Temporal";
}

// Reference image (luminance-free: per channel, RGB) for the renderer's frame.
inline std::vector<dvec3> reference(const TestScene& s, const Frame& f, double relTol = 1e-6) {
    ref::Options o;
    o.relTol = relTol;
    return ref::renderReference(refCamera(s.engine.camera), int(f.width), int(f.height), refScene(s, f.light, f.camera),
                                o);
}

// The same reference with every occluder grown (+delta) or shrunk (-delta): pixels where the two differ
// are the ones whose rays pass near a shadow boundary, where the shadow map's texel quantisation
// decides (the "edge band"). The room is not perturbed (it only shadows the outside).
inline ref::Scene perturbed(ref::Scene r, double delta) {
    for (auto& b : r.boxes) {
        b.min -= dvec3(delta);
        b.max += dvec3(delta);
    }
    for (auto& sp : r.spheres) sp.radius = std::max(sp.radius + delta, 1e-9);
    for (auto& rc : r.rects) {
        double lu = glm::length(rc.halfU), lv = glm::length(rc.halfV);
        rc.halfU *= std::max(lu + delta, 1e-9) / lu;
        rc.halfV *= std::max(lv + delta, 1e-9) / lv;
    }
    return r;
}

// Edge mask: true where the grown / shrunk references differ by more than `rel` of max(ref, floor).
// Shading rays (visibility along the view ray) use the same perturbed occluders, so a pixel whose
// visible surface changes between the two is also an edge pixel.
// floorFraction: differences are relative to max(value, floorFraction x the base image's mean).
inline std::vector<bool> edgeMask(const TestScene& s, const Frame& f, const std::vector<dvec3>& baseImage, double delta,
                                  double rel, double floorFraction) {
    double mean = 0.0;
    for (const auto& v : baseImage) mean += (v.x + v.y + v.z) / (3.0 * double(baseImage.size()));
    const double floor = floorFraction * mean;
    ref::Options o;
    o.relTol = 1e-5;
    const ref::Scene base = refScene(s, f.light, f.camera);
    const ref::Camera cam = refCamera(s.engine.camera);
    auto grown = ref::renderReference(cam, int(f.width), int(f.height), perturbed(base, delta), o);
    auto shrunk = ref::renderReference(cam, int(f.width), int(f.height), perturbed(base, -delta), o);
    std::vector<bool> edge(grown.size(), false);
    for (size_t i = 0; i < grown.size(); ++i) {
        for (int c = 0; c < 3; ++c) {
            double a = grown[i][c], b = shrunk[i][c];
            if (std::abs(a - b) > rel * std::max(std::max(a, b), floor)) edge[i] = true;
        }
    }
    // Dilate by one pixel: the GPU's shadow-map taps reach a little further than delta on grazing rays.
    std::vector<bool> out = edge;
    const int w = int(f.width), h = int(f.height);
    for (int y = 0; y < h; ++y)
        for (int x = 0; x < w; ++x)
            if (edge[size_t(y * w + x)])
                for (int dy = -1; dy <= 1; ++dy)
                    for (int dx = -1; dx <= 1; ++dx) {
                        int xx = x + dx, yy = y + dy;
                        if (xx >= 0 && yy >= 0 && xx < w && yy < h) out[size_t(yy * w + xx)] = true;
                    }
    return out;
}

struct ErrorStats {
    double relRmse = 0.0;     // sqrt(sum (a - r)^2 / sum r^2) over all pixels and channels
    double maxRelAway = 0.0;  // max |a - r| / max(r, floorFraction * mean) over pixels not in the edge mask
    double edgeRms = 0.0;     // RMS of (a - r) / peak over the edge-band pixels
    double edgeMax = 0.0;     // max |a - r| / peak over the edge band
    size_t edgePixels = 0, worstPixel = 0;
    double peak = 0.0, mean = 0.0;
};

inline ErrorStats compare(const std::vector<float>& img, const std::vector<dvec3>& r, const std::vector<bool>* edge,
                          double floorFraction) {
    ErrorStats e;
    for (const auto& v : r) {
        e.peak = std::max({e.peak, v.x, v.y, v.z});
        e.mean += (v.x + v.y + v.z) / (3.0 * double(r.size()));
    }
    const double floor = floorFraction * e.mean;  // relative errors below floorFraction x the image mean are absolute
    double num = 0.0, den = 0.0, edgeSq = 0.0;
    size_t edgeCount = 0;
    for (size_t i = 0; i < r.size(); ++i) {
        const bool isEdge = edge && (*edge)[i];
        if (isEdge) ++edgeCount;
        for (int c = 0; c < 3; ++c) {
            const double a = img[4 * i + size_t(c)], b = r[i][c];
            num += (a - b) * (a - b);
            den += b * b;
            if (isEdge) {
                edgeSq += (a - b) * (a - b);
                e.edgeMax = std::max(e.edgeMax, std::abs(a - b) / e.peak);
            } else {
                const double rel = std::abs(a - b) / std::max(b, floor);
                if (rel > e.maxRelAway) {
                    e.maxRelAway = rel;
                    e.worstPixel = i;
                }
            }
        }
    }
    e.relRmse = den > 0.0 ? std::sqrt(num / den) : std::sqrt(num);
    e.edgePixels = edgeCount;
    e.edgeRms = edgeCount ? std::sqrt(edgeSq / (3.0 * double(edgeCount))) / e.peak : 0.0;
    return e;
}

// Pixels outside the edge mask with a channel off the reference by more than rel x max(reference, floor).
inline size_t countAwayFromEdges(const std::vector<float>& img, const std::vector<dvec3>& r,
                                 const std::vector<bool>& edge, double rel, double floor) {
    size_t n = 0;
    for (size_t i = 0; i < r.size(); ++i) {
        if (edge[i]) continue;
        for (int c = 0; c < 3; ++c)
            if (std::abs(double(img[4 * i + size_t(c)]) - r[i][c]) > rel * std::max(r[i][c], floor)) {
                ++n;
                break;
            }
    }
    return n;
}

// Image vs image (float), same norms, no mask.
inline double relRmse(const std::vector<float>& a, const std::vector<float>& b) {
    double num = 0.0, den = 0.0;
    for (size_t i = 0; i < a.size(); ++i) {
        if (i % 4 == 3) continue;
        num += (double(a[i]) - b[i]) * (double(a[i]) - b[i]);
        den += double(b[i]) * b[i];
    }
    return den > 0.0 ? std::sqrt(num / den) : std::sqrt(num);
}

// On failure: writes actual, reference and |difference| as EXR under $TAVS_BINARY_DIR/test_output/.
inline void writeFailureImages(const std::string& name, const std::vector<float>& img, const std::vector<dvec3>& r,
                               uint32_t w, uint32_t h) {
    const char* bin = std::getenv("TAVS_BINARY_DIR");
    const std::string dir = std::string(bin ? bin : ".") + "/test_output";
    std::filesystem::create_directories(dir);
    io::ImageRgba a{w, h, img}, b{w, h, img}, d{w, h, img};
    for (size_t i = 0; i < r.size(); ++i)
        for (int c = 0; c < 3; ++c) {
            b.pixels[4 * i + size_t(c)] = float(r[i][c]);
            d.pixels[4 * i + size_t(c)] = float(std::abs(double(img[4 * i + size_t(c)]) - r[i][c]));
        }
    io::writeExr(dir + "/" + name + "_actual.exr", a);
    io::writeExr(dir + "/" + name + "_reference.exr", b);
    io::writeExr(dir + "/" + name + "_diff.exr", d);
    std::printf("wrote %s/%s_{actual,reference,diff}.exr\n", dir.c_str(), name.c_str());
}

// Farthest occluder point from the light (spot, point): the widest texel an occluder's edge projects to.
inline double occluderReach(const TestScene& s, const frame::LightState& l) {
    double far = 0.0;
    const dvec3 lp(l.position);
    for (const auto& b : s.ref.boxes)
        far = std::max(far, glm::length(0.5 * (b.min + b.max) - lp) + 0.5 * glm::length(b.max - b.min));
    for (const auto& sp : s.ref.spheres) far = std::max(far, glm::length(sp.center - lp) + sp.radius);
    for (const auto& r : s.ref.rects) far = std::max(far, glm::length(r.center - lp) + glm::length(r.halfU + r.halfV));
    return far;
}

// World-space width of one shadow-map texel at distance `dist` from the light (spot, point: a cube face)
// or anywhere (directional), from the renderer's light state.
inline double texelWidth(const frame::LightState& l, uint32_t shadowSize, double dist) {
    if (l.type != scene::LightType::Directional) return 2.0 * std::tan(0.5 * l.fov) / double(shadowSize) * dist;
    return 2.0 * l.orthoHalfWidth / double(shadowSize);
}

}  // namespace tavs::test::scatter
