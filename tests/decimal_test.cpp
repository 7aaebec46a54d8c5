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
  for (const char* s : {"0", "-0", "+0.000", "1", "-1.5", "0.1", "3.", ".5", "-.25", "007", "1e22", "1e-22",
                        "123456789012345e-22", "9007199254740992", "4.9e1", "1E+3", "2.5e-0"})
    EXPECT_TRUE(sameAsStrtod(s)) << s;
}

TEST(Decimal, SeventeenDigitsAreStrtodsToTheBit) {
  // What %.17g writes (normals-lab's own files, round trips) and longer, up to 19 digits.
  Random rng(12);
  char buf[64];
  int inRange = 0, inRangeRead = 0, scientificRead = 0;
  for (int i = 0; i < 300000; ++i) {
    const double v = rng.uniform(-1.0, 1.0) * std::pow(10.0, int(rng.next() % 18) - 2);  // 10^-3 .. 10^15
    std::snprintf(buf, sizeof buf, "%.*g", 17 + int(rng.next() % 3), v);
    if (std::abs(v) >= 0.1) ++inRange, inRangeRead += sameAsStrtod(buf);
    std::snprintf(buf, sizeof buf, "%.*e", 15 + int(rng.next() % 4), v * std::pow(10.0, int(rng.next() % 9) - 4));
    scientificRead += sameAsStrtod(buf);
  }
  EXPECT_EQ(inRangeRead, inRange);  // 17 to 19 digits of numbers from 0.1 up (10^-19 at most): always without strtod
  EXPECT_GT(scientificRead, 200000);
  // Decimals within 10^-19 of the midpoint between two doubles: which side they fall on is decided
  // by digits far below the last bit kept (and by the remainder of the division).
  int nearTiesRead = 0;
  for (int i = 0; i < 200000; ++i) {
    const double v = rng.uniform(0.1, 1.0) * std::pow(10.0, int(rng.next() % 15));
    const long double midpoint = (static_cast<long double>(v) + static_cast<long double>(std::nextafter(v, 2 * v))) / 2;
    std::snprintf(buf, sizeof buf, "%.*Lg", 18 + int(rng.next() % 2), midpoint);
    nearTiesRead += sameAsStrtod(buf);
  }
  EXPECT_EQ(nearTiesRead, 200000);
  // Exact ties between two doubles go to the even one (the integer and the divided paths), and the
  // ends of the ranges.
  for (const char* s :
       {"9007199254740993", "9007199254740995", "18014398509481986", "18014398509481990", "4503599627370497.5",
        "4503599627370498.5", "45035996273704975e-1", "-2251799813685248.25", "2251799813685248.75",
        "0.30000000000000004", "9999999999999999999", "9999999999999999999e19", "1e-19", "9999999999999999999e-19",
        "1234567890123456789e-19", "0.12345678901234567", "1.7976931348623157e19"})
    EXPECT_TRUE(sameAsStrtod(s)) << s;
}

TEST(Decimal, WhatItCannotReadExactlyIsLeftToStrtod) {
  // Twenty significant digits, long digits beyond 10^±19, short ones beyond 10^±22, special values, junk.
  for (const char* s :
       {"18446744073709551615", "4503599627370497.5000001", "1.2345678901234567e-05", "12345678901234567e20", "1e23",
        "1e-23", "nan", "inf", "-inf", "0x1p3", "", "-", ".", "1e", "1e+", "1.2.3", "12abc", "1,5", "--1"})
    EXPECT_FALSE(readShortDecimal(s).has_value()) << s;
}

}  // namespace
}  // namespace ddg
