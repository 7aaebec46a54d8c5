// readShortDecimal: strtod's answer to the bit where it answers, and nothing where it cannot.
#include "decimal.h"

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <string>

#include <gtest/gtest.h>

#include "random.h"

namespace ddg {
namespace {

double strtodOf(const std::string& s) { return std::strtod(s.c_str(), nullptr); }

// Where readShortDecimal answers, its answer is strtod's, bit for bit (signed zeros included).
bool sameAsStrtod(const std::string& s) {
  const auto x = readShortDecimal(s);
  if (!x) return false;
  const double y = strtodOf(s);
  EXPECT_EQ(std::memcmp(&*x, &y, sizeof y), 0) << s << ": " << *x << " vs " << y;
  return true;
}

TEST(Decimal, ShortNumbersAreStrtodsToTheBit) {
  Random rng(11);
  char buf[64];
  int fixed = 0, fixedRead = 0, scientificRead = 0;
  for (int i = 0; i < 300000; ++i) {
    const double v = rng.uniform(-1.0, 1.0) * std::pow(10.0, int(rng.next() % 12) - 6);
    std::snprintf(buf, sizeof buf, "%.*f", int(rng.next() % 10), v);  // as scanners write them
    ++fixed, fixedRead += sameAsStrtod(buf);
    std::snprintf(buf, sizeof buf, "%.*e", int(rng.next() % 15), v);  // with exponents (some beyond 10^±22 in effect)
    scientificRead += sameAsStrtod(buf);
  }
  EXPECT_EQ(fixedRead, fixed);  // up to nine decimals of numbers below 10^6: always the fast path
  EXPECT_GT(scientificRead, 150000);
  for (const char* s : {"0", "-0", "+0.000", "1", "-1.5", "0.1", "3.", ".5", "-.25", "007", "1e22", "1e-22", "123456789012345e-22",
                        "9007199254740992", "4.9e1", "1E+3", "2.5e-0"})
    EXPECT_TRUE(sameAsStrtod(s)) << s;
}

TEST(Decimal, WhatItCannotReadExactlyIsLeftToStrtod) {
  // Seventeen significant digits (above 2^53), exponents beyond 22, special values, junk.
  for (const char* s : {"0.12345678901234567", "9007199254740993", "1e23", "1e-23", "nan", "inf", "-inf", "0x1p3", "", "-", ".", "1e",
                        "1e+", "1.2.3", "12abc", "1,5", "--1"})
    EXPECT_FALSE(readShortDecimal(s).has_value()) << s;
}

}  // namespace
}  // namespace ddg
