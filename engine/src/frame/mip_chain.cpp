#include "frame/mip_chain.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstring>

namespace tavs::frame {
namespace {

// IEC 61966-2-1 transfer functions.
float srgbToLinear(float c) { return c <= 0.04045f ? c / 12.92f : std::pow((c + 0.055f) / 1.055f, 2.4f); }
float linearToSrgb(float c) { return c <= 0.0031308f ? c * 12.92f : 1.055f * std::pow(c, 1.0f / 2.4f) - 0.055f; }

const std::array<float, 256>& decodeTable() {
    static const std::array<float, 256> table = [] {
        std::array<float, 256> t{};
        for (int i = 0; i < 256; ++i) t[size_t(i)] = srgbToLinear(float(i) / 255.0f);
        return t;
    }();
    return table;
}

uint8_t quantize(float v) { return uint8_t(std::lround(std::clamp(v, 0.0f, 1.0f) * 255.0f)); }

}  // namespace

MipChain buildSrgbMipChain(const uint8_t* rgba, uint32_t width, uint32_t height, uint32_t levels) {
    const uint32_t full = 1 + uint32_t(std::floor(std::log2(double(std::max(width, height)))));
    const uint32_t count = levels == 0 ? full : std::min(levels, full);
    MipChain chain;
    size_t total = 0;
    for (uint32_t l = 0, w = width, h = height; l < count; ++l, w = std::max(1u, w / 2), h = std::max(1u, h / 2)) {
        chain.levels.push_back({w, h, total});
        total += size_t(w) * h * 4;
    }
    chain.texels.resize(total);
    std::memcpy(chain.texels.data(), rgba, size_t(width) * height * 4);
    const auto& decode = decodeTable();
    for (uint32_t l = 1; l < count; ++l) {
        const MipLevel& src = chain.levels[l - 1];
        const MipLevel& dst = chain.levels[l];
        const uint8_t* s = chain.texels.data() + src.offset;
        uint8_t* d = chain.texels.data() + dst.offset;
        for (uint32_t y = 0; y < dst.height; ++y)
            for (uint32_t x = 0; x < dst.width; ++x) {
                // The 2x2 block above (clamped: a side of 1 texel stays 1 texel).
                const uint32_t x0 = std::min(2 * x, src.width - 1), x1 = std::min(2 * x + 1, src.width - 1);
                const uint32_t y0 = std::min(2 * y, src.height - 1), y1 = std::min(2 * y + 1, src.height - 1);
                float sum[4] = {0, 0, 0, 0};
                for (uint32_t sy : {y0, y1})
                    for (uint32_t sx : {x0, x1}) {
                        const uint8_t* p = s + (size_t(sy) * src.width + sx) * 4;
                        for (int c = 0; c < 3; ++c) sum[c] += decode[p[c]];
                        sum[3] += float(p[3]) / 255.0f;
                    }
                uint8_t* q = d + (size_t(y) * dst.width + x) * 4;
                for (int c = 0; c < 3; ++c) q[c] = quantize(linearToSrgb(sum[c] * 0.25f));
                q[3] = quantize(sum[3] * 0.25f);
            }
    }
    return chain;
}

}  // namespace tavs::frame
