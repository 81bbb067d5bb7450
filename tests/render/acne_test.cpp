// Shadow acne regression: the lit floor of assets/box_room.glb (a spot light 3.9 m above it) must have
// no isolated dark pixels. With the light's near plane at 1e-4 of its far distance the shadow map
// resolved only ~1 mm at the floor and about 1% of the floor showed dark speckles.
#include <algorithm>
#include <vector>

#include <gtest/gtest.h>

#include "support/gpu_test.h"

namespace tavs::test {
namespace {

using Acne = GpuTest;

TEST_F(Acne, LitFloorOfTheBoxRoomHasNoSpeckles) {
    const scene::Scene s = bundledScene("assets/box_room.glb");
    render::RendererSettings rs;
    rs.width = rs.height = 160;
    const RenderResult r = renderScene(s, rs);
    const uint32_t w = r.width, h = r.height;
    auto lum = [&](uint32_t x, uint32_t y) {
        const float* p = &r.surface[4 * (size_t(y) * w + x)];
        return p[0] + p[1] + p[2];
    };
    size_t speckles = 0, compared = 0;
    // The lower half of the image is floor; a speckle is a pixel much darker than all 8 neighbours
    // while those neighbours agree (no shadow edge there).
    for (uint32_t y = h / 2; y + 1 < h; ++y)
        for (uint32_t x = 1; x + 1 < w; ++x) {
            float lo = 1e30f, hi = 0.0f;
            for (int dy = -1; dy <= 1; ++dy)
                for (int dx = -1; dx <= 1; ++dx) {
                    if (!dx && !dy) continue;
                    const float v = lum(x + dx, y + dy);
                    lo = std::min(lo, v);
                    hi = std::max(hi, v);
                }
            if (lo <= 0.0f || hi > 1.2f * lo) continue;  // an edge or an unlit region
            ++compared;
            if (lum(x, y) < 0.8f * lo) ++speckles;
        }
    ASSERT_GT(compared, size_t(w) * h / 8) << "the floor must be mostly lit and smooth";
    EXPECT_EQ(speckles, 0u) << "dark isolated pixels (shadow acne) on the lit floor, of " << compared;
}

}  // namespace
}  // namespace tavs::test
