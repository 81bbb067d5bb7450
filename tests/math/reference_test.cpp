// The double-precision reference itself: analytic shadow boundaries against brute-force visibility
// sampling, closed forms, geometry conventions, and the image renderer's camera convention.
#include "math_test_util.h"

#include <gtest/gtest.h>

#include <random>

namespace tavs::mathtest {
namespace {

using ref::dvec3;

ref::Scene baseScene(ref::LightType type) {
    ref::Scene s;
    s.light.type = type;
    s.light.position = dvec3(0.0, 5.0, 0.0);
    s.light.direction = glm::normalize(type == ref::LightType::Spot ? dvec3(0.0, -1.0, 0.0) : dvec3(0.2, -1.0, 0.1));
    s.light.cosOuter = -1.0;  // point light: the shadows are the subject here
    s.light.radius = 1e-4;
    s.light.planePoint = dvec3(0.0, 8.0, 0.0);
    s.medium.sigmaS = dvec3(0.1, 0.2, 0.3);
    s.medium.sigmaT = dvec3(0.2, 0.3, 0.4);
    s.medium.g = 0.4;
    return s;
}

// Every brute-force visibility sample must agree with the lit intervals, except within `tol` of an
// interval end; and every end must be a real visibility change (samples differ within tol on each side).
void checkLitIntervals(const ref::Scene& scene, const ref::Ray& ray, double t1, const char* what) {
    std::vector<std::pair<double, double>> lit = ref::litIntervals(scene, ray, 0.0, t1);
    auto inLit = [&](double t) {
        for (auto [a, b] : lit)
            if (t >= a && t <= b) return true;
        return false;
    };
    auto nearEnd = [&](double t, double tol) {
        for (auto [a, b] : lit)
            if (std::abs(t - a) < tol || std::abs(t - b) < tol) return true;
        return false;
    };
    const int n = 100000;
    double tol = 2.0 * t1 / n;
    int mismatches = 0;
    for (int i = 0; i < n; ++i) {
        double t = (i + 0.5) * t1 / n;
        bool v = ref::visible(scene, ray.origin + t * ray.dir);
        if (v != inLit(t) && !nearEnd(t, tol)) ++mismatches;
    }
    EXPECT_EQ(mismatches, 0) << what;
    for (auto [a, b] : lit) {
        for (double e : {a, b}) {
            if (e <= 1e-12 || e >= t1 - 1e-12) continue;  // segment ends, not shadow boundaries
            bool before = ref::visible(scene, ray.origin + (e - 1e-7) * ray.dir);
            bool after = ref::visible(scene, ray.origin + (e + 1e-7) * ray.dir);
            EXPECT_NE(before, after) << what << ": boundary " << e << " is not a visibility change";
        }
    }
}

TEST(Reference, SphereShadowMatchesBruteForceVisibility) {
    std::mt19937 rng(7);
    std::uniform_real_distribution<double> u(-1.0, 1.0);
    for (ref::LightType type : {ref::LightType::Spot, ref::LightType::Directional}) {
        ref::Scene scene = baseScene(type);
        scene.spheres.push_back({dvec3(0.0, 2.5, 0.0), 0.8});
        scene.spheres.push_back({dvec3(1.5, 1.0, 0.5), 0.4});
        for (int i = 0; i < 60; ++i) {
            ref::Ray ray{dvec3(-6.0, 0.5 + 0.5 * u(rng), 0.5 * u(rng)),
                         glm::normalize(dvec3(1.0, 0.1 * u(rng), 0.1 * u(rng)))};
            double t1 = std::min(12.0, ref::hitDistance(scene, ray));
            checkLitIntervals(scene, ray, t1, type == ref::LightType::Spot ? "sphere/point" : "sphere/directional");
        }
    }
}

TEST(Reference, BoxAndRectShadowsMatchBruteForceVisibility) {
    std::mt19937 rng(11);
    std::uniform_real_distribution<double> u(-1.0, 1.0);
    for (ref::LightType type : {ref::LightType::Spot, ref::LightType::Directional}) {
        ref::Scene scene = baseScene(type);
        scene.boxes.push_back({dvec3(-0.5, 2.0, -0.5), dvec3(0.5, 2.6, 0.5)});
        scene.rects.push_back({dvec3(2.0, 3.0, 0.0), dvec3(0.6, 0.0, 0.0), dvec3(0.0, 0.0, 0.6), true});
        scene.rects.push_back(
            {dvec3(-2.0, 3.0, 0.0), dvec3(0.6, 0.0, 0.0), dvec3(0.0, 0.0, -0.6), false});  // normal up
        for (int i = 0; i < 60; ++i) {
            ref::Ray ray{dvec3(-6.0, 0.3 * u(rng), 0.5 * u(rng)),
                         glm::normalize(dvec3(1.0, 0.05 * u(rng), 0.1 * u(rng)))};
            double t1 = std::min(12.0, ref::hitDistance(scene, ray));
            checkLitIntervals(scene, ray, t1, "box+rects");
        }
    }
}

TEST(Reference, OneSidedRectShadowsOnlyFromItsFront) {
    ref::Scene scene = baseScene(ref::LightType::Spot);
    ref::Rect r{dvec3(0.0, 3.0, 0.0), dvec3(1.0, 0.0, 0.0), dvec3(0.0, 0.0, 1.0), false};  // normal cross(x, z) = -y
    scene.rects.push_back(r);
    EXPECT_TRUE(ref::visible(scene, dvec3(0.0, 0.0, 0.0)));  // light (above) sees its back: culled
    scene.rects[0].halfV = dvec3(0.0, 0.0, -1.0);            // normal +y, towards the light
    EXPECT_FALSE(ref::visible(scene, dvec3(0.0, 0.0, 0.0)));
    scene.rects[0].twoSided = true;
    scene.rects[0].halfV = dvec3(0.0, 0.0, 1.0);
    EXPECT_FALSE(ref::visible(scene, dvec3(0.0, 0.0, 0.0)));
}

TEST(Reference, RoomWallsStopRaysButDoNotShadowTheInside) {
    ref::Scene scene = baseScene(ref::LightType::Spot);
    scene.room = ref::Box{dvec3(-10.0, -1.0, -10.0), dvec3(10.0, 9.0, 10.0)};
    ref::Ray ray{dvec3(0.0, 0.0, 0.0), dvec3(1.0, 0.0, 0.0)};
    EXPECT_DOUBLE_EQ(ref::hitDistance(scene, ray), 10.0);
    ref::Ray fromOutside{dvec3(-20.0, 0.0, 0.0), dvec3(1.0, 0.0, 0.0)};  // passes the outer (back) face
    EXPECT_DOUBLE_EQ(ref::hitDistance(scene, fromOutside), 30.0);
    std::vector<std::pair<double, double>> lit = ref::litIntervals(scene, ray, 0.0, 10.0);
    ASSERT_EQ(lit.size(), 1u);
    EXPECT_EQ(lit[0].first, 0.0);
    EXPECT_EQ(lit[0].second, 10.0);
    EXPECT_FALSE(ref::visible(scene, dvec3(-15.0, 0.0, 0.0)));  // outside the room: walls shadow it
    std::vector<std::pair<double, double>> litOut = ref::litIntervals(scene, fromOutside, 0.0, 30.0);
    ASSERT_EQ(litOut.size(), 1u);
    EXPECT_NEAR(litOut[0].first, 10.0, 1e-9);
}

// Shadowed integral against brute force: midpoint rule over V * integrand with 4e5 cells (its error on
// the shadow steps ~ integrand * dt, relative ~1e-5).
TEST(Reference, ShadowedIntegralMatchesBruteForce) {
    for (ref::LightType type : {ref::LightType::Spot, ref::LightType::Directional}) {
        ref::Scene scene = baseScene(type);
        scene.spheres.push_back({dvec3(0.0, 2.5, 0.0), 0.8});
        scene.boxes.push_back({dvec3(1.5, 1.5, -0.5), dvec3(2.0, 2.0, 0.5)});
        ref::Ray ray{dvec3(-6.0, 0.5, 0.2), glm::normalize(dvec3(1.0, 0.02, 0.0))};
        double t1 = 12.0;
        dvec3 exact = ref::scatter(scene, ray, 0.0, t1);
        const int n = 400000;
        dvec3 brute(0.0);
        for (int i = 0; i < n; ++i) {
            double t = (i + 0.5) * t1 / n;
            if (ref::visible(scene, ray.origin + t * ray.dir)) brute += ref::integrand(scene, ray, t) * (t1 / n);
        }
        for (int c = 0; c < 3; ++c) EXPECT_NEAR(exact[c] / brute[c], 1.0, 1e-4) << "channel " << c;
        dvec3 unshadowed = ref::scatterUnshadowed(scene, ray, 0.0, t1);
        EXPECT_LT(exact.x, 0.9 * unshadowed.x);  // the occluders do cast shadows on this ray
    }
}

TEST(Reference, NoExtinctionMatchesClosedForm) {
    ref::Scene scene = baseScene(ref::LightType::Spot);
    scene.medium.sigmaT = dvec3(0.0);
    scene.medium.g = 0.0;
    for (double h : {1e-4, 0.01, 1.0, 30.0}) {
        ref::Ray ray{dvec3(-7.0, 5.0 - h, 0.0), dvec3(1.0, 0.0, 0.0)};
        double tc = 7.0;
        dvec3 r = ref::scatterUnshadowed(scene, ray, 0.5, 20.0);
        double exact =
            1.0 / (4.0 * 3.14159265358979323846 * h) * (std::atan((20.0 - tc) / h) - std::atan((0.5 - tc) / h));
        for (int c = 0; c < 3; ++c) EXPECT_NEAR(r[c] / (scene.medium.sigmaS[c] * exact), 1.0, 1e-9) << "h=" << h;
    }
}

TEST(Reference, ConeClipMatchesSampling) {
    ref::Ray ray{dvec3(-10.0, 4.99, 0.0), dvec3(1.0, 0.0, 0.0)};
    std::optional<std::pair<double, double>> c =
        ref::clipToCone(ray, dvec3(0.0, 5.0, 0.0), dvec3(0.0, -1.0, 0.0), std::cos(glm::radians(30.0)), 0.0, 20.0);
    ASSERT_TRUE(c.has_value());
    double half = 0.01 * std::tan(glm::radians(30.0));
    EXPECT_NEAR(c->first, 10.0 - half, 1e-12);
    EXPECT_NEAR(c->second, 10.0 + half, 1e-12);
}

TEST(Reference, CameraConvention) {
    ref::Camera cam;  // at the origin looking down -Z, +Y up
    cam.verticalFov = glm::radians(90.0);
    ref::Ray centre = cam.pixelRay(2, 1, 5, 3);  // odd size: the centre pixel looks straight ahead
    EXPECT_NEAR(centre.dir.z, -1.0, 1e-15);
    ref::Ray topLeft = cam.pixelRay(0, 0, 4, 2);
    EXPECT_LT(topLeft.dir.x, 0.0);
    EXPECT_GT(topLeft.dir.y, 0.0);  // row 0 is the top
    ref::Ray bottomRight = cam.pixelRay(3, 1, 4, 2);
    EXPECT_GT(bottomRight.dir.x, 0.0);
    EXPECT_LT(bottomRight.dir.y, 0.0);
    // Vertical fov 90 degrees: the top edge of the image is at 45 degrees (pixel centres slightly inside).
    ref::Ray top = cam.pixelRay(0, 0, 1, 1000);
    EXPECT_NEAR(top.dir.y / -top.dir.z, std::tan(glm::radians(45.0)) * (1.0 - 1.0 / 1000.0), 1e-12);
    // aspect = width / height widens the horizontal extent.
    ref::Ray right = cam.pixelRay(999, 0, 1000, 1);
    EXPECT_NEAR(right.dir.x / -right.dir.z, 1000.0 * (1.0 - 1.0 / 1000.0), 1e-9);
    ref::Camera look = ref::Camera::lookAt(dvec3(0.0, 0.0, 5.0), dvec3(0.0), dvec3(0.0, 1.0, 0.0), 1.0);
    EXPECT_NEAR(glm::length(look.back - dvec3(0.0, 0.0, 1.0)), 0.0, 1e-15);
}

// A mirror-symmetric scene renders a mirror-symmetric image; the light above the view centre puts the
// brighter part of the shaft in the upper rows; the shadowing sphere darkens the image.
TEST(Reference, RenderReferenceConventions) {
    ref::Scene scene = baseScene(ref::LightType::Spot);
    scene.light.cosOuter = std::cos(glm::radians(35.0));
    scene.light.cosInner = std::cos(glm::radians(25.0));
    scene.room = ref::Box{dvec3(-8.0, -1.0, -8.0), dvec3(8.0, 7.0, 8.0)};
    ref::Camera cam = ref::Camera::lookAt(dvec3(0.0, 2.0, 7.5), dvec3(0.0, 2.0, 0.0), dvec3(0.0, 1.0, 0.0), 1.0);
    const int w = 12;
    const int h = 8;
    std::vector<dvec3> img = ref::renderReference(cam, w, h, scene, ref::Options{1e-7, 20000});
    ASSERT_EQ(img.size(), size_t(w * h));
    double top = 0.0;
    double bottom = 0.0;
    for (int y = 0; y < h; ++y)
        for (int x = 0; x < w; ++x) {
            const dvec3& p = img[y * w + x];
            const dvec3& m = img[y * w + (w - 1 - x)];
            EXPECT_NEAR(p.x, m.x, 1e-6 * std::max(1e-12, p.x)) << x << "," << y;
            (y < h / 2 ? top : bottom) += p.x;
        }
    EXPECT_GT(top, bottom);
    ref::Scene shadowed = scene;
    shadowed.spheres.push_back({dvec3(0.0, 3.5, 0.0), 0.7});
    std::vector<dvec3> img2 = ref::renderReference(cam, w, h, shadowed, ref::Options{1e-7, 20000});
    double sum1 = 0.0;
    double sum2 = 0.0;
    for (size_t i = 0; i < img.size(); ++i) {
        sum1 += img[i].x;
        sum2 += img2[i].x;
        EXPECT_LE(img2[i].x, img[i].x * (1.0 + 1e-6));
    }
    EXPECT_LT(sum2, 0.95 * sum1);
}

}  // namespace
}  // namespace tavs::mathtest
