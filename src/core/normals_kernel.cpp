// The triangle kernel of the normals: blocks of faces, every corner term in one vectorised loop,
// the sums scattered in face order, the normalisation four vertices at a time where that pays.

#include <cstdlib>
#include <cstring>
#include <numbers>

#if defined(__x86_64__)
#include <emmintrin.h>  // _mm_stream_pd, _mm_sfence (SSE2: every x86-64)
#endif

#include "normals_kernel.h"

namespace ddg::kernel {
namespace {

// ---- The triangle kernel --------------------------------------------------------------------------
// On a triangle mesh the pass goes over the faces in blocks copied into structure-of-arrays buffers,
// computes every corner term in one vectorised loop and adds them to per-vertex sums in face order,
// as the per-vertex code does: the same bits (docs/speed.md, "The triangle kernel").

// A block's triangles and their corner terms, in two objects so that compilers see that writing the
// terms cannot change the triangles (clang will not vectorise otherwise).
struct TriangleBlock {
  alignas(64) double ax[kBlock], ay[kBlock], az[kBlock], bx[kBlock], by[kBlock], bz[kBlock], cx[kBlock], cy[kBlock],
      cz[kBlock];
  // For the Gauss-curvature term: the unit normal of the face across edge ab, bc, ca, and whether
  // there is one (1) or the edge is a boundary or that face degenerate (0).
  alignas(64) double nx[3][kBlock], ny[3][kBlock], nz[3][kBlock], across[3][kBlock];
};
// A face's unit normal and vector area once per face, the corners' scale factors beside them, in
// structure of arrays: the face loop stores whole vectors (docs/speed.md, "Term blocks").
struct TermBlock {
  using Quads = double[4][kBlock];       // x, y, z and length (or weight)
  alignas(64) Quads unit;                // (N, 1): equally weighted; × θ, angle weighted
  alignas(64) Quads area;                // (A N, A): area weighted; × 2w, sphere inscribed
  alignas(64) double angle[3][kBlock];   // θ at corner a, b, c
  alignas(64) double sphere[3][kBlock];  // 2w = 2 / (|u|² |w|²) at corner a, b, c
  alignas(64) Quads corner[2][3];        // mean curvature, Gauss curvature: corner a/b/c
};

// Where triangle k of the block is read from.
inline void loadTriangle(TriangleBlock& B, int k, const Vec3& a, const Vec3& b, const Vec3& c) {
  B.ax[k] = a.x, B.ay[k] = a.y, B.az[k] = a.z, B.bx[k] = b.x, B.by[k] = b.y, B.bz[k] = b.z, B.cx[k] = c.x,
  B.cy[k] = c.y, B.cz[k] = c.z;
}

// The faces across the edges of face f (triangle k of the block): their unit normals, from
// faceNormals where given (the pass computes them once), else computed — the same values. A zero
// normal is a degenerate face's (faceFrame's): no term, as for a boundary edge.
inline void loadNeighbours(TriangleBlock& B, int k, const SurfaceMesh& mesh, Index f, const Vec3* faceNormals) {
  for (Index j = 0; j < 3; ++j) {
    const Index h = 3 * f + j;
    Vec3 across(0.0);
    if (!mesh.isBoundary(h)) {
      const Index g = mesh.twin(h) /
                      3;  // a triangle mesh's face of halfedge h is h / 3 (not through face(): one load less a corner)
      across = faceNormals ? faceNormals[g] : faceFrame(mesh, g).normal;
    }
    B.nx[j][k] = across.x, B.ny[j][k] = across.y, B.nz[j][k] = across.z,
    B.across[j][k] = across == Vec3(0.0) ? 0.0 : 1.0;
  }
}

// Triangle f alone, into lane 0 (with its neighbours, computed, when Mask has the Gauss term): the
// per-vertex functions' way into the kernel's face code.
template <unsigned Mask>
inline void loadOneTriangle(TriangleBlock& B, const SurfaceMesh& mesh, Index f) {
  const auto& P = mesh.positions();
  loadTriangle(B, 0, P[mesh.tailVertex(3 * f)], P[mesh.tailVertex(3 * f + 1)], P[mesh.tailVertex(3 * f + 2)]);
  if constexpr ((Mask & bit(5)) != 0) loadNeighbours(B, 0, mesh, f, nullptr);
}

// The terms of the three corners a, b, c of triangle k of the block, for the schemes in Mask.
template <unsigned Mask>
[[gnu::always_inline]] inline void triangleFaceTerms(const TriangleBlock& B, TermBlock& T, int k) {
  const Vec3 a(B.ax[k], B.ay[k], B.az[k]), b(B.bx[k], B.by[k], B.bz[k]), c(B.cx[k], B.cy[k], B.cz[k]);
  const Vec3 ab = b - a, bc = c - b, ca = a - c;
  const double lab = glm::dot(ab, ab), lbc = glm::dot(bc, bc), lca = glm::dot(ca, ca);  // squared lengths
  const Vec3 vectorArea = 0.5 * glm::cross(ab, c - a);                                  // as faceFrame computes it
  const double area = std::sqrt(glm::dot(vectorArea, vectorArea));
  const bool degenerate = !(area > kDegenerateFaceRatio * ((lab + lbc) + lca));
  const Vec3 normal = vectorArea * (1.0 / area);
  auto put = [&](TermBlock::Quads& d, const Vec3& v, double length, bool none = false) {  // selects, not branches
    const bool zero = degenerate | none;  // not ||: a branch, and the loop would not vectorise
    d[0][k] = zero ? 0.0 : v.x, d[1][k] = zero ? 0.0 : v.y, d[2][k] = zero ? 0.0 : v.z, d[3][k] = zero ? 0.0 : length;
  };
  auto scale = [&](double(&d)[3][kBlock], double atA, double atB,
                   double atC) {  // zero too: 2w is infinite on a zero edge
    d[0][k] = degenerate ? 0.0 : atA, d[1][k] = degenerate ? 0.0 : atB, d[2][k] = degenerate ? 0.0 : atC;
  };
  if constexpr ((Mask & (bit(0) | bit(2))) != 0) put(T.unit, normal, 1.0);
  if constexpr ((Mask & (bit(1) | bit(4))) != 0) put(T.area, vectorArea, area);
  if constexpr ((Mask & bit(2)) != 0) {
    // At a the edges are ab and −ca, so the cosine side is −ab·ca; |u × w| = 2 area at every corner.
    // The largest angle, opposite the longest edge, is π less the other two: one angleOf in three
    // saved, and its error an absolute one near ulp(π), within 2 ulp of an angle of at least π/3.
    constexpr double kPiLow = 1.2246467991473532e-16;  // π − double(π)
    const double y = 2.0 * area, xa = -glm::dot(ab, ca), xb = -glm::dot(bc, ab), xc = -glm::dot(ca, bc);
    const bool atA = lbc >= lca && lbc >= lab, atB = !atA && lca >= lab;  // where the largest angle is
    const double first = angleOf(y, atA ? xb : xa), second = angleOf(y, atA || atB ? xc : xb);
    const double largest = (std::numbers::pi - (first + second)) + kPiLow;
    scale(T.angle, atA ? largest : first, atA ? first : atB ? largest : second, atA || atB ? second : largest);
  }
  if constexpr ((Mask & bit(3)) != 0) {
    // ½ (p_next − p_prev) × N: the opposite edges are b − c, c − a, a − b.
    put(T.corner[0][0], 0.5 * glm::cross(-bc, normal), 0.5 * std::sqrt(lbc));
    put(T.corner[0][1], 0.5 * glm::cross(-ca, normal), 0.5 * std::sqrt(lca));
    put(T.corner[0][2], 0.5 * glm::cross(-ab, normal), 0.5 * std::sqrt(lab));
  }
  if constexpr ((Mask & bit(4)) != 0) {
    // (u × w) / (|u|² |w|²) with u × w = 2 × vector area: 2w times (A N, A).
    scale(T.sphere, 2.0 / (lab * lca), 2.0 / (lbc * lab), 2.0 / (lca * lbc));
  }
  if constexpr ((Mask & bit(5)) != 0) {
    // Each corner carries its outgoing edge (ab at a, bc at b, ca at c): −½ φ ê, φ the signed dihedral.
    // Called three times, not looped, and inlined (a call would keep the loop above from vectorising:
    // the six schemes took twice the time).
    auto gauss = [&](int j, const Vec3& edge, double length2) __attribute__((always_inline)) {
      const Vec3 other(B.nx[j][k], B.ny[j][k], B.nz[j][k]);
      const Vec3 ehat = edge * (1.0 / std::sqrt(length2));
      const double sine = glm::dot(ehat, glm::cross(normal, other));
      const double dihedral = std::copysign(angleOf(std::abs(sine), glm::dot(normal, other)), sine);
      put(T.corner[1][j], -0.5 * dihedral * ehat, 0.5 * std::abs(dihedral), B.across[j][k] == 0.0);
    };
    gauss(0, ab, lab), gauss(1, bc, lbc), gauss(2, ca, lca);
  }
}
// A vertex's sums hold four doubles per scheme in Mask (x, y, z and the sum of the terms' lengths).
template <unsigned Mask>
constexpr int kStride = 4 * std::popcount(Mask);
template <unsigned Mask>
constexpr int slot(std::size_t s) {
  return 4 * std::popcount(Mask & (bit(s) - 1));
}
// x, y, z and length side by side: one 4-wide add per scheme (GCC/clang vector types, lowered to
// two 2-wide adds where AVX is not available; element-wise, so the same sums).
typedef double Quad __attribute__((vector_size(32), aligned(8)));
typedef std::int64_t Bits __attribute__((vector_size(32), aligned(8)));  // a Quad's lanes as bits (masks, signs)
[[gnu::always_inline]] inline void load(Quad& q, const double* d) { std::memcpy(&q, d, sizeof q); }

// One face's terms, gathered from the block once for its three corners (only the fields of the
// schemes in Mask are set).
struct FaceTerms {
  Quad unit, area, corner[2][3];
  double angle[3], sphere[3];
};
template <unsigned Mask>
[[gnu::always_inline]] inline void faceTermsOf(const TermBlock& T, int k, FaceTerms& f) {
  auto quad = [k](const TermBlock::Quads& d, Quad& q) {
    const double x[4] = {d[0][k], d[1][k], d[2][k], d[3][k]};
    load(q, x);
  };
  if constexpr ((Mask & (bit(0) | bit(2))) != 0) quad(T.unit, f.unit);
  if constexpr ((Mask & (bit(1) | bit(4))) != 0) quad(T.area, f.area);
  for (int c = 0; c < 3; ++c) {
    if constexpr ((Mask & bit(2)) != 0) f.angle[c] = T.angle[c][k];
    if constexpr ((Mask & bit(4)) != 0) f.sphere[c] = T.sphere[c][k];
    if constexpr ((Mask & bit(3)) != 0) quad(T.corner[0][c], f.corner[0][c]);
    if constexpr ((Mask & bit(5)) != 0) quad(T.corner[1][c], f.corner[1][c]);
  }
}

// q · w, a corner's term from its face's: one multiply where vectors hold four doubles, in halves
// where they hold two (the baseline code, WebAssembly); the same bits either way (docs/speed.md).
typedef double Pair __attribute__((vector_size(16)));
template <bool FourLanes>
[[gnu::always_inline]] inline void scaled(const Quad& q, double w, Quad& t) {
  if constexpr (FourLanes) {
    t = q * w;
  } else {
    const Pair ww = {w, w};
    const Pair lo = __builtin_shufflevector(q, q, 0, 1) * ww, hi = __builtin_shufflevector(q, q, 2, 3) * ww;
    t = __builtin_shufflevector(lo, hi, 0, 1, 2, 3);
  }
}
// Scheme s's term of corner `corner` of a face: (x, y, z, length). (Out through a reference:
// returning a 32-byte vector from baseline code would change the ABI.)
template <bool FourLanes = true>
[[gnu::always_inline]] inline void cornerTerm(const FaceTerms& f, std::size_t s, int corner, Quad& t) {
  switch (s) {
    case 0:
      t = f.unit;
      return;
    case 1:
      t = f.area;
      return;
    case 2:
      return scaled<FourLanes>(f.unit, f.angle[corner], t);
    case 3:
      t = f.corner[0][corner];
      return;
    case 4:
      return scaled<FourLanes>(f.area, f.sphere[corner], t);
    default:
      t = f.corner[1][corner];
      return;
  }
}

// Adds corner `corner` of a face to one vertex's sums.
template <unsigned Mask, bool FourLanes = true>
[[gnu::always_inline]] inline void addCorner(const FaceTerms& f, int corner, double* sums) {
  for (std::size_t s = 0; s < kSchemeCount; ++s)
    if (Mask & bit(s)) {
      Quad acc, term;
      load(acc, sums + slot<Mask>(s)), cornerTerm<FourLanes>(f, s, corner, term);
      acc += term;
      std::memcpy(sums + slot<Mask>(s), &acc, sizeof acc);
    }
}

// Whether the schemes of Mask take the faces one by one rather than in blocks, where that measured
// faster (docs/speed.md, "Face by face or in blocks"); kLengthBound: area weighting natively, whose
// fourth lane is then a bound of Σ A_f, the few sums it does not settle computed again exactly.
#if defined(__x86_64__) && !defined(__clang__)
template <unsigned Mask>
constexpr bool kFaceByFace = false;
template <unsigned Mask>
constexpr bool kLengthBound = Mask == bit(1);
#else
template <unsigned Mask>
constexpr bool kFaceByFace = Mask == bit(1) || Mask == bit(4);
template <unsigned Mask>
constexpr bool kLengthBound = false;
#endif
// The bound's rounding (a few ulps a term, and under 1e-9 of a sum of a million terms) is well within
// this margin.
constexpr double kBoundedCancellation = kCancellation * 1.000001;

// Whether triangle abc, of vector area A = ½ ab × ac, is degenerate as triangleFaceTerms decides it,
// !(|A| > r Σ ℓ²), most faces settled without the edges' squares (clearlyNotDegenerate); the bounds
// that make both steps agree with the face code: docs/speed.md, "The degenerate test".
constexpr double kDegenerateRatio2 = kDegenerateFaceRatio * kDegenerateFaceRatio * (1.0 + 1e-12);
[[gnu::always_inline, maybe_unused]] inline bool clearlyNotDegenerate(double vectorArea1Norm, double m) {
  return vectorArea1Norm > std::max(32.0 * kDegenerateFaceRatio * (m * m), 1e-140);
}
[[gnu::noinline, maybe_unused]] bool degenerateTriangle(const Vec3& a, const Vec3& b, const Vec3& c,
                                                        const Vec3& vectorArea) {  // seldom called
  const Vec3 ab = b - a, bc = c - b, ca = a - c;
  const double area2 = glm::dot(vectorArea, vectorArea),
               edges2 = (glm::dot(ab, ab) + glm::dot(bc, bc)) + glm::dot(ca, ca);
  if (area2 > std::max(kDegenerateRatio2 * (edges2 * edges2), 1e-290)) return false;
  return !(std::sqrt(area2) > kDegenerateFaceRatio * edges2);
}

// Vertex v's sums.
template <unsigned Mask>
[[gnu::always_inline]] inline double* sumsOf(double* sums, const CornerShare& share, Index v) {
  return sums + std::size_t(kStride<Mask>) * share.slot(v);
}

// Area weighting face by face in four-double vectors, (x, y, z, 0), its fourth lane a bound of Σ A_f
// (kLengthBound), the edges' squares out of line (faster than scalars with them inline: docs/speed.md).
// `share` is a copy in registers: through a reference, every corner reloads it (the sums' stores
// might change it).
template <unsigned Mask, bool FourLanes>
[[gnu::always_inline]] inline void scatterBoundedArea(const SurfaceMesh& mesh, const CornerShare share, double* sums) {
  const Index* fv = mesh.faceVertices().data();
  const Vec3* P = mesh.positions().data();
  for (Index f = share.fBegin; f < share.fEnd; ++f) {
    const Index* v = fv + 3 * std::size_t(f);
    if (!share.touches(v)) continue;
    const Vec3 &a = P[v[0]], &b = P[v[1]], &c = P[v[2]];
    const Quad qa = {a.x, a.y, a.z, 0.0}, qb = {b.x, b.y, b.z, 0.0}, qc = {c.x, c.y, c.z, 0.0};
    const Quad ab = qb - qa, ac = qc - qa;
    // ½ ab × ac as glm::cross computes it (so as triangleFaceTerms does), lane by lane: the same
    // products and differences.
    const Quad vectorArea =
        0.5 * (__builtin_shufflevector(ab, ab, 1, 2, 0, 3) * __builtin_shufflevector(ac, ac, 2, 0, 1, 3) -
               __builtin_shufflevector(ac, ac, 1, 2, 0, 3) * __builtin_shufflevector(ab, ab, 2, 0, 1, 3));
    const Bits noSign = {INT64_MAX, INT64_MAX, INT64_MAX, INT64_MAX};
    const Quad absArea = Quad(Bits(vectorArea) & noSign), absAb = Quad(Bits(ab) & noSign),
               absAc = Quad(Bits(ac) & noSign);
    const double bound = (absArea[0] + absArea[1]) + absArea[2];
    const Quad extents = absAb > absAc ? absAb : absAc;
    const double m = std::max({extents[0], extents[1], extents[2]});
    bool degenerate = false;
    if (!clearlyNotDegenerate(bound, m)) [[unlikely]]
      degenerate = degenerateTriangle(a, b, c, Vec3(vectorArea[0], vectorArea[1], vectorArea[2]));
    const Quad term = {vectorArea[0], vectorArea[1], vectorArea[2], bound};
    FaceTerms terms;
    terms.area = degenerate ? Quad{} : term;  // zeros added, as the blocks add them (a sum of −0 becomes +0)
    for (int corner = 0; corner < 3; ++corner)
      addCorner<Mask, FourLanes>(terms, corner, sumsOf<Mask>(sums, share, v[corner]));
  }
}

// Face by face: the block's face code on lane 0 (kFaceByFace).
template <unsigned Mask, bool FourLanes>
[[gnu::always_inline]] inline void scatterFaceByFace(const SurfaceMesh& mesh, const CornerShare share, double* sums) {
  TriangleBlock B{};
  TermBlock T;
  const Index* fv = mesh.faceVertices().data();
  const Vec3* P = mesh.positions().data();
  for (Index f = share.fBegin; f < share.fEnd; ++f) {
    const Index* v = fv + 3 * std::size_t(f);
    if (!share.touches(v)) continue;
    loadTriangle(B, 0, P[v[0]], P[v[1]], P[v[2]]);
    triangleFaceTerms<Mask>(B, T, 0);
    FaceTerms terms;
    faceTermsOf<Mask>(T, 0, terms);
    for (int corner = 0; corner < 3; ++corner)
      addCorner<Mask, FourLanes>(terms, corner, sumsOf<Mask>(sums, share, v[corner]));
  }
}

// In blocks of kBlock faces: the face code across the block's lanes, then each face's corners added.
template <unsigned Mask, bool FourLanes>
[[gnu::always_inline]] inline void scatterBlocks(const SurfaceMesh& mesh, const CornerShare share, double* sums,
                                                 const Vec3* faceNormals) {
  TriangleBlock B{};  // zeros: a last, partial first block computes its unused lanes on degenerate triangles
  TermBlock T;
  const Index* fv = mesh.faceVertices().data();
  const Vec3* P = mesh.positions().data();
  Index face[kBlock];
  for (Index f = share.fBegin; f < share.fEnd;) {
    int n = 0;
    for (; f < share.fEnd && n < kBlock; ++f) {
      const Index* v = fv + 3 * std::size_t(f);
      if (!share.touches(v)) continue;
      face[n] = f, loadTriangle(B, n, P[v[0]], P[v[1]], P[v[2]]);
      if constexpr ((Mask & bit(5)) != 0) loadNeighbours(B, n, mesh, f, faceNormals);
      ++n;
    }
    // All kBlock lanes, a constant trip count: both compilers vectorise it without an epilogue.
    for (int k = 0; k < kBlock; ++k) triangleFaceTerms<Mask>(B, T, k);
    for (int k = 0; k < n; ++k) {
      FaceTerms terms;
      faceTermsOf<Mask>(T, k, terms);
      for (int corner = 0; corner < 3; ++corner)
        addCorner<Mask, FourLanes>(terms, corner, sumsOf<Mask>(sums, share, fv[3 * std::size_t(face[k]) + corner]));
    }
  }
}

// Scatters the corner terms of the faces of `share` into `sums`, in face order.
template <unsigned Mask, bool FourLanes>
[[gnu::always_inline]] inline void scatterTrianglesIn(const SurfaceMesh& mesh, const CornerShare& share, double* sums,
                                                      const Vec3* faceNormals) {
  if constexpr (kLengthBound<Mask> && FourLanes) return scatterBoundedArea<Mask, FourLanes>(mesh, share, sums);
  else if constexpr (kFaceByFace<Mask>)
    return scatterFaceByFace<Mask, FourLanes>(mesh, share, sums);
  else
    return scatterBlocks<Mask, FourLanes>(mesh, share, sums, faceNormals);
}

// The same, with the code for four-double vectors or for two (`fourLanes`, fourLanesPay below; only
// GCC on x86-64 has code of its own for four, as for kLengthBound).
template <unsigned Mask>
[[gnu::always_inline]] inline void scatterTriangles(const SurfaceMesh& mesh, const CornerShare& share, double* sums,
                                                    const Vec3* faceNormals, [[maybe_unused]] bool fourLanes) {
#if defined(__x86_64__) && !defined(__clang__)
  if (fourLanes) return scatterTrianglesIn<Mask, true>(mesh, share, sums, faceNormals);
#endif
  scatterTrianglesIn<Mask, false>(mesh, share, sums, faceNormals);
}

template <unsigned Mask>
[[gnu::always_inline]] inline void triangleVertexNormals(const SurfaceMesh& mesh, Index v, const NormalsView& out);
// Where a vertex's sums hold only a bound of their lengths (kLengthBound) and it does not settle
// whether they cancel: the normals by the per-vertex code (out of line: seldom called).
template <unsigned Mask>
[[gnu::noinline]] void exactNormalsAt(const SurfaceMesh& mesh, Index v, const NormalsView& out) {
  triangleVertexNormals<Mask>(mesh, v, out);
}

// Scheme s's normals of the four vertices v … v + 3 from their sums t (x, y, z and length; each
// vertex's `stride` doubles after the last's), computed as normalizeVertex computes them, four at a
// time: the sums transposed into x, y, z and length vectors, the normals back into x, y, z order.
// Only with GCC on x86-64, where it pays (docs/speed.md, "Normalising four at a time"). The sums are
// cleared once read.
#if defined(__x86_64__) && !defined(__clang__)
// Clears the sums t of four vertices (each vertex's `stride` doubles after the last's) for one scheme:
// four vector stores, where std::fill_n over the four vertices' sums became `rep stos`, whose start
// was slow (docs/speed.md, "Measured choices in the code").
[[gnu::always_inline]] inline void clearFour(double* t, std::size_t stride) {
  const Quad zero = {};
  for (std::size_t i = 0; i < 4; ++i) std::memcpy(t + i * stride, &zero, sizeof zero);
}
// `bounded`: the mesh where the lengths are bounds (kLengthBound), else none. `stream`: the normals
// go to memory past the caches (NormalsWorkspace::streamNormalsAbove).
template <unsigned Mask>
[[gnu::always_inline]] inline void unitVectorsOfFour(double* t, std::size_t stride, Index v, std::size_t s,
                                                     const NormalsView& out, const SurfaceMesh* bounded, bool stream) {
  Quad q0, q1, q2, q3;
  load(q0, t), load(q1, t + stride), load(q2, t + 2 * stride), load(q3, t + 3 * stride);
  const Quad xz01 = __builtin_shufflevector(q0, q1, 0, 4, 2, 6), ym01 = __builtin_shufflevector(q0, q1, 1, 5, 3, 7);
  const Quad xz23 = __builtin_shufflevector(q2, q3, 0, 4, 2, 6), ym23 = __builtin_shufflevector(q2, q3, 1, 5, 3, 7);
  const Quad x = __builtin_shufflevector(xz01, xz23, 0, 1, 4, 5), z = __builtin_shufflevector(xz01, xz23, 2, 3, 6, 7);
  const Quad y = __builtin_shufflevector(ym01, ym23, 0, 1, 4, 5), m = __builtin_shufflevector(ym01, ym23, 2, 3, 6, 7);
  const Quad len2 = (x * x + y * y) + z * z;  // glm::dot's order
  Quad len;
  for (int i = 0; i < 4; ++i) len[i] = std::sqrt(len2[i]);
  const Quad inverse = 1.0 / len;
  const Bits unit = len > (bounded ? kBoundedCancellation : kCancellation) * m;  // all ones or zero, lane by lane
  const Quad nx = Quad(Bits(x * inverse) & unit), ny = Quad(Bits(y * inverse) & unit),
             nz = Quad(Bits(z * inverse) & unit);
  const Quad xy01 = __builtin_shufflevector(nx, ny, 0, 4, 1, 5), yz12 = __builtin_shufflevector(ny, nz, 1, 5, 2, 6),
             xy33 = __builtin_shufflevector(nx, ny, 3, 7, 3, 7);
  const Quad o0 = __builtin_shufflevector(xy01, nz, 0, 1, 4, 2), o1 = __builtin_shufflevector(yz12, nx, 0, 1, 6, 2),
             o2 = __builtin_shufflevector(nz, xy33, 2, 4, 5, 3);
  static_assert(sizeof(Vec3) == 3 * sizeof(double));  // four normals are twelve doubles in a row
  // Stored as three vectors: put in an array first, they were read back from the stack as one wider
  // load, which waits for the three stores to retire (store forwarding fails): a fifth of the
  // normalisation's samples (perf).
  double* n = &out.normal[s][v - out.first].x;
  if (stream && (reinterpret_cast<std::uintptr_t>(n) & 15) == 0) {
    auto put = [](double* at, const Quad& q) {
      _mm_stream_pd(at, __m128d(__builtin_shufflevector(q, q, 0, 1))),
          _mm_stream_pd(at + 2, __m128d(__builtin_shufflevector(q, q, 2, 3)));
    };
    put(n, o0), put(n + 4, o1), put(n + 8, o2);
  } else {
    std::memcpy(n, &o0, sizeof o0), std::memcpy(n + 4, &o1, sizeof o1), std::memcpy(n + 8, &o2, sizeof o2);
  }
  typedef std::uint8_t Bytes __attribute__((vector_size(4)));
  const Bytes defined = __builtin_convertvector(unit & 1, Bytes);  // the four flags in one store
  std::memcpy(&out.defined[s][v - out.first], &defined, sizeof defined);
  const Bits inRange = (len2 > 1e-280) & (len2 < 1e280);  // inOneSquareRootRange
  const Bits settled = bounded ? inRange & unit : inRange;
  const Bits halves = settled & __builtin_shufflevector(settled, settled, 2, 3, 0, 1);
  if (!(halves[0] & halves[1])) [[unlikely]]  // one test, not four
    for (Index i = 0; i < 4; ++i)
      if (!settled[i]) {
        if (bounded) exactNormalsAt<Mask>(*bounded, v + i, out);
        else
          out.set(s, v + i,
                  unitOrUndefined(Vec3(t[i * stride], t[i * stride + 1], t[i * stride + 2]), t[i * stride + 3]));
      }
  clearFour(t, stride);
}
#endif

// Vertex v's normals from its sums `total`, for the schemes in `asked` (a mask without code of its
// own computes more): unitOrUndefined's arithmetic without its branches, except for the rare sums
// whose squared length is out of its one-square-root range (zero ones: undefined normals), and,
// where the lengths are bounds (`bounded`, the mesh), those the bound does not settle.
template <unsigned Mask>
[[gnu::always_inline]] inline void normalizeVertex(const double* total, Index v, unsigned asked, const NormalsView& out,
                                                   const SurfaceMesh* bounded) {
  auto squaredLength = [](const double* t) { return (t[0] * t[0] + t[1] * t[1]) + t[2] * t[2]; };  // glm::dot's order
  for (std::size_t s = 0; s < kSchemeCount; ++s)
    if ((Mask & bit(s)) && (asked & bit(s))) {
      const double* t = total + slot<Mask>(s);
      const double len2 = squaredLength(t), len = std::sqrt(len2), inverse = 1.0 / len;
      const bool unit = len > (bounded ? kBoundedCancellation : kCancellation) * t[3];
      out.normal[s][v - out.first] =
          Vec3(unit ? t[0] * inverse : 0.0, unit ? t[1] * inverse : 0.0, unit ? t[2] * inverse : 0.0);
      out.defined[s][v - out.first] = unit ? 1 : 0;
      if (bounded && !(unit && inOneSquareRootRange(len2))) [[unlikely]]
        exactNormalsAt<Mask>(*bounded, v, out);
      else if (!inOneSquareRootRange(len2)) [[unlikely]]
        out.set(s, v, unitOrUndefined(Vec3(t[0], t[1], t[2]), t[3]));
    }
}

// The normals of the vertices [vBegin, vEnd) from `sums`, which hold the sums of the vertices from
// `first` on: four vertices at a time where that has code and pays (`fourLanes`), the rest one by
// one. Each vertex's sums are cleared once read: the pass's next call then needs no zeroing pass.
template <unsigned Mask>
[[gnu::always_inline]] inline void normalizeSums(const SurfaceMesh& mesh, double* sums, Index first, Index vBegin,
                                                 Index vEnd, unsigned asked, const NormalsView& out,
                                                 [[maybe_unused]] bool fourLanes, [[maybe_unused]] bool stream) {
  const SurfaceMesh* bounded = kLengthBound<Mask> && fourLanes ? &mesh : nullptr;
  Index v = vBegin;
#if defined(__x86_64__) && !defined(__clang__)
  for (; fourLanes && v + 4 <= vEnd; v += 4) {
    double* total = sums + std::size_t(kStride<Mask>) * (v - first);
#pragma GCC unroll 6
    for (std::size_t s = 0; s < kSchemeCount; ++s)
      if ((Mask & bit(s)) && (asked & bit(s)))
        unitVectorsOfFour<Mask>(total + slot<Mask>(s), std::size_t(kStride<Mask>), v, s, out, bounded, stream);
      else if (Mask & bit(s))
        clearFour(total + slot<Mask>(s), std::size_t(kStride<Mask>));
  }
  if (stream) _mm_sfence();  // the streamed stores ordered before what follows (another thread reading the normals)
#endif
  for (; v < vEnd; ++v) {
    double* total = sums + std::size_t(kStride<Mask>) * (v - first);
    normalizeVertex<Mask>(total, v, asked, out, bounded);
    std::fill_n(total, kStride<Mask>, 0.0);
  }
}

// Every scheme's normal at vertex v of a triangle mesh: its corners' terms, by the face code of the
// pass, added in face order as the pass adds them.
template <unsigned Mask>
[[gnu::always_inline]] inline void triangleVertexNormals(const SurfaceMesh& mesh, Index v,
                                                         const NormalsView& out) {  // the lengths exact
  TriangleBlock B;
  TermBlock T;
  double sums[kStride<Mask>] = {};
  for (const Index* c = mesh.cornersBegin(v); c != mesh.cornersEnd(v); ++c) {
    loadOneTriangle<Mask>(B, mesh, *c / 3);
    triangleFaceTerms<Mask>(B, T, 0);
    FaceTerms terms;
    faceTermsOf<Mask>(T, 0, terms);
    addCorner<Mask>(terms, int(*c % 3), sums);
  }
  normalizeVertex<Mask>(sums, v, Mask, out, nullptr);
}

}  // namespace

// The masks the app, the CLI and the benchmarks ask for get code of their own (only those terms
// computed); any other is computed with all schemes and the others dropped. On x86-64 with GCC the
// functions below are compiled three times, for AVX-512, AVX2 and the baseline, and picked when the
// program loads: 8, 4 or 2 faces at once, with the same bits (the core is built without FMA
// contraction). -DNL_KERNEL_CLONES=OFF keeps the baseline only.
//
// With NL_TWO_LANES set in the environment, the pass makes the choices of two-double vectors (those
// of the baseline code) whatever the clone: the tests run so too (ctest's core_tests_two_lanes), so
// that those paths are tested on any machine.
namespace {
[[maybe_unused]] bool twoLanesAsked() { return std::getenv("NL_TWO_LANES") != nullptr; }
}  // namespace
#if defined(__x86_64__) && defined(__GNUC__) && !defined(__clang__) && !defined(__SANITIZE_ADDRESS__) && \
    !defined(NL_NO_KERNEL_CLONES)
#define NL_TARGET_CLONES [[gnu::target_clones("avx512f", "avx2", "default")]]
// Whether the clone that runs has AVX2 or AVX-512, four-double vectors: normalising four vertices at
// a time pays there, and area weighting alone face by face, not in the baseline's two-double
// vectors, where both are slower (docs/speed.md, "Measured choices in the code").
bool fourLanesPay() { return __builtin_cpu_supports("avx2") && !twoLanesAsked(); }
#else
#define NL_TARGET_CLONES
// Baseline code only: four lanes do not pay, but under the sanitizers, what is checked counts.
#if defined(__SANITIZE_ADDRESS__)
bool fourLanesPay() { return !twoLanesAsked(); }
#else
bool fourLanesPay() { return false; }
#endif
#endif
// Calls NAME<mask>(ARGS) for the dispatched mask. A switch, not a lambda: a lambda's body would be
// compiled once, for the baseline, outside the AVX2 clone.
#define NL_DISPATCH(mask, NAME, ...)    \
  switch (dispatched(mask)) {           \
    case bit(0):                        \
      return NAME<bit(0)>(__VA_ARGS__); \
    case bit(1):                        \
      return NAME<bit(1)>(__VA_ARGS__); \
    case bit(2):                        \
      return NAME<bit(2)>(__VA_ARGS__); \
    case bit(3):                        \
      return NAME<bit(3)>(__VA_ARGS__); \
    case bit(4):                        \
      return NAME<bit(4)>(__VA_ARGS__); \
    case kFive:                         \
      return NAME<kFive>(__VA_ARGS__);  \
    default:                            \
      return NAME<kAll>(__VA_ARGS__);   \
  }

int strideOf(unsigned mask) { return 4 * std::popcount(dispatched(mask)); }

// clang-format off
NL_TARGET_CLONES void scatterTriangles(const SurfaceMesh& mesh, unsigned mask, const CornerShare& share, double* sums,
                                       const Vec3* faceNormals, bool fourLanes) {
  NL_DISPATCH(mask, scatterTriangles, mesh, share, sums, faceNormals, fourLanes)
}
NL_TARGET_CLONES void normalizeSums(const SurfaceMesh& mesh, unsigned mask, double* sums, Index vBegin, Index vEnd,
                                    const NormalsView& out, bool fourLanes, bool stream) {
  NL_DISPATCH(mask, normalizeSums, mesh, sums, 0, vBegin, vEnd, mask, out, fourLanes, stream)
}
NL_TARGET_CLONES void triangleVertexNormals(const SurfaceMesh& mesh, Index v, const NormalsView& out) {
  triangleVertexNormals<kAll>(mesh, v, out);
}
// clang-format on

// The terms of the corner at the tail of halfedge h of a triangle mesh, by the kernel's code.
CornerTerms triangleCornerTermsOf(const SurfaceMesh& mesh, Index h) {
  TriangleBlock B;
  TermBlock T;
  loadOneTriangle<kAll>(B, mesh, h / 3);
  triangleFaceTerms<kAll>(B, T, 0);
  FaceTerms terms;
  faceTermsOf<kAll>(T, 0, terms);
  CornerTerms t;
  for (std::size_t s = 0; s < kSchemeCount; ++s) {
    Quad d;
    cornerTerm(terms, s, int(h % 3), d);
    t.term[s] = Vec3(d[0], d[1], d[2]), t.magnitude[s] = d[3];
  }
  return t;
}

}  // namespace ddg::kernel
