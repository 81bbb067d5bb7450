// The mip chain of an 8-bit RGBA texture whose colour is sRGB-encoded (base-colour textures): each level
// is the 2x2 box average of the one above, taken on linear colour (decoded, averaged, re-encoded) and
// linear alpha, so minified textures keep their brightness. Levels down to 1x1, packed one after another.
#pragma once
#include <cstddef>
#include <cstdint>
#include <vector>

namespace tavs::frame {

struct MipLevel {
    uint32_t width = 0, height = 0;
    size_t offset = 0;  // bytes into MipChain::texels
};

struct MipChain {
    std::vector<uint8_t> texels;
    std::vector<MipLevel> levels;  // levels[0] is the given image
};

// `levels`: how many to build (0: the full chain down to 1x1).
MipChain buildSrgbMipChain(const uint8_t* rgba, uint32_t width, uint32_t height, uint32_t levels = 0);

}  // namespace tavs::frame
