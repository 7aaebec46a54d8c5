#pragma once
//! The floor the speed figures are measured against: the least work any vertex normal takes.

#include <algorithm>
#include <vector>

#include <glm/geometric.hpp>

#include "mesh.h"

namespace ddg {

//! Sums each face's raw cross product (twice its vector area, fanned from its first vertex) into
//! its vertices: area weighted and not normalised, one indexed pass over the faces. `raw` holds one
//! vector per vertex.
inline void plainLoopSums(const SurfaceMesh& mesh, std::vector<Vec3>& raw) {
  std::fill(raw.begin(), raw.end(), Vec3(0.0));
  const auto& P = mesh.positions();
  const Index* fv = mesh.faceVertices().data();
  if (mesh.isTriangleMesh()) {
    for (Index f = 0; f < mesh.nFaces(); ++f) {
      const Index a = fv[3 * f], b = fv[3 * f + 1], c = fv[3 * f + 2];
      const Vec3 n = glm::cross(P[b] - P[a], P[c] - P[a]);
      raw[a] += n, raw[b] += n, raw[c] += n;
    }
    return;
  }
  for (Index f = 0; f < mesh.nFaces(); ++f) {
    const Index* v = fv + mesh.faceStart()[f];
    const Index degree = mesh.faceDegree(f);
    Vec3 n(0.0);
    for (Index k = 1; k + 1 < degree; ++k) n += glm::cross(P[v[k]] - P[v[0]], P[v[k + 1]] - P[v[0]]);
    for (Index k = 0; k < degree; ++k) raw[v[k]] += n;
  }
}

}  // namespace ddg
