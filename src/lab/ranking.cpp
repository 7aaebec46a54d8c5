#include "ranking.h"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace lab {

std::vector<SchemeError> rankedErrors(const Document& doc) {
  std::vector<SchemeError> ranked;
  if (doc.empty() || !doc.exact()) return ranked;
  const ddg::SurfaceMesh& mesh = doc.mesh();
  const ddg::VertexNormals& exact = *doc.exact();
  for (ddg::Scheme s : ddg::kSchemes) {
    const bool upToSign = s == ddg::Scheme::MeanCurvature || s == ddg::Scheme::GaussCurvature;
    const ddg::VertexNormals& n = doc.normals(s);
    SchemeError e{s};
    double squares = 0.0;
    for (Index v = 0; v < mesh.nVertices(); ++v) {
      if (!n.defined[v] || !exact.defined[v] || mesh.isBoundaryVertex(v)) continue;
      double degrees = ddg::angleBetween(n.normal[v], exact.normal[v]) * 180.0 / std::numbers::pi;
      if (upToSign) degrees = std::min(degrees, 180.0 - degrees);
      squares += degrees * degrees, e.max = std::max(e.max, degrees), ++e.compared;
    }
    e.rms = e.compared ? std::sqrt(squares / double(e.compared)) : 0.0;
    ranked.push_back(e);
  }
  // Those with no vertex to compare (curvature normals on flat pieces) go last.
  std::stable_sort(ranked.begin(), ranked.end(), [](const SchemeError& a, const SchemeError& b) {
    return (a.compared == 0) != (b.compared == 0) ? b.compared == 0 : a.rms < b.rms;
  });
  return ranked;
}

}  // namespace lab
