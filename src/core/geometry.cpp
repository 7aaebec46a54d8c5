#include "geometry.h"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <stdexcept>

#include <glm/geometric.hpp>

#include "angle.h"

namespace ddg {

Vec3 vectorArea(std::span<const Vec3> polygon) {
  Vec3 sum(0.0);
  const Vec3& p0 = polygon[0];
  for (std::size_t k = 1; k + 1 < polygon.size(); ++k) sum += glm::cross(polygon[k] - p0, polygon[k + 1] - p0);
  return 0.5 * sum;
}

namespace {
// Same sum as vectorArea, read straight from the mesh (no copy of the polygon); with Scaled, of the
// polygon's edges and spokes times `scale`.
template <bool Scaled = false>
Vec3 vectorAreaOf(const SurfaceMesh& m, Index f, double* squaredPerimeter, [[maybe_unused]] double scale = 1.0) {
  const auto& P = m.positions();
  const Index* fv = m.faceVertices().data();
  const Index b = m.faceStart()[f], e = m.faceStart()[f + 1];
  const Vec3& p0 = P[fv[b]];
  auto scaled = [&](const Vec3& d) { return Scaled ? d * scale : d; };
  Vec3 sum(0.0);
  double perimeter2 = 0.0;
  for (Index h = b; h < e; ++h) {
    const Vec3& p = P[fv[h]];
    const Vec3& q = P[fv[h + 1 == e ? b : h + 1]];
    const Vec3 edge = scaled(q - p);
    perimeter2 += glm::dot(edge, edge);
    if (h > b && h + 1 < e) sum += glm::cross(scaled(p - p0), scaled(q - p0));
  }
  if (squaredPerimeter) *squaredPerimeter = perimeter2;
  return 0.5 * sum;
}

template <bool Scaled = false>
FaceFrame frameOf(const SurfaceMesh& mesh, Index f, double scale = 1.0) {
  double perimeter2 = 0.0;
  const Vec3 vectorArea = vectorAreaOf<Scaled>(mesh, f, &perimeter2, scale);
  return frameOfVectorArea(vectorArea, perimeter2);
}
}  // namespace

Vec3 faceVectorArea(const SurfaceMesh& mesh, Index f) { return vectorAreaOf(mesh, f, nullptr); }

double faceArea(const SurfaceMesh& mesh, Index f) { return glm::length(faceVectorArea(mesh, f)); }

FaceFrame faceFrame(const SurfaceMesh& mesh, Index f) {
  if (mesh.faceDegree(f) != 3) return frameOf(mesh, f);
  const Index* v = mesh.faceVertices().data() + mesh.faceStart()[f];
  return triangleFrame(mesh.position(v[0]), mesh.position(v[1]), mesh.position(v[2]));
}

std::optional<Vec3> faceNormal(const SurfaceMesh& mesh, Index f) {
  const FaceFrame frame = faceFrame(mesh, f);
  if (frame.degenerate) return std::nullopt;
  return frame.normal;
}

std::optional<double> degenerateOnlyAtItsSize(const SurfaceMesh& mesh, Index f) {
  const auto& P = mesh.positions();
  auto edge = [&](Index h) { return P[mesh.tipVertex(h)] - P[mesh.tailVertex(h)]; };
  double extent = 0.0;  // the largest component of an edge
  for (Index h = mesh.faceStart()[f]; h < mesh.faceStart()[f + 1]; ++h) {
    const Vec3 e = edge(h);
    extent = std::max({extent, std::abs(e.x), std::abs(e.y), std::abs(e.z)});
  }
  if (!(extent > 0.0) || !std::isfinite(extent) || !faceFrame(mesh, f).degenerate) return std::nullopt;
  // By a power of two, so exactly: the edges about 1 long, nothing underflows (at most 2^1000: 2^1024
  // overflows, for subnormal edges, which then stay below 1).
  const double scale = std::ldexp(1.0, std::min(-std::ilogb(extent), 1000));
  if (frameOf<true>(mesh, f, scale).degenerate) return std::nullopt;
  double longest = 0.0;
  for (Index h = mesh.faceStart()[f]; h < mesh.faceStart()[f + 1]; ++h)
    longest = std::max(longest, glm::length(edge(h) * scale));
  return longest / scale;
}

bool isDegenerateFace(const SurfaceMesh& mesh, Index f) { return faceFrame(mesh, f).degenerate; }

double signedArea(std::span<const Vec3> polygon, const Vec3& q, const Vec3& n) {
  double sum = 0.0;
  for (std::size_t i = 0; i < polygon.size(); ++i) {
    const Vec3& a = polygon[i];
    const Vec3& b = polygon[(i + 1) % polygon.size()];
    sum += glm::dot(glm::cross(a - q, b - q), n);
  }
  return 0.5 * sum;
}

double angleBetween(const Vec3& a, const Vec3& b) { return angleOf(glm::length(glm::cross(a, b)), glm::dot(a, b)); }

double tipAngle(const Vec3& p, const Vec3& next, const Vec3& prev, const Vec3& n) {
  const Vec3 u = next - p, w = prev - p;
  const Vec3 c = glm::cross(u, w);
  const double theta = angleOf(glm::length(c), glm::dot(u, w));
  return glm::dot(c, n) < 0.0 ? 2.0 * std::numbers::pi - theta : theta;
}

double cornerAngle(const SurfaceMesh& mesh, Index h) {
  const auto& P = mesh.positions();
  const FaceFrame frame = faceFrame(mesh, mesh.face(h));
  return tipAngle(P[mesh.tailVertex(h)], P[mesh.tipVertex(h)], P[mesh.tailVertex(mesh.prev(h))], frame.normal);
}

double cotan(const Vec3& u, const Vec3& v) { return glm::dot(u, v) / glm::length(glm::cross(u, v)); }

double cotanOpposite(const SurfaceMesh& mesh, Index h) {
  if (mesh.faceDegree(mesh.face(h)) != 3) throw std::invalid_argument("cotanOpposite: the face is not a triangle");
  const auto& P = mesh.positions();
  const Vec3& opposite = P[mesh.tailVertex(mesh.prev(h))];
  return cotan(P[mesh.tailVertex(h)] - opposite, P[mesh.tipVertex(h)] - opposite);
}

Vec3 triangleAreaGradient(const Vec3& p, const Vec3& a, const Vec3& b) {
  const Vec3 n = glm::cross(a - p, b - p);
  const double len = glm::length(n);
  if (!(len > 0.0)) return Vec3(0.0);
  // (a − b) × N is the edge ab rotated a quarter turn in the plane, pointing toward p.
  return 0.5 * glm::cross(a - b, n / len);
}

Vec3 cornerAreaGradient(const SurfaceMesh& mesh, Index h) {
  const FaceFrame frame = faceFrame(mesh, mesh.face(h));
  const auto& P = mesh.positions();
  return 0.5 * glm::cross(P[mesh.tipVertex(h)] - P[mesh.tailVertex(mesh.prev(h))], frame.normal);
}

double totalArea(const SurfaceMesh& mesh) {
  double sum = 0.0;
  for (Index f = 0; f < mesh.nFaces(); ++f) sum += faceArea(mesh, f);
  return sum;
}

Vec3 areaGradient(const SurfaceMesh& mesh, Index v) {
  Vec3 sum(0.0);
  for (const Index* c = mesh.cornersBegin(v); c != mesh.cornersEnd(v); ++c) sum += cornerAreaGradient(mesh, *c);
  return sum;
}

Vec3 areaGradientCotan(const SurfaceMesh& mesh, Index v) {
  if (!mesh.isTriangleMesh()) throw std::invalid_argument("areaGradientCotan: the mesh has non-triangular faces");
  const auto& P = mesh.positions();
  const Vec3& p = P[v];
  Vec3 sum(0.0);
  // Each outgoing halfedge h = (v → j) sees α opposite it in its face, and β opposite its twin.
  // A boundary edge has only one of the two; an edge that is only incoming is reached through its
  // face's previous halfedge, whose opposite angle is the one at the far corner.
  for (const Index* c = mesh.cornersBegin(v); c != mesh.cornersEnd(v); ++c) {
    const Index h = *c;
    const Index j = mesh.tipVertex(h);
    sum += cotanOpposite(mesh, h) * (p - P[j]);
    const Index in = mesh.prev(h);  // (i → v) in the same face
    sum += cotanOpposite(mesh, in) * (p - P[mesh.tailVertex(in)]);
  }
  return 0.5 * sum;
}

double circumcentricDualArea(const SurfaceMesh& mesh, Index v) {
  if (!mesh.isTriangleMesh()) throw std::invalid_argument("circumcentricDualArea: the mesh has non-triangular faces");
  const auto& P = mesh.positions();
  double sum = 0.0;
  // The same walk as areaGradientCotan: every edge at v, with the angle opposite it in each face.
  for (const Index* c = mesh.cornersBegin(v); c != mesh.cornersEnd(v); ++c) {
    const Vec3 out = P[mesh.tipVertex(*c)] - P[v];
    const Index in = mesh.prev(*c);
    const Vec3 back = P[mesh.tailVertex(in)] - P[v];
    sum += cotanOpposite(mesh, *c) * glm::dot(out, out) + cotanOpposite(mesh, in) * glm::dot(back, back);
  }
  return sum / 8.0;
}

double barycentricDualArea(const SurfaceMesh& mesh, Index v) {
  double sum = 0.0;
  for (const Index* c = mesh.cornersBegin(v); c != mesh.cornersEnd(v); ++c) {
    const Index f = mesh.face(*c);
    sum += glm::length(faceVectorArea(mesh, f)) / double(mesh.faceDegree(f));
  }
  return sum;
}

double faceVolume(const SurfaceMesh& mesh, Index f, const Vec3& q) {
  const auto& P = mesh.positions();
  const Index h0 = mesh.faceHalfedge(f);
  const Vec3 a = P[mesh.tailVertex(h0)] - q;
  double sum = 0.0;
  for (Index k = 1; k + 1 < mesh.faceDegree(f); ++k)
    sum += glm::dot(a, glm::cross(P[mesh.tailVertex(h0 + k)] - q, P[mesh.tailVertex(h0 + k + 1)] - q));
  return sum / 6.0;
}

double enclosedVolume(const SurfaceMesh& mesh, const Vec3& q) {
  double sum = 0.0;
  for (Index f = 0; f < mesh.nFaces(); ++f) sum += faceVolume(mesh, f, q);
  return sum;
}

Vec3 volumeGradient(const SurfaceMesh& mesh, Index v) {
  Vec3 sum(0.0);
  for (const Index* c = mesh.cornersBegin(v); c != mesh.cornersEnd(v); ++c) sum += faceVectorArea(mesh, mesh.face(*c));
  return sum / 3.0;
}

namespace {
// Calls fn(polygon) for each face around v, with v's position replaced by p.
template <class F>
void forFacesAround(const SurfaceMesh& mesh, Index v, const Vec3& p, F&& fn) {
  std::vector<Vec3> polygon;
  for (const Index* c = mesh.cornersBegin(v); c != mesh.cornersEnd(v); ++c) {
    const Index f = mesh.face(*c);
    polygon.clear();
    for (Index h = mesh.faceStart()[f]; h < mesh.faceStart()[f + 1]; ++h)
      polygon.push_back(mesh.tailVertex(h) == v ? p : mesh.position(mesh.tailVertex(h)));
    fn(polygon);
  }
}

template <class F>
Vec3 centralDifference(F&& f, const Vec3& p, double h) {
  Vec3 g(0.0);
  for (int k = 0; k < 3; ++k) {
    Vec3 d(0.0);
    d[k] = h;
    g[k] = (f(p + d) - f(p - d)) / (2.0 * h);
  }
  return g;
}
}  // namespace

double areaAround(const SurfaceMesh& mesh, Index v, const Vec3& p) {
  double sum = 0.0;
  forFacesAround(mesh, v, p, [&](const std::vector<Vec3>& polygon) { sum += glm::length(vectorArea(polygon)); });
  return sum;
}

double volumeAround(const SurfaceMesh& mesh, Index v, const Vec3& p) {
  double sum = 0.0;
  forFacesAround(mesh, v, p, [&](const std::vector<Vec3>& polygon) {
    for (std::size_t k = 1; k + 1 < polygon.size(); ++k)
      sum += glm::dot(polygon[0], glm::cross(polygon[k], polygon[k + 1]));
  });
  return sum / 6.0;
}

Vec3 areaGradientFiniteDifference(const SurfaceMesh& mesh, Index v, double h) {
  return centralDifference([&](const Vec3& p) { return areaAround(mesh, v, p); }, mesh.position(v), h);
}

Vec3 volumeGradientFiniteDifference(const SurfaceMesh& mesh, Index v, double h) {
  return centralDifference([&](const Vec3& p) { return volumeAround(mesh, v, p); }, mesh.position(v), h);
}

void MeshTotals::add(const SurfaceMesh& mesh, Index f, double sign) {
  const Vec3 a = faceVectorArea(mesh, f);
  double perimeter = 0.0;
  for (Index h = mesh.faceStart()[f]; h < mesh.faceStart()[f + 1]; ++h)
    perimeter += glm::length(mesh.position(mesh.tipVertex(h)) - mesh.position(mesh.tailVertex(h)));
  area += sign * glm::length(a), volume += sign * faceVolume(mesh, f), halfedgeLength += sign * perimeter,
      vectorArea += sign * a;
}

MeshTotals meshTotals(const SurfaceMesh& mesh) {
  MeshTotals totals;
  for (Index f = 0; f < mesh.nFaces(); ++f) totals.add(mesh, f);
  return totals;
}

std::vector<Vec3> facePolygon(const SurfaceMesh& mesh, Index f) {
  std::vector<Vec3> polygon;
  polygon.reserve(mesh.faceDegree(f));
  for (Index k = 0; k < mesh.faceDegree(f); ++k)
    polygon.push_back(mesh.position(mesh.tailVertex(mesh.faceHalfedge(f) + k)));
  return polygon;
}

Vec3 faceCentroid(const SurfaceMesh& mesh, Index f) {
  Vec3 sum(0.0);
  for (Index h = mesh.faceStart()[f]; h < mesh.faceStart()[f + 1]; ++h) sum += mesh.position(mesh.tailVertex(h));
  return sum / double(mesh.faceDegree(f));
}

Vec3 vertexCentroid(const SurfaceMesh& mesh) {
  Vec3 sum(0.0);
  for (const Vec3& x : mesh.positions()) sum += x;
  return sum / double(std::max<Index>(mesh.nVertices(), 1));
}

Index nearestEdgeOfFace(const SurfaceMesh& mesh, Index f, const Vec3& at) {
  double best = INFINITY;
  Index nearest = mesh.faceStart()[f];
  for (Index h = mesh.faceStart()[f]; h < mesh.faceStart()[f + 1]; ++h) {
    const Vec3 p = mesh.position(mesh.tailVertex(h)), q = mesh.position(mesh.tipVertex(h));
    const double t = std::clamp(glm::dot(at - p, q - p) / std::max(glm::dot(q - p, q - p), 1e-300), 0.0, 1.0);
    if (const double d = glm::length(at - (p + t * (q - p))); d < best) best = d, nearest = h;
  }
  return nearest;
}

}  // namespace ddg
