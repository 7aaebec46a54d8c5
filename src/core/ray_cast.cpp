#include "ray_cast.h"

#include <algorithm>
#include <array>
#include <bit>

#include <glm/geometric.hpp>

namespace ddg {
namespace {

// Möller–Trumbore: the ray parameter where it crosses triangle abc, or INFINITY when it misses.
double crossing(const Vec3& o, const Vec3& d, const Vec3& a, const Vec3& b, const Vec3& c) {
  const Vec3 e1 = b - a, e2 = c - a;
  const Vec3 q = glm::cross(d, e2);
  const double det = glm::dot(e1, q);
  if (std::abs(det) < 1e-300) return INFINITY;  // parallel to the triangle's plane
  const Vec3 s = o - a;
  const double u = glm::dot(s, q) / det;
  const Vec3 r = glm::cross(s, e1);
  const double v = glm::dot(d, r) / det, t = glm::dot(e2, r) / det;
  return u < 0 || v < 0 || u + v > 1 || !(t > 0) ? INFINITY : t;
}

// Calls f(face, a, b, c) for every fan triangle of the mesh, in face order.
template <class F>
void forEachFanTriangle(const SurfaceMesh& mesh, const F& f) {
  for (Index face = 0; face < mesh.nFaces(); ++face) {
    const Index h0 = mesh.faceHalfedge(face);
    for (Index k = 1; k + 1 < mesh.faceDegree(face); ++k)
      f(face, mesh.tailVertex(h0), mesh.tailVertex(h0 + k), mesh.tailVertex(h0 + k + 1));
  }
}

// x, y, z (10 bits each) interleaved, x in the lowest bit.
std::uint32_t mortonCode(std::uint32_t x, std::uint32_t y, std::uint32_t z) {
  auto spread = [](std::uint32_t a) {  // bit k of a to bit 3k
    a &= 0x3FF;
    a = (a | a << 16) & 0x030000FF;
    a = (a | a << 8) & 0x0300F00F;
    a = (a | a << 4) & 0x030C30C3;
    a = (a | a << 2) & 0x09249249;
    return a;
  };
  return spread(x) | spread(y) << 1 | spread(z) << 2;
}

// Sorts by key, least significant byte first (four passes); stable.
void radixSort(std::vector<std::pair<std::uint32_t, std::uint32_t>>& items) {
  std::vector<std::pair<std::uint32_t, std::uint32_t>> other(items.size());
  for (int shift = 0; shift < 32; shift += 8) {
    std::array<std::size_t, 257> start{};
    for (const auto& item : items) ++start[((item.first >> shift) & 0xFF) + 1];
    for (int b = 0; b < 256; ++b) start[b + 1] += start[b];
    for (const auto& item : items) other[start[(item.first >> shift) & 0xFF]++] = item;
    items.swap(other);
  }
}

}  // namespace

RayHit castRayBruteForce(const SurfaceMesh& mesh, const Vec3& origin, const Vec3& direction) {
  RayHit hit;
  forEachFanTriangle(mesh, [&](Index face, Index a, Index b, Index c) {
    const double t = crossing(origin, direction, mesh.position(a), mesh.position(b), mesh.position(c));
    if (t < hit.t) hit.t = t, hit.face = face, hit.triangle[0] = a, hit.triangle[1] = b, hit.triangle[2] = c;
  });
  return hit;
}

namespace {
using Keyed = std::vector<std::pair<std::uint32_t, std::uint32_t>>;  // (Morton code, triangle)

// The triangles (three corners each) keyed by the Morton code of their centroids in the vertices'
// box (which holds the centroids), 10 bits an axis: enough to order picking's boxes.
Keyed mortonKeys(const SurfaceMesh& mesh, const std::vector<Index>& corners) {
  Keyed keyed(corners.size() / 3);
  Vec3 lo(INFINITY), hi(-INFINITY);
  for (const Vec3& p : mesh.positions()) lo = glm::min(lo, p), hi = glm::max(hi, p);
  const Vec3 scale = 1023.0 / glm::max(hi - lo, Vec3(1e-300));
  for (std::uint32_t i = 0; i < std::uint32_t(keyed.size()); ++i) {
    const Vec3 centroid =
        (mesh.position(corners[3 * i]) + mesh.position(corners[3 * i + 1]) + mesh.position(corners[3 * i + 2])) / 3.0;
    const Vec3 q = glm::clamp((centroid - lo) * scale, Vec3(0.0), Vec3(1023.0));
    keyed[i] = {mortonCode(std::uint32_t(q.x), std::uint32_t(q.y), std::uint32_t(q.z)), i};
  }
  return keyed;
}

// Where a run of sorted codes splits: where they first differ in their highest differing bit (a cut
// through space), or in half where they are all equal.
std::uint32_t splitOf(const Keyed& keyed, std::uint32_t first, std::uint32_t count) {
  const std::uint32_t a = keyed[first].first, b = keyed[first + count - 1].first;
  if (a == b) return count / 2;
  const std::uint32_t bit = 1u << (31 - std::countl_zero(a ^ b));
  const auto* begin = keyed.data() + first;
  return std::uint32_t(std::partition_point(begin, begin + count, [&](const auto& k) { return (k.first & bit) == 0; }) -
                       begin);
}
}  // namespace

// The triangles in the order of their centroids along a Morton (Z-order) curve: a node is a run of
// that order, and cutting the run where its codes' highest differing bit changes cuts it in space,
// with no per-node partitioning (docs/architecture.md).
TriangleBvh::TriangleBvh(const SurfaceMesh& mesh) {
  const std::size_t triangles = mesh.nHalfedges() - 2 * std::size_t(mesh.nFaces());  // a face of degree d has d − 2
  corners_.reserve(3 * triangles), face_.reserve(triangles);
  forEachFanTriangle(mesh, [&](Index face, Index a, Index b, Index c) {
    corners_.insert(corners_.end(), {a, b, c});
    face_.push_back(face);
  });
  const std::uint32_t n = std::uint32_t(face_.size());
  Keyed keyed = mortonKeys(mesh, corners_);
  radixSort(keyed);
  order_.resize(n);
  for (std::uint32_t i = 0; i < n; ++i) order_[i] = keyed[i].second;
  leafOf_.assign(n, 0);
  nodes_.reserve(2 * (n / 2 + 1));
  nodes_.push_back(Node{Vec3(0.0), Vec3(0.0), 0, n, 0, ~0u});
  // Split each node's run until 4 triangles or fewer remain.
  std::vector<std::uint32_t> work{0};
  while (!work.empty()) {
    const std::uint32_t i = work.back();
    work.pop_back();
    const Node node = nodes_[i];
    if (node.count <= 4) {
      nodes_[i].lo = Vec3(INFINITY), nodes_[i].hi = Vec3(-INFINITY);
      for (std::uint32_t k = node.first; k < node.first + node.count; ++k) leafOf_[order_[k]] = i;
      continue;
    }
    const std::uint32_t half = splitOf(keyed, node.first, node.count);
    const std::uint32_t left = std::uint32_t(nodes_.size());
    nodes_.push_back(Node{Vec3(0.0), Vec3(0.0), node.first, half, 0, i});
    nodes_.push_back(Node{Vec3(0.0), Vec3(0.0), node.first + half, node.count - half, 0, i});
    nodes_[i].count = 0, nodes_[i].left = left;
    work.push_back(left);
    work.push_back(left + 1);
  }
  keyed = {};
  fitBoxes(mesh);
}

void TriangleBvh::fitBoxes(const SurfaceMesh& mesh) {
  // Leaf boxes, triangle by triangle: the vertices are read in face order, near one another in memory,
  // where a leaf's own vertices are scattered over it.
  for (Node& node : nodes_)
    if (node.count) node.lo = Vec3(INFINITY), node.hi = Vec3(-INFINITY);
  for (std::uint32_t t = 0; t < std::uint32_t(face_.size()); ++t) growBox(mesh, nodes_[leafOf_[t]], t);
  // Inner boxes, children before parents: children always come after their parent in nodes_.
  for (std::size_t i = nodes_.size(); i-- > 0;)
    if (nodes_[i].count == 0) {
      const Node &a = nodes_[nodes_[i].left], &b = nodes_[nodes_[i].left + 1];
      nodes_[i].lo = glm::min(a.lo, b.lo), nodes_[i].hi = glm::max(a.hi, b.hi);
    }
}

bool TriangleBvh::refit(const SurfaceMesh& mesh) {
  // The same fan triangles face by face (face_ lists each triangle's face), or nothing changes.
  std::size_t t = 0;
  for (Index face = 0; face < mesh.nFaces(); ++face)
    for (Index k = 1; k + 1 < mesh.faceDegree(face); ++k, ++t)
      if (t >= face_.size() || face_[t] != face) return false;
  if (t != face_.size()) return false;
  t = 0;
  forEachFanTriangle(mesh, [&](Index, Index a, Index b, Index c) {
    corners_[3 * t] = a, corners_[3 * t + 1] = b, corners_[3 * t + 2] = c, ++t;
  });
  fitBoxes(mesh);
  return true;
}

void TriangleBvh::growBox(const SurfaceMesh& mesh, Node& n, std::uint32_t triangle) const {
  for (int j = 0; j < 3; ++j)
    n.lo = glm::min(n.lo, mesh.position(corners_[3 * triangle + j])),
    n.hi = glm::max(n.hi, mesh.position(corners_[3 * triangle + j]));
}

void TriangleBvh::fitLeaf(const SurfaceMesh& mesh, Node& n) const {
  n.lo = Vec3(INFINITY), n.hi = Vec3(-INFINITY);
  for (std::uint32_t k = n.first; k < n.first + n.count; ++k) growBox(mesh, n, order_[k]);
}

RayHit TriangleBvh::cast(const SurfaceMesh& mesh, const Vec3& origin, const Vec3& direction) const {
  RayHit hit;
  if (nodes_.empty() || face_.empty()) return hit;
  const Vec3 inv = 1.0 / direction;  // ±inf along an axis the ray does not move on: the slab test copes
  // Where the ray enters the node's box (or INFINITY if it misses it or only beyond the best hit).
  auto enter = [&](const Node& n) {
    double t0 = 0.0, t1 = hit.t;
    for (int a = 0; a < 3; ++a) {
      double lo = (n.lo[a] - origin[a]) * inv[a], hi = (n.hi[a] - origin[a]) * inv[a];
      if (lo > hi) std::swap(lo, hi);
      if (std::isnan(lo) || std::isnan(hi)) continue;  // 0 · inf: the origin lies on the slab's plane
      t0 = std::max(t0, lo), t1 = std::min(t1, hi);
    }
    return t0 <= t1 ? t0 : INFINITY;
  };
  std::vector<std::uint32_t> stack{0};
  while (!stack.empty()) {
    const Node& n = nodes_[stack.back()];
    stack.pop_back();
    if (enter(n) == INFINITY) continue;
    if (n.count) {
      for (std::uint32_t k = n.first; k < n.first + n.count; ++k) {
        const std::uint32_t tri = order_[k];
        const Index* c = &corners_[3 * tri];
        const double t = crossing(origin, direction, mesh.position(c[0]), mesh.position(c[1]), mesh.position(c[2]));
        // Ties go to the earlier face, as in the brute force (which keeps the first of equal t).
        if (t < hit.t || (t == hit.t && t < INFINITY && face_[tri] < hit.face))
          hit.t = t, hit.face = face_[tri], hit.triangle[0] = c[0], hit.triangle[1] = c[1], hit.triangle[2] = c[2];
      }
      continue;
    }
    // The nearer child is visited first (pushed last), so the farther one is often pruned.
    const double a = enter(nodes_[n.left]), b = enter(nodes_[n.left + 1]);
    if (a <= b) {
      if (b < INFINITY) stack.push_back(n.left + 1);
      if (a < INFINITY) stack.push_back(n.left);
    } else {
      if (a < INFINITY) stack.push_back(n.left);
      stack.push_back(n.left + 1);
    }
  }
  return hit;
}

void TriangleBvh::refitTrianglesOf(const SurfaceMesh& mesh, Index f, bool takeCorners) {
  // Triangles are numbered face by face: face f's fan starts after all earlier faces' fans.
  const auto first = std::size_t(std::lower_bound(face_.begin(), face_.end(), f) - face_.begin());
  const Index h0 = mesh.faceHalfedge(f);
  for (auto t = first; t < face_.size() && face_[t] == f; ++t) {
    if (takeCorners) {
      const Index k = Index(t - first) + 1;
      corners_[3 * t] = mesh.tailVertex(h0), corners_[3 * t + 1] = mesh.tailVertex(h0 + k),
                   corners_[3 * t + 2] = mesh.tailVertex(h0 + k + 1);
    }
    const std::uint32_t leaf = leafOf_[t];
    fitLeaf(mesh, nodes_[leaf]);
    for (std::uint32_t p = nodes_[leaf].parent; p != ~0u; p = nodes_[p].parent) {
      const Node &a = nodes_[nodes_[p].left], &b = nodes_[nodes_[p].left + 1];
      nodes_[p].lo = glm::min(a.lo, b.lo), nodes_[p].hi = glm::max(a.hi, b.hi);
    }
  }
}

void TriangleBvh::refitAround(const SurfaceMesh& mesh, Index v) {
  // The leaves holding a triangle of a face around v: their boxes, then their ancestors' boxes. A
  // leaf met twice is refitted twice, which is cheaper than a list and allocates nothing (a drag
  // refits after its vertex has moved, when running out of memory would leave the boxes stale).
  for (const Index* c = mesh.cornersBegin(v); c != mesh.cornersEnd(v); ++c)
    refitTrianglesOf(mesh, mesh.face(*c), false);
}

bool TriangleBvh::refitFaces(const SurfaceMesh& mesh, const std::vector<Index>& faces) {
  if (!mesh.isTriangleMesh() || face_.size() != mesh.nFaces())
    return false;  // one triangle a face, as in the hierarchy
  for (Index f : faces) refitTrianglesOf(mesh, f, true);
  return true;
}

}  // namespace ddg
