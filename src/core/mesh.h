#pragma once
//! Polygon surface mesh with halfedge connectivity, built from a face list and validated.

#include <cstdint>
#include <stdexcept>
#include <string>
#include <vector>

#include <glm/vec3.hpp>

namespace ddg {

using Vec3 = glm::dvec3;
using Index = std::uint32_t;

//! Coordinates beyond ±1e75 are refused: the sphere-inscribed weight multiplies four lengths, and
//! (2e75)⁴ is the largest such product a double holds.
inline constexpr double kMaxCoordinate = 1e75;

//! Sentinel for "no such element" (the twin of a boundary halfedge).
inline constexpr Index kNone = ~Index(0);

//! An invalid mesh: says which face or vertex is at fault so the caller can locate it in its file.
class MeshError : public std::runtime_error {
public:
  enum class Kind {
    NoFaces,
    FaceTooSmall,
    IndexOutOfRange,
    RepeatedVertex,
    NonManifoldEdge,
    InconsistentOrientation,
    NonFiniteCoordinate,
    CoordinateTooLarge
  };
  MeshError(Kind kind_, std::int64_t face_, std::int64_t vertex_, const std::string& message,
            std::vector<std::int64_t> faces_ = {}, std::int64_t edgeFrom_ = -1, std::int64_t edgeTo_ = -1)
      : std::runtime_error(message),
        kind(kind_),
        face(face_),
        vertex(vertex_),
        faces(std::move(faces_)),
        edgeFrom(edgeFrom_),
        edgeTo(edgeTo_) {}
  Kind kind;
  std::int64_t face;                //!< offending face (0-based), or -1
  std::int64_t vertex;              //!< offending vertex (0-based), or -1
  std::vector<std::int64_t> faces;  //!< every face involved (edge errors), in face order
  std::int64_t edgeFrom, edgeTo;    //!< the edge at fault (edge errors), or -1
  std::size_t facesOnEdge = 0;      //!< how many faces share it (NonManifoldEdge)
};

//! A face list: face f has the vertices faceVertices[faceStart[f] .. faceStart[f+1]) in
//! counter-clockwise order seen from outside.
struct PolygonSoup {
  std::vector<Vec3> positions;
  std::vector<Index> faceVertices;
  std::vector<Index> faceStart{0};  //!< size nFaces + 1

  void addFace(std::initializer_list<Index> vertices) {
    faceVertices.insert(faceVertices.end(), vertices);
    faceStart.push_back(Index(faceVertices.size()));
  }
  void addFace(const std::vector<Index>& vertices) {
    faceVertices.insert(faceVertices.end(), vertices.begin(), vertices.end());
    faceStart.push_back(Index(faceVertices.size()));
  }
  Index nFaces() const { return Index(faceStart.size() - 1); }
};

//! Halfedges are the faces' corners: halfedge h of face f runs from faceVertices[h] to the next
//! vertex of f. Boundary edges have one halfedge, whose twin is kNone. Geometry (positions) is kept
//! apart from connectivity so a vertex can move without touching the rest.
//!
//! Tolerated: boundary loops, isolated vertices, and non-manifold *vertices* (several fans meeting at
//! one point: the vertex's corners list reaches every face, so its normals are defined over all of
//! them). Rejected (MeshError): no faces, faces with fewer than 3 vertices, indices out of range, a
//! face repeating a vertex, an edge in more than two faces, neighbours with opposite orientation,
//! non-finite coordinates, coordinates beyond ±kMaxCoordinate.
class SurfaceMesh {
public:
  //! Builds and validates; throws MeshError.
  explicit SurfaceMesh(PolygonSoup soup);
  //! The same mesh, errors included, built faster where `soup`'s triangles differ from those of
  //! `like` in a few faces only (edge flips, a region retriangulated): the others' halfedges keep
  //! like's pairing, and the vertices not on a changed face like's corner lists.
  SurfaceMesh(PolygonSoup soup, const SurfaceMesh& like);

  Index nVertices() const { return Index(positions_.size()); }
  Index nFaces() const { return Index(faceStart_.size() - 1); }
  Index nHalfedges() const { return Index(faceVertices_.size()); }
  Index nEdges() const { return nEdges_; }

  // Geometry
  const std::vector<Vec3>& positions() const { return positions_; }
  const Vec3& position(Index v) const { return positions_[v]; }
  //! Moves a vertex (throws MeshError for a non-finite position).
  void setPosition(Index v, const Vec3& p);

  // Faces
  Index faceDegree(Index f) const { return faceStart_[f + 1] - faceStart_[f]; }
  Index faceHalfedge(Index f) const { return faceStart_[f]; }
  const std::vector<Index>& faceVertices() const { return faceVertices_; }
  const std::vector<Index>& faceStart() const { return faceStart_; }

  // Halfedges
  Index face(Index h) const { return halfedgeFace_[h]; }
  Index next(Index h) const { return h + 1 == faceStart_[face(h) + 1] ? faceStart_[face(h)] : h + 1; }
  Index prev(Index h) const { return h == faceStart_[face(h)] ? faceStart_[face(h) + 1] - 1 : h - 1; }
  Index twin(Index h) const { return twin_[h]; }
  bool isBoundary(Index h) const { return twin_[h] == kNone; }
  Index tailVertex(Index h) const { return faceVertices_[h]; }
  Index tipVertex(Index h) const { return faceVertices_[next(h)]; }
  //! Each undirected edge is listed once, by one of its halfedges.
  bool isEdgeRepresentative(Index h) const { return twin_[h] == kNone || h < twin_[h]; }

  // Vertices: the corners (= outgoing halfedges) at v, one per incident face.
  std::size_t vertexDegree(Index v) const { return cornerStart_[v + 1] - cornerStart_[v]; }
  const Index* cornersBegin(Index v) const { return corners_.data() + cornerStart_[v]; }
  const Index* cornersEnd(Index v) const { return corners_.data() + cornerStart_[v + 1]; }
  //! Vertex v's corners are corners()[cornerStart()[v] .. cornerStart()[v+1]).
  const std::vector<Index>& cornerStart() const { return cornerStart_; }
  const std::vector<Index>& corners() const { return corners_; }
  bool isBoundaryVertex(Index v) const;
  bool isIsolated(Index v) const { return vertexDegree(v) == 0; }
  bool isTriangleMesh() const { return nHalfedges() == 3 * nFaces(); }

  //! The face list this mesh was built from (for writing it back out).
  PolygonSoup soup() const;

  //! Names this mesh's connectivity, which never changes once built: distinct for every mesh built,
  //! kept by its copies, so that data derived from the connectivity alone can be cached by it.
  std::uint64_t connectivityId() const { return connectivityId_; }

private:
  void checkFacesAndPositions();
  void pairHalfedges();                        // every halfedge, with its twin or none
  std::vector<Index> checkFacesAndListTips();  // each halfedge's face, and its tip vertex
  void pairEdgeRun(Index v, Index hi, const Index* run, std::ptrdiff_t count);  // the halfedges of edge v-hi
  void listCorners();
  void listCornersLike(
      const SurfaceMesh& like,
      const std::vector<Index>& changed);           // like's lists, those at the changed triangles' vertices anew
  bool pairHalfedgesLike(const SurfaceMesh& like);  // false: not in a few faces, or invalid there (nothing to keep)
  std::vector<Vec3> positions_;
  std::vector<Index> faceVertices_;
  std::vector<Index> faceStart_;
  std::vector<Index> halfedgeFace_;
  std::vector<Index> twin_;
  std::vector<Index> cornerStart_;
  std::vector<Index> corners_;
  Index nEdges_ = 0;
  std::uint64_t connectivityId_ = 0;
};

//! The halfedges of triangles `faces` (of triangle meshes, as many faces in each) with their twins
//! in `a` and, where given, in `b`, sorted, each once: where an edit of those triangles can change
//! the pairing.
std::vector<Index> halfedgesOfAndAcross(const std::vector<Index>& faces, const SurfaceMesh& a,
                                        const SurfaceMesh* b = nullptr);

}  // namespace ddg
