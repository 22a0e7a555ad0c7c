#pragma once
// A 5x7 bitmap font for labelling diagnostic pictures (benchmark plots): digits, letters
// (lower case drawn as upper case) and the punctuation numbers and names need. No font
// library is worth depending on for axis labels.
#include <string_view>

#include "render/image.hpp"

namespace bowc {

inline constexpr int kGlyphWidth = 5, kGlyphHeight = 7, kGlyphAdvance = 6;

// Draws text with its top-left corner at (x, y), each font pixel `scale` image pixels.
// Characters without a glyph are drawn as a hollow box.
void draw_text(Image& img, int x, int y, std::string_view text, Rgb colour, int scale = 1);
int text_width(std::string_view text, int scale = 1);

}  // namespace bowc
