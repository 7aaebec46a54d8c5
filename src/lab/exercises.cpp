#include "exercises.h"

#include <algorithm>
#include <cmath>

#include "shapes.h"
#include "surfaces.h"

namespace lab {

const Scene kScenes[7] = {
    {SceneKind::SignedAreas, "polygon", "Exercise 2.1: signed areas from any point q",
     "The triangles (q, p_i, p_i+1) are counted with sign: positive (filled blue) where they turn like the polygon, "
     "negative (vermillion) where they turn back. Grab q on the canvas and move it anywhere, even outside: where a "
     "positive and a negative triangle overlap they cancel (the pale parts), and their sum stays the polygon's area, "
     "A = ½ Σ ((p_i − q) × (p_i+1 − q)) · N.",
     [](int) {
       ddg::PolygonSoup s;
       s.positions = {Vec3(0, 0, 0), Vec3(2, 0, 0), Vec3(2, 1, 0), Vec3(1, 1, 0), Vec3(1, 2, 0), Vec3(0, 2, 0)};
       s.addFace({0, 1, 2, 3, 4, 5});
       return s;
     },
     false},
    {SceneKind::VectorAreaPatch, "patch", "Exercise 2.2: the vector area depends only on the boundary",
     "A dome spanning a fixed circle. Drag its interior vertices (D): the area changes, the vector area "
     "Σ A_f N_f does not: it is ½ ∫ x × dx around the boundary loop.",
     [](int) { return ddg::diskPatch(16, 5, [](double r) { return 0.8 * std::sqrt(1 - r * r); }); }, true},
    {SceneKind::VectorAreaBand, "band", "Exercise 2.2: a circular band has zero vector area",
     "A cylinder without caps: its two boundary circles run opposite ways, so the vector area is zero however the band "
     "is shaped. Drag vertices and watch it stay (near) zero.",
     [](int) {
       return ddg::makeShape("cylinder", {8, ddg::Tessellation::Regular, 1}).soup;
     },
     true},
    {SceneKind::TriangleGradient, "triangle", "Exercise 2.3: the area gradient of a triangle",
     "Drag a corner: the gradient of the area with respect to it is ½ u⊥, the opposite edge turned a quarter "
     "toward the corner, half its length (the orange arrow). Moving the corner along the edge changes nothing.",
     [](int) {
       ddg::PolygonSoup s;
       s.positions = {Vec3(0, 0, 0), Vec3(1, 0, 0), Vec3(0.3, 0.8, 0)};
       s.addFace({0, 1, 2});
       return s;
     },
     true},
    {SceneKind::CotanOneRing, "one-ring", "Exercise 2.4: the cotan formula on a one-ring",
     "Drag the centre: each face adds its ½ u⊥, and together they make ½ Σ (cot α_j + cot β_j)(p − p_j). "
     "The weights cot α_j + cot β_j are written on the edges; the two gradients in the panel agree.",
     [](int) { return ddg::oneRing(6, 0.4); }, true},
    {SceneKind::CotanLaplacian, "laplacian", "Exercise 2.5: the cotan Laplacian tends to 2HN",
     "The unit sphere, refined level by level. At each vertex the cotan Laplacian "
     "½ Σ (cot α_j + cot β_j)(p_j − p) (the area gradient reversed) is divided by a dual area and "
     "compared with 2HN, which on the sphere has length 2 and points to the centre. Drawn at each vertex, twice its "
     "length: the error over the circumcentric area (vermillion) and over the barycentric one, a third of each "
     "triangle (sky blue). With every vertex on the sphere, the circumcentric quotient's "
     "part along p is exact (that area is ½ p · ∇A there): only its sideways part errs, and from level 2 on its "
     "worst error halves with each level. The barycentric quotient's worst error stays above 13% from level 2 on, at a "
     "vertex with five neighbours: it does not converge pointwise.",
     [](int level) { return ddg::icosphere(level, 1.0); }, false, 5, 2},
    {SceneKind::Tetrahedra, "tetrahedra", "Exercise 2.6: tetrahedra from any point q",
     "A closed torus. Each triangle and a point q make a tetrahedron, counted with sign: positive (blue) where q is on "
     "the side the triangle's normal turns away from, negative (vermillion) where not. Grab q (where the grey edges "
     "meet) and move it anywhere, inside or outside: the signed volumes sum to the enclosed volume. Put q on a vertex "
     "p (drag it onto one): the tetrahedra of p's triangles are flat, the others do not depend on p, so the gradient of "
     "the volume at p is the sum over p's triangles of ⅓ A_i N_i (blue), a third of p's vector area Σ A_i N_i "
     "(green).",
     [](int) { return ddg::makeShape("torus", {6, ddg::Tessellation::Regular, 1}).soup; }, false},
};

const Scene* findScene(std::string_view id) {
  for (const Scene& scene : kScenes)
    if (id == scene.id) return &scene;
  return nullptr;
}

bool hasQ(const Scene& scene) { return scene.kind == SceneKind::SignedAreas || scene.kind == SceneKind::Tetrahedra; }

Vec3 startingQ(const Scene& scene) {
  return scene.kind == SceneKind::Tetrahedra ? Vec3(0.0, 0.0, 0.6) : Vec3(0.3, 0.4, 0.0);  // over the hole; in the L
}

SignedAreas signedAreas(const ddg::SurfaceMesh& polygon, const Vec3& q) {
  const std::vector<Vec3> corners = ddg::facePolygon(polygon, 0);
  return {ddg::signedArea(corners, q, Vec3(0, 0, 1)), glm::length(ddg::vectorArea(corners))};
}

DragGradients dragGradients(const ddg::SurfaceMesh& m, Index v, double meanEdge) {
  DragGradients g{m.isTriangleMesh() ? ddg::areaGradientCotan(m, v) : ddg::areaGradient(m, v),
                  ddg::areaGradientFiniteDifference(m, v, 1e-6 * meanEdge), ddg::volumeGradient(m, v),
                  ddg::volumeGradientFiniteDifference(m, v, 1e-6 * meanEdge)};
  bool polygons = false;
  for (const Index* c = m.cornersBegin(v); c != m.cornersEnd(v); ++c)
    polygons = polygons || m.faceDegree(m.face(*c)) != 3;
  g.identity = m.isBoundaryVertex(v) ? VolumeIdentity::AtBoundary
               : polygons            ? VolumeIdentity::BesidePolygons
                                     : VolumeIdentity::Holds;
  return g;
}

std::vector<Segment> dragArrows(const ddg::SurfaceMesh& m, Index v, const DragGradients& g, double meanEdge,
                                const std::optional<Vec3>& areaWeighted) {
  std::vector<Segment> arrows;
  const Vec3 p = m.position(v);
  // One scale for the total and the faces' parts (the largest arrow two mean edges long).
  double longest = glm::length(g.area);
  for (const Index* c = m.cornersBegin(v); c != m.cornersEnd(v); ++c)
    longest = std::max(longest, glm::length(ddg::cornerAreaGradient(m, *c)));
  const double scale = 2.0 * meanEdge / std::max(longest, 1e-300);
  arrows.push_back({p, p + scale * g.area, kVermillion});
  for (const Index* c = m.cornersBegin(v); c != m.cornersEnd(v); ++c) {
    const Vec3 centroid = ddg::faceCentroid(m, m.face(*c));
    arrows.push_back({centroid, centroid + scale * ddg::cornerAreaGradient(m, *c), kVermillion});
  }
  arrows.push_back({p, p + 2.0 * meanEdge / std::max(glm::length(g.volume), 1e-300) * g.volume, kBlue});
  if (areaWeighted) arrows.push_back({p, p + 1.5 * meanEdge * *areaWeighted, kBluishGreen});
  return arrows;
}

namespace {

constexpr Rgb kGrey{0.45f, 0.45f, 0.45f};

// Exercise 2.1: the sides of the triangles (q, p_i, p_i+1), over the polygon.
void signedTriangleSides(const ddg::SurfaceMesh& m, const Vec3& q, std::vector<Segment>& out) {
  const std::vector<Vec3> polygon = ddg::facePolygon(m, 0);
  const Vec3 lift(0, 0, 0.01);  // over the face, not in it
  for (std::size_t i = 0; i < polygon.size(); ++i) {
    const Vec3 &a = polygon[i], &b = polygon[(i + 1) % polygon.size()];
    const Rgb colour = glm::cross(a - q, b - q).z >= 0.0 ? kBlue : kVermillion;
    for (const auto& [from, to] : {std::pair{q, a}, std::pair{a, b}, std::pair{b, q}})
      out.push_back({from + lift, to + lift, colour});
  }
}

// The cotan Laplacian at v (−∇A), over either dual area.
Vec3 cotanLaplacian(const ddg::SurfaceMesh& m, Index v) { return -ddg::areaGradientCotan(m, v); }

// Exercise 2.5: at each vertex both quotients' errors against 2HN at twice their length (a 10% error,
// 0.2, is drawn 0.4 long on the unit sphere): the barycentric one's, the circumcentric one's over it.
void laplacianArrows(const ddg::SurfaceMesh& m, std::vector<Segment>& out) {
  if (!m.isTriangleMesh()) return;
  for (Index v = 0; v < m.nVertices(); ++v) {
    const Vec3 p = m.position(v), laplacian = cotanLaplacian(m, v), twoHN = -2.0 * glm::normalize(p);
    out.push_back({p, p + 2.0 * (laplacian / ddg::barycentricDualArea(m, v) - twoHN), kSkyBlue});
    out.push_back({p, p + 2.0 * (laplacian / ddg::circumcentricDualArea(m, v) - twoHN), kVermillion});
  }
}

// Exercise 2.6: the tetrahedra's edges from q; with q on vertex p, ⅓ Σ A_i N_i and Σ A_i N_i there.
void tetrahedraEdges(const ddg::SurfaceMesh& m, const Vec3& q, double meanEdge, std::vector<Segment>& out) {
  for (Index v = 0; v < m.nVertices(); ++v) out.push_back({q, m.position(v), kGrey});
  const auto p = vertexAtPoint(m, q);
  if (!p) return;
  Vec3 vectorArea(0.0);
  for (const Index* c = m.cornersBegin(*p); c != m.cornersEnd(*p); ++c) vectorArea += ddg::faceVectorArea(m, m.face(*c));
  const double scale = 1.5 * meanEdge / std::max(glm::length(vectorArea), 1e-300);
  out.push_back({q, q + scale * vectorArea, kBluishGreen});
  out.push_back({q, q + scale * ddg::volumeGradient(m, *p), kBlue});
}

}  // namespace

std::vector<Segment> sceneOverlay(const Scene& scene, const ddg::SurfaceMesh& m, const Vec3& q,
                                  const ddg::MeshTotals& totals, double meanEdge) {
  std::vector<Segment> out;
  switch (scene.kind) {
    case SceneKind::SignedAreas: signedTriangleSides(m, q, out); break;
    case SceneKind::VectorAreaPatch:
    case SceneKind::VectorAreaBand: {
      const Vec3 centroid = ddg::vertexCentroid(m);
      out.push_back(
          {centroid, centroid + totals.vectorArea / std::max(std::sqrt(totals.area), 1e-300), kReddishPurple});
      break;
    }
    case SceneKind::CotanLaplacian: laplacianArrows(m, out); break;
    case SceneKind::Tetrahedra: tetrahedraEdges(m, q, meanEdge, out); break;
    default: break;
  }
  return out;
}

LaplacianErrors laplacianErrors(const ddg::SurfaceMesh& m) {
  LaplacianErrors e;
  e.vertices = m.nVertices();
  for (Index v = 0; v < m.nVertices(); ++v) {
    const Vec3 laplacian = cotanLaplacian(m, v), twoHN = -2.0 * glm::normalize(m.position(v));
    const double circumcentric = glm::length(laplacian / ddg::circumcentricDualArea(m, v) - twoHN) / 2.0;
    const double barycentric = glm::length(laplacian / ddg::barycentricDualArea(m, v) - twoHN) / 2.0;
    e.circumcentric = std::max(e.circumcentric, circumcentric);
    if (barycentric > e.barycentric) e.barycentric = barycentric, e.worstBarycentric = v;
  }
  return e;
}

const std::vector<LaplacianErrors>& laplacianTable() {
  static const std::vector<LaplacianErrors> table = [] {
    const Scene& scene = *findScene("laplacian");
    std::vector<LaplacianErrors> out;
    for (int level = 0; level <= scene.maxLevel; ++level)
      out.push_back(laplacianErrors(ddg::SurfaceMesh{scene.build(level)}));
    return out;
  }();
  return table;
}

Tetrahedra tetrahedraFrom(const ddg::SurfaceMesh& m, const Vec3& q) {
  Tetrahedra t;
  t.enclosed = ddg::enclosedVolume(m);
  for (Index f = 0; f < m.nFaces(); ++f) {
    const double v = ddg::faceVolume(m, f, q);
    t.sum += v;
    (v > 0.0 ? t.positive : v < 0.0 ? t.negative : t.flat) += 1;
  }
  return t;
}

std::optional<Index> vertexAtPoint(const ddg::SurfaceMesh& m, const Vec3& q) {
  for (Index v = 0; v < m.nVertices(); ++v)
    if (m.position(v) == q) return v;
  return std::nullopt;
}

std::vector<FilledTriangle> sceneFills(const Scene& scene, const ddg::SurfaceMesh& m, const Vec3& q) {
  std::vector<FilledTriangle> out;
  if (scene.kind == SceneKind::Tetrahedra) {
    for (Index f = 0; f < m.nFaces(); ++f) {
      const double volume = ddg::faceVolume(m, f, q);
      const auto n = ddg::faceNormal(m, f);
      if (volume == 0.0 || !n || m.faceDegree(f) != 3) continue;
      const Vec3 lift = 0.004 * *n;  // over the face (the torus is about 2.8 wide)
      const std::vector<Vec3> c = ddg::facePolygon(m, f);
      out.push_back({{c[0] + lift, c[1] + lift, c[2] + lift}, volume > 0.0 ? kBlue : kVermillion, volume});
    }
    return out;
  }
  if (scene.kind != SceneKind::SignedAreas) return out;
  const std::vector<Vec3> polygon = ddg::facePolygon(m, 0);
  const Vec3 lift(0, 0, 0.005);  // over the face, under the outlines
  for (std::size_t i = 0; i < polygon.size(); ++i) {
    const Vec3 &a = polygon[i], &b = polygon[(i + 1) % polygon.size()];
    const double area = 0.5 * glm::cross(a - q, b - q).z;
    out.push_back({{q + lift, a + lift, b + lift}, area >= 0.0 ? kBlue : kVermillion, area});
  }
  return out;
}

std::vector<EdgeWeight> cotanWeightsAround(const ddg::SurfaceMesh& m, Index v) {
  std::vector<EdgeWeight> out;
  for (const Index* c = m.cornersBegin(v); c != m.cornersEnd(v); ++c) {
    const Index h = *c;
    const double weight = ddg::cotanOpposite(m, h) + (m.isBoundary(h) ? 0.0 : ddg::cotanOpposite(m, m.twin(h)));
    out.push_back({0.5 * (m.position(v) + m.position(m.tipVertex(h))), weight});
  }
  return out;
}

}  // namespace lab
