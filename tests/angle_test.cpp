// angleOf, the libm-free atan2 of the kernels, against a long-double reference.
#include "angle.h"

#include <cmath>
#include <numbers>

#include <gtest/gtest.h>

#include "random.h"

namespace ddg {
namespace {

// |x − ref| in units in the last place of the double nearest ref.
double ulpsFrom(double x, long double ref) {
  const double r = double(ref);
  const double ulp = std::nextafter(std::abs(r), INFINITY) - std::abs(r);
  return double(std::fabs((long double)x - ref) / ulp);
}

TEST(Angle, WithinTwoAndAHalfUlpOfTheReferenceEverywhere) {
  Random rng(5);
  double worst = 0.0;
  for (int i = 0; i < 400000; ++i) {
    // Directions in every octant the kernels meet, over sixty binary orders of magnitude of scale
    // and of aspect (tiny and near-straight angles included).
    const double y = std::ldexp(rng.uniform(0.0, 1.0), int(rng.next() % 60) - 30);
    const double x = std::ldexp(rng.uniform(-1.0, 1.0), int(rng.next() % 60) - 30);
    const double ulps = ulpsFrom(angleOf(y, x), atan2l((long double)y, (long double)x));
    worst = std::max(worst, ulps);
    ASSERT_LT(ulps, 2.5) << "y " << y << " x " << x;
  }
  EXPECT_GT(worst, 0.0);  // the sampling reaches inexact results
}

TEST(Angle, AxesAndTheOrigin) {
  EXPECT_EQ(angleOf(0.0, 1.0), 0.0);
  EXPECT_EQ(angleOf(0.0, 0.0), 0.0);  // no NaN where the direction is undefined
  EXPECT_NEAR(angleOf(1.0, 0.0), std::numbers::pi / 2, 1e-16);
  EXPECT_NEAR(angleOf(0.0, -2.0), std::numbers::pi, 4e-16);
  EXPECT_NEAR(angleOf(1.0, 1.0), std::numbers::pi / 4, 1e-16);
  EXPECT_NEAR(angleOf(1.0, -1.0), 3 * std::numbers::pi / 4, 4e-16);
}

TEST(Angle, TinyAnglesKeepTheirRelativePrecision) {
  // Where acos would have lost half the digits: atan2(ε, 1) = ε (1 − ε²/3 + ε⁴/5 …).
  for (double eps : {1e-3, 1e-8, 1e-12, 1e-200})
    EXPECT_NEAR(angleOf(eps, 1.0) / eps, 1.0 - eps * eps / 3 + eps * eps * eps * eps / 5, 3e-16) << eps;
  // and the straight angle from the other side: π − ε.
  EXPECT_NEAR(angleOf(1e-9, -1.0), std::numbers::pi - 1e-9, 5e-16);
}

}  // namespace
}  // namespace ddg
