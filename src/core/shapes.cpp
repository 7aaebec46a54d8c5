#include "shapes.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <map>
#include <numbers>

#include <glm/geometric.hpp>

#include "random.h"
#include "surfaces.h"
#include "tessellation.h"

namespace ddg {

PolygonSoup icosphere(int level, double radius) {
  const double t = (1.0 + std::sqrt(5.0)) / 2.0;
  PolygonSoup s;
  for (const Vec3& p :
       {Vec3(-1, t, 0), Vec3(1, t, 0), Vec3(-1, -t, 0), Vec3(1, -t, 0), Vec3(0, -1, t), Vec3(0, 1, t), Vec3(0, -1, -t),
        Vec3(0, 1, -t), Vec3(t, 0, -1), Vec3(t, 0, 1), Vec3(-t, 0, -1), Vec3(-t, 0, 1)})
    s.positions.push_back(glm::normalize(p));
  std::vector<std::array<Index, 3>> tris = {{0, 11, 5}, {0, 5, 1},  {0, 1, 7},   {0, 7, 10}, {0, 10, 11},
                                            {1, 5, 9},  {5, 11, 4}, {11, 10, 2}, {10, 7, 6}, {7, 1, 8},
                                            {3, 9, 4},  {3, 4, 2},  {3, 2, 6},   {3, 6, 8},  {3, 8, 9},
                                            {4, 9, 5},  {2, 4, 11}, {6, 2, 10},  {8, 6, 7},  {9, 8, 1}};
  for (int l = 0; l < level; ++l) {
    std::map<std::pair<Index, Index>, Index> midpoint;
    auto mid = [&](Index a, Index b) {
      const auto key = std::minmax(a, b);
      auto [it, fresh] = midpoint.try_emplace({key.first, key.second}, Index(s.positions.size()));
      if (fresh) s.positions.push_back(glm::normalize(s.positions[a] + s.positions[b]));
      return it->second;
    };
    std::vector<std::array<Index, 3>> finer;
    finer.reserve(tris.size() * 4);
    for (const auto& [a, b, c] : tris) {
      const Index ab = mid(a, b), bc = mid(b, c), ca = mid(c, a);
      finer.push_back({a, ab, ca});
      finer.push_back({b, bc, ab});
      finer.push_back({c, ca, bc});
      finer.push_back({ab, bc, ca});
    }
    tris = std::move(finer);
  }
  for (Vec3& p : s.positions) p *= radius;
  for (const auto& [a, b, c] : tris) s.addFace({a, b, c});
  return s;
}

PolygonSoup jitteredIcosphere(int level, std::uint64_t seed) {
  PolygonSoup s = icosphere(level, 1.0);
  Random rng(seed);
  // Up to 0.3 edge lengths in the tangent plane (the icosahedron's edge is 1.05 on the unit sphere),
  // little enough that no triangle folds over.
  const double amount = 0.17 * 1.0515 / double(1 << level);
  for (Vec3& p : s.positions) {
    Vec3 d;
    for (int k = 0; k < 3; ++k) d[k] = rng.uniform(-amount, amount);  // in order: a call's arguments have none
    p = glm::normalize(p + d - glm::dot(d, p) * p);
  }
  return s;
}

PolygonSoup irregularSphere(int level, std::uint64_t seed) {
  PolygonSoup s = jitteredIcosphere(level, seed);
  flipRandomEdges(s, seed, s.nFaces() / 8);
  return s;
}

PolygonSoup diskPatch(int n, int rings, double (*lift)(double r)) {
  PolygonSoup s;
  for (int k = 0; k < rings; ++k) {
    const double r = 1.0 - double(k) / rings;
    for (int i = 0; i < n; ++i) {
      const double t = 2 * std::numbers::pi * i / n;
      s.positions.push_back(Vec3(r * std::cos(t), r * std::sin(t), k == 0 ? 0.0 : lift(r)));
    }
  }
  s.positions.push_back(Vec3(0, 0, lift(0.0)));
  const Index apex = Index(s.positions.size() - 1);
  auto id = [&](int k, int i) { return Index(k * n + (i % n)); };
  for (int k = 0; k + 1 < rings; ++k)
    for (int i = 0; i < n; ++i) s.addFace({id(k, i), id(k, i + 1), id(k + 1, i + 1), id(k + 1, i)});
  for (int i = 0; i < n; ++i) s.addFace({id(rings - 1, i), id(rings - 1, i + 1), apex});
  return s;
}

PolygonSoup oneRing(int valence, double height) {
  PolygonSoup s;
  s.positions.push_back(Vec3(0, 0, height));
  for (int i = 0; i < valence; ++i) {
    const double t = 2 * std::numbers::pi * i / valence;
    s.positions.push_back(Vec3(std::cos(t), std::sin(t), 0.0));
  }
  for (int i = 0; i < valence; ++i) s.addFace({0, Index(1 + i), Index(1 + (i + 1) % valence)});
  return s;
}

namespace {
// Splits the quad (a, b, c, d), counter-clockwise, along ac or bd.
void addQuad(PolygonSoup& s, Index a, Index b, Index c, Index d, bool quads, bool alongAC) {
  if (quads) s.addFace({a, b, c, d});
  else if (alongAC) {
    s.addFace({a, b, c});
    s.addFace({a, c, d});
  } else {
    s.addFace({a, b, d});
    s.addFace({b, c, d});
  }
}

bool diagonalAC(Diagonals d, int i, int j, Random& rng) {
  switch (d) {
    case Diagonals::Regular:
      return true;
    case Diagonals::Alternating:
      return (i + j) % 2 == 0;
    case Diagonals::Random:
      return rng.coin();
  }
  return true;
}
}  // namespace

PolygonSoup gridPlane(int nx, int ny, bool quads, Diagonals diagonals, std::uint64_t seed) {
  PolygonSoup s;
  Random rng(seed);
  for (int j = 0; j <= ny; ++j)
    for (int i = 0; i <= nx; ++i) s.positions.push_back(Vec3(double(i) / nx, double(j) / ny, 0.0));
  auto id = [&](int i, int j) { return Index(j * (nx + 1) + i); };
  for (int j = 0; j < ny; ++j)
    for (int i = 0; i < nx; ++i)
      addQuad(s, id(i, j), id(i + 1, j), id(i + 1, j + 1), id(i, j + 1), quads, diagonalAC(diagonals, i, j, rng));
  return s;
}

PolygonSoup cube(int n, bool quads, Diagonals diagonals, std::uint64_t seed) {
  // The catalogue's cube (surfaces.h), which also knows its reference normals.
  const Tessellation t = diagonals == Diagonals::Regular       ? Tessellation::Regular
                         : diagonals == Diagonals::Alternating ? Tessellation::Alternating
                                                               : Tessellation::RandomFlips;
  return makeShape("cube", {n, quads ? Tessellation::Regular : t, seed, quads}).soup;
}

}  // namespace ddg
