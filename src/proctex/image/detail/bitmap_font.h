#pragma once
// A 5x7 pixel font for plot labels: digits, letters, and the punctuation numbers and axis
// titles need. Drawn at integer scales, so no anti-aliasing is needed.
#include <array>
#include <cstdint>
#include <string_view>

namespace proctex::image::detail {

inline constexpr int kGlyphWidth = 5;
inline constexpr int kGlyphHeight = 7;
inline constexpr int kGlyphAdvance = kGlyphWidth + 1;  // one column of spacing

// Seven rows, top first; bit 4 (0x10) is the leftmost column. Characters without a glyph are
// drawn as '?'.
using Glyph = std::array<std::uint8_t, kGlyphHeight>;
const Glyph& glyph(char c);

// Width in font pixels (before scaling) of `text` on one line.
inline int text_width(std::string_view text) {
  return text.empty() ? 0 : static_cast<int>(text.size()) * kGlyphAdvance - 1;
}

}  // namespace proctex::image::detail
