#pragma once
//! The five vertex normals of the homework, and the Gauss-curvature normal, per vertex and for the
//! whole mesh.
//!
//! Every corner (vertex p in face f, with neighbours next and prev in f) contributes one term per
//! scheme; a vertex normal is the normalized sum over its corners:
//!   equally-weighted  N_f
//!   area-weighted     A_f N_f                                  (the vector area)
//!   angle-weighted    θ_f N_f                                  (θ_f the tip angle at p)
//!   mean-curvature    ½ (p_next − p_prev) × N_f = ½ u⊥         (the area gradient ∇_p A)
//!   sphere-inscribed  (e_next × e_prev) / (|e_next|² |e_prev|²)  (Max 1999; e = neighbour − p)
//!   gauss-curvature   −½ φ ê for the edge from p to p_next     (φ its signed dihedral angle, ê = e/|e|)
//! The Gauss-curvature normal (CMU DDG: ½ Σ (φ_ij / |e_ij|) e_ij, e_ij = p_j − p_i) is taken with the
//! opposite sign, which makes it the gradient of the total mean curvature Σ ½ ℓ φ: outward on convex
//! regions (K > 0), inward where K < 0. Each corner carries its outgoing edge, so every interior edge
//! is counted once.
//! The mean-curvature normal is oriented by the area gradient: outward on a convex, outward-oriented
//! surface, the opposite of the cotan Laplacian Δf. A degenerate face contributes nothing. Where the
//! sum cancels (|Σ| ≤ kCancellation · Σ |term|) the normal is *undefined*: reported as such, never NaN.

#include <array>
#include <cstdint>
#include <optional>
#include <string_view>
#include <vector>

#include "geometry.h"
#include "mesh.h"

namespace ddg {

enum class Scheme : std::uint8_t {
  EquallyWeighted,
  AreaWeighted,
  AngleWeighted,
  MeanCurvature,
  SphereInscribed,
  GaussCurvature
};
inline constexpr std::size_t kSchemeCount = 6;
//! The schemes in the homework's order, then the Gauss-curvature normal.
inline constexpr std::array<Scheme, kSchemeCount> kSchemes = {Scheme::EquallyWeighted, Scheme::AreaWeighted,
                                                              Scheme::AngleWeighted,   Scheme::MeanCurvature,
                                                              Scheme::SphereInscribed, Scheme::GaussCurvature};

//! CLI id, e.g. "angle-weighted".
std::string_view schemeId(Scheme s);
//! Name for people, e.g. "angle weighted".
std::string_view schemeName(Scheme s);
std::optional<Scheme> schemeFromId(std::string_view id);

//! A sum is said to cancel when its length is at most this fraction of the sum of its terms' lengths.
inline constexpr double kCancellation = 1e-9;

//! The terms of one corner (the tail of halfedge h), one per scheme, in kSchemes order.
std::array<Vec3, kSchemeCount> cornerTerms(const SurfaceMesh& mesh, Index h);

std::optional<Vec3> normalEquallyWeighted(const SurfaceMesh& mesh, Index v);
std::optional<Vec3> normalAreaWeighted(const SurfaceMesh& mesh, Index v);
std::optional<Vec3> normalAngleWeighted(const SurfaceMesh& mesh, Index v);
std::optional<Vec3> normalMeanCurvature(const SurfaceMesh& mesh, Index v);
std::optional<Vec3> normalSphereInscribed(const SurfaceMesh& mesh, Index v);
std::optional<Vec3> normalGaussCurvature(const SurfaceMesh& mesh, Index v);
//! The normal of vertex v under scheme s, or nothing where it is undefined.
std::optional<Vec3> vertexNormal(const SurfaceMesh& mesh, Index v, Scheme s);

//! One scheme's normals for every vertex: normal[v] is a unit vector where defined[v], else zero.
struct VertexNormals {
  std::vector<Vec3> normal;
  std::vector<std::uint8_t> defined;
  std::size_t countUndefined() const;
  std::optional<Vec3> at(Index v) const { return defined[v] ? std::optional<Vec3>(normal[v]) : std::nullopt; }
};

//! One scheme for every vertex.
VertexNormals vertexNormals(const SurfaceMesh& mesh, Scheme s);
//! All schemes for every vertex in one pass over the faces, in kSchemes order.
std::array<VertexNormals, kSchemeCount> allVertexNormals(const SurfaceMesh& mesh);
//! The given schemes for every vertex in one pass (the others' arrays are left empty).
std::array<VertexNormals, kSchemeCount> vertexNormalsOf(const SurfaceMesh& mesh, std::initializer_list<Scheme> schemes);

//! Scratch memory of the whole-mesh pass, kept between calls: on a large mesh, writing freshly
//! allocated memory costs more than the arithmetic (the drag demo recomputes every frame).
struct NormalsWorkspace {
  std::array<std::vector<Vec3>, kSchemeCount> sum;
  std::array<std::vector<double>, kSchemeCount> magnitude;
  std::vector<double> triangleSums;  //!< the triangle pass's per-vertex sums (one slot more per thread)
  bool sumsZero = true;              //!< triangleSums is all zero, as each pass leaves it (false while one runs)
  std::vector<std::uint8_t> owner;   //!< with more than one thread: which one adds the corners of each run of vertices
  //! A run of faces [first, last) one thread looks at; `allMine`: every corner there is of its own vertices.
  struct FaceSpan {
    Index first = 0, last = 0;
    bool allMine = false;
  };
  std::vector<std::vector<FaceSpan>> faceSpans;                   //!< and the runs of faces each thread looks at
  std::vector<std::vector<std::pair<Index, Index>>> vertexSpans;  //!< and the runs of vertices [first, last) it owns
  std::uint64_t ownersOf = 0;     //!< the connectivityId owner and the spans were found for (0: none)
  unsigned ownersThreads = 0;     //!< and for how many threads
  unsigned threads = 0;           //!< how many threads the last triangle pass ran on
  std::vector<Vec3> faceNormals;  //!< every face's unit normal (zero where degenerate), for the Gauss-curvature term
  //! Above this many bytes of normals a pass writes them past the caches (non-temporal stores, x86-64
  //! with AVX2): their lines are then not read first, nor do they evict the sums still to be read.
  //! Above 32 MB it pays; a single scheme's normals are below (docs/speed.md).
  std::size_t streamNormalsAbove = std::size_t(32) << 20;
};
//! The same pass into `out`, reusing `out`'s and the workspace's memory, on up to `threads` threads
//! (triangle meshes of at least 32,768 faces per thread, each adding the corners of the runs of
//! vertices first seen in its share of the faces, then normalising those vertices). On any number
//! of threads the result is bit for bit that of the per-vertex functions. The other schemes'
//! arrays in `out` are left as they were.
void vertexNormalsInto(const SurfaceMesh& mesh, std::initializer_list<Scheme> schemes, NormalsWorkspace& workspace,
                       std::array<VertexNormals, kSchemeCount>& out, unsigned threads = 1);

//! The vertices that share a face with v, sorted: exactly those whose normals can change when v moves
//! (their faces' normals, areas and angles, and the dihedral angles of those faces' edges, depend on v).
std::vector<Index> verticesSharingAFace(const SurfaceMesh& mesh, Index v);
//! Recomputes in place every scheme's normals of `vertices`, allocating nothing (so a caller that
//! listed them first cannot run out of memory half way).
void recomputeNormalsAt(const SurfaceMesh& mesh, const std::vector<Index>& vertices,
                        std::array<VertexNormals, kSchemeCount>& normals);
//! After vertex v has moved: recomputes in place the normals of verticesSharingAFace(mesh, v) and
//! returns them. Equal to a full recompute (tested).
std::vector<Index> updateNormalsAround(const SurfaceMesh& mesh, Index v,
                                       std::array<VertexNormals, kSchemeCount>& normals);

}  // namespace ddg
