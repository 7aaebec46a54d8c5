#include "tessellation.h"

#include <algorithm>
#include <array>
#include <optional>
#include <unordered_set>

#include "random.h"

namespace ddg {
namespace {

// The flip of interior edge h, if it is one between two triangles whose other diagonal cd is not an
// edge yet (isEdge(c, d)): the triangles (a, b, c) and (b, a, d) become (a, d, c) and (b, c, d),
// written into the soup in place (faces keep their size). Returns the two faces, or nothing.
template <class IsEdge>
std::optional<std::array<Index, 2>> flipInPlace(const SurfaceMesh& mesh, Index h, PolygonSoup& soup, const IsEdge& isEdge) {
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

}  // namespace

bool flipEdge(PolygonSoup& soup, Index a, Index b) {
  const SurfaceMesh mesh{soup};
  if (a >= mesh.nVertices() || b >= mesh.nVertices()) return false;
  auto isEdge = [&](Index c, Index d) {
    for (const Index* k = mesh.cornersBegin(c); k != mesh.cornersEnd(c); ++k)
      if (mesh.tipVertex(*k) == d || mesh.tailVertex(mesh.prev(*k)) == d) return true;
    return false;
  };
  for (const Index* k = mesh.cornersBegin(a); k != mesh.cornersEnd(a); ++k)
    if (mesh.tipVertex(*k) == b) return flipInPlace(mesh, *k, soup, isEdge).has_value();
  return false;
}

std::size_t flipRandomEdges(PolygonSoup& soup, std::uint64_t seed, std::size_t count) {
  Random rng(seed);
  std::size_t flipped = 0;
  // Flip in rounds: each round flips edges of disjoint faces on one connectivity, then rebuilds it.
  for (int round = 0; round < 64 && flipped < count; ++round) {
    const SurfaceMesh mesh{soup};
    std::unordered_set<std::uint64_t> edges;
    auto key = [](Index a, Index b) { return (std::uint64_t(std::min(a, b)) << 32) | std::max(a, b); };
    for (Index h = 0; h < mesh.nHalfedges(); ++h) edges.insert(key(mesh.tailVertex(h), mesh.tipVertex(h)));
    std::vector<Index> candidates;
    for (Index h = 0; h < mesh.nHalfedges(); ++h)
      if (!mesh.isBoundary(h) && h < mesh.twin(h)) candidates.push_back(h);
    rng.shuffle(candidates);
    std::vector<std::uint8_t> touched(mesh.nFaces(), 0);
    const std::size_t before = flipped;
    for (Index h : candidates) {
      if (flipped >= count) break;
      const Index f = mesh.face(h), g = mesh.face(mesh.twin(h));
      if (touched[f] || touched[g]) continue;  // this round's connectivity no longer describes them
      const Index a = mesh.tailVertex(h), b = mesh.tipVertex(h);
      if (!flipInPlace(mesh, h, soup, [&](Index c, Index d) { return edges.count(key(c, d)) != 0; })) continue;
      edges.erase(key(a, b));
      edges.insert(key(mesh.tailVertex(mesh.prev(h)), mesh.tailVertex(mesh.prev(mesh.twin(h)))));
      touched[f] = touched[g] = 1;
      ++flipped;
    }
    if (flipped == before) break;
  }
  return flipped;
}

}  // namespace ddg
