#pragma once
// The normals' code shared by its three sources (not part of the core's interface): a corner's terms
// on polygons, the sums and normalisation of one vertex, what one thread of the pass adds, and the
// triangle kernel's entry points (normals_kernel.cpp), which the pass (normals_pass.cpp) and the
// per-vertex functions (normals.cpp) call.

#include <algorithm>
#include <array>
#include <bit>
#include <cmath>
#include <optional>

#include <glm/geometric.hpp>

#include "angle.h"
#include "geometry.h"
#include "normals.h"

namespace ddg::kernel {

inline constexpr unsigned bit(std::size_t s) { return 1u << s; }
inline constexpr unsigned kAll = (1u << kSchemeCount) - 1;

// The per-scheme terms of one corner at p of a polygon (not the Gauss-curvature term, which needs
// the face across an edge: gaussTerm adds it); only the schemes in `mask` are computed.
inline std::array<Vec3, kSchemeCount> terms(const FaceFrame& face, const Vec3& p, const Vec3& next, const Vec3& prev,
                                            unsigned mask) {
  std::array<Vec3, kSchemeCount> t{};
  if (face.degenerate) return t;
  const Vec3 u = next - p, w = prev - p;
  const Vec3 c = glm::cross(u, w);
  if (mask & bit(0)) t[0] = face.normal;
  if (mask & bit(1)) t[1] = face.vectorArea;
  if (mask & bit(2)) t[2] = tipAngle(p, next, prev, face.normal) * face.normal;  // reflex where the corner turns back
  if (mask & bit(3)) t[3] = 0.5 * glm::cross(next - prev, face.normal);
  if (mask & bit(4)) t[4] = c / (glm::dot(u, u) * glm::dot(w, w));
  return t;
}

// One corner's terms and their lengths (the lengths tell cancellation from a true zero).
struct CornerTerms {
  std::array<Vec3, kSchemeCount> term{};
  std::array<double, kSchemeCount> magnitude{};
};

// The Gauss-curvature term of the corner at the tail of h: −½ φ ê for its outgoing edge, φ the signed
// dihedral angle between h's face and the face across that edge (polygon meshes; triangles have it
// in the kernel's face code).
inline void gaussTerm(const SurfaceMesh& mesh, Index h, CornerTerms& t) {
  t.term[5] = Vec3(0.0), t.magnitude[5] = 0.0;
  if (mesh.isBoundary(h)) return;
  const FaceFrame here = faceFrame(mesh, mesh.face(h)), across = faceFrame(mesh, mesh.face(mesh.twin(h)));
  if (here.degenerate || across.degenerate) return;
  const Vec3& normal = here.normal;
  const auto& P = mesh.positions();
  const Vec3 ehat = glm::normalize(P[mesh.tipVertex(h)] - P[mesh.tailVertex(h)]);
  const double sine = glm::dot(ehat, glm::cross(normal, across.normal));
  const double dihedral = std::copysign(angleOf(std::abs(sine), glm::dot(normal, across.normal)), sine);
  t.term[5] = -0.5 * dihedral * ehat, t.magnitude[5] = 0.5 * std::abs(dihedral);
}

// The terms of the corner at the tail of halfedge h of a polygon (frame: its face's), for the schemes
// in `mask` (the others zero); triangle meshes take the kernel below.
inline CornerTerms polygonCornerTermsAt(const SurfaceMesh& mesh, Index h, const FaceFrame& frame, unsigned mask) {
  CornerTerms out;
  if (frame.degenerate) return out;
  const Index f = mesh.face(h), b = mesh.faceStart()[f], e = mesh.faceStart()[f + 1];
  const auto& P = mesh.positions();
  const Vec3& p = P[mesh.tailVertex(h)];
  const Vec3& next = P[mesh.tailVertex(h + 1 == e ? b : h + 1)];
  const Vec3& prev = P[mesh.tailVertex(h == b ? e - 1 : h - 1)];
  const auto t = terms(frame, p, next, prev, mask & ~bit(5));
  for (std::size_t s = 0; s < kSchemeCount; ++s) out.term[s] = t[s], out.magnitude[s] = glm::length(t[s]);
  if (mask & bit(5)) gaussTerm(mesh, h, out);
  return out;
}

// Faces per block: the block's buffers, 15 KB, stay in L1 (the size measured best: docs/speed.md).
inline constexpr int kBlock = 32;

// Sums of one vertex's corner terms and of their lengths.
struct Accumulator {
  std::array<Vec3, kSchemeCount> sum{};
  std::array<double, kSchemeCount> magnitude{};
  void add(const CornerTerms& t) {
    for (std::size_t s = 0; s < kSchemeCount; ++s) sum[s] += t.term[s], magnitude[s] += t.magnitude[s];
  }
};

// Far from underflow and overflow (a squared length in this range), one square root and one
// division give the unit vector.
inline bool inOneSquareRootRange(double len2) { return len2 > 1e-280 && len2 < 1e280; }

inline std::optional<Vec3> unitOrUndefined(const Vec3& sum, double magnitude) {
  const double len2 = glm::dot(sum, sum);
  if (inOneSquareRootRange(len2)) {
    const double len = std::sqrt(len2);
    if (!(len > kCancellation * magnitude)) return std::nullopt;
    return sum * (1.0 / len);
  }
  const double len = glm::length(sum);
  if (!(len > kCancellation * magnitude) || !(len > 0.0)) return std::nullopt;
  // Otherwise scale to the largest component first: sums of tiny terms (the sphere-inscribed weights
  // of a mesh with coordinates near 1e75 are near 1e-150) would lose digits to underflow when squared.
  const Vec3 scaled = sum / std::max({std::abs(sum.x), std::abs(sum.y), std::abs(sum.z)});
  return scaled / glm::length(scaled);
}

// Where the kernel writes: vertex v's normal under scheme s goes to normal[s][v − first].
struct NormalsView {
  std::array<Vec3*, kSchemeCount> normal{};
  std::array<std::uint8_t*, kSchemeCount> defined{};
  Index first = 0;
  NormalsView(std::array<VertexNormals, kSchemeCount>& out, Index first_) : first(first_) {
    for (std::size_t s = 0; s < kSchemeCount; ++s) normal[s] = out[s].normal.data(), defined[s] = out[s].defined.data();
  }
  void set(std::size_t s, Index v, const std::optional<Vec3>& n) const {
    normal[s][v - first] = n.value_or(Vec3(0.0));
    defined[s][v - first] = n ? 1 : 0;
  }
};

// Vertices go to threads in runs of this many, so that threads seldom write the same cache line of
// sums (only where two runs meet).
inline constexpr Index kOwnerRun = 8;

// Which corners one thread of the pass adds, and where: with one thread all of them, into
// sums[kStride · v]; with more, thread t adds the corners of the vertices owner[v / kOwnerRun] == t
// gives it and sends the others to its own slot `sink` (written, never read). It looks at the faces
// [fBegin, fEnd).
struct CornerShare {
  Index fBegin, fEnd;
  const std::uint8_t* owner = nullptr;  // none: every vertex is this thread's
  std::uint8_t thread = 0;
  Index sink = 0;
  bool mine(Index v) const { return !owner || owner[v / kOwnerRun] == thread; }
  Index slot(Index v) const { return mine(v) ? v : sink; }
  bool touches(const Index* v) const {
    return !owner || mine(v[0]) || mine(v[1]) || mine(v[2]);
  }  // a triangle with a corner to add
};

inline constexpr unsigned kFive = kAll & ~bit(5);
// The masks with code of their own; any other is computed as kAll.
constexpr unsigned dispatched(unsigned mask) {
  return (mask == bit(0) || mask == bit(1) || mask == bit(2) || mask == bit(3) || mask == bit(4) || mask == kFive)
             ? mask
             : kAll;
}
//! Doubles a vertex's sums take for the schemes of `mask` (as dispatched).
int strideOf(unsigned mask);
//! Whether four-double vectors pay in the code that runs (AVX2 or AVX-512, NL_TWO_LANES unset).
bool fourLanesPay();
//! The triangle pass's corner terms of `share`'s faces added into `sums`.
void scatterTriangles(const SurfaceMesh& mesh, unsigned mask, const CornerShare& share, double* sums,
                      const Vec3* faceNormals, bool fourLanes);
//! The normals of the vertices [vBegin, vEnd) from `sums`, which are cleared once read.
void normalizeSums(const SurfaceMesh& mesh, unsigned mask, double* sums, Index vBegin, Index vEnd,
                   const NormalsView& out, bool fourLanes, bool stream);
//! Every scheme's normal of vertex v of a triangle mesh, by the kernel's face code.
void triangleVertexNormals(const SurfaceMesh& mesh, Index v, const NormalsView& out);
//! The terms of the corner at the tail of halfedge h of a triangle mesh, by the kernel's code.
CornerTerms triangleCornerTermsOf(const SurfaceMesh& mesh, Index h);

}  // namespace ddg::kernel
