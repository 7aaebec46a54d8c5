#pragma once
//! Discrete geometry of polygon meshes: vector area, tip angles, cotans, area and volume with their
//! gradients. Every function here is named after the quantity it computes.

#include <optional>
#include <span>

#include <glm/geometric.hpp>

#include "mesh.h"

namespace ddg {

//! A face whose area is below this fraction of its squared perimeter has no reliable normal
//! (the cross products are then dominated by rounding): it is *degenerate* and contributes nothing.
inline constexpr double kDegenerateFaceRatio = 1e-10;

//! Vector area ½ Σ (p_k − p_0) × (p_{k+1} − p_0) of a polygon, planar or not. Its length is the area,
//! its direction the normal. Measured from p_0 rather than the origin, which gives the same vector
//! without the cancellation of large coordinates.
Vec3 vectorArea(std::span<const Vec3> polygon);
//! Vector area of face f.
Vec3 faceVectorArea(const SurfaceMesh& mesh, Index f);
//! Area |vectorArea| of face f.
double faceArea(const SurfaceMesh& mesh, Index f);
//! Unit normal of face f, or nothing for a degenerate face.
std::optional<Vec3> faceNormal(const SurfaceMesh& mesh, Index f);
//! Whether face f is degenerate (see kDegenerateFaceRatio).
bool isDegenerateFace(const SurfaceMesh& mesh, Index f);
//! For a face degenerate only because it is small — scaled up (by a power of two, exactly) until its
//! edges are about 1 long, it has a normal: the square of its area underflowed (edges shorter than
//! about 1e-80) — its longest edge's length; nothing for any other face.
std::optional<double> degenerateOnlyAtItsSize(const SurfaceMesh& mesh, Index f);

//! Geometry of one face, computed once and shared by its corners.
struct FaceFrame {
  Vec3 vectorArea{0.0};
  Vec3 normal{0.0};  //!< unit; zero for a degenerate face
  double area = 0.0;
  bool degenerate = true;
};
FaceFrame faceFrame(const SurfaceMesh& mesh, Index f);
//! The frame of a face of vector area `vectorArea` and squared perimeter Σ ℓ² `squaredPerimeter`.
inline FaceFrame frameOfVectorArea(const Vec3& vectorArea, double squaredPerimeter) {
  FaceFrame frame;
  frame.vectorArea = vectorArea;
  frame.area = glm::length(vectorArea);
  frame.degenerate = !(frame.area > kDegenerateFaceRatio * squaredPerimeter);
  if (!frame.degenerate) frame.normal = vectorArea / frame.area;
  return frame;
}
//! faceFrame of the triangle (a, b, c), inline for loops over a triangle mesh's faces: faceFrame's
//! sums in faceFrame's order, so the same bits (faceFrame takes it for triangles).
inline FaceFrame triangleFrame(const Vec3& a, const Vec3& b, const Vec3& c) {
  const Vec3 ab = b - a, bc = c - b, ca = a - c;
  // From zero, as a polygon's sum is: a −0 becomes +0.
  return frameOfVectorArea(0.5 * (Vec3(0.0) + glm::cross(ab, c - a)),
                           (glm::dot(ab, ab) + glm::dot(bc, bc)) + glm::dot(ca, ca));
}

//! Signed area of a polygon measured from a point q: Σ ½ ((p_i − q) × (p_{i+1} − q)) · n, the
//! triangles (q, p_i, p_{i+1}) counted positive when they turn like the polygon around the unit
//! normal n. For a planar polygon it equals the polygon's area wherever q is (Exercise 2.1).
double signedArea(std::span<const Vec3> polygon, const Vec3& q, const Vec3& n);

//! Angle between two vectors, atan2(|a × b|, a · b): full precision near 0 and π, unlike acos.
double angleBetween(const Vec3& a, const Vec3& b);
//! Tip (corner) angle at p between the edges to next and prev, in [0, 2π): reflex when the corner
//! turns against the face normal n.
double tipAngle(const Vec3& p, const Vec3& next, const Vec3& prev, const Vec3& n);
//! Tip angle of the corner at the tail of halfedge h.
double cornerAngle(const SurfaceMesh& mesh, Index h);
//! Cotangent of the angle between u and v: (u · v) / |u × v|.
double cotan(const Vec3& u, const Vec3& v);
//! Cotangent of the angle opposite halfedge h in its (triangular) face.
double cotanOpposite(const SurfaceMesh& mesh, Index h);

//! Gradient with respect to p of the area of the triangle (p, a, b): ½ u⊥, u = b − a rotated π/2
//! in the triangle's plane toward p (Exercise 2.3). Zero for a degenerate triangle.
Vec3 triangleAreaGradient(const Vec3& p, const Vec3& a, const Vec3& b);
//! Gradient with respect to the tail of halfedge h of the area of its face (any polygon):
//! ½ (p_next − p_prev) × N_f, which for a triangle is ½ u⊥.
Vec3 cornerAreaGradient(const SurfaceMesh& mesh, Index h);

//! Total surface area Σ_f |A_f|.
double totalArea(const SurfaceMesh& mesh);
//! Gradient of the total area with respect to vertex v: Σ over its faces of the corner gradients.
//! It points *outward* on a convex outward-oriented surface (the negative of the cotan Laplacian).
Vec3 areaGradient(const SurfaceMesh& mesh, Index v);
//! The same gradient on a triangle mesh by the cotan formula ½ Σ_j (cot α_j + cot β_j)(p − p_j)
//! (Exercise 2.4), walking the one-ring's halfedges. Throws std::invalid_argument on polygon faces.
Vec3 areaGradientCotan(const SurfaceMesh& mesh, Index v);

//! Circumcentric dual area of vertex v on a triangle mesh, ⅛ Σ_j (cot α_j + cot β_j) |p_j − p|²: the
//! area the cotan Laplacian is divided by to approximate 2HN. It is the Voronoi area of v only where
//! no triangle at v is obtuse (an obtuse one's circumcentre lies outside it). Throws on polygon faces.
double circumcentricDualArea(const SurfaceMesh& mesh, Index v);
//! Barycentric dual area of vertex v: ⅓ Σ_f A_f over its triangles (a polygon's area shared among its
//! corners alike). Dividing the cotan Laplacian by it does not converge pointwise to 2HN (Exercise 2.5).
double barycentricDualArea(const SurfaceMesh& mesh, Index v);

//! Enclosed volume Σ of signed tetrahedra (q, p_0, p_k, p_{k+1}) over each face's fan; for a closed
//! mesh it does not depend on q.
double enclosedVolume(const SurfaceMesh& mesh, const Vec3& q = Vec3(0.0));
//! Face f's part of it: the signed volume of the tetrahedra (q, p_0, p_k, p_{k+1}) of its fan.
double faceVolume(const SurfaceMesh& mesh, Index f, const Vec3& q = Vec3(0.0));
//! ⅓ Σ_f A_f N_f over the faces of vertex v (Exercise 2.6): the gradient of the enclosed volume with
//! respect to v where v is inside the surface and its faces are triangles; at a boundary vertex or
//! beside a polygon it is not (volumeGradientFiniteDifference is).
Vec3 volumeGradient(const SurfaceMesh& mesh, Index v);

//! Σ of the areas of the faces around vertex v, with v placed at p: all of the total area that
//! depends on v (so moving v changes the total by areaAround(new) − areaAround(old)).
double areaAround(const SurfaceMesh& mesh, Index v, const Vec3& p);
//! Σ of the signed tetrahedra (origin, fan of the face) of the faces around v, with v placed at p.
double volumeAround(const SurfaceMesh& mesh, Index v, const Vec3& p);
//! Gradients of the total area and enclosed volume with respect to v by central differences of
//! areaAround / volumeAround (step h): the numbers the drag demo sets beside the analytic gradients.
Vec3 areaGradientFiniteDifference(const SurfaceMesh& mesh, Index v, double h);
Vec3 volumeGradientFiniteDifference(const SurfaceMesh& mesh, Index v, double h);

//! The totals the app shows of a mesh: its area Σ |A_f|, enclosed volume, vector area Σ A_f, and the
//! sum of its halfedges' lengths (interior edges twice; its mean sets the scale of glyphs and steps).
struct MeshTotals {
  double area = 0.0, volume = 0.0, halfedgeLength = 0.0;
  Vec3 vectorArea{0.0};
  //! Adds face f of `mesh` (sign 1), or takes it away (sign −1): after an edit of a few faces, the
  //! totals from their change alone.
  void add(const SurfaceMesh& mesh, Index f, double sign = 1.0);
};
MeshTotals meshTotals(const SurfaceMesh& mesh);

//! The face's vertex positions, in order (for the span-based functions).
std::vector<Vec3> facePolygon(const SurfaceMesh& mesh, Index f);

//! The mean of the face's vertex positions.
Vec3 faceCentroid(const SurfaceMesh& mesh, Index f);
//! The mean of every vertex position of the mesh.
Vec3 vertexCentroid(const SurfaceMesh& mesh);
//! The halfedge of face f whose edge (as a segment) is nearest to the point `at`.
Index nearestEdgeOfFace(const SurfaceMesh& mesh, Index f, const Vec3& at);

}  // namespace ddg
