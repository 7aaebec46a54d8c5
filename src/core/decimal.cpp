#include "decimal.h"

#include <cmath>
#include <cstdint>

namespace ddg {

namespace {

__extension__ typedef unsigned __int128 Wide;  // GCC and Clang (natively and in WebAssembly)

int bitLength(Wide x) {
  const std::uint64_t high = std::uint64_t(x >> 64);
  return high ? 128 - __builtin_clzll(high) : 64 - __builtin_clzll(std::uint64_t(x));
}

// The double nearest q·2^binaryExponent (q > 0), ties to even; `inexact` says the true value is a
// little above q (a nonzero remainder was dropped). No overflow or underflow in the ranges used here.
double roundToDouble(Wide q, bool inexact, int binaryExponent) {
  const int drop = bitLength(q) - 53;
  if (drop <= 0) return std::ldexp(double(std::uint64_t(q)), binaryExponent);  // exact (and then not inexact)
  Wide kept = q >> drop;
  const Wide rest = q & ((Wide(1) << drop) - 1), half = Wide(1) << (drop - 1);
  if (rest > half || (rest == half && (inexact || (kept & 1)))) ++kept;  // 2^53 after a carry is still exact
  return std::ldexp(double(std::uint64_t(kept)), binaryExponent + drop);
}

constexpr std::uint64_t pow10Integer(int k) {
  std::uint64_t p = 1;
  while (k-- > 0) p *= 10;
  return p;
}

}  // namespace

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
  double x = 0.0;
  if (digits <= kExactIntegers && exponent >= -22 && exponent <= 22) {
    // One correctly rounded operation on exact operands: the nearest double, as strtod gives.
    const double w = double(digits);
    x = exponent >= 0 ? w * kPow10[exponent] : w / kPow10[-exponent];
  } else if (exponent >= 0 && exponent <= 19) {
    x = roundToDouble(Wide(digits) * pow10Integer(exponent), false, 0);  // < 2^64 · 10^19 < 2^128: exact
  } else if (exponent < 0 && exponent >= -19) {
    // digits / 10^k: the digits shifted up to bit 127 make a quotient of at least 64 bits, and the
    // remainder says whether anything was cut off below them.
    const std::uint64_t divisor = pow10Integer(-exponent);
    const int shift = 64 + __builtin_clzll(digits);
    const Wide numerator = Wide(digits) << shift;
    x = roundToDouble(numerator / divisor, numerator % divisor != 0, -shift);
  } else {
    return std::nullopt;
  }
  return negative ? -x : x;
}

}  // namespace ddg
