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

// The per-scheme terms of one corner at p of a polygon (not the Gauss-curvature term, which needs
// the face across an edge: faceCornerTerms adds it); only the schemes in `mask` are computed.
std::array<Vec3, kSchemeCount> terms(const FaceFrame& face, const Vec3& p, const Vec3& next, const Vec3& prev, unsigned mask) {
  std::array<Vec3, kSchemeCount> t{};
  if (face.degenerate) return t;
  const Vec3 u = next - p, w = prev - p;
  const Vec3 c = glm::cross(u, w);
  if (mask & bit(0)) t[0] = face.normal;
  if (mask & bit(1)) t[1] = face.vectorArea;
  if (mask & bit(2)) t[2] = tipAngle(p, next, prev, face.normal) * face.normal;  // reflex where the corner turns back
  if (mask & bit(3)) t[3] = 0.5 * glm::cross(next - prev, face.normal);
  if (mask & bit(4)) t[4] = c / (glm::dot(u, u) * glm::dot(w, w));
  return t;
}

// One corner's terms and their lengths (the lengths tell cancellation from a true zero).
struct CornerTerms {
  std::array<Vec3, kSchemeCount> term{};
  std::array<double, kSchemeCount> magnitude{};
};

// The terms of every corner of face f, computed together. The whole-mesh pass and the per-vertex
// functions both call this, so that they agree to the last bit. On a triangle the face's quantities
// are shared by its three corners: n = 2 × vector area is every corner's (u × w), |n| gives the tip
// angles' sines, the third angle is π minus the other two unless that is small (where subtracting
// would lose its digits), and the terms' lengths are known without a square root. Other polygons go
// corner by corner. frameOf(g) gives face g's frame (the face across an edge, for the Gauss term).
template <class FrameOf>
void faceCornerTerms(const SurfaceMesh& mesh, Index f, const FaceFrame& frame, const FrameOf& frameOf, unsigned mask, std::vector<CornerTerms>& out) {
  const Index b = mesh.faceStart()[f], e = mesh.faceStart()[f + 1], degree = e - b;
  // Only the schemes in `mask` are written (and read by the callers): no clearing of the others.
  out.resize(degree);
  if (frame.degenerate) {
    for (auto& t : out) t = CornerTerms{};
    return;
  }
  const auto& P = mesh.positions();
  auto gauss = [&](Index h, const Vec3& edge, CornerTerms& t) {
    if (!(mask & bit(5))) return;
    t.term[5] = Vec3(0.0), t.magnitude[5] = 0.0;
    if (mesh.isBoundary(h)) return;
    const FaceFrame across = frameOf(mesh.face(mesh.twin(h)));
    if (across.degenerate) return;
    const Vec3 ehat = glm::normalize(edge);
    const double dihedral = std::atan2(glm::dot(ehat, glm::cross(frame.normal, across.normal)), glm::dot(frame.normal, across.normal));
    t.term[5] = -0.5 * dihedral * ehat, t.magnitude[5] = 0.5 * std::abs(dihedral);
  };
  if (degree != 3) {
    for (Index k = 0; k < degree; ++k) {
      const Index h = b + k;
      const Vec3& p = P[mesh.tailVertex(h)];
      const Vec3& next = P[mesh.tailVertex(k + 1 == degree ? b : h + 1)];
      const Vec3& prev = P[mesh.tailVertex(k == 0 ? e - 1 : h - 1)];
      const auto t = terms(frame, p, next, prev, mask & ~bit(5));
      for (std::size_t s = 0; s < kSchemeCount; ++s) out[k].term[s] = t[s], out[k].magnitude[s] = glm::length(t[s]);
      gauss(h, next - p, out[k]);
    }
    return;
  }
  const Vec3 &a = P[mesh.tailVertex(b)], &bv = P[mesh.tailVertex(b + 1)], &c = P[mesh.tailVertex(b + 2)];
  const Vec3 ab = bv - a, ac = c - a, bc = c - bv;
  const Vec3 n = 2.0 * frame.vectorArea;
  const double twiceArea = 2.0 * frame.area;
  const double len2[3] = {glm::dot(ab, ab), glm::dot(bc, bc), glm::dot(ac, ac)};          // edges ab, bc, ca
  const double u2[3] = {len2[0], len2[1], len2[2]}, w2[3] = {len2[2], len2[0], len2[1]};  // each corner's two edges
  double theta[3] = {0.0, 0.0, 0.0};
  if (mask & bit(2)) {
    theta[0] = std::atan2(twiceArea, glm::dot(ab, ac));
    theta[1] = std::atan2(twiceArea, -glm::dot(ab, bc));
    theta[2] = std::numbers::pi - theta[0] - theta[1];
    if (theta[2] < 0.01) theta[2] = std::atan2(twiceArea, glm::dot(ac, bc));
  }
  const Vec3 opposite[3] = {-bc, ac, -ab};  // p_next − p_prev at a, b, c
  const double oppositeLength2[3] = {len2[1], len2[2], len2[0]};
  const Vec3 outgoing[3] = {ab, bc, -ac};
  for (int k = 0; k < 3; ++k) {
    CornerTerms& t = out[std::size_t(k)];
    if (mask & bit(0)) t.term[0] = frame.normal, t.magnitude[0] = 1.0;
    if (mask & bit(1)) t.term[1] = frame.vectorArea, t.magnitude[1] = frame.area;
    if (mask & bit(2)) t.term[2] = theta[k] * frame.normal, t.magnitude[2] = theta[k];
    if (mask & bit(3)) t.term[3] = 0.5 * glm::cross(opposite[k], frame.normal), t.magnitude[3] = 0.5 * std::sqrt(oppositeLength2[k]);
    if (mask & bit(4)) {
      const double weight = 1.0 / (u2[k] * w2[k]);
      t.term[4] = weight * n, t.magnitude[4] = weight * twiceArea;
    }
    gauss(b + Index(k), outgoing[k], t);
  }
}

// Sums of one vertex's corner terms and of their lengths.
struct Accumulator {
  std::array<Vec3, kSchemeCount> sum{};
  std::array<double, kSchemeCount> magnitude{};
  void add(const CornerTerms& t) {
    for (std::size_t s = 0; s < kSchemeCount; ++s) sum[s] += t.term[s], magnitude[s] += t.magnitude[s];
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

CornerTerms termsOfCorner(const SurfaceMesh& mesh, Index h, std::vector<CornerTerms>& buffer) {
  const Index f = mesh.face(h);
  faceCornerTerms(mesh, f, faceFrame(mesh, f), [&mesh](Index g) { return faceFrame(mesh, g); }, kAll, buffer);
  return buffer[h - mesh.faceStart()[f]];
}

Accumulator accumulateVertex(const SurfaceMesh& mesh, Index v) {
  Accumulator acc;
  std::vector<CornerTerms> buffer;
  for (const Index* c = mesh.cornersBegin(v); c != mesh.cornersEnd(v); ++c) acc.add(termsOfCorner(mesh, *c, buffer));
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
  std::vector<CornerTerms> buffer;
  return termsOfCorner(mesh, h, buffer).term;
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
void normalsOfSchemesInto(const SurfaceMesh& mesh, unsigned mask, NormalsWorkspace& ws, std::array<VertexNormals, kSchemeCount>& out) {
  const Index nV = mesh.nVertices();
  auto& sum = ws.sum;
  auto& magnitude = ws.magnitude;
  for (std::size_t s = 0; s < kSchemeCount; ++s)
    if (mask & bit(s)) sum[s].assign(nV, Vec3(0.0)), magnitude[s].assign(nV, 0.0);
  // Frames are kept only when the Gauss-curvature term reads them across edges.
  auto& frames = ws.frames;
  frames.clear();
  if (mask & bit(std::size_t(Scheme::GaussCurvature))) {
    frames.resize(mesh.nFaces());
    for (Index f = 0; f < mesh.nFaces(); ++f) frames[f] = faceFrame(mesh, f);
  }
  const auto frameOf = [&frames](Index g) { return frames[g]; };
  const Index* fv = mesh.faceVertices().data();
  std::vector<CornerTerms> corner;
  for (Index f = 0; f < mesh.nFaces(); ++f) {
    const FaceFrame frame = frames.empty() ? faceFrame(mesh, f) : frames[f];
    if (frame.degenerate) continue;
    faceCornerTerms(mesh, f, frame, frameOf, mask, corner);
    const Index b = mesh.faceStart()[f];
    for (Index k = 0; k < corner.size(); ++k) {
      const Index v = fv[b + k];
      for (std::size_t s = 0; s < kSchemeCount; ++s)
        if (mask & bit(s)) sum[s][v] += corner[k].term[s], magnitude[s][v] += corner[k].magnitude[s];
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
