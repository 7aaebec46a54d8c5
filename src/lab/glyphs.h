#pragma once
//! The characters the panel's font is rasterised with: Latin-1, Greek, punctuation, super- and
//! subscripts, number forms (⅓), arrows and the mathematical operators, so that formulas are written
//! with their symbols.

#include <cstdint>
#include <optional>
#include <string_view>
#include <vector>

namespace lab {

//! Pairs of first and last code points, ending in 0 (as ImGui's glyph ranges are given).
inline constexpr std::uint16_t kGlyphRanges[] = {0x0020, 0x00FF, 0x0370, 0x03FF, 0x2000, 0x206F, 0x2070,
                                                 0x209F, 0x2150, 0x21FF, 0x2200, 0x22FF, 0};

//! The code points of UTF-8 `text`, in order; U+FFFD for bytes that are not UTF-8.
std::vector<char32_t> codePoints(std::string_view text);
//! The first code point of UTF-8 `text` outside kGlyphRanges (or not valid UTF-8: U+FFFD), if any,
//! other than a line break.
std::optional<char32_t> firstOutsideGlyphRanges(std::string_view text);

}  // namespace lab
