// Double-precision CPU reference for the `surface` and `depth` AOVs of scenes made of axis-aligned boxes
// (a floor or a wall is a box of zero thickness), written from the definition in shaders/surface.frag,
// not from its code:
//
//   surface = (albedo / pi * I * color * A * max(0, n.l) / d^2 * exp(-sigma_t * d_light) * V
//              + albedo * ambient) * exp(-sigma_t * t_hit)
//   depth   = t_hit = |p - camera|, camera far where the ray hits nothing (surface = 0 there)
//
// A: KHR_lights_punctual smooth spot falloff, squared; V: analytic (the segment p -> light against
// every box; directional: the ray from p towards -direction); n: the face normal facing the camera
// (the shader shades two-sided). Directional lights have no 1/d^2 and d_light is measured from the
// plane where the light enters the scene's bounding sphere (render/frame_setup.cpp, lightState()).
#pragma once
#include <algorithm>
#include <cmath>
#include <limits>
#include <optional>
#include <vector>

#include <glm/glm.hpp>

#include "scene/scene.h"

namespace tavs::test::analytic {

using glm::dvec3;

struct Box {
    dvec3 lo, hi;
    dvec3 albedo;
};

struct Hit {
    double t = 0.0;
    dvec3 p{0.0}, n{0.0};  // n: unit, facing the ray origin
    int face = -1;         // box * 6 + axis * 2 + (n positive ? 1 : 0)
    int box = -1;
};

// Slab test of origin + s * dir against box b; the overlap of the ray's line with b is [sNear, sFar].
inline bool slab(const Box& b, const dvec3& origin, const dvec3& dir, double& sNear, double& sFar, int& nearAxis) {
    sNear = -std::numeric_limits<double>::infinity();
    sFar = std::numeric_limits<double>::infinity();
    nearAxis = -1;
    for (int a = 0; a < 3; ++a) {
        if (dir[a] == 0.0) {
            if (origin[a] < b.lo[a] || origin[a] > b.hi[a]) return false;
            continue;
        }
        double s0 = (b.lo[a] - origin[a]) / dir[a], s1 = (b.hi[a] - origin[a]) / dir[a];
        if (s0 > s1) std::swap(s0, s1);
        if (s0 > sNear) {
            sNear = s0;
            nearAxis = a;
        }
        sFar = std::min(sFar, s1);
    }
    return sNear <= sFar;
}

struct Scene {
    std::vector<Box> boxes;
    scene::LightType lightType = scene::LightType::Spot;
    dvec3 lightPos{0.0}, lightDir{0.0, -1.0, 0.0}, radiance{1.0};
    double cosInner = 1.0, cosOuter = 0.7;
    double range = 0.0;                  // spot, point: KHR_lights_punctual range (0 = infinite)
    dvec3 planePoint{0.0};               // directional
    dvec3 boundsLo{0.0}, boundsHi{0.0};  // the scene's world AABB (the directional shadow map covers its sphere)
    dvec3 sigmaT{0.0}, ambient{0.0};
    double cameraFar = 100.0;

    // Built from the tavs scene (meshes must be the axis-aligned boxes of `boxes`, identity nodes).
    static Scene from(const scene::Scene& s, std::vector<Box> boxes, glm::vec3 ambient) {
        Scene r;
        r.boxes = std::move(boxes);
        r.lightType = s.lights[0].type;
        r.lightPos = dvec3(s.lights[0].position);
        r.lightDir = glm::normalize(dvec3(s.lights[0].direction));
        r.radiance = dvec3(s.lights[0].color) * double(s.lights[0].intensity);
        r.cosInner = std::cos(double(s.lights[0].innerConeAngle));
        r.cosOuter = std::cos(double(s.lights[0].outerConeAngle));
        r.range = double(s.lights[0].range);
        // Where a directional light enters the bounding sphere of the (static) scene's world AABB.
        const dvec3 lo(s.boundsMin), hi(s.boundsMax);
        const double radius = std::max(0.5 * glm::length(hi - lo), 1e-6);
        r.planePoint = 0.5 * (lo + hi) - r.lightDir * radius;
        r.boundsLo = lo;
        r.boundsHi = hi;
        r.sigmaT = dvec3(s.medium.sigmaT());
        r.ambient = dvec3(ambient);
        r.cameraFar = double(s.camera.zfar);
        return r;
    }

    std::optional<Hit> trace(const dvec3& origin, const dvec3& dir) const {
        std::optional<Hit> best;
        for (int i = 0; i < int(boxes.size()); ++i) {
            double s0, s1;
            int axis;
            if (!slab(boxes[size_t(i)], origin, dir, s0, s1, axis) || axis < 0 || s0 <= 0.0) continue;
            if (best && s0 >= best->t) continue;
            Hit h;
            h.t = s0;
            h.p = origin + s0 * dir;
            h.n = dvec3(0.0);
            h.n[axis] = dir[axis] > 0.0 ? -1.0 : 1.0;  // the entered face's outward normal faces the origin
            h.face = i * 6 + axis * 2 + (h.n[axis] > 0.0 ? 1 : 0);
            h.box = i;
            best = h;
        }
        return best;
    }

    // 1 if the light reaches p (p on a box face; the box it lies on does not occlude it from outside).
    bool visible(const dvec3& p) const {
        dvec3 dir;
        double sMax;
        if (lightType == scene::LightType::Directional) {
            dir = -lightDir;
            sMax = 1e9;
        } else {
            dir = lightPos - p;
            sMax = 1.0;
        }
        const double eps = 1e-9;
        for (const Box& b : boxes) {
            double s0, s1;
            int axis;
            if (!slab(b, p, dir, s0, s1, axis)) continue;
            if (s1 > eps && s0 < sMax - eps && s1 - std::max(s0, 0.0) > eps) return false;
        }
        return true;
    }

    // False if the shadow map's filter footprint around p (a disc of `radiusTexels` shadow-map texels,
    // shadowMapSize texels across the light's frustum; the spot frustum's fov is spotFov) may see
    // another visibility or leave p's face: 16 points on the disc's rim, perpendicular to the light,
    // moved along the light's rays back onto p's face plane, must keep p's face and visibility.
    bool shadowFootprintUniform(const Hit& h, double radiusTexels, double shadowMapSize, double spotFov) const {
        const Box& b = boxes[size_t(h.box)];
        const int axis = (h.face % 6) / 2;
        const dvec3 along = lightType == scene::LightType::Directional ? lightDir : glm::normalize(h.p - lightPos);
        const dvec3 helper = std::abs(along.y) < 0.9 ? dvec3(0, 1, 0) : dvec3(1, 0, 0);
        const dvec3 u = glm::normalize(glm::cross(along, helper)), v = glm::cross(along, u);
        double texel;
        if (lightType == scene::LightType::Directional) {
            const double radius = std::max(0.5 * glm::length(boundsHi - boundsLo), 1e-6);
            texel = 2.0 * radius / shadowMapSize;
        } else if (lightType == scene::LightType::Point) {
            // A cube face's texel subtends at most 2 / size radians (at the face's centre).
            texel = 2.0 * glm::length(h.p - lightPos) / shadowMapSize;
        } else {
            texel = 2.0 * glm::dot(h.p - lightPos, lightDir) * std::tan(0.5 * spotFov) / shadowMapSize;
        }
        const double w = radiusTexels * texel;
        const bool v0 = visible(h.p);
        for (int k = 0; k < 16; ++k) {
            const double phi = 2.0 * 3.14159265358979323846 * k / 16.0;
            const dvec3 q = h.p + w * (std::cos(phi) * u + std::sin(phi) * v);
            const dvec3 ray = lightType == scene::LightType::Directional ? lightDir : glm::normalize(q - lightPos);
            if (std::abs(ray[axis]) < 1e-9) return false;
            const dvec3 onPlane = q + ray * ((h.p[axis] - q[axis]) / ray[axis]);
            for (int a = 0; a < 3; ++a)
                if (a != axis && (onPlane[a] < b.lo[a] || onPlane[a] > b.hi[a])) return false;
            if (visible(onPlane) != v0) return false;
        }
        return true;
    }

    double spotFactor(const dvec3& toPoint) const {
        if (lightType == scene::LightType::Point) return 1.0;  // no cone
        const double cd = glm::dot(lightDir, toPoint);
        const double scale = 1.0 / std::max(0.001, cosInner - cosOuter);
        const double a = std::clamp(cd * scale - cosOuter * scale, 0.0, 1.0);
        return a * a;
    }

    // Surface radiance arriving at the camera from hit h (already attenuated by exp(-sigma_t t_hit)).
    // state: 0 unlit (facing away or outside the cone), 1 lit, 2 in the shadow of a box.
    dvec3 surface(const Hit& h, int* state = nullptr) const {
        const dvec3 albedo = boxes[size_t(h.box)].albedo;
        dvec3 l, direct(0.0);
        double falloff, lightPath;
        if (lightType == scene::LightType::Directional) {
            l = -lightDir;
            falloff = 1.0;
            lightPath = std::max(0.0, glm::dot(h.p - planePoint, lightDir));
        } else {
            const dvec3 d = h.p - lightPos;
            const double dist = glm::length(d);
            l = -d / dist;
            falloff = spotFactor(d / dist) / (dist * dist);
            if (range > 0.0) {  // KHR_lights_punctual's recommended window
                const double a = std::clamp(1.0 - std::pow(dist / range, 4.0), 0.0, 1.0);
                falloff *= a * a;
            }
            lightPath = dist;
        }
        const double ndl = std::max(0.0, glm::dot(h.n, l));
        const bool v = visible(h.p);
        if (state) *state = ndl > 0.0 && falloff > 0.0 ? (v ? 1 : 2) : 0;
        if (v) direct = albedo / 3.14159265358979323846 * radiance * ndl * falloff * glm::exp(-sigmaT * lightPath);
        return (direct + albedo * ambient) * glm::exp(-sigmaT * h.t);
    }
};

// Pinhole camera ray through the centre of pixel (px, py), row 0 at the top, from the glTF camera
// (looks down local -Z, +Y up; yfov vertical; the image's aspect, as render/frame_setup.cpp uses).
inline void cameraRay(const scene::Camera& cam, int px, int py, int width, int height, dvec3& origin, dvec3& dir) {
    const glm::dmat4 m(cam.cameraToWorld);
    const dvec3 right = glm::normalize(dvec3(m[0])), up = glm::normalize(dvec3(m[1])),
                back = glm::normalize(dvec3(m[2]));
    origin = dvec3(m[3]);
    const double th = std::tan(0.5 * double(cam.yfov)), aspect = double(width) / double(height);
    const double nx = (px + 0.5) / width * 2.0 - 1.0, ny = 1.0 - (py + 0.5) / height * 2.0;
    dir = glm::normalize(nx * th * aspect * right + ny * th * up - back);
}

}  // namespace tavs::test::analytic
