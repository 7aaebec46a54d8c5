#include "exercises.h"

#include <algorithm>
#include <cmath>

#include "shapes.h"
#include "surfaces.h"

namespace lab {

const Scene kScenes[5] = {
    {SceneKind::SignedAreas, "polygon", "Exercise 2.1: signed areas from any point q",
     "The triangles (q, p_i, p_i+1) are counted with sign: positive (filled blue) where they turn like the polygon, "
     "negative (vermillion) where they turn back. Grab q on the canvas and move it anywhere, even outside: where a "
     "positive and a negative triangle overlap they cancel (the pale parts), and their sum stays the polygon's area, "
     "A = 1/2 sum ((p_i - q) x (p_i+1 - q)) . N.",
     [] {
       ddg::PolygonSoup s;
       s.positions = {Vec3(0, 0, 0), Vec3(2, 0, 0), Vec3(2, 1, 0), Vec3(1, 1, 0), Vec3(1, 2, 0), Vec3(0, 2, 0)};
       s.addFace({0, 1, 2, 3, 4, 5});
       return s;
     },
     false},
    {SceneKind::VectorAreaPatch, "patch", "Exercise 2.2: the vector area depends only on the boundary",
     "A dome spanning a fixed circle. Drag its interior vertices (D): the area changes, the vector area "
     "(the sum over faces of A_f N_f) does not - it is 1/2 the integral over the boundary loop of x cross dx.",
     [] { return ddg::diskPatch(16, 5, [](double r) { return 0.8 * std::sqrt(1 - r * r); }); }, true},
    {SceneKind::VectorAreaBand, "band", "Exercise 2.2: a circular band has zero vector area",
     "A cylinder without caps: its two boundary circles run opposite ways, so the vector area is zero however the band "
     "is shaped. Drag vertices and watch it stay (near) zero.",
     [] {
       return ddg::makeShape("cylinder", {8, ddg::Tessellation::Regular, 1}).soup;
     },
     true},
    {SceneKind::TriangleGradient, "triangle", "Exercise 2.3: the area gradient of a triangle",
     "Drag a corner: the gradient of the area with respect to it is 1/2 u-perp, the opposite edge turned a quarter "
     "toward the corner, half its length (the orange arrow). Moving the corner along the edge changes nothing.",
     [] {
       ddg::PolygonSoup s;
       s.positions = {Vec3(0, 0, 0), Vec3(1, 0, 0), Vec3(0.3, 0.8, 0)};
       s.addFace({0, 1, 2});
       return s;
     },
     true},
    {SceneKind::CotanOneRing, "one-ring", "Exercise 2.4: the cotan formula on a one-ring",
     "Drag the centre: each face adds its 1/2 u-perp, and together they make 1/2 sum (cot a_j + cot b_j)(p - p_j). "
     "The weights cot a_j + cot b_j are written on the edges; the two gradients in the panel agree.",
     [] { return ddg::oneRing(6, 0.4); }, true},
};

const Scene* findScene(std::string_view id) {
  for (const Scene& scene : kScenes)
    if (id == scene.id) return &scene;
  return nullptr;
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

std::vector<Segment> sceneOverlay(const Scene& scene, const ddg::SurfaceMesh& m, const Vec3& q,
                                  const ddg::MeshTotals& totals) {
  std::vector<Segment> out;
  if (scene.kind == SceneKind::SignedAreas) {
    const std::vector<Vec3> polygon = ddg::facePolygon(m, 0);
    const Vec3 lift(0, 0, 0.01);  // over the face, not in it
    for (std::size_t i = 0; i < polygon.size(); ++i) {
      const Vec3 &a = polygon[i], &b = polygon[(i + 1) % polygon.size()];
      const Rgb colour = glm::cross(a - q, b - q).z >= 0.0 ? kBlue : kVermillion;
      for (const auto& [from, to] : {std::pair{q, a}, std::pair{a, b}, std::pair{b, q}})
        out.push_back({from + lift, to + lift, colour});
    }
  }
  if (scene.kind == SceneKind::VectorAreaPatch || scene.kind == SceneKind::VectorAreaBand) {
    const Vec3 centroid = ddg::vertexCentroid(m);
    out.push_back({centroid, centroid + totals.vectorArea / std::max(std::sqrt(totals.area), 1e-300), kReddishPurple});
  }
  return out;
}

std::vector<FilledTriangle> sceneFills(const Scene& scene, const ddg::SurfaceMesh& m, const Vec3& q) {
  std::vector<FilledTriangle> out;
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
