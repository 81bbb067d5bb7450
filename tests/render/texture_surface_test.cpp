// Base-colour textures and alpha masking in the surface AOV, against an analytic expectation: a wall
// facing the camera, lit by ambient only (no light, no medium), so each pixel's surface radiance is
// exactly its albedo, baseColorFactor * the sRGB-decoded texel its ray hits. The texture is 4 x 4 texels
// of 16 different colours sampled with nearest filtering, so a pixel whose footprint lies inside one
// texel (one pixel of margin in texture space) has exactly one expected value; the others are skipped.
#include <cmath>
#include <cstdio>

#include <gtest/gtest.h>

#include "support/gpu_test.h"
#include "support/scene_builder.h"

namespace tavs::test {
namespace {

constexpr uint32_t kSize = 96;
constexpr int kTexels = 4;
const glm::vec4 kFactor{0.9f, 0.8f, 1.0f, 1.0f};
// The sampler's sRGB decode against the exact IEC 61966-2-1 curve. llvmpipe decodes with a polynomial
// approximation (measured here: worst relative error 1.9e-2, on values near 1e-2 where kAbsTol covers it); reading the texels as linear would be off
// by 20% to 1000%, so the test still tells sRGB decoding from none.
constexpr double kRelTol = 1e-2;
constexpr double kAbsTol = 1e-4;

double srgbToLinear(double c) { return c <= 0.04045 ? c / 12.92 : std::pow((c + 0.055) / 1.055, 2.4); }

// Texel (i, j) (column, row from the top): distinct sRGB values over the whole range; alpha 0 on the
// checkerboard's odd squares when `holes`.
scene::Image checker(bool holes) {
    scene::Image im;
    im.name = "checker";
    im.width = im.height = kTexels;
    for (int j = 0; j < kTexels; ++j)
        for (int i = 0; i < kTexels; ++i) {
            const int k = j * kTexels + i;
            im.rgba.insert(im.rgba.end(), {uint8_t(17 * k), uint8_t(255 - 13 * k), uint8_t((70 * k) % 256),
                                           uint8_t(holes && (i + j) % 2 ? 0 : 255)});
        }
    return im;
}

struct Wall {
    scene::Scene scene;
    glm::mat3 uvTransform{1.0f};
};

// The wall z = 0, x, y in [-1, 1], seen head-on from z = 3; TEXCOORD_0 maps (x, y) = (-1, 1) (top left)
// to uv (0, 0) and (1, -1) to (1, 1) (glTF: v runs down the image).
Wall texturedWall(const glm::mat3& uvTransform, bool masked, float distance = 3.0f) {
    Wall w;
    scene::Scene& s = w.scene;
    scene::Mesh m = wallMesh("wall", -1, 1, -1, 1, 0, glm::vec3(kFactor));
    for (const glm::vec3& p : m.positions) m.texcoords[0].push_back({0.5f * (p.x + 1.0f), 0.5f * (1.0f - p.y)});
    scene::TextureRef ref;
    ref.sampler.mag = ref.sampler.min = scene::Filter::Nearest;
    ref.sampler.mip = scene::MipFilter::None;
    ref.uvTransform = uvTransform;
    m.baseColorTexture = ref;
    if (masked) m.alphaMode = scene::AlphaMode::Mask;
    s.images.push_back(checker(masked));
    addMesh(s, std::move(m));
    s.camera.cameraToWorld = lookAtCameraToWorld({0, 0, distance}, {0, 0, 0});
    s.camera.yfov = 0.6f;
    s.camera.zfar = 50.0f;
    s.lights[0].intensity = 0.0f;  // ambient only
    finishScene(s);
    w.uvTransform = uvTransform;
    return w;
}

render::RendererSettings ambientOnly() {
    render::RendererSettings r;
    r.width = r.height = kSize;
    r.surface.ambient = {1.0f, 1.0f, 1.0f};
    return r;
}

struct Counts {
    size_t textured = 0, holes = 0, bad = 0;
    double worstRel = 0.0;
};

// The texel a wall point's texture coordinate falls in (repeat wrap), or -1 when within `margin` (in
// texels) of a texel edge.
int texelAt(const Wall& w, glm::dvec2 uv0, double margin) {
    const glm::dvec3 uv = glm::dmat3(w.uvTransform) * glm::dvec3(uv0, 1.0);
    int index[2];
    for (int c = 0; c < 2; ++c) {
        const double t = (uv[c] - std::floor(uv[c])) * kTexels;
        const double f = t - std::floor(t);
        if (f < margin || f > 1.0 - margin) return -1;
        index[c] = int(std::floor(t));
    }
    return index[1] * kTexels + index[0];
}

Counts compare(const Wall& w, bool masked) {
    const RenderResult r = renderScene(w.scene, ambientOnly());
    const scene::Image im = checker(masked);
    const double tanHalf = std::tan(0.5 * double(w.scene.camera.yfov));
    // One pixel spans 2 tan(fov/2) * 3 / kSize wall units = that / 2 in uv, times the transform's scale.
    const glm::dmat3 m(w.uvTransform);
    const double scale = std::max(glm::length(glm::dvec2(m[0])), glm::length(glm::dvec2(m[1])));
    const double margin = 2.0 * tanHalf * 3.0 / kSize * 0.5 * scale * kTexels * 1.5;
    Counts c;
    for (uint32_t y = 0; y < kSize; ++y)
        for (uint32_t x = 0; x < kSize; ++x) {
            // The camera ray through the pixel centre meets z = 0 at (X, Y).
            const double nx = (x + 0.5) / kSize * 2.0 - 1.0, ny = 1.0 - (y + 0.5) / kSize * 2.0;
            const double X = 3.0 * nx * tanHalf, Y = 3.0 * ny * tanHalf;
            if (std::abs(X) > 0.98 || std::abs(Y) > 0.98) continue;
            const int k = texelAt(w, {0.5 * (X + 1.0), 0.5 * (1.0 - Y)}, margin);
            if (k < 0) continue;
            const size_t i = size_t(y) * kSize + x;
            const float* s = &r.surface[4 * i];
            if (im.rgba[size_t(4 * k + 3)] == 0) {
                // A hole: the ray passes the wall and hits nothing.
                ++c.holes;
                if (s[0] != 0.0f || s[1] != 0.0f || s[2] != 0.0f || r.depth[4 * i] != w.scene.camera.zfar) {
                    if (++c.bad <= 5) ADD_FAILURE() << "hole at (" << x << "," << y << ") was drawn: " << s[0];
                }
                continue;
            }
            ++c.textured;
            for (int ch = 0; ch < 3; ++ch) {
                const double e = srgbToLinear(im.rgba[size_t(4 * k + ch)] / 255.0) * double(kFactor[ch]);
                const double err = std::abs(double(s[ch]) - e);
                if (e >= 1e-2) c.worstRel = std::max(c.worstRel, err / e);
                if (err > kRelTol * e + kAbsTol && ++c.bad <= 5)
                    ADD_FAILURE() << "pixel (" << x << "," << y << ") channel " << ch << ": got " << s[ch]
                                  << ", expected " << e << " (texel " << k << ")";
            }
        }
    std::printf("textured wall: %zu textured pixels, %zu hole pixels compared, %zu bad; worst relative error %.3g\n",
                c.textured, c.holes, c.bad, c.worstRel);
    return c;
}

class TextureSurface : public GpuTest {};

TEST_F(TextureSurface, NearestTexelsDecodedFromSrgb) {
    const Counts c = compare(texturedWall(glm::mat3(1.0f), false), false);
    EXPECT_EQ(c.bad, 0u);
    EXPECT_GT(c.textured, size_t(kSize) * kSize / 3);
}

// KHR_texture_transform (scale 2 and an offset, repeat wrap): the checker tiles twice, shifted.
TEST_F(TextureSurface, TextureTransformRepeats) {
    glm::mat3 t(1.0f);
    t[0][0] = 2.0f;
    t[1][1] = 2.0f;
    t[2] = glm::vec3(0.125f, -0.375f, 1.0f);
    const Counts c = compare(texturedWall(t, false), false);
    EXPECT_EQ(c.bad, 0u);
    EXPECT_GT(c.textured, size_t(kSize) * kSize / 5);
}

// alphaMode MASK: the transparent squares are discarded (the camera sees through them).
TEST_F(TextureSurface, AlphaMaskDiscardsHoles) {
    const Counts c = compare(texturedWall(glm::mat3(1.0f), true), true);
    EXPECT_EQ(c.bad, 0u);
    EXPECT_GT(c.textured, size_t(kSize) * kSize / 6);
    EXPECT_GT(c.holes, size_t(kSize) * kSize / 6);
}

// Minification through the mip chain: a 64 x 64 checker of single black and white texels seen from
// afar (about 6 texels per pixel) with trilinear filtering. Every level from 1 on is uniform, the
// linear-light average 0.5 (sRGB 188); the base level alone would alias to black or white per pixel,
// and averaging the sRGB codes instead would give linear 0.21.
TEST_F(TextureSurface, MipmapsAverageLinearLight) {
    Wall w = texturedWall(glm::mat3(1.0f), false, 30.0f);
    scene::Image& im = w.scene.images[0];
    im.width = im.height = 64;
    im.rgba.clear();
    for (uint32_t j = 0; j < 64; ++j)
        for (uint32_t i = 0; i < 64; ++i) {
            const uint8_t v = (i + j) % 2 ? 255 : 0;
            im.rgba.insert(im.rgba.end(), {v, v, v, 255});
        }
    w.scene.meshes[0].baseColorTexture->sampler = scene::Sampler{};  // trilinear
    w.scene.meshes[0].baseColor = glm::vec4(1.0f);
    const RenderResult r = renderScene(w.scene, ambientOnly());
    // The wall spans 2 / (2 tan(0.3) 30) of the image: ~10 pixels around the centre; test the inner 6 x 6.
    const double expected = srgbToLinear(188.0 / 255.0);
    size_t tested = 0;
    double worst = 0.0;
    for (uint32_t y = kSize / 2 - 3; y < kSize / 2 + 3; ++y)
        for (uint32_t x = kSize / 2 - 3; x < kSize / 2 + 3; ++x)
            for (int ch = 0; ch < 3; ++ch) {
                worst =
                    std::max(worst, std::abs(double(r.surface[4 * (size_t(y) * kSize + x) + size_t(ch)]) - expected));
                ++tested;
            }
    std::printf("mipmapped wall: %zu values, worst |error| %.3g against %.4f\n", tested, worst, expected);
    EXPECT_LT(worst, 1e-2);
}

}  // namespace
}  // namespace tavs::test
