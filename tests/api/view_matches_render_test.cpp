// tavs-view shows what tavs renders: its screenshots of the default scene (under Xvfb, temporal method,
// frame 3 at t = 3/30, the scene's camera) against tavs-render's AOVs of the same frame (the engine's
// Renderer with tavs-render's default settings, as `tavs-render --method temporal --frames 4` runs it):
// the linear beauty and surface within a stated relative RMSE, the PNG tonemapped as tavs-render's, and
// per pixel against the analytic surface term at points found by ray casting the scene on the CPU: the
// floor in the bunny's umbra gets ambient light only, the lit floor ambient + Lambert, and the bunny's
// side turned away from the light no direct light at all.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <limits>
#include <optional>
#include <string>
#include <unistd.h>
#include <vector>

#include <OpenImageIO/imageio.h>
#include <glm/glm.hpp>
#include <glm/gtc/constants.hpp>
#include <glm/gtc/type_ptr.hpp>
#include <gtest/gtest.h>

#include "host_support.h"
#include "io/image_io.h"
#include "support/gpu_test.h"

namespace tavs::test {
namespace {

constexpr uint32_t kWidth = 320, kHeight = 240;
constexpr int kFrames = 4;
constexpr float kAmbient = 0.02f;  // tavs-render's default surface ambient (frame::SurfaceSettings)

struct Rgb {
    std::vector<float> px;  // RGB float per pixel, row 0 at the top
    uint32_t width = 0, height = 0;
    glm::vec3 at(uint32_t x, uint32_t y) const { return glm::make_vec3(&px[(size_t(y) * width + x) * 3]); }
};

std::optional<Rgb> readRgb(const std::string& path) {
    auto in = OIIO::ImageInput::open(path);
    if (!in) return std::nullopt;
    const OIIO::ImageSpec spec = in->spec();
    if (spec.nchannels < 3) return std::nullopt;
    std::vector<float> all(size_t(spec.width) * spec.height * spec.nchannels);
    if (!in->read_image(0, 0, 0, spec.nchannels, OIIO::TypeDesc::FLOAT, all.data())) return std::nullopt;
    Rgb img;
    img.width = uint32_t(spec.width);
    img.height = uint32_t(spec.height);
    img.px.resize(size_t(img.width) * img.height * 3);
    for (size_t i = 0; i < size_t(img.width) * img.height; ++i)
        for (size_t c = 0; c < 3; ++c) img.px[3 * i + c] = all[i * size_t(spec.nchannels) + c];
    return img;
}

Rgb fromRgba(const std::vector<float>& rgba, uint32_t w, uint32_t h) {
    Rgb img;
    img.width = w;
    img.height = h;
    img.px.resize(size_t(w) * h * 3);
    for (size_t i = 0; i < size_t(w) * h; ++i)
        for (size_t c = 0; c < 3; ++c) img.px[3 * i + c] = rgba[4 * i + c];
    return img;
}

// sqrt(sum (a - b)^2 / sum b^2) over every channel of every pixel.
double relativeRmse(const Rgb& a, const Rgb& b) {
    double num = 0.0, den = 0.0;
    for (size_t i = 0; i < b.px.size(); ++i) {
        const double d = double(a.px[i]) - double(b.px[i]);
        num += d * d;
        den += double(b.px[i]) * double(b.px[i]);
    }
    return std::sqrt(num / den);
}

// The scene at the screenshot's time as world triangles, for CPU ray casts.
struct Triangle {
    glm::vec3 p[3], n[3];
    uint32_t draw = 0;
};
struct Hit {
    float t = std::numeric_limits<float>::max();
    uint32_t draw = 0;
    glm::vec3 position{0.0f}, normal{0.0f};  // interpolated vertex normal, unit
};

class SceneRays {
public:
    SceneRays(const host::Scene& scene, const std::vector<glm::mat4>& world)
        : lo_(scene.draws.size()), hi_(lo_.size()) {
        for (uint32_t d = 0; d < scene.draws.size(); ++d) {
            const host::Primitive& prim = scene.primitives[scene.draws[d].primitive];
            const glm::mat4 m = world[scene.draws[d].node];
            const glm::mat3 nm = glm::transpose(glm::inverse(glm::mat3(m)));
            lo_[d] = glm::vec3(std::numeric_limits<float>::max());
            hi_[d] = -lo_[d];
            for (size_t i = 0; i + 2 < prim.indices.size(); i += 3) {
                Triangle tri;
                tri.draw = d;
                for (int k = 0; k < 3; ++k) {
                    const uint32_t v = prim.indices[i + size_t(k)];
                    tri.p[k] = glm::vec3(m * glm::vec4(glm::make_vec3(&prim.positions[3 * v]), 1.0f));
                    tri.n[k] = nm * glm::make_vec3(&prim.normals[3 * v]);
                    lo_[d] = glm::min(lo_[d], tri.p[k]);
                    hi_[d] = glm::max(hi_[d], tri.p[k]);
                }
                tris_.push_back(tri);
            }
        }
    }
    uint32_t triangleCount(uint32_t draw) const {
        return uint32_t(std::count_if(tris_.begin(), tris_.end(), [&](const Triangle& t) { return t.draw == draw; }));
    }
    // Nearest hit along o + t d (d unit) with tMin < t < tMax.
    std::optional<Hit> cast(glm::vec3 o, glm::vec3 d, float tMin, float tMax) const {
        std::vector<bool> boxHit(lo_.size());
        for (size_t i = 0; i < lo_.size(); ++i) boxHit[i] = slab(o, d, lo_[i], hi_[i], tMax);
        Hit best;
        best.t = tMax;
        bool found = false;
        for (const Triangle& tri : tris_) {
            if (!boxHit[tri.draw]) continue;
            // Moller-Trumbore.
            const glm::vec3 e1 = tri.p[1] - tri.p[0], e2 = tri.p[2] - tri.p[0], pv = glm::cross(d, e2);
            const float det = glm::dot(e1, pv);
            if (std::abs(det) < 1e-12f) continue;
            const glm::vec3 tv = o - tri.p[0];
            const float u = glm::dot(tv, pv) / det;
            if (u < 0.0f || u > 1.0f) continue;
            const glm::vec3 qv = glm::cross(tv, e1);
            const float v = glm::dot(d, qv) / det;
            if (v < 0.0f || u + v > 1.0f) continue;
            const float t = glm::dot(e2, qv) / det;
            if (t <= tMin || t >= best.t) continue;
            best.t = t;
            best.draw = tri.draw;
            best.position = o + t * d;
            best.normal = glm::normalize((1.0f - u - v) * tri.n[0] + u * tri.n[1] + v * tri.n[2]);
            found = true;
        }
        return found ? std::optional<Hit>(best) : std::nullopt;
    }

private:
    static bool slab(glm::vec3 o, glm::vec3 d, glm::vec3 lo, glm::vec3 hi, float tMax) {
        float t0 = 0.0f, t1 = tMax;
        for (int a = 0; a < 3; ++a) {
            const float inv = 1.0f / d[a];
            float ta = (lo[a] - 1e-4f - o[a]) * inv, tb = (hi[a] + 1e-4f - o[a]) * inv;
            if (ta > tb) std::swap(ta, tb);
            t0 = std::max(t0, ta);
            t1 = std::min(t1, tb);
        }
        return t0 <= t1;
    }
    std::vector<Triangle> tris_;
    std::vector<glm::vec3> lo_, hi_;
};

// The surface term tavs's surface pass computes at a point (shaders/surface.frag), split into the
// ambient part and the direct part with visibility 1; both include the camera path's extinction.
struct SurfaceTerm {
    glm::vec3 ambient{0.0f}, direct{0.0f};
    float cone = 0.0f;  // the spot's cone factor there
};
SurfaceTerm surfaceTerm(const host::Scene& scene, const tavs::Light& light, glm::vec3 p, glm::vec3 n, glm::vec3 eye,
                        glm::vec3 albedo) {
    const glm::vec3 sigmaT = glm::make_vec3(scene.medium.sigmaA) + glm::make_vec3(scene.medium.sigmaS);
    const glm::vec3 toCamera = eye - p;
    if (glm::dot(n, toCamera) < 0.0f) n = -n;
    const glm::vec3 d = p - glm::make_vec3(light.position);
    const float dist = glm::length(d);
    const glm::vec3 l = -d / dist;
    const float cosOuter = std::cos(light.outerConeAngle), cosInner = std::cos(light.innerConeAngle);
    const float a = std::clamp((glm::dot(glm::normalize(glm::make_vec3(light.direction)), d / dist) - cosOuter) /
                                   std::max(0.001f, cosInner - cosOuter),
                               0.0f, 1.0f);
    const glm::vec3 camera = glm::exp(-sigmaT * glm::length(toCamera));
    SurfaceTerm s;
    s.cone = a * a;
    s.ambient = albedo * kAmbient * camera;
    s.direct = albedo / glm::pi<float>() * glm::make_vec3(light.color) * light.intensity *
               std::max(0.0f, glm::dot(n, l)) * s.cone / (dist * dist) * glm::exp(-sigmaT * dist) * camera;
    return s;
}

float luminance(glm::vec3 c) { return (c.r + c.g + c.b) / 3.0f; }

class ViewMatchesRender : public GpuTest {};

TEST_F(ViewMatchesRender, ScreenshotIsTavsRendersPicture) {
#ifndef TAVS_VIEW_EXE
    GTEST_SKIP() << "tavs-view is not built (TAVS_BUILD_TOOLS=OFF)";
#else
    if (std::system("command -v xvfb-run > /dev/null 2>&1") != 0)
        GTEST_SKIP() << "xvfb-run is not installed (tools/install_deps.sh installs it)";
    const std::filesystem::path dir =
        std::filesystem::temp_directory_path() / ("tavs_view_render_" + std::to_string(::getpid()));
    std::filesystem::create_directories(dir);
    auto screenshot = [&](const std::string& file, const std::string& show) {
        const std::string path = (dir / file).string();
        // --validation: the viewer's own messenger; it exits 1 on any validation error.
        const std::string cmd = "xvfb-run -a -s '-screen 0 640x480x24' '" TAVS_VIEW_EXE "' --validation --size " +
                                std::to_string(kWidth) + "x" + std::to_string(kHeight) + " --frames " +
                                std::to_string(kFrames) + " --show " + show + " --screenshot '" + path + "'";
        EXPECT_EQ(std::system(cmd.c_str()), 0) << cmd;
        return readRgb(path);
    };
    const std::optional<Rgb> beauty = screenshot("beauty.exr", "beauty");
    const std::optional<Rgb> surface = screenshot("surface.exr", "surface");
    const std::optional<Rgb> shown = screenshot("beauty.png", "beauty");
    std::filesystem::remove_all(dir);
    ASSERT_TRUE(beauty && surface && shown) << "a screenshot is missing or unreadable";
    ASSERT_EQ(beauty->width, kWidth);
    ASSERT_EQ(beauty->height, kHeight);

    // tavs-render's frame: its default settings with --method temporal.
    render::RendererSettings settings;
    settings.width = kWidth;
    settings.height = kHeight;
    settings.method = frame::ScatterMethod::Temporal;
    const RenderResult ref = renderScene(bundledScene("assets/default_scene.glb"), settings, kFrames);
    const Rgb refBeauty = fromRgba(ref.beauty, kWidth, kHeight), refSurface = fromRgba(ref.surface, kWidth, kHeight);

    // The viewer's shadow map is its own (host::ShadowMapper: the size and biases of tavs's, a projection
    // fitted a little differently), so shadow edges land up to a texel apart; that is all of the surface
    // difference (0.8% of the pixels differ at all). Its scatter comes from the host path (the host's
    // depth instead of tavs's surface pass: 6e-5 of the peak, see host_render_test). Measured at 320x240:
    // beauty 3.1e-3, surface 6.8e-3 (the scatter, identical away from edges, dilutes the beauty's). The
    // bounds are about twice that.
    const double beautyRmse = relativeRmse(*beauty, refBeauty), surfaceRmse = relativeRmse(*surface, refSurface);
    std::printf("tavs-view vs tavs-render: relative RMSE beauty %.3g, surface %.3g\n", beautyRmse, surfaceRmse);
    EXPECT_LT(beautyRmse, 6.5e-3);
    EXPECT_LT(surfaceRmse, 1.4e-2);

    // The PNG is the linear picture through tavs-render's tonemap (GPU pow vs std::pow: one step of 255).
    int worstStep = 0;
    for (size_t i = 0; i < shown->px.size(); ++i)
        worstStep = std::max(
            worstStep,
            int(std::lround(std::abs(shown->px[i] * 255.0f - io::tonemapChannel(beauty->px[i], 1.0f) * 255.0f))));
    EXPECT_LE(worstStep, 1) << "the PNG is not the EXR through tavs-render's tonemap";

    // Per pixel, against the analytic surface term at the surface the pixel's centre sees.
    const host::Scene& scene = hostScene();
    const std::vector<glm::mat4> world = scene.worldTransforms(double(kFrames - 1) / 30.0);
    const tavs::Light light = host::worldLight(scene, world);
    const glm::vec3 lightPos = glm::make_vec3(light.position);
    const glm::mat4 view = host::cameraView(scene, world);
    const glm::mat4 proj = host::vulkanPerspective(scene.yfov, float(kWidth) / float(kHeight), scene.znear, scene.zfar);
    const glm::mat4 inv = glm::inverse(proj * view);
    const glm::vec3 eye(glm::inverse(view)[3]);
    const SceneRays rays(scene, world);
    uint32_t bunny = 0;  // the Stanford bunny: the draw with the most triangles
    for (uint32_t d = 1; d < scene.draws.size(); ++d)
        if (rays.triangleCount(d) > rays.triangleCount(bunny)) bunny = d;

    struct Stats {
        size_t count = 0, bad = 0;
        double worst = 0.0, sumViewer = 0.0, sumExpected = 0.0;
    };
    Stats umbra, lit, away, engineUmbra, engineLit, engineAway;
    auto check = [](Stats& s, glm::vec3 got, glm::vec3 want, float tolerance) {
        const double e = glm::length(got - want) / std::max(glm::length(want), 1e-9f);
        s.worst = std::max(s.worst, e);
        s.bad += e > tolerance;
        ++s.count;
        s.sumViewer += luminance(got);
        s.sumExpected += luminance(want);
    };
    for (uint32_t y = 0; y < kHeight; ++y)
        for (uint32_t x = 0; x < kWidth; ++x) {
            const glm::vec2 ndc((float(x) + 0.5f) / float(kWidth) * 2.0f - 1.0f,
                                (float(y) + 0.5f) / float(kHeight) * 2.0f - 1.0f);
            const glm::vec4 a = inv * glm::vec4(ndc, 0.0f, 1.0f), b = inv * glm::vec4(ndc, 0.5f, 1.0f);
            const glm::vec3 ray = glm::normalize(glm::vec3(b) / b.w - glm::vec3(a) / a.w);
            const std::optional<Hit> hit = rays.cast(eye, ray, 0.0f, scene.zfar);
            if (!hit) continue;
            // Silhouettes: where tavs's own surface pass saw another distance, the pixel is ambiguous.
            const float refDistance = ref.depth[(size_t(y) * kWidth + x) * 4];
            if (std::abs(refDistance - hit->t) > 1e-3f * hit->t) continue;
            const glm::vec3 albedo = glm::vec3(scene.primitives[scene.draws[hit->draw].primitive].color);
            const SurfaceTerm term = surfaceTerm(scene, light, hit->position, hit->normal, eye, albedo);
            const glm::vec3 got = surface->at(x, y), engine = refSurface.at(x, y);
            glm::vec3 n = hit->normal;
            if (glm::dot(n, eye - hit->position) < 0.0f) n = -n;
            const float ndl = glm::dot(n, glm::normalize(lightPos - hit->position));
            if (hit->draw == bunny && ndl < -0.1f && term.cone > 0.0f) {
                // Turned away from the light inside its cone: ambient only (fp32 rounding).
                check(away, got, term.ambient, 1e-3f);
                check(engineAway, engine, term.ambient, 1e-3f);
                continue;
            }
            const bool floor = std::abs(hit->position.y) < 1e-3f && n.y > 0.999f;
            if (!floor || term.cone < 0.9f) continue;
            // Umbra or fully lit: the light ray from the point and from 8 points 3 cm around it (twice the
            // PCF footprint, 1.5 texels of ~1 cm at most on this floor) all hit the bunny, or none hits anything.
            int toBunny = 0, blocked = 0, rays9 = 0;
            for (int k = -1; k < 8; ++k) {
                const float angle = float(k) * glm::quarter_pi<float>();
                const glm::vec3 offset =
                    k < 0 ? glm::vec3(0.0f) : 0.03f * glm::vec3(std::cos(angle), 0, std::sin(angle));
                const glm::vec3 q = hit->position + offset + glm::vec3(0.0f, 1e-4f, 0.0f);
                const float reach = glm::length(lightPos - q);
                const std::optional<Hit> occluder = rays.cast(q, (lightPos - q) / reach, 1e-4f, reach);
                blocked += occluder.has_value();
                toBunny += occluder && occluder->draw == bunny;
                ++rays9;
            }
            // Lit pixels: the analytic term, to the precision of the pixel-centre point (the rasteriser's
            // interpolated position against the ray cast's: 1e-3 relative covers 1/d^2 and the cone).
            if (toBunny == rays9) {
                check(umbra, got, term.ambient, 1e-3f);
                check(engineUmbra, engine, term.ambient, 1e-3f);
            } else if (blocked == 0) {
                check(lit, got, term.ambient + term.direct, 1e-3f);
                check(engineLit, engine, term.ambient + term.direct, 1e-3f);
            }
        }
    std::printf(
        "floor in the bunny's umbra: %zu pixels, worst %.3g; lit floor: %zu, worst %.3g; bunny turned away "
        "from the light: %zu, worst %.3g; tavs-render on all of them: worst %.3g\n",
        umbra.count, umbra.worst, lit.count, lit.worst, away.count, away.worst,
        std::max({engineUmbra.worst, engineLit.worst, engineAway.worst}));
    ASSERT_GE(umbra.count, 50u) << "too few floor pixels in the bunny's umbra to judge";
    ASSERT_GE(lit.count, 500u);
    ASSERT_GE(away.count, 50u) << "too few bunny pixels turned away from the light to judge";
    EXPECT_EQ(engineUmbra.bad + engineLit.bad + engineAway.bad, 0u)
        << "the analytic surface term does not describe tavs-render's surface AOV";
    EXPECT_EQ(umbra.bad, 0u) << "the floor under the bunny is lit (worst relative error " << umbra.worst << ")";
    EXPECT_EQ(lit.bad, 0u) << "the lit floor is not ambient + Lambert (worst relative error " << lit.worst << ")";
    EXPECT_EQ(away.bad, 0u) << "the bunny's side away from the light gets direct light (worst relative error "
                            << away.worst << ")";
    // The shadow's depth: mean umbra over mean lit floor radiance, as the analytic terms predict.
    const double factor = (umbra.sumViewer / double(umbra.count)) / (lit.sumViewer / double(lit.count));
    const double expected = (umbra.sumExpected / double(umbra.count)) / (lit.sumExpected / double(lit.count));
    std::printf("umbra / lit floor: %.4f (expected %.4f)\n", factor, expected);
    EXPECT_NEAR(factor, expected, 1e-3 * expected);
#endif
}

}  // namespace
}  // namespace tavs::test
