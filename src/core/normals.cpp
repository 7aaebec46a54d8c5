#include "normals.h"

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <cstring>
#include <exception>
#include <bit>
#include <numbers>
#include <thread>

#include <glm/geometric.hpp>
#if defined(__x86_64__)
#include <emmintrin.h>  // _mm_stream_pd, _mm_sfence (SSE2: every x86-64)
#endif

#include "angle.h"
#include "geometry.h"

namespace ddg {

namespace {
constexpr std::array<std::string_view, kSchemeCount> kIds = {"equally-weighted", "area-weighted",    "angle-weighted",
                                                             "mean-curvature",   "sphere-inscribed", "gauss-curvature"};
constexpr std::array<std::string_view, kSchemeCount> kNames = {"equally weighted", "area weighted",    "angle weighted",
                                                               "mean curvature",   "sphere inscribed", "Gauss curvature"};

constexpr unsigned bit(std::size_t s) { return 1u << s; }
constexpr unsigned kAll = (1u << kSchemeCount) - 1;

// The per-scheme terms of one corner at p of a polygon (not the Gauss-curvature term, which needs
// the face across an edge: gaussTerm adds it); only the schemes in `mask` are computed.
std::array<Vec3, kSchemeCount> terms(const FaceFrame& face, const Vec3& p, const Vec3& next, const Vec3& prev, unsigned mask) {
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
void gaussTerm(const SurfaceMesh& mesh, Index h, CornerTerms& t) {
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
CornerTerms polygonCornerTermsAt(const SurfaceMesh& mesh, Index h, const FaceFrame& frame, unsigned mask) {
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

// ---- The triangle kernel --------------------------------------------------------------------------
// On a triangle mesh the pass goes over the faces in blocks: each block's triangles are copied into
// structure-of-arrays buffers, one straight-line loop the compiler vectorises computes every corner
// term of every face (angleOf needs no libm call; the face's vector area, edge lengths and area are
// shared by its three corners), and the terms are scattered into per-vertex sums, in face order. A
// vertex's corners are listed in face order too, so the per-vertex functions and the local update,
// which run the same face code on one face at a time and add in that order, agree with the pass to
// the bit.

// Faces per block: the block's buffers, 15 KB, stay in L1. In-process A/B of 32 against 64, 15
// rounds: 0.91-1.00x on every case, one thread and two (16 was no better; 128 was 1.02-1.05x).
constexpr int kBlock = 32;

// A block's triangles and their corner terms, in two objects so that compilers see that writing the
// terms cannot change the triangles (clang will not vectorise otherwise).
struct TriangleBlock {
  alignas(64) double ax[kBlock], ay[kBlock], az[kBlock], bx[kBlock], by[kBlock], bz[kBlock], cx[kBlock], cy[kBlock], cz[kBlock];
  // For the Gauss-curvature term: the unit normal of the face across edge ab, bc, ca, and whether
  // there is one (1) or the edge is a boundary or that face degenerate (0).
  alignas(64) double nx[3][kBlock], ny[3][kBlock], nz[3][kBlock], across[3][kBlock];
};
// Four of the five terms are a face's unit normal or vector area scaled per corner, so a block keeps
// those two once per face with the corners' scale factors beside them (the corner's term is formed
// as it is added). Structure of arrays, so the vectorised face loop stores whole vectors; the
// scatter gathers each face's values once for its three corners (FaceTerms). Face records here
// made the face loop transpose every value it wrote: five in one call 7-12% slower natively.
struct TermBlock {
  using Quads = double[4][kBlock];  // x, y, z and length (or weight)
  alignas(64) Quads unit;       // (N, 1): equally weighted; × θ, angle weighted
  alignas(64) Quads area;       // (A N, A): area weighted; × 2w, sphere inscribed
  alignas(64) double angle[3][kBlock];   // θ at corner a, b, c
  alignas(64) double sphere[3][kBlock];  // 2w = 2 / (|u|² |w|²) at corner a, b, c
  alignas(64) Quads corner[2][3];        // mean curvature, Gauss curvature: corner a/b/c
};

// Where triangle k of the block is read from.
inline void loadTriangle(TriangleBlock& B, int k, const Vec3& a, const Vec3& b, const Vec3& c) {
  B.ax[k] = a.x, B.ay[k] = a.y, B.az[k] = a.z, B.bx[k] = b.x, B.by[k] = b.y, B.bz[k] = b.z, B.cx[k] = c.x, B.cy[k] = c.y, B.cz[k] = c.z;
}

// The faces across the edges of face f (triangle k of the block): their unit normals, from
// faceNormals where given (the pass computes them once), else computed — the same values. A zero
// normal is a degenerate face's (faceFrame's): no term, as for a boundary edge.
inline void loadNeighbours(TriangleBlock& B, int k, const SurfaceMesh& mesh, Index f, const Vec3* faceNormals) {
  for (Index j = 0; j < 3; ++j) {
    const Index h = 3 * f + j;
    Vec3 across(0.0);
    if (!mesh.isBoundary(h)) {
      const Index g = mesh.twin(h) / 3;  // a triangle mesh's face of halfedge h is h / 3 (not through face(): one load less a corner)
      across = faceNormals ? faceNormals[g] : faceFrame(mesh, g).normal;
    }
    B.nx[j][k] = across.x, B.ny[j][k] = across.y, B.nz[j][k] = across.z, B.across[j][k] = across == Vec3(0.0) ? 0.0 : 1.0;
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
  const Vec3 vectorArea = 0.5 * glm::cross(ab, c - a);  // as faceFrame computes it
  const double area = std::sqrt(glm::dot(vectorArea, vectorArea));
  const bool degenerate = !(area > kDegenerateFaceRatio * ((lab + lbc) + lca));
  const Vec3 normal = vectorArea * (1.0 / area);
  auto put = [&](TermBlock::Quads& d, const Vec3& v, double length, bool none = false) {  // selects, not branches
    const bool zero = degenerate | none;  // not ||: a branch, and the loop would not vectorise
    d[0][k] = zero ? 0.0 : v.x, d[1][k] = zero ? 0.0 : v.y, d[2][k] = zero ? 0.0 : v.z, d[3][k] = zero ? 0.0 : length;
  };
  auto scale = [&](double (&d)[3][kBlock], double atA, double atB, double atC) {  // zero too: 2w is infinite on a zero edge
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

// q · w, a corner's term from its face's: one multiply where vectors hold four doubles; in halves
// where they hold two (the baseline code, WebAssembly). In the baseline code GCC built {w, w, w, w}
// through the stack otherwise (since 7950512), and angle weighting and sphere inscribed took 1.4x
// and 2x the time (`normals-lab bench`, the 1M-face torus, built with -DNL_KERNEL_CLONES=OFF); in
// halves, AVX-512 took 3-4% longer, WebAssembly the same. The same bits either way.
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
    case 0: t = f.unit; return;
    case 1: t = f.area; return;
    case 2: return scaled<FourLanes>(f.unit, f.angle[corner], t);
    case 3: t = f.corner[0][corner]; return;
    case 4: return scaled<FourLanes>(f.area, f.sphere[corner], t);
    default: t = f.corner[1][corner]; return;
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

// Vertices go to threads in runs of this many, so that threads seldom write the same cache line of
// sums (only where two runs meet).
constexpr Index kOwnerRun = 8;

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
  bool touches(const Index* v) const { return !owner || mine(v[0]) || mine(v[1]) || mine(v[2]); }  // a triangle with a corner to add
};

// Whether the schemes of Mask take the faces one by one rather than in blocks: area weighted and
// sphere inscribed in WebAssembly, where the block's copies cost more than its two-double vectors
// save (area 16.0-17.1 ms against 17.8-19.9 in blocks on the 1M-face torus). Everything else, and
// everything natively, where the square roots and divisions of 4 or 8 faces at once pay: in blocks,
// equally weighted took 15-25% less time on the 1M-face torus and the 1.3M-face icosphere, area
// weighted and sphere inscribed 13-18% less on the torus and 0-2% more on the icosphere.
//
// Natively, where vectors hold four doubles (fourLanes below), area weighting alone takes the plain
// loop's way instead (kLengthBound): face by face, no blocks and no square root a face (a face's
// term is its vector area). The fourth lane of its sums is then not Σ A_f but a bound of it,
// Σ |A N|₁ (a 1-norm is at least the length, at most √3 times it): a vertex whose sum is longer than
// kCancellation times the bound does not cancel; the few others are computed again by the
// per-vertex code, whose lengths are exact (the same sums, so the same bits). In-process A/B
// against the blocks, 21 rounds: 0.95x on the 1M-face torus, 0.92x on the 1.3M-face icosphere, one
// thread and two. In WebAssembly under node it was slower (17.6-18.1 ms against 16.2-16.5 face by
// face, the torus), and so in the baseline code, where a four-double vector built from scalars goes
// through the stack (the torus 20.9-21.0 ms against 14.3-14.7 in blocks; the icosphere 25.2-30.0
// against 14.7-19.3; `normals-lab bench`, two runs each, built with -DNL_KERNEL_CLONES=OFF).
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
// !(|A| > r Σ ℓ²) with r = kDegenerateFaceRatio, in two steps. Most faces are settled without the
// edges' squares (clearlyNotDegenerate): |A| ≥ |A|₁ / √3 and Σ ℓ² ≤ 3 (|ab|² + |ac|²) ≤ 18 m² (m the
// largest coordinate of ab and ac), so |A|₁ > 32 r m² means "not degenerate" (18√3 < 31.2: the rest
// is a margin far above the roundings). Above 1e-140, |A|² does not underflow (the decision is then
// the face code's even for the sums that the normalisation recomputes anyway); with coordinates
// within ±1e75 (the mesh's bound) nothing overflows. The other faces take the squares, and where
// those are within their rounding, the square root (degenerateTriangle: correctly rounded and
// monotone; 1e-290 keeps the squares clear of underflow). In-process A/B of area weighting alone
// against the squares for every face: 0.89-0.90x on the 1.3M-face icosphere and the 1M-face torus,
// one thread and two.
constexpr double kDegenerateRatio2 = kDegenerateFaceRatio * kDegenerateFaceRatio * (1.0 + 1e-12);
[[gnu::always_inline, maybe_unused]] inline bool clearlyNotDegenerate(double vectorArea1Norm, double m) {
  return vectorArea1Norm > std::max(32.0 * kDegenerateFaceRatio * (m * m), 1e-140);
}
[[gnu::noinline, maybe_unused]] bool degenerateTriangle(const Vec3& a, const Vec3& b, const Vec3& c, const Vec3& vectorArea) {  // seldom called
  const Vec3 ab = b - a, bc = c - b, ca = a - c;
  const double area2 = glm::dot(vectorArea, vectorArea), edges2 = (glm::dot(ab, ab) + glm::dot(bc, bc)) + glm::dot(ca, ca);
  if (area2 > std::max(kDegenerateRatio2 * (edges2 * edges2), 1e-290)) return false;
  return !(std::sqrt(area2) > kDegenerateFaceRatio * edges2);
}

// Scatters the corner terms of the faces of `share` into `sums`, in face order.
template <unsigned Mask, bool FourLanes>
[[gnu::always_inline]] inline void scatterTrianglesIn(const SurfaceMesh& mesh, const CornerShare& given, double* sums, const Vec3* faceNormals) {
  const CornerShare share = given;  // a copy in registers: through the reference, every corner reloads it (the sums' stores might change it)
  TriangleBlock B{};  // zeros: a last, partial first block computes its unused lanes on degenerate triangles
  TermBlock T;
  const Index* fv = mesh.faceVertices().data();
  const Vec3* P = mesh.positions().data();
  auto at = [&](Index v) { return sums + std::size_t(kStride<Mask>) * share.slot(v); };
  if constexpr (kLengthBound<Mask> && FourLanes) {
    for (Index f = share.fBegin; f < share.fEnd; ++f) {
      const Index* v = fv + 3 * std::size_t(f);
      if (!share.touches(v)) continue;
      const Vec3 &a = P[v[0]], &b = P[v[1]], &c = P[v[2]];
      // Face by face in four-double vectors: (x, y, z, 0), the edges' squares out of line. In-process
      // A/B against the same in scalars with the squares inline (faf8ada): 0.90x on the 1.3M-face
      // icosphere and the 1M-face torus, one thread and two.
      const Quad qa = {a.x, a.y, a.z, 0.0}, qb = {b.x, b.y, b.z, 0.0}, qc = {c.x, c.y, c.z, 0.0};
      const Quad ab = qb - qa, ac = qc - qa;
      // ½ ab × ac as glm::cross computes it (so as triangleFaceTerms does), lane by lane: the same
      // products and differences.
      const Quad vectorArea = 0.5 * (__builtin_shufflevector(ab, ab, 1, 2, 0, 3) * __builtin_shufflevector(ac, ac, 2, 0, 1, 3) -
                                     __builtin_shufflevector(ac, ac, 1, 2, 0, 3) * __builtin_shufflevector(ab, ab, 2, 0, 1, 3));
      const Bits noSign = {INT64_MAX, INT64_MAX, INT64_MAX, INT64_MAX};
      const Quad absArea = Quad(Bits(vectorArea) & noSign), absAb = Quad(Bits(ab) & noSign), absAc = Quad(Bits(ac) & noSign);
      const double bound = (absArea[0] + absArea[1]) + absArea[2];
      const Quad extents = absAb > absAc ? absAb : absAc;
      const double m = std::max({extents[0], extents[1], extents[2]});
      bool degenerate = false;
      if (!clearlyNotDegenerate(bound, m)) [[unlikely]]
        degenerate = degenerateTriangle(a, b, c, Vec3(vectorArea[0], vectorArea[1], vectorArea[2]));
      const Quad term = {vectorArea[0], vectorArea[1], vectorArea[2], bound};
      FaceTerms terms;
      terms.area = degenerate ? Quad{} : term;  // zeros added, as the blocks add them (a sum of −0 becomes +0)
      for (int corner = 0; corner < 3; ++corner) addCorner<Mask, FourLanes>(terms, corner, at(v[corner]));
    }
    return;
  }
  if constexpr (kFaceByFace<Mask>) {
    // Face by face: the block's face code on lane 0.
    for (Index f = share.fBegin; f < share.fEnd; ++f) {
      const Index* v = fv + 3 * std::size_t(f);
      if (!share.touches(v)) continue;
      loadTriangle(B, 0, P[v[0]], P[v[1]], P[v[2]]);
      triangleFaceTerms<Mask>(B, T, 0);
      FaceTerms terms;
      faceTermsOf<Mask>(T, 0, terms);
      for (int corner = 0; corner < 3; ++corner) addCorner<Mask, FourLanes>(terms, corner, at(v[corner]));
    }
    return;
  }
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
      for (int corner = 0; corner < 3; ++corner) addCorner<Mask, FourLanes>(terms, corner, at(fv[3 * std::size_t(face[k]) + corner]));
    }
  }
}

// The same, with the code for four-double vectors or for two (`fourLanes`, fourLanesPay below; only
// GCC on x86-64 has code of its own for four, as for kLengthBound).
template <unsigned Mask>
[[gnu::always_inline]] inline void scatterTriangles(const SurfaceMesh& mesh, const CornerShare& share, double* sums, const Vec3* faceNormals,
                                                    [[maybe_unused]] bool fourLanes) {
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
// One at a time, each square root and division waits on the divider (3.9 ns a vertex and scheme
// here); left to itself, the compiler vectorises the loop but moves the lanes one by one, which is
// slower still. Only with GCC on x86-64: in WebAssembly, four lanes and two were both slower than
// one at a time. The sums are cleared once read.
#if defined(__x86_64__) && !defined(__clang__)
// Clears the sums t of four vertices (each vertex's `stride` doubles after the last's) for one scheme:
// four vector stores, where std::fill_n over the four vertices' sums became `rep stos`, whose start
// took 4-6% of the normalisation's samples (perf).
[[gnu::always_inline]] inline void clearFour(double* t, std::size_t stride) {
  const Quad zero = {};
  for (std::size_t i = 0; i < 4; ++i) std::memcpy(t + i * stride, &zero, sizeof zero);
}
// `bounded`: the mesh where the lengths are bounds (kLengthBound), else none. `stream`: the normals
// go to memory past the caches (NormalsWorkspace::streamNormalsAbove).
template <unsigned Mask>
[[gnu::always_inline]] inline void unitVectorsOfFour(double* t, std::size_t stride, Index v, std::size_t s, const NormalsView& out, const SurfaceMesh* bounded,
                                                     bool stream) {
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
  const Quad nx = Quad(Bits(x * inverse) & unit), ny = Quad(Bits(y * inverse) & unit), nz = Quad(Bits(z * inverse) & unit);
  const Quad xy01 = __builtin_shufflevector(nx, ny, 0, 4, 1, 5), yz12 = __builtin_shufflevector(ny, nz, 1, 5, 2, 6), xy33 = __builtin_shufflevector(nx, ny, 3, 7, 3, 7);
  const Quad o0 = __builtin_shufflevector(xy01, nz, 0, 1, 4, 2), o1 = __builtin_shufflevector(yz12, nx, 0, 1, 6, 2), o2 = __builtin_shufflevector(nz, xy33, 2, 4, 5, 3);
  static_assert(sizeof(Vec3) == 3 * sizeof(double));  // four normals are twelve doubles in a row
  // Stored as three vectors: put in an array first, they were read back from the stack as one wider
  // load, which waits for the three stores to retire (store forwarding fails): a fifth of the
  // normalisation's samples (perf).
  double* n = &out.normal[s][v - out.first].x;
  if (stream && (reinterpret_cast<std::uintptr_t>(n) & 15) == 0) {
    auto put = [](double* at, const Quad& q) {
      _mm_stream_pd(at, __m128d(__builtin_shufflevector(q, q, 0, 1))), _mm_stream_pd(at + 2, __m128d(__builtin_shufflevector(q, q, 2, 3)));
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
        else out.set(s, v + i, unitOrUndefined(Vec3(t[i * stride], t[i * stride + 1], t[i * stride + 2]), t[i * stride + 3]));
      }
  clearFour(t, stride);
}
#endif

// Vertex v's normals from its sums `total`, for the schemes in `asked` (a mask without code of its
// own computes more): unitOrUndefined's arithmetic without its branches, except for the rare sums
// whose squared length is out of its one-square-root range (zero ones: undefined normals), and,
// where the lengths are bounds (`bounded`, the mesh), those the bound does not settle.
template <unsigned Mask>
[[gnu::always_inline]] inline void normalizeVertex(const double* total, Index v, unsigned asked, const NormalsView& out, const SurfaceMesh* bounded) {
  auto squaredLength = [](const double* t) { return (t[0] * t[0] + t[1] * t[1]) + t[2] * t[2]; };  // glm::dot's order
  for (std::size_t s = 0; s < kSchemeCount; ++s)
    if ((Mask & bit(s)) && (asked & bit(s))) {
      const double* t = total + slot<Mask>(s);
      const double len2 = squaredLength(t), len = std::sqrt(len2), inverse = 1.0 / len;
      const bool unit = len > (bounded ? kBoundedCancellation : kCancellation) * t[3];
      out.normal[s][v - out.first] = Vec3(unit ? t[0] * inverse : 0.0, unit ? t[1] * inverse : 0.0, unit ? t[2] * inverse : 0.0);
      out.defined[s][v - out.first] = unit ? 1 : 0;
      if (bounded && !(unit && inOneSquareRootRange(len2))) [[unlikely]]
        exactNormalsAt<Mask>(*bounded, v, out);
      else if (!inOneSquareRootRange(len2)) [[unlikely]]
        out.set(s, v, unitOrUndefined(Vec3(t[0], t[1], t[2]), t[3]));
    }
}

// The normals of the vertices [vBegin, vEnd) from `sums`, which hold the sums of the vertices from
// `first` on: four vertices at a time where that has code and pays (`fourLanes`), the rest one by
// one. Each vertex's sums are cleared once read: the pass's next call then needs no zeroing pass
// over them (the lines are in cache here; such a pass was 5-10% of the five's time on a million
// faces).
template <unsigned Mask>
[[gnu::always_inline]] inline void normalizeSums(const SurfaceMesh& mesh, double* sums, Index first, Index vBegin, Index vEnd, unsigned asked, const NormalsView& out,
                                                 [[maybe_unused]] bool fourLanes, [[maybe_unused]] bool stream) {
  const SurfaceMesh* bounded = kLengthBound<Mask> && fourLanes ? &mesh : nullptr;
  Index v = vBegin;
#if defined(__x86_64__) && !defined(__clang__)
  for (; fourLanes && v + 4 <= vEnd; v += 4) {
    double* total = sums + std::size_t(kStride<Mask>) * (v - first);
#pragma GCC unroll 6
    for (std::size_t s = 0; s < kSchemeCount; ++s)
      if ((Mask & bit(s)) && (asked & bit(s))) unitVectorsOfFour<Mask>(total + slot<Mask>(s), std::size_t(kStride<Mask>), v, s, out, bounded, stream);
      else if (Mask & bit(s)) clearFour(total + slot<Mask>(s), std::size_t(kStride<Mask>));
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
[[gnu::always_inline]] inline void triangleVertexNormals(const SurfaceMesh& mesh, Index v, const NormalsView& out) {  // the lengths exact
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

// The masks the app, the CLI and the benchmarks ask for get code of their own (only those terms
// computed); any other is computed with all schemes and the others dropped. On x86-64 with GCC the
// functions below are compiled three times, for AVX-512, AVX2 and the baseline, and picked when the
// program loads: 8, 4 or 2 faces at once, with the same bits (the core is built without FMA
// contraction). -DNL_KERNEL_CLONES=OFF keeps the baseline only.
//
// With NL_TWO_LANES set in the environment, the pass makes the choices of two-double vectors (those
// of the baseline code) whatever the clone: the tests run so too (ctest's core_tests_two_lanes), so
// that those paths are tested on any machine.
[[maybe_unused]] bool twoLanesAsked() { return std::getenv("NL_TWO_LANES") != nullptr; }
#if defined(__x86_64__) && defined(__GNUC__) && !defined(__clang__) && !defined(__SANITIZE_ADDRESS__) && !defined(NL_NO_KERNEL_CLONES)
#define NL_TARGET_CLONES [[gnu::target_clones("avx512f", "avx2", "default")]]
// Whether the clone that runs has AVX2 or AVX-512, four-double vectors: normalising four vertices at
// a time pays there, and area weighting alone face by face, not in the baseline's two-double
// vectors (four vertices at a time 1.2-1.4x slower; area weighting face by face 1.4-1.7x slower).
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
constexpr unsigned kFive = kAll & ~bit(5);
// The masks with code of their own; any other is computed as kAll.
constexpr unsigned dispatched(unsigned mask) {
  return (mask == bit(0) || mask == bit(1) || mask == bit(2) || mask == bit(3) || mask == bit(4) || mask == kFive) ? mask : kAll;
}
// Calls NAME<mask>(ARGS) for the dispatched mask. A switch, not a lambda: a lambda's body would be
// compiled once, for the baseline, outside the AVX2 clone.
#define NL_DISPATCH(mask, NAME, ...)                          \
  switch (dispatched(mask)) {                                 \
    case bit(0): return NAME<bit(0)>(__VA_ARGS__);            \
    case bit(1): return NAME<bit(1)>(__VA_ARGS__);            \
    case bit(2): return NAME<bit(2)>(__VA_ARGS__);            \
    case bit(3): return NAME<bit(3)>(__VA_ARGS__);            \
    case bit(4): return NAME<bit(4)>(__VA_ARGS__);            \
    case kFive: return NAME<kFive>(__VA_ARGS__);              \
    default: return NAME<kAll>(__VA_ARGS__);                  \
  }

int strideOf(unsigned mask) { return 4 * std::popcount(dispatched(mask)); }

NL_TARGET_CLONES void scatterTriangles(const SurfaceMesh& mesh, unsigned mask, const CornerShare& share, double* sums, const Vec3* faceNormals, bool fourLanes) {
  NL_DISPATCH(mask, scatterTriangles, mesh, share, sums, faceNormals, fourLanes)
}
NL_TARGET_CLONES void normalizeSums(const SurfaceMesh& mesh, unsigned mask, double* sums, Index vBegin, Index vEnd, const NormalsView& out, bool fourLanes,
                                    bool stream) {
  NL_DISPATCH(mask, normalizeSums, mesh, sums, 0, vBegin, vEnd, mask, out, fourLanes, stream)
}
NL_TARGET_CLONES void triangleVertexNormals(const SurfaceMesh& mesh, Index v, const NormalsView& out) { triangleVertexNormals<kAll>(mesh, v, out); }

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

// The terms of the corner at the tail of halfedge h, allocating nothing.
CornerTerms termsOfCorner(const SurfaceMesh& mesh, Index h) {
  return mesh.isTriangleMesh() ? triangleCornerTermsOf(mesh, h) : polygonCornerTermsAt(mesh, h, faceFrame(mesh, mesh.face(h)), kAll);
}

// Every scheme's normal at vertex v, into `out`, allocating nothing.
void normalsAtVertex(const SurfaceMesh& mesh, Index v, const NormalsView& out) {
  if (mesh.isTriangleMesh()) return triangleVertexNormals(mesh, v, out);
  Accumulator acc;
  for (const Index* c = mesh.cornersBegin(v); c != mesh.cornersEnd(v); ++c) acc.add(termsOfCorner(mesh, *c));
  for (std::size_t s = 0; s < kSchemeCount; ++s) out.set(s, v, unitOrUndefined(acc.sum[s], acc.magnitude[s]));
}

std::optional<Vec3> normalOf(const SurfaceMesh& mesh, Index v, Scheme s) {
  std::array<VertexNormals, kSchemeCount> one;
  for (auto& n : one) n.normal.resize(1), n.defined.resize(1);
  normalsAtVertex(mesh, v, NormalsView(one, v));
  return one[std::size_t(s)].at(0);
}
}  // namespace

std::string_view schemeId(Scheme s) { return kIds[std::size_t(s)]; }
std::string_view schemeName(Scheme s) { return kNames[std::size_t(s)]; }
std::optional<Scheme> schemeFromId(std::string_view id) {
  for (Scheme s : kSchemes)
    if (schemeId(s) == id) return s;
  return std::nullopt;
}

std::array<Vec3, kSchemeCount> cornerTerms(const SurfaceMesh& mesh, Index h) { return termsOfCorner(mesh, h).term; }

std::optional<Vec3> normalEquallyWeighted(const SurfaceMesh& mesh, Index v) { return normalOf(mesh, v, Scheme::EquallyWeighted); }
std::optional<Vec3> normalAreaWeighted(const SurfaceMesh& mesh, Index v) { return normalOf(mesh, v, Scheme::AreaWeighted); }
std::optional<Vec3> normalAngleWeighted(const SurfaceMesh& mesh, Index v) { return normalOf(mesh, v, Scheme::AngleWeighted); }
std::optional<Vec3> normalMeanCurvature(const SurfaceMesh& mesh, Index v) { return normalOf(mesh, v, Scheme::MeanCurvature); }
std::optional<Vec3> normalSphereInscribed(const SurfaceMesh& mesh, Index v) { return normalOf(mesh, v, Scheme::SphereInscribed); }
std::optional<Vec3> normalGaussCurvature(const SurfaceMesh& mesh, Index v) { return normalOf(mesh, v, Scheme::GaussCurvature); }
std::optional<Vec3> vertexNormal(const SurfaceMesh& mesh, Index v, Scheme s) { return normalOf(mesh, v, s); }

std::size_t VertexNormals::countUndefined() const { return std::size_t(std::count(defined.begin(), defined.end(), std::uint8_t(0))); }

namespace {
// The polygon-mesh pass for the schemes in `mask`: one pass over the faces scattering every corner's
// terms into the workspace's sums, then one normalisation per vertex.
void polygonNormalsInto(const SurfaceMesh& mesh, unsigned mask, NormalsWorkspace& ws, std::array<VertexNormals, kSchemeCount>& out) {
  const Index nV = mesh.nVertices();
  auto& sum = ws.sum;
  auto& magnitude = ws.magnitude;
  for (std::size_t s = 0; s < kSchemeCount; ++s)
    if (mask & bit(s)) sum[s].assign(nV, Vec3(0.0)), magnitude[s].assign(nV, 0.0);
  const Index* fv = mesh.faceVertices().data();
  for (Index f = 0; f < mesh.nFaces(); ++f) {
    const FaceFrame frame = faceFrame(mesh, f);
    if (frame.degenerate) continue;
    for (Index h = mesh.faceStart()[f]; h < mesh.faceStart()[f + 1]; ++h) {
      const CornerTerms corner = polygonCornerTermsAt(mesh, h, frame, mask);
      for (std::size_t s = 0; s < kSchemeCount; ++s)
        if (mask & bit(s)) sum[s][fv[h]] += corner.term[s], magnitude[s][fv[h]] += corner.magnitude[s];
    }
  }
  const NormalsView view(out, 0);
  for (std::size_t s = 0; s < kSchemeCount; ++s)
    if (mask & bit(s))
      for (Index v = 0; v < nV; ++v) view.set(s, v, unitOrUndefined(sum[s][v], magnitude[s][v]));
}

// Where thread t's share of n items begins (share t runs to shareStart(n, t + 1, threads)).
Index shareStart(Index n, unsigned t, unsigned threads) { return Index(std::uint64_t(n) * t / threads); }

// The share holding item i: floor(i · threads / n), or the next one where the shares' rounding down
// starts that one at or before i.
unsigned shareOf(Index n, Index i, unsigned threads) {
  unsigned t = unsigned(std::uint64_t(i) * threads / n);
  if (t + 1 < threads && shareStart(n, t + 1, threads) <= i) ++t;
  return t;
}

// Runs f(0), …, f(count − 1) at once, f(0) on the calling thread; rethrows what one of them threw
// (std::bad_alloc, say) once all have ended, as it does a failure to start a thread: an exception
// left in a thread, or a thread left running, would end the program.
template <class F>
void onThreads(unsigned count, const F& f) {
  if (count == 1) return f(0);  // allocating nothing (the speed report's recovery counts on it)
  std::vector<std::exception_ptr> failure(count);
  auto run = [&](unsigned t) {
    try {
      f(t);
    } catch (...) {
      failure[t] = std::current_exception();
    }
  };
  {
    std::vector<std::thread> pool;
    struct JoinAll {
      std::vector<std::thread>& pool;
      ~JoinAll() {
        for (auto& thread : pool) thread.join();
      }
    } joinAll{pool};
    pool.reserve(count - 1);
    for (unsigned t = 1; t < count; ++t) pool.emplace_back(run, t);
    run(0);
  }
  for (const auto& e : failure)
    if (e) std::rethrow_exception(e);
}

// The whole-mesh pass for the schemes in `mask`.
void normalsOfSchemesInto(const SurfaceMesh& mesh, unsigned mask, unsigned threads, NormalsWorkspace& ws,
                          std::array<VertexNormals, kSchemeCount>& out) {
  const Index nV = mesh.nVertices();
  // The other schemes' arrays are left as they are: clearing them would mean zeroing them on the
  // next call that asks for them, which costs as much as a scheme.
  for (std::size_t s = 0; s < kSchemeCount; ++s)
    if (mask & bit(s)) out[s].normal.resize(nV), out[s].defined.resize(nV);
  if (!mesh.isTriangleMesh()) return polygonNormalsInto(mesh, mask, ws, out);
#if defined(__EMSCRIPTEN__) && !defined(__EMSCRIPTEN_PTHREADS__)
  threads = 1;  // a WASM build without pthreads has no second thread to start
#elif defined(__EMSCRIPTEN_PTHREADS__)
  threads = std::min(threads, unsigned(NL_WASM_THREADS));  // the workers that start with the module (src/core/CMakeLists.txt)
#endif
  // Below ~32k faces per thread starting one costs more than it saves.
  threads = std::clamp<unsigned>(std::min<unsigned>(threads, mesh.nFaces() / 32768), 1u, 64u);
  // Every run of kOwnerRun vertices belongs to the thread whose share of the faces holds the run's
  // first face; each thread adds, in face order, the corners of its own vertices only, over the faces
  // from its vertices' first to their last (faces with corners of two threads' vertices are computed
  // by both: few, where faces and vertices are numbered alike, as meshes are). So every vertex's sum
  // is added in the order the per-vertex functions add it (the same bits on any number of threads),
  // into one array. The Gauss-curvature term reads the normals of both faces at every edge: computed
  // once here.
  const Index nF = mesh.nFaces();
  const bool faceNormals = dispatched(mask) & bit(5);
  if (faceNormals) ws.faceNormals.resize(nF);
  const std::size_t stride = std::size_t(strideOf(mask));
  // All zero between calls (normalizeSums clears what it reads, the sinks are cleared below, growing
  // adds zeros), whatever the stride: no zeroing pass here unless a pass was cut short (an exception
  // starting a thread).
  if (!ws.sumsZero) std::fill(ws.triangleSums.begin(), ws.triangleSums.end(), 0.0);
  ws.sumsZero = false;
  ws.triangleSums.resize(stride * (std::size_t(nV) + threads) + 7);  // and a sink slot per thread, and room to align
  // On a cache line: a vertex's sums are 32-byte vectors, and where the array starts 16 bytes past a
  // line (as large allocations do), every other one would straddle two lines.
  double* const sums = ws.triangleSums.data() + (-(reinterpret_cast<std::uintptr_t>(ws.triangleSums.data()) / sizeof(double)) & 7);
  ws.threads = threads;
  // Who owns which vertices depends on the connectivity alone: found once per mesh and thread count
  // (1.4-2 ms a call on a million faces, 14-19% of equally weighted on two threads).
  const Index runs = (nV + kOwnerRun - 1) / kOwnerRun;
  const bool ownersKnown = threads == 1 || (ws.ownersOf == mesh.connectivityId() && ws.ownersThreads == threads);
  // The faces each thread looks at, as found by each part of the vertices: [part p][thread u].
  std::vector<std::pair<Index, Index>> window;
  if (!ownersKnown) ws.ownersOf = 0, ws.owner.resize(runs), window.assign(std::size_t(threads) * threads, {nF, 0});
  auto prepare = [&](unsigned t) {
    if (faceNormals)
      for (Index f = shareStart(nF, t, threads); f < shareStart(nF, t + 1, threads); ++f) {  // inline: through faceFrame's call, the six took 1.08x
        const Index* v = mesh.faceVertices().data() + 3 * std::size_t(f);
        ws.faceNormals[f] = triangleFrame(mesh.position(v[0]), mesh.position(v[1]), mesh.position(v[2])).normal;
      }
    if (ownersKnown) return;
    for (Index r = shareStart(runs, t, threads); r < shareStart(runs, t + 1, threads); ++r) {
      Index first = nF, last = 0;  // the run's first and last face (corners are listed in face order; a triangle's corners are 3f, 3f+1, 3f+2)
      for (Index v = r * kOwnerRun; v < std::min(nV, (r + 1) * kOwnerRun); ++v)
        if (mesh.cornersBegin(v) != mesh.cornersEnd(v)) first = std::min(first, *mesh.cornersBegin(v) / 3), last = std::max(last, mesh.cornersEnd(v)[-1] / 3);
      const unsigned u = first < nF ? shareOf(nF, first, threads) : 0;  // a run of isolated vertices: thread 0, no faces
      ws.owner[r] = std::uint8_t(u);
      auto& [b, e] = window[std::size_t(t) * threads + u];
      if (first < nF) b = std::min(b, first), e = std::max(e, last + 1);
    }
  };
  if (faceNormals || !ownersKnown) onThreads(threads, prepare);
  if (!ownersKnown) {
    // Each thread's vertices, as runs; and within its window, the runs of kBlock faces it looks at,
    // those holding a corner of its vertices: where the last faces close the surface onto the first
    // (a torus), the first thread's window is every face and half of them have none. On the 1M-face
    // torus, two threads: equally weighted 0.86x the time of looking at each, angle weighted
    // 0.89-0.93x, the five 0.98-0.99x.
    ws.faceSpans.assign(threads, {}), ws.vertexSpans.assign(threads, {});
    onThreads(threads, [&](unsigned t) {
      for (Index r = 0; r < runs; ++r)
        if (ws.owner[r] == t) {
          const Index b = r * kOwnerRun, e = std::min(nV, b + kOwnerRun);
          auto& spans = ws.vertexSpans[t];
          if (!spans.empty() && spans.back().second == b) spans.back().second = e;
          else spans.push_back({b, e});
        }
      Index b = nF, e = 0;
      for (unsigned p = 0; p < threads; ++p) b = std::min(b, window[std::size_t(p) * threads + t].first), e = std::max(e, window[std::size_t(p) * threads + t].second);
      // Runs where every corner is the thread's own are added as one thread adds them, asking no
      // owner: most faces (on the 1M-face torus 99% of those each thread looks at, on the 1.3M-face
      // icosphere 90-93%). In-process A/B, two threads: singles 0.89-0.95x, the five 0.95-0.99x.
      const CornerShare share{0, 0, ws.owner.data(), std::uint8_t(t), 0};
      auto& spans = ws.faceSpans[t];
      for (Index f = b; f < e; f += kBlock) {
        const Index end = std::min(e, f + kBlock);
        bool any = false, all = true;
        for (Index g = f; g < end; ++g) {
          const Index* v = mesh.faceVertices().data() + 3 * std::size_t(g);
          any = any || share.touches(v), all = all && share.mine(v[0]) && share.mine(v[1]) && share.mine(v[2]);
        }
        if (!any) continue;
        if (!spans.empty() && spans.back().last == f && spans.back().allMine == all) spans.back().last = end;
        else spans.push_back({f, end, all});
      }
    });
    ws.ownersOf = mesh.connectivityId(), ws.ownersThreads = threads;
  }
  // Each thread adds its vertices' corners, then normalises its vertices: only it adds to their sums,
  // so it need not wait for the others in between.
  const NormalsView view(out, 0);
  static const bool fourLanes = fourLanesPay();
  const Vec3* faceUnitNormals = faceNormals ? ws.faceNormals.data() : nullptr;
  const bool stream = std::size_t(nV) * sizeof(Vec3) * std::popcount(mask) > ws.streamNormalsAbove;
  onThreads(threads, [&](unsigned t) {
    if (threads == 1) {
      scatterTriangles(mesh, mask, CornerShare{0, nF}, sums, faceUnitNormals, fourLanes);
      return normalizeSums(mesh, mask, sums, 0, nV, view, fourLanes, stream);
    }
    for (const auto& span : ws.faceSpans[t])
      scatterTriangles(mesh, mask, CornerShare{span.first, span.last, span.allMine ? nullptr : ws.owner.data(), std::uint8_t(t), nV + t}, sums, faceUnitNormals, fourLanes);
    for (const auto& [b, e] : ws.vertexSpans[t]) normalizeSums(mesh, mask, sums, b, e, view, fourLanes, stream);
    std::fill_n(sums + stride * (nV + t), stride, 0.0);  // the sink
  });
  ws.sumsZero = true;
}

std::array<VertexNormals, kSchemeCount> normalsOfSchemes(const SurfaceMesh& mesh, unsigned mask) {
  NormalsWorkspace ws;
  std::array<VertexNormals, kSchemeCount> out;
  normalsOfSchemesInto(mesh, mask, 1, ws, out);
  return out;
}

unsigned maskOf(std::initializer_list<Scheme> schemes) {
  unsigned mask = 0;
  for (Scheme s : schemes) mask |= bit(std::size_t(s));
  return mask;
}
}  // namespace

std::array<VertexNormals, kSchemeCount> allVertexNormals(const SurfaceMesh& mesh) { return normalsOfSchemes(mesh, kAll); }

std::array<VertexNormals, kSchemeCount> vertexNormalsOf(const SurfaceMesh& mesh, std::initializer_list<Scheme> schemes) {
  return normalsOfSchemes(mesh, maskOf(schemes));
}

void vertexNormalsInto(const SurfaceMesh& mesh, std::initializer_list<Scheme> schemes, NormalsWorkspace& workspace,
                       std::array<VertexNormals, kSchemeCount>& out, unsigned threads) {
  normalsOfSchemesInto(mesh, maskOf(schemes), threads, workspace, out);
}

std::vector<Index> verticesSharingAFace(const SurfaceMesh& mesh, Index v) {
  std::vector<Index> vertices;
  for (const Index* c = mesh.cornersBegin(v); c != mesh.cornersEnd(v); ++c) {
    const Index f = mesh.face(*c);
    for (Index h = mesh.faceStart()[f]; h < mesh.faceStart()[f + 1]; ++h) vertices.push_back(mesh.tailVertex(h));
  }
  std::sort(vertices.begin(), vertices.end());
  vertices.erase(std::unique(vertices.begin(), vertices.end()), vertices.end());
  return vertices;
}

void recomputeNormalsAt(const SurfaceMesh& mesh, const std::vector<Index>& vertices, std::array<VertexNormals, kSchemeCount>& normals) {
  const NormalsView view(normals, 0);
  for (Index u : vertices) normalsAtVertex(mesh, u, view);
}

std::vector<Index> updateNormalsAround(const SurfaceMesh& mesh, Index v, std::array<VertexNormals, kSchemeCount>& normals) {
  std::vector<Index> affected = verticesSharingAFace(mesh, v);
  recomputeNormalsAt(mesh, affected, normals);
  return affected;
}

VertexNormals vertexNormals(const SurfaceMesh& mesh, Scheme s) { return std::move(normalsOfSchemes(mesh, bit(std::size_t(s)))[std::size_t(s)]); }

}  // namespace ddg
