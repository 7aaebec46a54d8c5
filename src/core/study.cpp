#include "study.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>

#include <glm/geometric.hpp>

#include "geometry.h"

namespace ddg {

VertexAngles anglesToExact(const ShapeMesh& shape, const VertexNormals& normals, Scheme s) {
  const std::size_t n = normals.normal.size();
  VertexNormals target{shape.exact.normal, shape.exact.defined};
  const std::vector<double>* curvature = s == Scheme::MeanCurvature    ? &shape.meanCurvature
                                         : s == Scheme::GaussCurvature ? &shape.gaussCurvature
                                                                       : nullptr;
  double largest = 0.0;
  if (curvature)
    for (double c : *curvature) largest = std::max(largest, std::abs(c));
  for (std::size_t v = 0; v < n; ++v) {
    if (shape.boundary[v]) target.defined[v] = 0;  // boundary normals lean outward by construction
    if (!curvature) continue;
    const double c = (*curvature)[v];
    if (!(std::abs(c) >= kCurvatureFloor * largest) || c == 0.0) target.defined[v] = 0;
    else if (c < 0.0)
      target.normal[v] = -target.normal[v];
  }
  return anglesBetween(normals, target);
}

Study convergenceStudy(std::string_view shape, Tessellation t, int levels, std::uint64_t seed) {
  Study study{std::string(shape), t, {}, {}};
  const bool subdivision = shape == "icosphere";
  const int base = subdivision ? 1 : std::max(1, defaultResolution(shape) / 2);
  for (int l = 0; l < levels; ++l) {
    ShapeOptions options{subdivision ? base + l : base << l, t, seed};
    const ShapeMesh m = makeShape(shape, options);
    const SurfaceMesh mesh{m.soup};
    StudyLevel level{options.resolution, mesh.nVertices(), mesh.nFaces(), 0.0, {}};
    double edges = 0.0;
    for (Index h = 0; h < mesh.nHalfedges(); ++h)
      edges += glm::length(mesh.position(mesh.tipVertex(h)) - mesh.position(mesh.tailVertex(h)));
    level.meanEdge = edges / mesh.nHalfedges();
    const auto all = allVertexNormals(mesh);
    for (std::size_t s = 0; s < kSchemeCount; ++s)
      level.error[s] = angleStatistics(anglesToExact(m, all[s], kSchemes[s]));
    study.levels.push_back(level);
  }
  for (std::size_t s = 0; s < kSchemeCount; ++s) {
    double sx = 0, sy = 0, sxx = 0, sxy = 0;
    int count = 0;
    for (const StudyLevel& level : study.levels) {
      const AngleStatistics& e = level.error[s];
      if (!aboveRounding(e)) continue;
      const double x = std::log(level.meanEdge), y = std::log(e.rms);
      sx += x, sy += y, sxx += x * x, sxy += x * y, ++count;
    }
    study.order[s] =
        count >= 3 ? (count * sxy - sx * sy) / (count * sxx - sx * sx) : std::numeric_limits<double>::quiet_NaN();
  }
  return study;
}

}  // namespace ddg
