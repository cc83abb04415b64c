// shadecheck's own 5x7 pixel font, for the heat map's labels and legend.
#pragma once

#include <string_view>

#include "report/canvas.h"

namespace shadecheck::report {

// Each glyph is 5x7 font pixels drawn as scale x scale blocks, advancing 6 font pixels
// (one blank column between characters). The font covers what the heat map writes:
// digits, the letters of its words, space and - + . , | ( ) /. Other characters are
// drawn as a hollow box, so a missing glyph shows instead of vanishing.
inline constexpr int glyphWidth = 5;
inline constexpr int glyphHeight = 7;
inline constexpr int glyphAdvance = 6;

bool hasGlyph(char c);

// Width in canvas pixels of text at this scale, without a trailing blank column.
int textWidth(std::string_view text, int scale);

// Draws text with its top-left corner at (x, y); only the glyphs' set pixels are drawn.
void drawText(Canvas& canvas, int x, int y, std::string_view text, int scale, image::Rgb8 color);

}  // namespace shadecheck::report
