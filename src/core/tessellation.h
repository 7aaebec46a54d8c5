#pragma once
//! Changing a triangulation without moving a vertex: the lever of every tessellation-dependence demo.

#include <array>
#include <cstdint>
#include <optional>
#include <vector>

#include "mesh.h"
#include "normals.h"

namespace ddg {

//! Flips up to `count` interior edges of a triangle mesh, chosen at random (seeded): the two triangles
//! (a, b, c) and (b, a, d) around edge ab become (a, d, c) and (b, c, d). An edge is skipped when cd is
//! already an edge (the flip would make it non-manifold) or when either face is not a triangle.
//! Vertex positions are untouched. Returns the number of edges flipped.
//!
//! Here and below, `connectivity`, where given, is the soup's mesh as the caller has it already (its
//! faces are the soup's): it is not built again (on a million faces most of one flip's time). The
//! same flips either way.
//! Where `sound` is given (the angle-weighted normals before the flips), only flips that make no
//! faulty triangle (triangleFault) are taken; where no flip would, the same flips as without it.
std::size_t flipRandomEdges(PolygonSoup& soup, std::uint64_t seed, std::size_t count,
                            const SurfaceMesh* connectivity = nullptr, const VertexNormals* sound = nullptr);

//! What is wrong with a triangle an edit would make: degenerate (kDegenerateFaceRatio, as the OBJ
//! reader judges faces), or folded (its normal more than 90° from the normal one of its corners had
//! before the edit).
struct TriangleFault {
  std::array<Index, 3> corners{};
  bool degenerate = false;
  Index vertex = 0;     //!< folded: the corner whose normal it turned from
  double degrees = 0.0;  //!< folded: by how much
};
//! The fault of triangle `corners` on `mesh`'s positions against `before` (the angle-weighted
//! normals before the edit; a corner whose normal is undefined does not count); none if sound.
std::optional<TriangleFault> triangleFault(const SurfaceMesh& mesh, const std::array<Index, 3>& corners,
                                           const VertexNormals& before);
//! The first fault among the triangles of `after` that `before` does not have (the same vertices):
//! what an edit of the triangles made. None where they are all sound.
std::optional<TriangleFault> firstFaultOfEdit(const SurfaceMesh& before, const SurfaceMesh& after,
                                              const VertexNormals& angleWeightedBefore);

//! Whether flipping interior edge h keeps the surface as it is: its two faces are triangles in one
//! plane (unit normals within kCoplanarRadians) whose quad is strictly convex (both new triangles
//! face the same way and are not degenerate). Only the cut of that flat quad changes.
inline constexpr double kCoplanarRadians = 1e-12;
bool flipKeepsSurface(const SurfaceMesh& mesh, Index h);
//! flipRandomEdges limited to the edges whose flip keeps the surface (flipKeepsSurface).
std::size_t flipRandomEdgesKeepingSurface(PolygonSoup& soup, std::uint64_t seed, std::size_t count,
                                          const SurfaceMesh* connectivity = nullptr);

//! Flips the edge between vertices a and b by the same rule; false (and the soup untouched) when
//! there is no such interior edge between two triangles, or when the other diagonal is an edge already.
bool flipEdge(PolygonSoup& soup, Index a, Index b, const SurfaceMesh* connectivity = nullptr);

//! The faces within `rings` rings of face `face`: the face, then every face sharing a vertex with the
//! region so far, `rings` times. Sorted.
std::vector<Index> faceRegion(const SurfaceMesh& mesh, Index face, int rings);

enum class RegionTriangulation : std::uint8_t {
  Delaunay,  //!< flip until every interior edge is locally Delaunay (opposite angles sum ≤ π)
  Random     //!< flip about half of the interior edges, in a seeded random order
};
struct RegionReport {
  std::size_t polygonsSplit = 0, flips = 0;
};
//! Retriangulates a region of faces without moving a vertex: its polygons become fans of triangles
//! (from each polygon's first corner), then edges with a region triangle on both sides are flipped.
//! Faces outside the region keep their vertices and order; the region's triangles follow the split.
//! Where `sound` is given (the angle-weighted normals before), no flip that would make a faulty
//! triangle (triangleFault) is taken; where none would, the same flips as without it.
RegionReport retriangulateRegion(PolygonSoup& soup, const std::vector<Index>& faces, RegionTriangulation how,
                                 std::uint64_t seed = 1, const SurfaceMesh* connectivity = nullptr,
                                 const VertexNormals* sound = nullptr);

//! Where two triangle meshes on the same vertices with as many faces differ, as after edge flips:
//! the faces whose vertices differ, and those faces' vertices in both (sorted): where any scheme's
//! normals can differ (a face's terms depend on it alone, the Gauss term's dihedral angles on the
//! two faces of an edge, whose ends are those faces' vertices).
struct TriangleChange {
  std::vector<Index> faces, vertices;
};
//! None where the positions or the face counts differ, or either mesh has a face that is not a triangle.
std::optional<TriangleChange> changedTriangles(const SurfaceMesh& before, const SurfaceMesh& after);

//! Every edge's two ends, tail and tip of the halfedge that represents it, edges in the order of
//! those halfedges: the wireframe's line list, and the slots EdgeSlots starts from.
std::vector<Index> edgeEnds(const SurfaceMesh& mesh);

//! Where each edge of a mesh is in a list of its edges (edgeEnds' order at first), kept through
//! edits of the triangles so that an edge that stays keeps its place: the edges an edit takes away
//! leave their slots to those it makes, and a line list drawn from the slots is rewritten there alone.
class EdgeSlots {
public:
  explicit EdgeSlots(const SurfaceMesh& mesh);
  //! The slot of halfedge h's edge where h represents it (SurfaceMesh::isEdgeRepresentative), else kNone.
  Index slot(Index h) const { return slot_[h]; }
  //! From the mesh listed (`before`) to `after`, which differ by `change` (changedTriangles(before,
  //! after)): the halfedges of `after` given a slot again, sorted, whose tails and tips are to be
  //! written there (every slot the edit can have changed is among theirs). None, and nothing
  //! changed, where the edges are not as many.
  std::optional<std::vector<Index>> update(const SurfaceMesh& before, const SurfaceMesh& after,
                                           const TriangleChange& change);

private:
  std::vector<Index> slot_;  // per halfedge
};

}  // namespace ddg
