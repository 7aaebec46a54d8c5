#pragma once
//! The homework's exercises as scenes: a mesh, a paragraph, and what the canvas draws over it (plain
//! segments in mesh coordinates), with the numbers the panel shows.

#include <optional>
#include <span>
#include <string_view>
#include <vector>

#include "geometry.h"
#include "mesh.h"
#include "palette.h"

namespace lab {

using ddg::Index;
using ddg::Vec3;

enum class SceneKind {
  SignedAreas,
  VectorAreaPatch,
  VectorAreaBand,
  TriangleGradient,
  CotanOneRing,
  CotanLaplacian,
  Tetrahedra
};

struct Scene {
  SceneKind kind;
  const char* id;  //!< in links: scene:ID, or scene:ID:LEVEL where it has levels
  const char* title;
  const char* text;
  ddg::PolygonSoup (*build)(int level);
  bool dragTool;         //!< opened with the drag tool on
  int maxLevel = 0;      //!< refinements 0..maxLevel (0: the scene has one mesh)
  int defaultLevel = 0;  //!< the level scene:ID opens
};
extern const Scene kScenes[7];
//! Whether the scene has a point q to grab (Exercises 2.1 and 2.6), and where q starts.
bool hasQ(const Scene& scene);
Vec3 startingQ(const Scene& scene);
//! The scene with this id; none where there is no such scene.
const Scene* findScene(std::string_view id);

struct Segment {
  Vec3 from, to;
  Rgb colour;
};

//! A triangle filled over the surface, see-through: Exercise 2.1's signed triangles from q.
struct FilledTriangle {
  std::array<Vec3, 3> corners;
  Rgb colour;
  double signedArea = 0.0;  //!< its area, negative where it turns the other way round N = +z (2.6: its tetrahedron's volume)
};
//! The triangles (q, p_i, p_i+1) of Exercise 2.1's polygon, blue where they turn the polygon's way
//! (positive area), vermillion where not; Exercise 2.6's faces, blue where the tetrahedron from q to
//! them is positive, vermillion where negative, none where flat; none in another scene.
std::vector<FilledTriangle> sceneFills(const Scene& scene, const ddg::SurfaceMesh& mesh, const Vec3& q);

//! Exercise 2.1's two numbers: the signed areas of the triangles (q, p_i, p_i+1) summed, and the area.
struct SignedAreas {
  double sum, area;
};
//! Of the polygon scene's one face (in the plane z = 0), from q.
SignedAreas signedAreas(const ddg::SurfaceMesh& polygon, const Vec3& q);

//! The gradients at a dragged vertex, by their formulas and by finite differences (steps of 10⁻⁶
//! mean edges).
//! Whether ⅓ Σ A_f N_f is the gradient of the enclosed volume at the dragged vertex: at a vertex
//! inside the surface all of whose faces are triangles; not at the boundary, not beside a polygon.
enum class VolumeIdentity : std::uint8_t { Holds, AtBoundary, BesidePolygons };
struct DragGradients {
  Vec3 area{0.0}, areaFD{0.0}, volume{0.0}, volumeFD{0.0};
  VolumeIdentity identity = VolumeIdentity::Holds;
};
DragGradients dragGradients(const ddg::SurfaceMesh& mesh, Index v, double meanEdge);
//! Their arrows: the area gradient and each face's own ½ u⊥ (one scale, so they add up on screen),
//! the volume gradient, and the area-weighted normal where it is defined.
std::vector<Segment> dragArrows(const ddg::SurfaceMesh& mesh, Index v, const DragGradients& g, double meanEdge,
                                const std::optional<Vec3>& areaWeighted);

//! What a scene draws: the signed triangles from q (2.1), the vector area from the centroid (2.2),
//! the cotan Laplacian over each dual area at every vertex (2.5), the tetrahedra's edges from q and,
//! with q on a vertex, its volume gradient beside its vector area (2.6).
std::vector<Segment> sceneOverlay(const Scene& scene, const ddg::SurfaceMesh& mesh, const Vec3& q,
                                  const ddg::MeshTotals& totals, double meanEdge);

//! Exercise 2.5 on a mesh of the unit sphere: the worst relative error over the vertices of the cotan
//! Laplacian Δp = ½ Σ (cot α + cot β)(p_j − p) divided by each dual area, against 2HN = −2p/|p|.
struct LaplacianErrors {
  Index vertices = 0;
  double circumcentric = 0.0, barycentric = 0.0;
  Index worstBarycentric = 0;  //!< the vertex where the barycentric area errs most
};
LaplacianErrors laplacianErrors(const ddg::SurfaceMesh& sphere);
//! The same for the scene's every level, 0 to its maxLevel (computed once).
const std::vector<LaplacianErrors>& laplacianTable();

//! Exercise 2.6: the tetrahedra from q to every face (each face's fan), their signed volumes summed,
//! against the enclosed volume (from the origin), and how many are positive, negative and flat (q in
//! the plane of their face: the faces at q where q is on a vertex).
struct Tetrahedra {
  double sum = 0.0, enclosed = 0.0;
  std::size_t positive = 0, negative = 0, flat = 0;
};
Tetrahedra tetrahedraFrom(const ddg::SurfaceMesh& mesh, const Vec3& q);
//! The vertex at q exactly (q put on it); none elsewhere.
std::optional<Index> vertexAtPoint(const ddg::SurfaceMesh& mesh, const Vec3& q);

//! Exercise 2.4's weights cot α + cot β on the edges at v, with their midpoints.
struct EdgeWeight {
  Vec3 midpoint;
  double weight;
};
std::vector<EdgeWeight> cotanWeightsAround(const ddg::SurfaceMesh& mesh, Index v);

}  // namespace lab
