#include "normals.h"

#include <algorithm>
#include <cmath>
#include <glm/geometric.hpp>

#include "geometry.h"

namespace ddg {

namespace {
constexpr std::array<std::string_view, kSchemeCount> kIds = {"equally-weighted", "area-weighted",    "angle-weighted",
                                                             "mean-curvature",   "sphere-inscribed", "gauss-curvature"};
constexpr std::array<std::string_view, kSchemeCount> kNames = {"equally weighted", "area weighted",    "angle weighted",
                                                               "mean curvature",   "sphere inscribed", "Gauss curvature"};

// The per-scheme terms of one corner at p, given its face's frame and the frame of the face across
// the outgoing edge p → next (null on the boundary).
std::array<Vec3, kSchemeCount> terms(const FaceFrame& face, const FaceFrame* across, const Vec3& p, const Vec3& next, const Vec3& prev) {
  if (face.degenerate) return {};
  const Vec3 u = next - p, w = prev - p;
  const Vec3 c = glm::cross(u, w);
  const double uu = glm::dot(u, u), ww = glm::dot(w, w);
  Vec3 gauss(0.0);
  if (across && !across->degenerate) {
    const Vec3 e = u / std::sqrt(uu);
    const double dihedral = std::atan2(glm::dot(e, glm::cross(face.normal, across->normal)), glm::dot(face.normal, across->normal));
    gauss = -0.5 * dihedral * e;
  }
  return {face.normal, face.vectorArea, tipAngle(p, next, prev, face.normal) * face.normal, 0.5 * glm::cross(next - prev, face.normal),
          c / (uu * ww), gauss};
}

// Running sum of one vertex's terms and of their lengths (to tell cancellation from a true zero).
struct Accumulator {
  std::array<Vec3, kSchemeCount> sum{};
  std::array<double, kSchemeCount> magnitude{};
  void add(const std::array<Vec3, kSchemeCount>& t) {
    for (std::size_t s = 0; s < kSchemeCount; ++s) {
      sum[s] += t[s];
      magnitude[s] += glm::length(t[s]);
    }
  }
};

std::optional<Vec3> unitOrUndefined(const Vec3& sum, double magnitude) {
  const double len = glm::length(sum);
  if (!(len > kCancellation * magnitude) || !(len > 0.0)) return std::nullopt;
  // Scale to the largest component first: sums of tiny terms (the sphere-inscribed weights of a mesh
  // with coordinates near 1e75 are near 1e-150) would lose digits to underflow when squared.
  const Vec3 scaled = sum / std::max({std::abs(sum.x), std::abs(sum.y), std::abs(sum.z)});
  return scaled / glm::length(scaled);
}

Accumulator accumulateVertex(const SurfaceMesh& mesh, Index v) {
  Accumulator acc;
  for (const Index* c = mesh.cornersBegin(v); c != mesh.cornersEnd(v); ++c) acc.add(cornerTerms(mesh, *c));
  return acc;
}

std::optional<Vec3> normalOf(const SurfaceMesh& mesh, Index v, Scheme s) {
  const Accumulator acc = accumulateVertex(mesh, v);
  return unitOrUndefined(acc.sum[std::size_t(s)], acc.magnitude[std::size_t(s)]);
}
}  // namespace

std::string_view schemeId(Scheme s) { return kIds[std::size_t(s)]; }
std::string_view schemeName(Scheme s) { return kNames[std::size_t(s)]; }
std::optional<Scheme> schemeFromId(std::string_view id) {
  for (Scheme s : kSchemes)
    if (schemeId(s) == id) return s;
  return std::nullopt;
}

std::array<Vec3, kSchemeCount> cornerTerms(const SurfaceMesh& mesh, Index h) {
  const auto& P = mesh.positions();
  std::optional<FaceFrame> across;
  if (!mesh.isBoundary(h)) across = faceFrame(mesh, mesh.face(mesh.twin(h)));
  return terms(faceFrame(mesh, mesh.face(h)), across ? &*across : nullptr, P[mesh.tailVertex(h)], P[mesh.tipVertex(h)],
               P[mesh.tailVertex(mesh.prev(h))]);
}

std::optional<Vec3> normalEquallyWeighted(const SurfaceMesh& mesh, Index v) { return normalOf(mesh, v, Scheme::EquallyWeighted); }
std::optional<Vec3> normalAreaWeighted(const SurfaceMesh& mesh, Index v) { return normalOf(mesh, v, Scheme::AreaWeighted); }
std::optional<Vec3> normalAngleWeighted(const SurfaceMesh& mesh, Index v) { return normalOf(mesh, v, Scheme::AngleWeighted); }
std::optional<Vec3> normalMeanCurvature(const SurfaceMesh& mesh, Index v) { return normalOf(mesh, v, Scheme::MeanCurvature); }
std::optional<Vec3> normalSphereInscribed(const SurfaceMesh& mesh, Index v) { return normalOf(mesh, v, Scheme::SphereInscribed); }
std::optional<Vec3> normalGaussCurvature(const SurfaceMesh& mesh, Index v) { return normalOf(mesh, v, Scheme::GaussCurvature); }
std::optional<Vec3> vertexNormal(const SurfaceMesh& mesh, Index v, Scheme s) { return normalOf(mesh, v, s); }

std::size_t VertexNormals::countUndefined() const { return std::size_t(std::count(defined.begin(), defined.end(), std::uint8_t(0))); }

std::array<VertexNormals, kSchemeCount> allVertexNormals(const SurfaceMesh& mesh) {
  const Index nV = mesh.nVertices();
  std::vector<Accumulator> acc(nV);
  const auto& P = mesh.positions();
  const Index* fv = mesh.faceVertices().data();
  std::vector<FaceFrame> frames(mesh.nFaces());  // each face's frame is also read across its edges
  for (Index f = 0; f < mesh.nFaces(); ++f) frames[f] = faceFrame(mesh, f);
  for (Index f = 0; f < mesh.nFaces(); ++f) {
    const FaceFrame& frame = frames[f];
    if (frame.degenerate) continue;
    const Index b = mesh.faceStart()[f], e = mesh.faceStart()[f + 1];
    for (Index h = b; h < e; ++h) {
      const Index v = fv[h];
      const FaceFrame* across = mesh.isBoundary(h) ? nullptr : &frames[mesh.face(mesh.twin(h))];
      acc[v].add(terms(frame, across, P[v], P[fv[h + 1 == e ? b : h + 1]], P[fv[h == b ? e - 1 : h - 1]]));
    }
  }
  std::array<VertexNormals, kSchemeCount> out;
  for (std::size_t s = 0; s < kSchemeCount; ++s) {
    out[s].normal.assign(nV, Vec3(0.0));
    out[s].defined.assign(nV, 0);
    for (Index v = 0; v < nV; ++v)
      if (auto n = unitOrUndefined(acc[v].sum[s], acc[v].magnitude[s])) {
        out[s].normal[v] = *n;
        out[s].defined[v] = 1;
      }
  }
  return out;
}

VertexNormals vertexNormals(const SurfaceMesh& mesh, Scheme s) { return std::move(allVertexNormals(mesh)[std::size_t(s)]); }

}  // namespace ddg
