#include "tessellation.h"

#include <algorithm>
#include <array>
#include <numbers>
#include <optional>
#include <unordered_set>
#include <utility>

#include "geometry.h"
#include "random.h"

namespace ddg {
namespace {

// The flip of interior edge h, if it is one between two triangles whose other diagonal cd is not an
// edge yet (isEdge(c, d)): the triangles (a, b, c) and (b, a, d) become (a, d, c) and (b, c, d),
// written into the soup in place (faces keep their size). Returns the two faces, or nothing.
template <class IsEdge>
std::optional<std::array<Index, 2>> flipInPlace(const SurfaceMesh& mesh, Index h, PolygonSoup& soup,
                                                const IsEdge& isEdge) {
  if (mesh.isBoundary(h)) return std::nullopt;
  const Index t = mesh.twin(h), f = mesh.face(h), g = mesh.face(t);
  if (mesh.faceDegree(f) != 3 || mesh.faceDegree(g) != 3) return std::nullopt;
  const Index a = mesh.tailVertex(h), b = mesh.tipVertex(h);
  const Index c = mesh.tailVertex(mesh.prev(h)), d = mesh.tailVertex(mesh.prev(t));
  if (c == d || isEdge(c, d)) return std::nullopt;
  const Index* nf = soup.faceStart.data();
  std::copy_n(std::array<Index, 3>{a, d, c}.begin(), 3, soup.faceVertices.begin() + nf[f]);
  std::copy_n(std::array<Index, 3>{b, c, d}.begin(), 3, soup.faceVertices.begin() + nf[g]);
  return std::array<Index, 2>{f, g};
}

// Whether c and d are the ends of an edge of `mesh` (one of c's faces has it).
bool isEdgeOf(const SurfaceMesh& mesh, Index c, Index d) {
  for (const Index* k = mesh.cornersBegin(c); k != mesh.cornersEnd(c); ++k)
    if (mesh.tipVertex(*k) == d || mesh.tailVertex(mesh.prev(*k)) == d) return true;
  return false;
}

}  // namespace

bool flipEdge(PolygonSoup& soup, Index a, Index b, const SurfaceMesh* connectivity) {
  std::optional<SurfaceMesh> built;
  const SurfaceMesh& mesh = connectivity ? *connectivity : built.emplace(soup);
  if (a >= mesh.nVertices() || b >= mesh.nVertices()) return false;
  auto isEdge = [&](Index c, Index d) { return isEdgeOf(mesh, c, d); };
  for (const Index* k = mesh.cornersBegin(a); k != mesh.cornersEnd(a); ++k)
    if (mesh.tipVertex(*k) == b) return flipInPlace(mesh, *k, soup, isEdge).has_value();
  return false;
}

namespace {
// Rounds of flips. Each round builds the connectivity, lists the interior edges (`order` may shuffle
// them), and flips every one that `wants(mesh, h)` and whose two faces no flip of this round has
// touched (the connectivity no longer describes those). Stops after `maxFlips` flips, after a round
// that flips nothing, or after `maxRounds` rounds. Face ids survive flips, so callers can track faces.
// `first`, where given, is the soup's connectivity already built (the first round's).
template <class Wants, class Order>
std::size_t flipInRounds(PolygonSoup& soup, std::size_t maxFlips, int maxRounds, const Wants& wants, const Order& order,
                         const SurfaceMesh* first = nullptr) {
  std::size_t flipped = 0;
  for (int round = 0; round < maxRounds && flipped < maxFlips; ++round) {
    std::optional<SurfaceMesh> built;
    const SurfaceMesh& mesh = round == 0 && first ? *first : built.emplace(soup);
    // The edges this round's flips made and unmade; the mesh has the others (a set of every edge
    // costs much more memory on large meshes: docs/speed.md).
    std::unordered_set<std::uint64_t> made, unmade;
    auto key = [](Index a, Index b) { return (std::uint64_t(std::min(a, b)) << 32) | std::max(a, b); };
    auto isEdge = [&](Index c, Index d) {
      return made.count(key(c, d)) != 0 || (unmade.count(key(c, d)) == 0 && isEdgeOf(mesh, c, d));
    };
    std::vector<Index> candidates;
    candidates.reserve(mesh.nEdges());  // one allocation, not a growing array's copies
    for (Index h = 0; h < mesh.nHalfedges(); ++h)
      if (!mesh.isBoundary(h) && h < mesh.twin(h)) candidates.push_back(h);
    order(candidates);
    std::vector<std::uint8_t> touched(mesh.nFaces(), 0);
    const std::size_t before = flipped;
    for (Index h : candidates) {
      if (flipped >= maxFlips) break;
      const Index f = mesh.face(h), g = mesh.face(mesh.twin(h));
      if (touched[f] || touched[g] || !wants(mesh, h)) continue;
      const Index a = mesh.tailVertex(h), b = mesh.tipVertex(h);
      if (!flipInPlace(mesh, h, soup, isEdge)) continue;
      unmade.insert(key(a, b));
      made.insert(key(mesh.tailVertex(mesh.prev(h)), mesh.tailVertex(mesh.prev(mesh.twin(h)))));
      touched[f] = touched[g] = 1;
      ++flipped;
    }
    if (flipped == before) break;
  }
  return flipped;
}

// Whether the flip of interior edge h makes no faulty triangle against `sound` (none: every flip is).
bool flipIsSound(const SurfaceMesh& mesh, Index h, const VertexNormals* sound) {
  if (!sound || mesh.faceDegree(mesh.face(h)) != 3 || mesh.faceDegree(mesh.face(mesh.twin(h))) != 3) return true;
  const Index a = mesh.tailVertex(h), b = mesh.tipVertex(h);
  const Index c = mesh.tailVertex(mesh.prev(h)), d = mesh.tailVertex(mesh.prev(mesh.twin(h)));
  return !triangleFault(mesh, {a, d, c}, *sound) && !triangleFault(mesh, {b, c, d}, *sound);  // flipInPlace's two
}

}  // namespace

std::size_t flipRandomEdges(PolygonSoup& soup, std::uint64_t seed, std::size_t count, const SurfaceMesh* connectivity,
                            const VertexNormals* sound) {
  Random rng(seed);
  auto wants = [&](const SurfaceMesh& mesh, Index h) { return flipIsSound(mesh, h, sound); };
  return flipInRounds(
      soup, count, 64, wants, [&](std::vector<Index>& c) { rng.shuffle(c); }, connectivity);
}

std::optional<TriangleFault> triangleFault(const SurfaceMesh& mesh, const std::array<Index, 3>& corners,
                                           const VertexNormals& before) {
  const FaceFrame frame =
      triangleFrame(mesh.position(corners[0]), mesh.position(corners[1]), mesh.position(corners[2]));
  if (frame.degenerate) return TriangleFault{corners, true};
  for (Index v : corners) {
    const std::optional<Vec3> n = before.at(v);
    if (n && glm::dot(frame.normal, *n) < 0.0)
      return TriangleFault{corners, false, v, angleBetween(frame.normal, *n) * 180.0 / std::numbers::pi};
  }
  return std::nullopt;
}

std::optional<TriangleFault> firstFaultOfEdit(const SurfaceMesh& before, const SurfaceMesh& after,
                                              const VertexNormals& angleWeightedBefore) {
  auto sorted = [](std::array<Index, 3> t) { return std::sort(t.begin(), t.end()), t; };
  struct Hash {
    std::size_t operator()(const std::array<Index, 3>& t) const {
      return std::size_t((std::uint64_t(t[0]) * 0x9E3779B97F4A7C15ull) ^ (std::uint64_t(t[1]) << 21) ^
                         (std::uint64_t(t[2]) << 42) ^ t[2]);
    }
  };
  auto corners = [](const SurfaceMesh& m, Index f) {
    const Index* v = m.faceVertices().data() + m.faceStart()[f];
    return std::array<Index, 3>{v[0], v[1], v[2]};
  };
  std::vector<Index> made;  // the faces of `after` that may be new
  if (const auto change = changedTriangles(before, after)) {
    made = change->faces;
  } else {
    std::unordered_set<std::array<Index, 3>, Hash> had;  // the triangles before, by their sorted corners
    for (Index f = 0; f < before.nFaces(); ++f)
      if (before.faceDegree(f) == 3) had.insert(sorted(corners(before, f)));
    for (Index f = 0; f < after.nFaces(); ++f)
      if (after.faceDegree(f) == 3 && !had.count(sorted(corners(after, f)))) made.push_back(f);
  }
  for (Index f : made)
    if (auto fault = triangleFault(after, corners(after, f), angleWeightedBefore)) return fault;
  return std::nullopt;
}

bool flipKeepsSurface(const SurfaceMesh& mesh, Index h) {
  if (mesh.isBoundary(h)) return false;
  const Index f = mesh.face(h), g = mesh.face(mesh.twin(h));
  if (mesh.faceDegree(f) != 3 || mesh.faceDegree(g) != 3) return false;
  const FaceFrame nf = faceFrame(mesh, f), ng = faceFrame(mesh, g);
  if (nf.degenerate || ng.degenerate || angleBetween(nf.normal, ng.normal) > kCoplanarRadians) return false;
  const Vec3 &a = mesh.position(mesh.tailVertex(h)), &b = mesh.position(mesh.tipVertex(h));
  const Vec3 &c = mesh.position(mesh.tailVertex(mesh.prev(h))),
             &d = mesh.position(mesh.tailVertex(mesh.prev(mesh.twin(h))));
  for (const FaceFrame& t : {triangleFrame(a, d, c), triangleFrame(b, c, d)})
    if (t.degenerate || !(glm::dot(t.normal, nf.normal) > 0.0)) return false;
  return true;
}

std::size_t flipRandomEdgesKeepingSurface(PolygonSoup& soup, std::uint64_t seed, std::size_t count,
                                          const SurfaceMesh* connectivity) {
  Random rng(seed);
  return flipInRounds(
      soup, count, 64, flipKeepsSurface, [&](std::vector<Index>& c) { rng.shuffle(c); }, connectivity);
}

std::vector<Index> faceRegion(const SurfaceMesh& mesh, Index face, int rings) {
  std::vector<std::uint8_t> in(mesh.nFaces(), 0), seen(mesh.nVertices(), 0);
  std::vector<Index> region{face};
  in[face] = 1;
  for (int ring = 0; ring < rings; ++ring) {
    const std::size_t end = region.size();
    for (std::size_t i = 0; i < end; ++i)
      for (Index h = mesh.faceStart()[region[i]]; h < mesh.faceStart()[region[i] + 1]; ++h) {
        const Index v = mesh.tailVertex(h);
        if (std::exchange(seen[v], 1)) continue;
        for (const Index* c = mesh.cornersBegin(v); c != mesh.cornersEnd(v); ++c)
          if (!std::exchange(in[mesh.face(*c)], 1)) region.push_back(mesh.face(*c));
      }
  }
  std::sort(region.begin(), region.end());
  return region;
}

namespace {
// The region's polygons split into fans from their first corner; returns which faces of the soup
// after are the region's (its triangles, tracked through the flips: face ids survive them).
std::vector<std::uint8_t> splitRegionPolygons(PolygonSoup& soup, const std::vector<Index>& faces,
                                              RegionReport& report) {
  std::vector<std::uint8_t> inRegion(soup.nFaces(), 0);
  for (Index f : faces)
    if (f < soup.nFaces()) inRegion[f] = 1;
  const bool polygons = std::any_of(faces.begin(), faces.end(), [&](Index f) {
    return f < soup.nFaces() && soup.faceStart[f + 1] - soup.faceStart[f] != 3;
  });
  if (!polygons) return inRegion;  // the region's triangles as they are: no copy of the soup
  std::vector<std::uint8_t> tracked;
  PolygonSoup out;
  out.positions = std::move(soup.positions);
  out.faceVertices.reserve(soup.faceVertices.size() + 2 * faces.size());
  for (Index f = 0; f < soup.nFaces(); ++f) {
    const Index b = soup.faceStart[f], e = soup.faceStart[f + 1];
    const Index* v = soup.faceVertices.data() + b;
    if (!inRegion[f] || e - b == 3) {
      out.faceVertices.insert(out.faceVertices.end(), v, v + (e - b));
      out.faceStart.push_back(Index(out.faceVertices.size()));
      tracked.push_back(inRegion[f]);
      continue;
    }
    ++report.polygonsSplit;
    for (Index k = 1; k + 1 < e - b; ++k) {
      out.addFace({v[0], v[k], v[k + 1]});
      tracked.push_back(1);
    }
  }
  soup = std::move(out);
  return tracked;
}
}  // namespace

RegionReport retriangulateRegion(PolygonSoup& soup, const std::vector<Index>& faces, RegionTriangulation how,
                                 std::uint64_t seed, const SurfaceMesh* connectivity, const VertexNormals* sound) {
  RegionReport report;
  const std::vector<std::uint8_t> tracked = splitRegionPolygons(soup, faces, report);
  if (report.polygonsSplit) connectivity = nullptr;  // the soup's faces changed
  auto inside = [&](const SurfaceMesh& mesh, Index h) {
    return tracked[mesh.face(h)] && tracked[mesh.face(mesh.twin(h))];
  };
  auto soundInside = [&](const SurfaceMesh& mesh, Index h) { return inside(mesh, h) && flipIsSound(mesh, h, sound); };
  if (how == RegionTriangulation::Delaunay) {
    // Lawson's flips: an edge whose opposite angles sum to more than π is not locally Delaunay.
    auto notDelaunay = [&](const SurfaceMesh& mesh, Index h) {
      if (!soundInside(mesh, h)) return false;
      const Vec3 &a = mesh.position(mesh.tailVertex(h)), &b = mesh.position(mesh.tipVertex(h));
      const Vec3 &c = mesh.position(mesh.tailVertex(mesh.prev(h))),
                 &d = mesh.position(mesh.tailVertex(mesh.prev(mesh.twin(h))));
      return angleBetween(a - c, b - c) + angleBetween(a - d, b - d) > std::numbers::pi + 1e-12;
    };
    report.flips = flipInRounds(
        soup, ~std::size_t(0), 1000, notDelaunay, [](std::vector<Index>&) {}, connectivity);
    return report;
  }
  // About half of the region's interior edges, in a seeded random order.
  std::optional<SurfaceMesh> built;
  const SurfaceMesh& mesh = connectivity ? *connectivity : built.emplace(soup);
  std::size_t interior = 0;
  for (Index h = 0; h < mesh.nHalfedges(); ++h) interior += !mesh.isBoundary(h) && h < mesh.twin(h) && inside(mesh, h);
  Random rng(seed);
  report.flips = flipInRounds(
      soup, (interior + 1) / 2, 64, soundInside, [&](std::vector<Index>& c) { rng.shuffle(c); }, &mesh);
  return report;
}

std::optional<TriangleChange> changedTriangles(const SurfaceMesh& before, const SurfaceMesh& after) {
  if (!before.isTriangleMesh() || !after.isTriangleMesh() || before.nFaces() != after.nFaces() ||
      before.positions() != after.positions())
    return std::nullopt;
  const Index* b = before.faceVertices().data();
  const Index* a = after.faceVertices().data();
  TriangleChange change;
  for (Index f = 0; f < after.nFaces(); ++f) {
    const std::size_t k = 3 * std::size_t(f);
    if (a[k] != b[k] || a[k + 1] != b[k + 1] || a[k + 2] != b[k + 2])
      change.faces.push_back(f),
          change.vertices.insert(change.vertices.end(), {a[k], a[k + 1], a[k + 2], b[k], b[k + 1], b[k + 2]});
  }
  std::sort(change.vertices.begin(), change.vertices.end());
  change.vertices.erase(std::unique(change.vertices.begin(), change.vertices.end()), change.vertices.end());
  return change;
}

std::vector<Index> edgeEnds(const SurfaceMesh& mesh) {
  std::vector<Index> ends;
  ends.reserve(2 * std::size_t(mesh.nEdges()));
  for (Index h = 0; h < mesh.nHalfedges(); ++h)
    if (mesh.isEdgeRepresentative(h)) ends.insert(ends.end(), {mesh.tailVertex(h), mesh.tipVertex(h)});
  return ends;
}

EdgeSlots::EdgeSlots(const SurfaceMesh& mesh) : slot_(mesh.nHalfedges(), kNone) {
  Index next = 0;
  for (Index h = 0; h < mesh.nHalfedges(); ++h)
    if (mesh.isEdgeRepresentative(h)) slot_[h] = next++;
}

std::optional<std::vector<Index>> EdgeSlots::update(const SurfaceMesh& before, const SurfaceMesh& after,
                                                    const TriangleChange& change) {
  if (before.nEdges() != after.nEdges() || after.nHalfedges() != slot_.size()) return std::nullopt;
  // A halfedge whose face is unchanged, and whose twin is in none of the changed faces before or
  // after, has the same twin in both (the unchanged face across), so it represents its edge in both
  // or in neither. Only the changed faces' halfedges and their twins, before and after, are looked at.
  const std::vector<Index> around = halfedgesOfAndAcross(change.faces, before, &after);
  std::vector<Index> freed, written;
  for (Index h : around) {
    if (slot_[h] != kNone) freed.push_back(slot_[h]);
    if (after.isEdgeRepresentative(h)) written.push_back(h);
  }
  if (freed.size() != written.size())
    return std::nullopt;  // as many edges, so as many representatives here: not reached
  // Nothing allocates from here on: an edit runs short of memory before any slot has moved.
  for (Index h : around) slot_[h] = kNone;
  std::sort(freed.begin(), freed.end());
  for (std::size_t k = 0; k < written.size(); ++k) slot_[written[k]] = freed[k];
  return written;
}

}  // namespace ddg
