#include "glyphs.h"

namespace lab {

namespace {

// The code point at text[i], advancing i; U+FFFD where the bytes are not UTF-8.
char32_t decode(std::string_view text, std::size_t& i) {
  const auto byte = [&](std::size_t k) { return static_cast<unsigned char>(text[k]); };
  const unsigned char b = byte(i++);
  const int more = b < 0x80 ? 0 : (b >> 5) == 0x6 ? 1 : (b >> 4) == 0xE ? 2 : (b >> 3) == 0x1E ? 3 : -1;
  if (more < 0) return 0xFFFD;
  char32_t c = more == 0 ? b : b & (0x3F >> more);
  for (int k = 0; k < more; ++k, ++i) {
    if (i >= text.size() || (byte(i) >> 6) != 0x2) return 0xFFFD;
    c = (c << 6) | (byte(i) & 0x3F);
  }
  return c;
}

}  // namespace

std::vector<char32_t> codePoints(std::string_view text) {
  std::vector<char32_t> out;
  for (std::size_t i = 0; i < text.size();) out.push_back(decode(text, i));
  return out;
}

std::optional<char32_t> firstOutsideGlyphRanges(std::string_view text) {
  for (const char32_t c : codePoints(text)) {
    if (c == '\n') continue;
    bool inside = false;
    for (std::size_t r = 0; kGlyphRanges[r] != 0; r += 2)
      inside = inside || (c >= kGlyphRanges[r] && c <= kGlyphRanges[r + 1]);
    if (!inside) return c;
  }
  return std::nullopt;
}

}  // namespace lab
