#pragma once
//! Procedural meshes whose geometry is known exactly (for tests, the teaching set and the app).

#include <cstdint>

#include "mesh.h"

namespace ddg {

//! How a grid of quads is split into triangles.
enum class Diagonals { Regular, Alternating, Random };

//! Icosahedron subdivided `level` times (each triangle into four), vertices on the sphere of radius r.
PolygonSoup icosphere(int level, double radius = 1.0);
//! An icosphere subdivided `level` times with each vertex moved at random (seeded) within the tangent
//! plane, up to 0.3 edge lengths, and projected back onto the unit sphere; connectivity unchanged.
PolygonSoup jitteredIcosphere(int level, std::uint64_t seed);
//! An icosphere whose vertices are moved at random (seeded) and projected back onto the unit sphere,
//! with an eighth of its edges flipped: irregular triangles, every vertex still on the sphere (where
//! the sphere-inscribed normal is exact).
PolygonSoup irregularSphere(int level, std::uint64_t seed);
//! The unit square [0,1]² in z = 0 as an nx × ny grid, of quads or of triangles.
PolygonSoup gridPlane(int nx, int ny, bool quads, Diagonals diagonals = Diagonals::Regular, std::uint64_t seed = 1);
//! The cube [−1,1]³, each face an n × n grid split into triangles by `diagonals` (quads if `quads`).
PolygonSoup cube(int n, bool quads, Diagonals diagonals = Diagonals::Random, std::uint64_t seed = 1);

//! A patch spanning the circle of n points in z = 0: `rings` rings of quads shrinking to an apex,
//! ring k at height lift(r_k) (r from 1 at the boundary to 0 at the apex). Flat when lift is 0, a dome
//! otherwise: the boundary loop is the same (Exercise 2.2).
PolygonSoup diskPatch(int n, int rings, double (*lift)(double r));
//! One vertex at (0, 0, height) joined to a ring of `valence` points on the unit circle: a one-ring.
PolygonSoup oneRing(int valence, double height);

}  // namespace ddg
