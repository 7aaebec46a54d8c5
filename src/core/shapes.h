#pragma once
//! Procedural meshes whose geometry is known exactly (for tests, the teaching set and the app).

#include <cstdint>

#include "mesh.h"

namespace ddg {

//! How a grid of quads is split into triangles.
enum class Diagonals { Regular, Alternating, Random };

//! Icosahedron subdivided `level` times (each triangle into four), vertices on the sphere of radius r.
PolygonSoup icosphere(int level, double radius = 1.0);
//! An icosphere whose vertices are moved at random (seeded) and projected back onto the unit sphere,
//! with an eighth of its edges flipped: irregular triangles, every vertex still on the sphere (where
//! the sphere-inscribed normal is exact).
PolygonSoup irregularSphere(int level, std::uint64_t seed);
//! The unit square [0,1]² in z = 0 as an nx × ny grid, of quads or of triangles.
PolygonSoup gridPlane(int nx, int ny, bool quads, Diagonals diagonals = Diagonals::Regular, std::uint64_t seed = 1);
//! The cube [−1,1]³, each face an n × n grid split into triangles by `diagonals` (quads if `quads`).
PolygonSoup cube(int n, bool quads, Diagonals diagonals = Diagonals::Random, std::uint64_t seed = 1);

}  // namespace ddg
