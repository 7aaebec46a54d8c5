#include "heatmap.h"

#include <algorithm>
#include <cmath>

namespace lab {

const ddg::VertexNormals& Heatmap::normals(const Document& doc, HeatTarget t) {
  return t.scheme ? doc.normals(*t.scheme) : *doc.exact();
}

void Heatmap::fit(const Document& doc) {
  if (a.isExact()) a = {ddg::Scheme::EquallyWeighted};
  if (b.isExact() && !doc.exact()) b = {ddg::Scheme::AngleWeighted};
}

ddg::VertexAngles Heatmap::update(const Document& doc) {
  ddg::VertexAngles angles = ddg::anglesBetween(normals(doc, a), normals(doc, b));
  stats = ddg::angleStatistics(angles);
  if (fitRange) max = float(std::max(oneValue() ? 2.0 * stats.max : stats.p95, 1e-3)), fitRange = false;
  const auto counts = ddg::angleHistogram(angles, 32, 0.0, max);
  histogram.assign(counts.begin(), counts.end());
  return angles;
}

bool Heatmap::oneValue() const { return stats.count > 0 && stats.max - stats.min <= 1e-9 * std::max(stats.max, 1.0); }

float Heatmap::valueAt(const Document& doc, Index v, bool& defined) const {
  const auto na = normals(doc, a).at(v), nb = normals(doc, b).at(v);
  defined = na && nb;
  return defined ? float(ddg::angleBetween(*na, *nb) * 180.0 / M_PI) : 0.0f;
}

}  // namespace lab
