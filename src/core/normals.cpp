#include "normals.h"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <glm/geometric.hpp>

#include "geometry.h"

namespace ddg {

namespace {
constexpr std::array<std::string_view, kSchemeCount> kIds = {"equally-weighted", "area-weighted",    "angle-weighted",
                                                             "mean-curvature",   "sphere-inscribed", "gauss-curvature"};
constexpr std::array<std::string_view, kSchemeCount> kNames = {"equally weighted", "area weighted",    "angle weighted",
                                                               "mean curvature",   "sphere inscribed", "Gauss curvature"};

constexpr unsigned bit(std::size_t s) { return 1u << s; }
constexpr unsigned kAll = (1u << kSchemeCount) - 1;

// The per-scheme terms of one corner at p, given its face's frame and the frame of the face across
// the outgoing edge p → next (null on the boundary); only the schemes in `mask` are computed.
std::array<Vec3, kSchemeCount> terms(const FaceFrame& face, const FaceFrame* across, const Vec3& p, const Vec3& next, const Vec3& prev,
                                     unsigned mask = kAll) {
  std::array<Vec3, kSchemeCount> t{};
  if (face.degenerate) return t;
  const Vec3 u = next - p, w = prev - p;
  const Vec3 c = glm::cross(u, w);
  if (mask & bit(0)) t[0] = face.normal;
  if (mask & bit(1)) t[1] = face.vectorArea;
  if (mask & bit(2)) {
    // The tip angle (as tipAngle computes it, reusing the cross product): reflex where the corner
    // turns against the face's normal.
    const double theta = std::atan2(glm::length(c), glm::dot(u, w));
    t[2] = (glm::dot(c, face.normal) < 0.0 ? 2.0 * std::numbers::pi - theta : theta) * face.normal;
  }
  if (mask & bit(3)) t[3] = 0.5 * glm::cross(next - prev, face.normal);
  if (mask & bit(4)) t[4] = c / (glm::dot(u, u) * glm::dot(w, w));
  if ((mask & bit(5)) && across && !across->degenerate) {
    const Vec3 e = glm::normalize(u);
    const double dihedral = std::atan2(glm::dot(e, glm::cross(face.normal, across->normal)), glm::dot(face.normal, across->normal));
    t[5] = -0.5 * dihedral * e;
  }
  return t;
}

// Running sum of one vertex's terms and of their lengths (to tell cancellation from a true zero).
struct Accumulator {
  std::array<Vec3, kSchemeCount> sum{};
  std::array<double, kSchemeCount> magnitude{};
  void add(const std::array<Vec3, kSchemeCount>& t, unsigned mask = kAll) {
    for (std::size_t s = 0; s < kSchemeCount; ++s)
      if (mask & bit(s)) {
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

namespace {
// The whole-mesh pass for the schemes in `mask`: one pass over the faces scattering every corner's
// terms; the other schemes' arrays are left empty. Sums and term lengths are kept only for the
// schemes asked for, and face frames only when the Gauss-curvature normal reads them across edges:
// freshly allocated memory costs more here than the arithmetic.
// The same sums on a triangle mesh, with each face's quantities computed once and shared by its
// three corners: the cross product n of two edges is every corner's (u × w), |n| = 2A gives the
// tip angles' sines, and the third angle is π minus the other two (an absolute error of a few ulp
// of π, which is what an angle weight can notice).
void accumulateTriangles(const SurfaceMesh& mesh, unsigned mask, NormalsWorkspace& ws) {
  auto& sum = ws.sum;
  auto& magnitude = ws.magnitude;
  const auto& P = mesh.positions();
  const Index* fv = mesh.faceVertices().data();
  const bool gauss = mask & bit(std::size_t(Scheme::GaussCurvature));
  auto& frames = ws.frames;
  if (gauss) {
    frames.resize(mesh.nFaces());
    for (Index f = 0; f < mesh.nFaces(); ++f) frames[f] = faceFrame(mesh, f);
  }
  for (Index f = 0; f < mesh.nFaces(); ++f) {
    const Index i[3] = {fv[3 * f], fv[3 * f + 1], fv[3 * f + 2]};
    const Vec3 &a = P[i[0]], &b = P[i[1]], &c = P[i[2]];
    const Vec3 ab = b - a, ac = c - a, bc = c - b;
    const Vec3 n = glm::cross(ab, ac);
    const double len2[3] = {glm::dot(ab, ab), glm::dot(bc, bc), glm::dot(ac, ac)};  // edges ab, bc, ca
    const double twiceArea = glm::length(n);
    if (!(0.5 * twiceArea > kDegenerateFaceRatio * (len2[0] + len2[1] + len2[2]))) continue;
    const Vec3 normal = n / twiceArea;
    // Corner k sits between edges (k, k+1) and (k, k−1): the squared lengths of those two edges.
    const double u2[3] = {len2[0], len2[1], len2[2]}, w2[3] = {len2[2], len2[0], len2[1]};
    for (int k = 0; k < 3; ++k) {
      const Index v = i[k];
      if (mask & bit(0)) sum[0][v] += normal, magnitude[0][v] += 1.0;
      if (mask & bit(1)) sum[1][v] += 0.5 * n, magnitude[1][v] += 0.5 * twiceArea;
      if (mask & bit(4)) {
        const double weight = 1.0 / (u2[k] * w2[k]);
        sum[4][v] += weight * n, magnitude[4][v] += weight * twiceArea;
      }
    }
    if (mask & bit(2)) {
      const double ta = std::atan2(twiceArea, glm::dot(ab, ac)), tb = std::atan2(twiceArea, -glm::dot(ab, bc));
      const double theta[3] = {ta, tb, std::max(0.0, std::numbers::pi - ta - tb)};
      for (int k = 0; k < 3; ++k) sum[2][i[k]] += theta[k] * normal, magnitude[2][i[k]] += theta[k];
    }
    if (mask & bit(3)) {
      // ½ (p_next − p_prev) × N at a, b, c: b − c, c − a, a − b (the opposite edges, reversed to rotate toward the corner).
      const Vec3 e[3] = {-bc, ac, -ab};
      const double len[3] = {std::sqrt(len2[1]), std::sqrt(len2[2]), std::sqrt(len2[0])};
      for (int k = 0; k < 3; ++k) sum[3][i[k]] += 0.5 * glm::cross(e[k], normal), magnitude[3][i[k]] += 0.5 * len[k];
    }
    if (gauss)
      for (int k = 0; k < 3; ++k) {
        const Index h = 3 * f + Index(k);
        if (mesh.isBoundary(h)) continue;
        const FaceFrame& across = frames[mesh.face(mesh.twin(h))];
        if (across.degenerate) continue;
        const Vec3 edge = P[i[(k + 1) % 3]] - P[i[k]];
        const Vec3 ehat = glm::normalize(edge);
        const double dihedral = std::atan2(glm::dot(ehat, glm::cross(normal, across.normal)), glm::dot(normal, across.normal));
        sum[5][i[k]] += -0.5 * dihedral * ehat, magnitude[5][i[k]] += 0.5 * std::abs(dihedral);
      }
  }
}

void normalsOfSchemesInto(const SurfaceMesh& mesh, unsigned mask, NormalsWorkspace& ws, std::array<VertexNormals, kSchemeCount>& out) {
  const Index nV = mesh.nVertices();
  auto& sum = ws.sum;
  auto& magnitude = ws.magnitude;
  for (std::size_t s = 0; s < kSchemeCount; ++s)
    if (mask & bit(s)) sum[s].assign(nV, Vec3(0.0)), magnitude[s].assign(nV, 0.0);
  const auto& P = mesh.positions();
  const Index* fv = mesh.faceVertices().data();
  auto& frames = ws.frames;
  frames.clear();
  if (mesh.isTriangleMesh()) accumulateTriangles(mesh, mask, ws);
  else {
  if (mask & bit(std::size_t(Scheme::GaussCurvature))) {
    frames.resize(mesh.nFaces());
    for (Index f = 0; f < mesh.nFaces(); ++f) frames[f] = faceFrame(mesh, f);
  }
  for (Index f = 0; f < mesh.nFaces(); ++f) {
    const FaceFrame frame = frames.empty() ? faceFrame(mesh, f) : frames[f];
    if (frame.degenerate) continue;
    const Index b = mesh.faceStart()[f], e = mesh.faceStart()[f + 1];
    for (Index h = b; h < e; ++h) {
      const Index v = fv[h];
      const FaceFrame* across = frames.empty() || mesh.isBoundary(h) ? nullptr : &frames[mesh.face(mesh.twin(h))];
      const auto t = terms(frame, across, P[v], P[fv[h + 1 == e ? b : h + 1]], P[fv[h == b ? e - 1 : h - 1]], mask);
      for (std::size_t s = 0; s < kSchemeCount; ++s)
        if (mask & bit(s)) sum[s][v] += t[s], magnitude[s][v] += glm::length(t[s]);
    }
  }
  }
  for (std::size_t s = 0; s < kSchemeCount; ++s) {
    if (!(mask & bit(s))) {
      out[s].normal.clear(), out[s].defined.clear();
      continue;
    }
    out[s].normal.resize(nV);
    out[s].defined.resize(nV);
    for (Index v = 0; v < nV; ++v) {
      const auto n = unitOrUndefined(sum[s][v], magnitude[s][v]);
      out[s].normal[v] = n.value_or(Vec3(0.0));
      out[s].defined[v] = n ? 1 : 0;
    }
  }
}

std::array<VertexNormals, kSchemeCount> normalsOfSchemes(const SurfaceMesh& mesh, unsigned mask) {
  NormalsWorkspace ws;
  std::array<VertexNormals, kSchemeCount> out;
  normalsOfSchemesInto(mesh, mask, ws, out);
  return out;
}
}  // namespace

std::array<VertexNormals, kSchemeCount> allVertexNormals(const SurfaceMesh& mesh) { return normalsOfSchemes(mesh, kAll); }

namespace {
unsigned maskOf(std::initializer_list<Scheme> schemes) {
  unsigned mask = 0;
  for (Scheme s : schemes) mask |= bit(std::size_t(s));
  return mask;
}
}  // namespace

std::array<VertexNormals, kSchemeCount> vertexNormalsOf(const SurfaceMesh& mesh, std::initializer_list<Scheme> schemes) {
  return normalsOfSchemes(mesh, maskOf(schemes));
}

void vertexNormalsInto(const SurfaceMesh& mesh, std::initializer_list<Scheme> schemes, NormalsWorkspace& workspace,
                       std::array<VertexNormals, kSchemeCount>& out) {
  normalsOfSchemesInto(mesh, maskOf(schemes), workspace, out);
}

std::vector<Index> updateNormalsAround(const SurfaceMesh& mesh, Index v, std::array<VertexNormals, kSchemeCount>& normals) {
  std::vector<Index> affected;
  for (const Index* c = mesh.cornersBegin(v); c != mesh.cornersEnd(v); ++c) {
    const Index f = mesh.face(*c);
    for (Index h = mesh.faceStart()[f]; h < mesh.faceStart()[f + 1]; ++h) affected.push_back(mesh.tailVertex(h));
  }
  std::sort(affected.begin(), affected.end());
  affected.erase(std::unique(affected.begin(), affected.end()), affected.end());
  for (Index u : affected) {
    const Accumulator acc = accumulateVertex(mesh, u);
    for (std::size_t s = 0; s < kSchemeCount; ++s) {
      const auto n = unitOrUndefined(acc.sum[s], acc.magnitude[s]);
      normals[s].normal[u] = n.value_or(Vec3(0.0));
      normals[s].defined[u] = n ? 1 : 0;
    }
  }
  return affected;
}

VertexNormals vertexNormals(const SurfaceMesh& mesh, Scheme s) { return std::move(normalsOfSchemes(mesh, bit(std::size_t(s)))[std::size_t(s)]); }

}  // namespace ddg
