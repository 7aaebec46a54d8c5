#include "normals.h"

#include <algorithm>

#include "normals_kernel.h"

namespace ddg {

using namespace kernel;

namespace {
constexpr std::array<std::string_view, kSchemeCount> kIds = {"equally-weighted", "area-weighted",    "angle-weighted",
                                                             "mean-curvature",   "sphere-inscribed", "gauss-curvature"};
constexpr std::array<std::string_view, kSchemeCount> kNames = {
    "equally weighted", "area weighted", "angle weighted", "mean curvature", "sphere inscribed", "Gauss curvature"};

// The terms of the corner at the tail of halfedge h, allocating nothing.
CornerTerms termsOfCorner(const SurfaceMesh& mesh, Index h) {
  return mesh.isTriangleMesh() ? triangleCornerTermsOf(mesh, h)
                               : polygonCornerTermsAt(mesh, h, faceFrame(mesh, mesh.face(h)), kAll);
}

// Every scheme's normal at vertex v, into `out`, allocating nothing.
void normalsAtVertex(const SurfaceMesh& mesh, Index v, const NormalsView& out) {
  if (mesh.isTriangleMesh()) return triangleVertexNormals(mesh, v, out);
  Accumulator acc;
  for (const Index* c = mesh.cornersBegin(v); c != mesh.cornersEnd(v); ++c) acc.add(termsOfCorner(mesh, *c));
  for (std::size_t s = 0; s < kSchemeCount; ++s) out.set(s, v, unitOrUndefined(acc.sum[s], acc.magnitude[s]));
}

std::optional<Vec3> normalOf(const SurfaceMesh& mesh, Index v, Scheme s) {
  std::array<VertexNormals, kSchemeCount> one;
  for (auto& n : one) n.normal.resize(1), n.defined.resize(1);
  normalsAtVertex(mesh, v, NormalsView(one, v));
  return one[std::size_t(s)].at(0);
}
}  // namespace

std::string_view schemeId(Scheme s) { return kIds[std::size_t(s)]; }
std::string_view schemeName(Scheme s) { return kNames[std::size_t(s)]; }
std::optional<Scheme> schemeFromId(std::string_view id) {
  for (Scheme s : kSchemes)
    if (schemeId(s) == id) return s;
  return std::nullopt;
}

std::array<Vec3, kSchemeCount> cornerTerms(const SurfaceMesh& mesh, Index h) { return termsOfCorner(mesh, h).term; }

std::optional<Vec3> normalEquallyWeighted(const SurfaceMesh& mesh, Index v) {
  return normalOf(mesh, v, Scheme::EquallyWeighted);
}
std::optional<Vec3> normalAreaWeighted(const SurfaceMesh& mesh, Index v) {
  return normalOf(mesh, v, Scheme::AreaWeighted);
}
std::optional<Vec3> normalAngleWeighted(const SurfaceMesh& mesh, Index v) {
  return normalOf(mesh, v, Scheme::AngleWeighted);
}
std::optional<Vec3> normalMeanCurvature(const SurfaceMesh& mesh, Index v) {
  return normalOf(mesh, v, Scheme::MeanCurvature);
}
std::optional<Vec3> normalSphereInscribed(const SurfaceMesh& mesh, Index v) {
  return normalOf(mesh, v, Scheme::SphereInscribed);
}
std::optional<Vec3> normalGaussCurvature(const SurfaceMesh& mesh, Index v) {
  return normalOf(mesh, v, Scheme::GaussCurvature);
}
std::optional<Vec3> vertexNormal(const SurfaceMesh& mesh, Index v, Scheme s) { return normalOf(mesh, v, s); }

std::size_t VertexNormals::countUndefined() const {
  return std::size_t(std::count(defined.begin(), defined.end(), std::uint8_t(0)));
}

std::vector<Index> verticesSharingAFace(const SurfaceMesh& mesh, Index v) {
  std::vector<Index> vertices;
  for (const Index* c = mesh.cornersBegin(v); c != mesh.cornersEnd(v); ++c) {
    const Index f = mesh.face(*c);
    for (Index h = mesh.faceStart()[f]; h < mesh.faceStart()[f + 1]; ++h) vertices.push_back(mesh.tailVertex(h));
  }
  std::sort(vertices.begin(), vertices.end());
  vertices.erase(std::unique(vertices.begin(), vertices.end()), vertices.end());
  return vertices;
}

void recomputeNormalsAt(const SurfaceMesh& mesh, const std::vector<Index>& vertices,
                        std::array<VertexNormals, kSchemeCount>& normals) {
  const NormalsView view(normals, 0);
  for (Index u : vertices) normalsAtVertex(mesh, u, view);
}

std::vector<Index> updateNormalsAround(const SurfaceMesh& mesh, Index v,
                                       std::array<VertexNormals, kSchemeCount>& normals) {
  std::vector<Index> affected = verticesSharingAFace(mesh, v);
  recomputeNormalsAt(mesh, affected, normals);
  return affected;
}

}  // namespace ddg
