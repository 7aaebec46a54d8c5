#pragma once
// Helpers shared by the tests: random meshes, finite differences, angle checks.

#include <cmath>
#include <functional>
#include <numbers>

#include <gtest/gtest.h>
#include <glm/geometric.hpp>

#include "geometry.h"
#include "mesh.h"
#include "random.h"
#include "shapes.h"
#include "tessellation.h"

namespace ddg::test {

inline double degrees(const Vec3& a, const Vec3& b) { return angleBetween(a, b) * 180.0 / std::numbers::pi; }

//! A vector of three uniform coordinates in [lo, hi), drawn x, y, z in that order (a constructor
//! call's arguments are unsequenced, so Vec3(u(), u(), u()) may differ between compilers).
inline Vec3 uniformVector(Random& rng, double lo, double hi) {
  Vec3 v;
  for (int k = 0; k < 3; ++k) v[k] = rng.uniform(lo, hi);
  return v;
}

//! Moves every vertex by a random offset of up to `amount` in each coordinate.
inline void jitter(PolygonSoup& soup, double amount, std::uint64_t seed) {
  Random rng(seed);
  for (Vec3& p : soup.positions) p += uniformVector(rng, -amount, amount);
}

//! An irregular closed triangle mesh with every vertex on the sphere of radius r (centre c).
inline PolygonSoup irregularSphere(int level, double r, std::uint64_t seed, const Vec3& c = Vec3(0.0)) {
  PolygonSoup s = ddg::irregularSphere(level, seed);
  for (Vec3& p : s.positions) p = c + r * p;
  return s;
}

//! Central finite-difference gradient of f with respect to vertex v's position.
inline Vec3 finiteDifferenceGradient(SurfaceMesh& mesh, Index v, const std::function<double(const SurfaceMesh&)>& f,
                                     double h) {
  const Vec3 p = mesh.position(v);
  Vec3 g(0.0);
  for (int k = 0; k < 3; ++k) {
    Vec3 d(0.0);
    d[k] = h;
    mesh.setPosition(v, p + d);
    const double plus = f(mesh);
    mesh.setPosition(v, p - d);
    const double minus = f(mesh);
    g[k] = (plus - minus) / (2.0 * h);
  }
  mesh.setPosition(v, p);
  return g;
}

//! |a − b| / |b|
inline double relativeError(const Vec3& a, const Vec3& b) { return glm::length(a - b) / glm::length(b); }

}  // namespace ddg::test
