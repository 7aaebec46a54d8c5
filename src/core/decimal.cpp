#include "decimal.h"

#include <cstdint>

namespace ddg {

std::optional<double> readShortDecimal(std::string_view text) {
  // Powers of ten that doubles hold exactly.
  static constexpr double kPow10[] = {1e0,  1e1,  1e2,  1e3,  1e4,  1e5,  1e6,  1e7,  1e8,  1e9,  1e10, 1e11,
                                      1e12, 1e13, 1e14, 1e15, 1e16, 1e17, 1e18, 1e19, 1e20, 1e21, 1e22};
  constexpr std::uint64_t kExactIntegers = std::uint64_t(1) << 53;
  std::size_t i = 0;
  const bool negative = i < text.size() && text[i] == '-';
  if (i < text.size() && (text[i] == '-' || text[i] == '+')) ++i;
  std::uint64_t digits = 0;  // the significant digits, as an integer
  int significant = 0, exponent = 0, seen = 0;
  bool point = false;
  for (; i < text.size(); ++i) {
    const char c = text[i];
    if (c == '.' && !point) {
      point = true;
      continue;
    }
    if (c < '0' || c > '9') break;
    ++seen;
    if (digits == 0 && c == '0') {  // leading zeros carry no digit, only the point's place
      if (point) --exponent;
      continue;
    }
    if (++significant > 19) return std::nullopt;  // past what 64 bits hold
    digits = 10 * digits + std::uint64_t(c - '0');
    if (point) --exponent;
  }
  if (seen == 0) return std::nullopt;
  if (i < text.size() && (text[i] == 'e' || text[i] == 'E')) {
    ++i;
    const bool down = i < text.size() && text[i] == '-';
    if (i < text.size() && (text[i] == '-' || text[i] == '+')) ++i;
    int e = 0, expDigits = 0;
    for (; i < text.size() && text[i] >= '0' && text[i] <= '9'; ++i, ++expDigits)
      if (e < 10000) e = 10 * e + (text[i] - '0');
    if (expDigits == 0) return std::nullopt;
    exponent += down ? -e : e;
  }
  if (i != text.size()) return std::nullopt;
  if (digits == 0) return negative ? -0.0 : 0.0;
  if (digits > kExactIntegers || exponent < -22 || exponent > 22) return std::nullopt;
  // One correctly rounded operation on exact operands: the nearest double, as strtod gives.
  const double w = double(digits);
  const double x = exponent >= 0 ? w * kPow10[exponent] : w / kPow10[-exponent];
  return negative ? -x : x;
}

}  // namespace ddg
