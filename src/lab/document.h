#pragma once
//! The mesh shown and all derived from it: picking hierarchy, the six schemes' normals, the exact
//! normal of a procedural shape, totals, origin and mean edge. Every change is all-or-nothing and
//! says what changed.

#include <array>
#include <cstdint>
#include <functional>
#include <optional>
#include <vector>

#include "geometry.h"
#include "mesh.h"
#include "mesh_id.h"
#include "normals.h"
#include "ray_cast.h"
#include "tessellation.h"

namespace lab {

using Normals = std::array<ddg::VertexNormals, ddg::kSchemeCount>;

//! What a change of the document changed, for those who draw it; one or more changes merged.
struct Change {
  bool mesh = false;                //!< a new mesh (its buffers staged): everything drawn anew
  bool triangles = false;           //!< other triangles on the same vertices (staged)
  std::optional<float> viewRadius;  //!< the view to reset, to a scene of this radius (none: kept)
  std::vector<Index> vertices;      //!< whose normals changed (sorted, without repeats)
  std::vector<Index> moved;         //!< whose positions changed (without repeats)
  bool redraw = false;              //!< the lists were lost (out of memory): draw everything anew
  bool shown() const { return mesh || triangles; }
  bool any() const { return mesh || triangles || redraw || !vertices.empty() || !moved.empty(); }
  //! This change, then `next`. Never throws: out of memory, `redraw` says the lists are incomplete.
  void merge(Change next) noexcept;
};

//! How long the last operations took, in milliseconds (−1: none yet on this mesh).
struct Timings {
  double recomputeMs = 0.0;       //!< one full recompute of the six schemes
  unsigned recomputeThreads = 1;  //!< on how many threads it ran
  double setupMs = 0.0, bvhMs = 0.0;
  double moveMs = -1.0, localUpdateMs = -1.0;  //!< the last vertex move, and its normals
  double editMs = -1.0;                        //!< the last edit of the triangles: its normals
  Index editVertices = 0;                      //!< at how many vertices
};

class Document {
public:
  //! Called with the mesh about to be shown, its origin, and (after an edit of the triangles) the
  //! change: the last step that may fail (std::bad_alloc) before the document commits.
  using Stage =
      std::function<void(const ddg::SurfaceMesh& next, const Vec3& origin, const ddg::TriangleChange* change)>;

  //! `threads`: the most the whole-mesh pass takes.
  explicit Document(unsigned threads = 1) : threads_(threads) {}
  void onStage(Stage stage) { stage_ = std::move(stage); }

  bool empty() const { return !mesh_; }
  const ddg::SurfaceMesh& mesh() const { return *mesh_; }
  const ddg::TriangleBvh& bvh() const { return *bvh_; }
  const Normals& normals() const { return normals_; }
  const ddg::VertexNormals& normals(ddg::Scheme s) const { return normals_[std::size_t(s)]; }
  const std::optional<ddg::VertexNormals>& exact() const { return exact_; }
  const ddg::MeshTotals& totals() const { return totals_; }
  const Vec3& origin() const { return origin_; }
  double meanEdge() const { return meanEdge_; }
  const MeshId& id() const { return id_; }
  const Timings& timings() const { return timings_; }
  //! Counts the changes of the mesh and its normals: what is derived from them is current while it stays.
  std::uint64_t revision() const { return revision_; }
  //! `normals-lab bench`'s JSON for the mesh shown, on up to `threads`; the mesh and its normals end
  //! as they began.
  std::string bench(unsigned threads, int repeat);

  //! Shows `mesh` with this id. `keepView`: the same vertices under another tessellation. Throws
  //! (std::bad_alloc, or what the stage throws) with the document as it was.
  Change show(ddg::SurfaceMesh mesh, MeshId id, std::optional<ddg::VertexNormals> exact, bool keepView = false);
  //! Shows `mesh`, the mesh shown with other triangles on the same vertices. Where `triangles`
  //! (changedTriangles) holds, only it is recomputed. The view and the exact normal are kept.
  Change showEdited(ddg::SurfaceMesh mesh, MeshId id, std::optional<ddg::TriangleChange> triangles);
  //! Moves vertex v to p: its faces' totals, normals and picking boxes in place. Throws
  //! ddg::MeshError (p not finite) or std::bad_alloc before anything changes.
  Change moveVertex(Index v, const Vec3& p);
  //! The id alone, for a move recorded or undone (nothing else changes).
  MeshId& id() { return id_; }

  //! Every scheme's normals at `vertices` only, in their order.
  Normals normalsAt(const std::vector<Index>& vertices) const;

private:
  void recomputeAll(const ddg::SurfaceMesh& mesh);
  Change commit(ddg::SurfaceMesh mesh, MeshId id, std::optional<ddg::VertexNormals> exact);

  unsigned threads_;
  Stage stage_;
  std::optional<ddg::SurfaceMesh> mesh_;
  std::optional<ddg::TriangleBvh> bvh_;  // for picking, refitted as vertices move
  MeshId id_;
  Normals normals_;
  ddg::NormalsWorkspace workspace_;
  std::optional<ddg::VertexNormals> exact_;
  ddg::MeshTotals totals_;
  Vec3 origin_{0.0};
  double meanEdge_ = 1.0;  // the mean halfedge length
  Timings timings_;
  std::uint64_t revision_ = 0;
};

}  // namespace lab
