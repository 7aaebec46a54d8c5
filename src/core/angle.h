#pragma once
//! The angle of a direction, atan2(y, x) for y ≥ 0, without a libm call: straight-line code the
//! compiler vectorises, accurate to 2 ulp against a long-double reference (tests/angle_test.cpp).
//!
//! The ratio of the smaller to the larger of y and |x| lies in [0, 1]; above tan(π/8) it is mapped to
//! (a − b)/(a + b) (the angle less π/4), so one division gives a z with |z| ≤ tan(π/8), where
//! atan z = z g(z²) with g a degree-10 polynomial (near-minimax, relative error 3.5e-17; the
//! coefficients come from tools/atan_coefficients.py 11). Quadrants are restored by subtracting from
//! π/2 and π, each held as two doubles so the constant's rounding does not show.

namespace ddg {

//! atan2(y, x) ∈ [0, π] for finite y ≥ 0 and x; 0 when both are zero.
[[gnu::always_inline]] inline double angleOf(double y, double x) {  // inlined, so loops calling it vectorise
  constexpr double kTanPiOver8 = 0.41421356237309503;               // √2 − 1
  constexpr double kPiOver4 = 0.78539816339744828, kPiOver4Low = 3.0616169978683830e-17;
  constexpr double kPiOver2 = 1.5707963267948966, kPiOver2Low = 6.1232339957367660e-17;
  constexpr double kPi = 3.1415926535897931, kPiLow = 1.2246467991473532e-16;
  const double ax = x < 0.0 ? -x : x;
  const bool steep = y > ax;  // the angle from the y axis is the smaller one
  const double a = steep ? ax : y, b = steep ? y : ax;
  const bool wide = a > kTanPiOver8 * b;
  const double num = wide ? a - b : a, den = wide ? a + b : b;
  const double z = num / (den > 0.0 ? den : 1.0);  // a select, not a branch: keeps the loop vectorisable
  const double s = z * z;
  // Estrin's scheme: the same polynomial as pairs (c_k + c_{k+1} s) joined by s², s⁴, s⁸ — a
  // dependency chain of 7 operations instead of Horner's 18.
  const double s2 = s * s, s4 = s2 * s2, s8 = s4 * s4;
  const double q0 = -0.33333333333328441 + 0.19999999998855111 * s, q1 = -0.14285714180976467 + 0.11111106180455946 * s;
  const double q2 = -0.090907730748084142 + 0.076899534963068575 * s,
               q3 = -0.066402339304294081 + 0.056883492268090106 * s;
  const double q4 = -0.043480522157164622 + 0.021135373157693246 * s;
  const double p = ((q0 + q1 * s2) + (q2 + q3 * s2) * s4) + q4 * s8;
  double r = z + z * (s * p);  // atan z; the leading coefficient 1 is exact
  r = wide ? kPiOver4 + (r + kPiOver4Low) : r;
  r = steep ? kPiOver2 - r + kPiOver2Low : r;
  r = x < 0.0 ? kPi - r + kPiLow : r;
  return r;
}

}  // namespace ddg
