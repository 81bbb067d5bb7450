// The shadow map's min/max pyramid (passes/shadow_minmax_pass.*) against a CPU reduction of the same
// depth values: level 0's bilinear footprints with the sampler's border, every level's 2x2 reduction and
// the atlas layout, for odd, tiny and non-square maps and both depth conventions; and an update over the
// texels that changed against the reduction of the changed map.
#include <algorithm>
#include <cstring>
#include <random>

#include "graph/frame_graph.h"
#include "graph/persistent.h"
#include "passes/readback_pass.h"
#include "passes/shadow_minmax_pass.h"
#include "support/gpu_test.h"
#include "vk/command_runner.h"
#include "vk/memory.h"
#include "vk/resources.h"
#include "vk/vulkan_backend.h"

namespace tavs::test {
namespace {

struct MinMax {
    float lo, hi;
};

// The reference: per footprint f (texels f - 1 and f on each axis, border outside), then 2x2 reductions.
std::vector<std::vector<MinMax>> cpuPyramid(const std::vector<float>& depth, glm::uvec2 size, bool reversedZ,
                                            std::vector<glm::uvec2>& levelSizes) {
    const float sign = reversedZ ? -1.0f : 1.0f, border = reversedZ ? 0.0f : 1.0f;
    auto key = [&](int x, int y) {
        const bool inside = x >= 0 && y >= 0 && x < int(size.x) && y < int(size.y);
        return sign * (inside ? depth[size_t(y) * size.x + size_t(x)] : border);
    };
    std::vector<std::vector<MinMax>> levels;
    glm::uvec2 n = size + 1u;
    std::vector<MinMax> l0(size_t(n.x) * n.y);
    for (uint32_t y = 0; y < n.y; ++y)
        for (uint32_t x = 0; x < n.x; ++x) {
            const float v[4] = {key(int(x) - 1, int(y) - 1), key(int(x), int(y) - 1), key(int(x) - 1, int(y)),
                                key(int(x), int(y))};
            l0[size_t(y) * n.x + x] = {*std::min_element(v, v + 4), *std::max_element(v, v + 4)};
        }
    levels.push_back(std::move(l0));
    levelSizes = {n};
    while (n.x > 1 || n.y > 1) {
        const glm::uvec2 m = (n + 1u) / 2u;
        std::vector<MinMax> next(size_t(m.x) * m.y, {INFINITY, -INFINITY});
        const auto& prev = levels.back();
        for (uint32_t y = 0; y < n.y; ++y)
            for (uint32_t x = 0; x < n.x; ++x) {
                MinMax& t = next[size_t(y / 2) * m.x + x / 2];
                const MinMax& s = prev[size_t(y) * n.x + x];
                t.lo = std::min(t.lo, s.lo);
                t.hi = std::max(t.hi, s.hi);
            }
        levels.push_back(std::move(next));
        levelSizes.push_back(m);
        n = m;
    }
    return levels;
}

// Uploads `depth` into a D32 image, builds its pyramid on the GPU and reads the atlas back (RG pairs).
// With `changed`: then uploads `updated` (which differs from depth only in those texels) and updates the
// pyramid for it in place, reading back the result.
std::vector<float> gpuPyramid(const std::vector<float>& depth, glm::uvec2 size, bool reversedZ,
                              const std::vector<float>* updated = nullptr,
                              const passes::MapTexelRect* changed = nullptr) {
    vk::Context& ctx = gpuContext();
    vk::MemoryAllocator memory(ctx);
    vk::ResourceAllocator resources(ctx, memory);
    std::vector<float> result;
    {
        vk::VulkanBackend backend(ctx, resources, 1);
        passes::Samplers samplers;
        samplers.nearestClamp = vk::Sampler(ctx, VK_FILTER_NEAREST, VK_SAMPLER_ADDRESS_MODE_CLAMP_TO_EDGE);
        frame::LightState light;
        light.shadowReversedZ = reversedZ;
        passes::PassFrame pf;
        pf.ctx = &ctx;
        pf.samplers = &samplers;
        pf.light = &light;
        passes::ShadowMinMaxPass pass(ctx);
        const glm::uvec2 atlas = passes::minmaxAtlasExtent(size);
        graph::PersistentBuffer staging("depth_upload", VK_BUFFER_USAGE_TRANSFER_SRC_BIT, true);
        staging.ensure(resources, {VkDeviceSize(depth.size() * 8)});
        std::memcpy(staging.physical().mapped, depth.data(), depth.size() * 4);
        if (updated)
            std::memcpy(static_cast<char*>(staging.physical().mapped) + depth.size() * 4, updated->data(),
                        depth.size() * 4);
        graph::PersistentBuffer readback("pyramid_readback", VK_BUFFER_USAGE_TRANSFER_DST_BIT, true);
        readback.ensure(resources, {VkDeviceSize(atlas.x) * atlas.y * 8});

        graph::FrameGraph g;
        struct Upload {
            graph::BufferHandle src;
            graph::ImageHandle depth;
        };
        const graph::BufferHandle src = g.usePersistent(staging);
        auto upload = [&](const char* name, VkDeviceSize offset) {
            return g
                .addPass<Upload>(
                    name,
                    [&](graph::PassBuilder& b, Upload& d) {
                        b.stage(stageId(FrameStage::Shadow));
                        d.src = b.read(src, graph::Access::TransferSrc);
                        d.depth = b.write(b.createImage(name, {passes::kShadowMapFormat, size.x, size.y}),
                                          graph::Access::TransferDst);
                    },
                    [&ctx, size, offset](graph::PassContext& pc, const Upload& d) {
                        VkBufferImageCopy region{};
                        region.bufferOffset = offset;
                        region.imageSubresource = {VK_IMAGE_ASPECT_DEPTH_BIT, 0, 0, 1};
                        region.imageExtent = {size.x, size.y, 1};
                        ctx.fn().vkCmdCopyBufferToImage(pc.cmd(), pc.buffer(d.src).buffer, pc.image(d.depth).image,
                                                        VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL, 1, &region);
                    })
                .depth;
        };
        graph::ImageHandle pyramid = pass.add(g, pf, upload("depth", 0), size);
        if (updated) pyramid = pass.add(g, pf, upload("depth_updated", depth.size() * 4), size, pyramid, changed);
        passes::addReadbackPass(g, pf, "pyramid", pyramid, readback);
        g.compile();
        vk::CommandRunner runner(ctx);
        VkCommandBuffer cmd = runner.begin(0);
        backend.beginFrame(0);
        g.execute(backend, cmd, 0);
        runner.submit();
        runner.waitIdle();
        const float* p = static_cast<const float*>(readback.physical().mapped);
        result.assign(p, p + size_t(atlas.x) * atlas.y * 2);
        staging.release();
        readback.release();
    }
    return result;
}

// Compares a GPU atlas with the CPU reduction of `depth`, level by level.
void expectPyramid(const std::vector<float>& atlas, const std::vector<float>& depth, glm::uvec2 size, bool reversedZ) {
    std::vector<glm::uvec2> levelSizes;
    const auto ref = cpuPyramid(depth, size, reversedZ, levelSizes);
    ASSERT_EQ(levelSizes.size(), passes::minmaxLevelCount(size));
    const glm::uvec2 extent = passes::minmaxAtlasExtent(size);
    size_t mismatches = 0;
    uint32_t originY = 0;
    for (size_t k = 0; k < ref.size(); ++k) {
        const glm::uvec2 origin = k == 0 ? glm::uvec2(0) : glm::uvec2(levelSizes[0].x, originY);
        if (k > 0) originY += levelSizes[k].y;
        ASSERT_LE(origin.x + levelSizes[k].x, extent.x);
        ASSERT_LE(origin.y + levelSizes[k].y, extent.y);
        for (uint32_t y = 0; y < levelSizes[k].y; ++y)
            for (uint32_t x = 0; x < levelSizes[k].x; ++x) {
                const size_t a = (size_t(origin.y + y) * extent.x + origin.x + x) * 2;
                const MinMax& r = ref[k][size_t(y) * levelSizes[k].x + x];
                if (atlas[a] != r.lo || atlas[a + 1] != r.hi) {
                    if (mismatches++ < 5)
                        ADD_FAILURE() << "level " << k << " texel (" << x << ", " << y << "): gpu (" << atlas[a] << ", "
                                      << atlas[a + 1] << ") cpu (" << r.lo << ", " << r.hi << ")";
                }
            }
    }
    EXPECT_EQ(mismatches, 0u);
    EXPECT_EQ(levelSizes.back(), glm::uvec2(1u));
}

class ShadowMinMax : public GpuTest, public ::testing::WithParamInterface<std::tuple<glm::uvec2, bool>> {};

std::vector<float> randomDepth(std::mt19937& rng, glm::uvec2 size, bool reversedZ) {
    std::uniform_real_distribution<float> u(0.0f, 1.0f);
    std::vector<float> depth(size_t(size.x) * size.y);
    for (float& d : depth) d = u(rng) < 0.3f ? (reversedZ ? 0.0f : 1.0f) : u(rng);  // cleared texels too
    return depth;
}

TEST_P(ShadowMinMax, MatchesTheCpuReduction) {
    const auto [size, reversedZ] = GetParam();
    std::mt19937 rng(size.x * 131u + size.y);
    const std::vector<float> depth = randomDepth(rng, size, reversedZ);
    expectPyramid(gpuPyramid(depth, size, reversedZ), depth, size, reversedZ);
}

// An update over the texels that changed equals a whole build of the new map: a rectangle inside, one on
// the last row and column (whose footprints reach the border), and the whole map.
TEST_P(ShadowMinMax, UpdateOverChangedTexelsEqualsAWholeBuild) {
    const auto [size, reversedZ] = GetParam();
    std::mt19937 rng(size.x * 7u + size.y * 3u);
    const std::vector<float> depth = randomDepth(rng, size, reversedZ);
    const glm::uvec2 last = size - 1u;
    for (const passes::MapTexelRect rect : {passes::MapTexelRect{size / 3u, glm::min(size / 3u + size / 4u, last)},
                                            passes::MapTexelRect{size - glm::max(size / 5u, glm::uvec2(1u)), last},
                                            passes::MapTexelRect{{0u, 0u}, last}}) {
        SCOPED_TRACE("texels (" + std::to_string(rect.first.x) + ", " + std::to_string(rect.first.y) + ") .. (" +
                     std::to_string(rect.last.x) + ", " + std::to_string(rect.last.y) + ")");
        std::vector<float> updated = depth;
        const std::vector<float> fresh = randomDepth(rng, size, reversedZ);
        size_t differing = 0;
        for (uint32_t y = rect.first.y; y <= rect.last.y; ++y)
            for (uint32_t x = rect.first.x; x <= rect.last.x; ++x) {
                const size_t i = size_t(y) * size.x + x;
                updated[i] = fresh[i];
                differing += updated[i] != depth[i];
            }
        ASSERT_GT(differing, 0u);  // the update has something to do
        expectPyramid(gpuPyramid(depth, size, reversedZ, &updated, &rect), updated, size, reversedZ);
    }
}

INSTANTIATE_TEST_SUITE_P(Sizes, ShadowMinMax,
                         ::testing::Values(std::tuple{glm::uvec2(16, 16), false}, std::tuple{glm::uvec2(17, 17), false},
                                           std::tuple{glm::uvec2(100, 37), false}, std::tuple{glm::uvec2(1, 1), false},
                                           std::tuple{glm::uvec2(64, 64), true}, std::tuple{glm::uvec2(33, 70), true}),
                         [](const ::testing::TestParamInfo<std::tuple<glm::uvec2, bool>>& p) {
                             const glm::uvec2 s = std::get<0>(p.param);
                             return std::to_string(s.x) + "x" + std::to_string(s.y) +
                                    (std::get<1>(p.param) ? "_reversedZ" : "");
                         });

}  // namespace
}  // namespace tavs::test
