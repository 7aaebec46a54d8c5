#pragma once
//! Ray casts against a mesh's faces (for picking: WebGL cannot read depth back), through a bounding
//! volume hierarchy over the triangles of each face's fan, refitted in place when a vertex moves or
//! edges flip.

#include <cmath>
#include <cstdint>
#include <vector>

#include "mesh.h"

namespace ddg {

//! Where a ray first meets the mesh: its parameter t (origin + t · direction), the face, and the
//! three vertices of the fan triangle hit. face == kNone when the ray misses.
struct RayHit {
  double t = INFINITY;
  Index face = kNone;
  Index triangle[3] = {kNone, kNone, kNone};
};

//! The first hit of a ray, by testing every triangle: the reference the hierarchy is tested against.
RayHit castRayBruteForce(const SurfaceMesh& mesh, const Vec3& origin, const Vec3& direction);

class TriangleBvh {
public:
  //! Builds the hierarchy over mesh's fan triangles (runs of their Morton order cut at the codes'
  //! highest differing bit, up to 4 triangles a leaf).
  explicit TriangleBvh(const SurfaceMesh& mesh);
  //! The first hit of the ray origin + t · direction, t > 0: the brute force's answer, faster.
  RayHit cast(const SurfaceMesh& mesh, const Vec3& origin, const Vec3& direction) const;
  //! After vertex v moved: refits the boxes of the triangles around it and of their ancestors,
  //! allocating nothing.
  void refitAround(const SurfaceMesh& mesh, Index v);
  //! For a mesh whose faces are as many and as large but hold other vertices (after edge flips):
  //! takes its triangles and refits every box, keeping the hierarchy, allocating nothing. Casts stay
  //! exact; where the triangles moved far from where they were ordered, slower. False (nothing
  //! changed) for faces of other numbers or sizes.
  bool refit(const SurfaceMesh& mesh);
  //! The same where only `faces` hold other vertices (triangles, as many as the hierarchy's): their
  //! triangles and the boxes above them, allocating nothing. False (nothing changed) for faces of
  //! other numbers or sizes.
  bool refitFaces(const SurfaceMesh& mesh, const std::vector<Index>& faces);
  std::size_t nodeCount() const { return nodes_.size(); }

private:
  struct Node {
    Vec3 lo, hi;
    std::uint32_t first = 0, count = 0;    // a leaf's triangles: order_[first, first + count); count 0: inner node
    std::uint32_t left = 0, parent = ~0u;  // an inner node's children are left and left + 1
  };
  void growBox(const SurfaceMesh& mesh, Node& n, std::uint32_t triangle) const;  // to hold the triangle
  void fitLeaf(const SurfaceMesh& mesh, Node& n) const;
  void fitBoxes(const SurfaceMesh& mesh);  // every leaf's box from its triangles, then every inner node's
  // Face f's triangles' leaves, and their ancestors; `takeCorners`: their vertices from the mesh first.
  void refitTrianglesOf(const SurfaceMesh& mesh, Index f, bool takeCorners);
  std::vector<Node> nodes_;
  std::vector<std::uint32_t> order_;   // triangle ids, grouped by leaf
  std::vector<Index> corners_;         // three vertices per triangle
  std::vector<Index> face_;            // each triangle's face
  std::vector<std::uint32_t> leafOf_;  // each triangle's leaf
};

}  // namespace ddg
