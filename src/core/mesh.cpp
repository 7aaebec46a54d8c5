#include "mesh.h"

#include <algorithm>
#include <atomic>
#include <cmath>
#include <numeric>
#include <sstream>
#include <utility>

namespace ddg {
namespace {

bool isFinite(const Vec3& p) { return std::isfinite(p.x) && std::isfinite(p.y) && std::isfinite(p.z); }
bool isInRange(const Vec3& p) {
  return std::abs(p.x) <= kMaxCoordinate && std::abs(p.y) <= kMaxCoordinate && std::abs(p.z) <= kMaxCoordinate;
}

std::string str(std::initializer_list<std::string> parts) {
  std::string s;
  for (const auto& p : parts) s += p;
  return s;
}
std::string num(std::int64_t i) { return std::to_string(i); }

// A face repeating a vertex has a zero-length edge or a pinched loop: reject it before it reaches
// the connectivity, where it would make a halfedge its own twin.
void checkNoRepeatedVertex(const Index* begin, const Index* end, Index f) {
  const std::size_t n = std::size_t(end - begin);
  if (n <= 16) {
    for (std::size_t i = 0; i < n; ++i)
      for (std::size_t j = i + 1; j < n; ++j)
        if (begin[i] == begin[j])
          throw MeshError(MeshError::Kind::RepeatedVertex, f, begin[i],
                          str({"face ", num(f), " repeats vertex ", num(begin[i])}));
    return;
  }
  std::vector<Index> sorted(begin, end);
  std::sort(sorted.begin(), sorted.end());
  auto dup = std::adjacent_find(sorted.begin(), sorted.end());
  if (dup != sorted.end())
    throw MeshError(MeshError::Kind::RepeatedVertex, f, *dup, str({"face ", num(f), " repeats vertex ", num(*dup)}));
}

}  // namespace

SurfaceMesh::SurfaceMesh(PolygonSoup soup)
    : positions_(std::move(soup.positions)),
      faceVertices_(std::move(soup.faceVertices)),
      faceStart_(std::move(soup.faceStart)) {
  checkFacesAndPositions();
  pairHalfedges();
  listCorners();
}

SurfaceMesh::SurfaceMesh(PolygonSoup soup, const SurfaceMesh& like)
    : positions_(std::move(soup.positions)),
      faceVertices_(std::move(soup.faceVertices)),
      faceStart_(std::move(soup.faceStart)) {
  checkFacesAndPositions();
  if (pairHalfedgesLike(like)) return;
  pairHalfedges();  // the whole pairing, and its located errors
  listCorners();
}

void SurfaceMesh::checkFacesAndPositions() {
  if (faceStart_.empty() || faceStart_.front() != 0 || faceStart_.back() != faceVertices_.size())
    throw std::invalid_argument("SurfaceMesh: faceStart does not describe faceVertices");
  if (nFaces() == 0) throw MeshError(MeshError::Kind::NoFaces, -1, -1, "the mesh has no faces");
  static std::atomic<std::uint64_t> built{0};  // meshes may be built on several threads at once
  connectivityId_ = ++built;
  for (Index v = 0; v < nVertices(); ++v) {
    if (!isFinite(positions_[v]))
      throw MeshError(MeshError::Kind::NonFiniteCoordinate, -1, v,
                      str({"vertex ", num(v), " has a non-finite coordinate"}));
    if (!isInRange(positions_[v]))
      throw MeshError(MeshError::Kind::CoordinateTooLarge, -1, v,
                      str({"vertex ", num(v), " has a coordinate beyond ±1e75"}));
  }
}

// Every face checked (at least three vertices, each one that exists, none repeated), each halfedge's
// face set; returns each halfedge's tip vertex, read many times by the pairing (one pass here, not a
// face lookup each time).
std::vector<Index> SurfaceMesh::checkFacesAndListTips() {
  const Index nV = nVertices(), nF = nFaces();
  std::vector<Index> tip(faceVertices_.size());
  for (Index f = 0; f < nF; ++f) {
    const Index b = faceStart_[f], e = faceStart_[f + 1];
    if (e < b + 3)
      throw MeshError(MeshError::Kind::FaceTooSmall, f, -1,
                      str({"face ", num(f), " has ", num(std::int64_t(e) - b), " vertices; a face needs at least 3"}));
    for (Index h = b; h < e; ++h) {
      if (faceVertices_[h] >= nV)
        throw MeshError(
            MeshError::Kind::IndexOutOfRange, f, faceVertices_[h],
            str({"face ", num(f), " uses vertex ", num(faceVertices_[h]), " but there are ", num(nV), " vertices"}));
      halfedgeFace_[h] = f;
      tip[h] = faceVertices_[h + 1 < e ? h + 1 : b];
    }
    checkNoRepeatedVertex(faceVertices_.data() + b, faceVertices_.data() + e, f);
  }
  return tip;
}

// The `count` halfedges `run` of edge v-hi: one (a boundary edge), or two of opposite directions
// made twins; more is a non-manifold edge, two of one direction an inconsistent orientation.
void SurfaceMesh::pairEdgeRun(Index v, Index hi, const Index* run, std::ptrdiff_t count) {
  if (count > 2) {
    std::vector<std::int64_t> faces;
    for (std::ptrdiff_t k = 0; k < count; ++k) faces.push_back(face(run[k]));
    MeshError error(
        MeshError::Kind::NonManifoldEdge, face(run[2]), -1,
        str({"edge ", num(v), "-", num(hi), " is shared by ", num(count), " faces (faces ", num(face(run[0])), ", ",
             num(face(run[1])), ", ", num(face(run[2])), count > 3 ? ", ...)" : ")"}),
        faces, v, hi);
    error.facesOnEdge = std::size_t(count);
    throw error;
  }
  if (count == 2) {
    if (tailVertex(run[0]) == tailVertex(run[1]))
      throw MeshError(
          MeshError::Kind::InconsistentOrientation, face(run[1]), -1,
          str({"faces ", num(face(run[0])), " and ", num(face(run[1])), " run through edge ", num(tailVertex(run[0])),
               "-", num(tipVertex(run[0])), " in the same direction (inconsistent orientation, or a duplicated face)"}),
          {face(run[0]), face(run[1])}, tailVertex(run[0]), tipVertex(run[0]));
    twin_[run[0]] = run[1];
    twin_[run[1]] = run[0];
  }
  ++nEdges_;
}

// Pairs halfedges into edges: buckets every halfedge by its smaller endpoint (counting sort, linear
// time), then sorts each small bucket by the larger endpoint. The scratch arrays end before the
// corner lists are made, which can reuse their memory.
void SurfaceMesh::pairHalfedges() {
  const Index nV = nVertices();
  const Index nH = Index(faceVertices_.size());
  halfedgeFace_.resize(nH);
  const std::vector<Index> tip = checkFacesAndListTips();
  std::vector<Index> bucketStart(std::size_t(nV) + 1, 0);
  auto lo = [&](Index h) { return std::min(faceVertices_[h], tip[h]); };
  auto hi = [&](Index h) { return std::max(faceVertices_[h], tip[h]); };
  for (Index h = 0; h < nH; ++h) ++bucketStart[lo(h) + 1];
  std::partial_sum(bucketStart.begin(), bucketStart.end(), bucketStart.begin());
  std::vector<Index> bucket(nH);
  {
    std::vector<Index> fill(bucketStart.begin(), bucketStart.end() - 1);
    for (Index h = 0; h < nH; ++h) bucket[fill[lo(h)]++] = h;
  }
  twin_.assign(nH, kNone);
  nEdges_ = 0;
  for (Index v = 0; v < nV; ++v) {
    auto b = bucket.begin() + bucketStart[v], e = bucket.begin() + bucketStart[v + 1];
    std::sort(b, e, [&](Index x, Index y) { return hi(x) != hi(y) ? hi(x) < hi(y) : x < y; });
    for (auto it = b; it != e;) {
      auto run = it;
      while (run != e && hi(*run) == hi(*it)) ++run;
      pairEdgeRun(v, hi(*it), &*it, run - it);
      it = run;
    }
  }
}

void SurfaceMesh::listCorners() {
  // Vertex -> corners, in face order.
  const Index nH = nHalfedges();
  cornerStart_.assign(std::size_t(nVertices()) + 1, 0);
  for (Index h = 0; h < nH; ++h) ++cornerStart_[tailVertex(h) + 1];
  std::partial_sum(cornerStart_.begin(), cornerStart_.end(), cornerStart_.begin());
  corners_.resize(nH);
  std::vector<Index> fill(cornerStart_.begin(), cornerStart_.end() - 1);
  for (Index h = 0; h < nH; ++h) corners_[fill[tailVertex(h)]++] = h;
}

void SurfaceMesh::listCornersLike(const SurfaceMesh& like, const std::vector<Index>& changed) {
  // The corners of the changed triangles, after the edit and before, as (tail, halfedge): sorted,
  // each vertex's in halfedge (= face) order.
  std::vector<std::pair<Index, Index>> added, removed;
  added.reserve(3 * changed.size()), removed.reserve(3 * changed.size());
  for (Index f : changed)
    for (Index h = 3 * f; h < 3 * f + 3; ++h)
      added.emplace_back(faceVertices_[h], h), removed.emplace_back(like.faceVertices_[h], h);
  std::sort(added.begin(), added.end()), std::sort(removed.begin(), removed.end());
  std::vector<Index> vertices;  // the vertices whose corners change, in order
  vertices.reserve(added.size() + removed.size());
  for (const auto& c : added) vertices.push_back(c.first);
  for (const auto& c : removed) vertices.push_back(c.first);
  std::sort(vertices.begin(), vertices.end());
  vertices.erase(std::unique(vertices.begin(), vertices.end()), vertices.end());
  // Built in vertex order by appending: between those vertices, like's corners as they are, at
  // starts shifted by the degrees changed before them.
  const Index nV = nVertices();
  cornerStart_.resize(std::size_t(nV) + 1);
  corners_.clear(), corners_.reserve(nHalfedges());
  Index v = 0;
  std::int64_t shift = 0;
  auto keepUpTo = [&](Index end) {
    corners_.insert(corners_.end(), like.corners_.begin() + like.cornerStart_[v],
                    like.corners_.begin() + like.cornerStart_[end]);
    for (; v < end; ++v) cornerStart_[v] = Index(like.cornerStart_[v] + shift);
  };
  std::size_t a = 0, r = 0;  // u's runs of added and removed
  for (Index u : vertices) {
    keepUpTo(u);
    cornerStart_[u] = Index(corners_.size());
    // like's corners at u less those of changed triangles, merged with theirs after the edit.
    for (const Index* c = like.cornersBegin(u); c != like.cornersEnd(u); ++c) {
      if (r < removed.size() && removed[r] == std::make_pair(u, *c)) {
        ++r;
        continue;
      }
      for (; a < added.size() && added[a].first == u && added[a].second < *c; ++a) corners_.push_back(added[a].second);
      corners_.push_back(*c);
    }
    for (; a < added.size() && added[a].first == u; ++a) corners_.push_back(added[a].second);
    v = u + 1;
    shift = std::int64_t(corners_.size()) - std::int64_t(like.cornerStart_[v]);
  }
  keepUpTo(nV);
  cornerStart_[nV] = Index(corners_.size());
}

bool SurfaceMesh::pairHalfedgesLike(const SurfaceMesh& like) {
  // Triangles of like's number, on as many vertices: halfedge h is corner h % 3 of face h / 3 in both.
  const Index nF = nFaces(), nH = nHalfedges();
  if (!like.isTriangleMesh() || like.nFaces() != nF || like.nVertices() != nVertices() || nH != 3 * nF ||
      faceStart_ != like.faceStart_)
    return false;
  std::vector<Index> changed;  // the faces whose vertices differ, in order
  for (Index f = 0; f < nF; ++f) {
    const Index* v = faceVertices_.data() + 3 * std::size_t(f);
    const Index* w = like.faceVertices_.data() + 3 * std::size_t(f);
    if (v[0] != w[0] || v[1] != w[1] || v[2] != w[2]) {
      // An index out of range or a repeated vertex: the whole build says where.
      if (v[0] >= nVertices() || v[1] >= nVertices() || v[2] >= nVertices() || v[0] == v[1] || v[1] == v[2] ||
          v[2] == v[0])
        return false;
      changed.push_back(f);
    }
    if (changed.size() > nF / 8) return false;  // so many that the whole pairing is as quick
  }
  // The halfedges whose twins can differ from like's: those of the changed faces, and their twins there.
  const std::vector<Index> touched = halfedgesOfAndAcross(changed, like);
  std::size_t pairsBefore = 0;  // twice the pairs among the touched halfedges in like (a pair's two are both touched)
  for (Index h : touched) pairsBefore += like.twin_[h] != kNone;
  halfedgeFace_ = like.halfedgeFace_;
  twin_ = like.twin_;
  listCornersLike(like, changed);
  for (Index h : touched) twin_[h] = kNone;
  std::size_t pairsAfter = 0;  // twice the pairs with a touched halfedge
  for (Index h : touched) {
    // Its edge's other halfedges, from the corners at either end: one the other way at most, none
    // the same way. Anything else the whole pairing reports (an edge of three faces, a flipped face).
    const Index u = tailVertex(h), v = tipVertex(h);
    Index same = 0, opposite = 0, other = kNone;
    for (const Index* c = cornersBegin(u); c != cornersEnd(u); ++c) same += tipVertex(*c) == v;
    for (const Index* c = cornersBegin(v); c != cornersEnd(v); ++c)
      if (tipVertex(*c) == u) ++opposite, other = *c;
    if (same != 1 || opposite > 1) return false;
    if (other == kNone) continue;
    twin_[h] = other, twin_[other] = h;  // `other` untouched: a boundary edge of like's gains its twin
    pairsAfter += std::binary_search(touched.begin(), touched.end(), other) ? 1 : 2;
  }
  nEdges_ = like.nEdges_ + Index(pairsBefore / 2) - Index(pairsAfter / 2);
  return true;
}

void SurfaceMesh::setPosition(Index v, const Vec3& p) {
  if (!isFinite(p))
    throw MeshError(MeshError::Kind::NonFiniteCoordinate, -1, v,
                    str({"vertex ", num(v), " would get a non-finite coordinate"}));
  if (!isInRange(p))
    throw MeshError(MeshError::Kind::CoordinateTooLarge, -1, v,
                    str({"vertex ", num(v), " would get a coordinate beyond ±1e75"}));
  positions_[v] = p;
}

bool SurfaceMesh::isBoundaryVertex(Index v) const {
  // A vertex is on the boundary when one of its outgoing or incoming halfedges has no twin.
  for (const Index* c = cornersBegin(v); c != cornersEnd(v); ++c)
    if (isBoundary(*c) || isBoundary(prev(*c))) return true;
  return false;
}

std::vector<Index> halfedgesOfAndAcross(const std::vector<Index>& faces, const SurfaceMesh& a, const SurfaceMesh* b) {
  std::vector<Index> around;
  around.reserve((b ? 9 : 6) * faces.size());
  for (Index f : faces)
    for (Index h = 3 * f; h < 3 * f + 3; ++h) {
      around.push_back(h);
      if (!a.isBoundary(h)) around.push_back(a.twin(h));
      if (b && !b->isBoundary(h)) around.push_back(b->twin(h));
    }
  std::sort(around.begin(), around.end());
  around.erase(std::unique(around.begin(), around.end()), around.end());
  return around;
}

PolygonSoup SurfaceMesh::soup() const { return PolygonSoup{positions_, faceVertices_, faceStart_}; }

}  // namespace ddg
