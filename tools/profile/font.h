// A tiny 5x7 bitmap font for the PNG plot (no font library on the box, and the plot needs only labels).
#pragma once
#include <cstdint>

namespace tavs::profile {

constexpr int kGlyphWidth = 5, kGlyphHeight = 7, kGlyphAdvance = 6;
// Seven rows of five bits (bit 4 = leftmost); unknown characters draw as '?'.
const uint8_t* glyphRows(char c);

}  // namespace tavs::profile
