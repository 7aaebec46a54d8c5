#include "analysis.h"

#include <algorithm>
#include <cmath>
#include <numbers>

#include "geometry.h"

namespace ddg {

VertexAngles anglesBetween(const VertexNormals& a, const VertexNormals& b) {
  const std::size_t n = a.normal.size();
  VertexAngles out{std::vector<double>(n, 0.0), std::vector<std::uint8_t>(n, 0)};
  for (std::size_t v = 0; v < n; ++v) {
    if (!a.defined[v] || !b.defined[v]) continue;
    out.degrees[v] = angleBetween(a.normal[v], b.normal[v]) * (180.0 / std::numbers::pi);
    out.defined[v] = 1;
  }
  return out;
}

AngleStatistics angleStatistics(const VertexAngles& angles) {
  AngleStatistics s;
  std::vector<double> values;
  values.reserve(angles.degrees.size());
  for (std::size_t v = 0; v < angles.degrees.size(); ++v)
    if (angles.defined[v]) values.push_back(angles.degrees[v]);
  s.count = values.size();
  s.undefined = angles.degrees.size() - values.size();
  if (values.empty()) return s;
  double sum = 0.0, sum2 = 0.0;
  s.min = values.front();
  for (double x : values) {
    sum += x;
    sum2 += x * x;
    s.max = std::max(s.max, x), s.min = std::min(s.min, x);
  }
  s.mean = sum / double(values.size());
  s.rms = std::sqrt(sum2 / double(values.size()));
  const std::size_t rank = std::size_t(std::ceil(0.95 * double(values.size())));
  std::nth_element(values.begin(), values.begin() + (rank - 1), values.end());
  s.p95 = values[rank - 1];
  return s;
}

std::vector<std::size_t> angleHistogram(const VertexAngles& angles, std::size_t bins, double lo, double hi) {
  std::vector<std::size_t> counts(bins, 0);
  if (bins == 0 || !(hi > lo)) return counts;
  for (std::size_t v = 0; v < angles.degrees.size(); ++v) {
    if (!angles.defined[v]) continue;
    const double t = (angles.degrees[v] - lo) / (hi - lo) * double(bins);
    counts[std::size_t(std::clamp(t, 0.0, double(bins - 1)))]++;
  }
  return counts;
}

}  // namespace ddg
