#include "tessellation.h"

#include <algorithm>
#include <array>
#include <unordered_set>

#include "random.h"

namespace ddg {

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
    std::vector<std::array<Index, 3>> faces(mesh.nFaces());
    std::size_t before = flipped;
    for (Index h : candidates) {
      if (flipped >= count) break;
      const Index t = mesh.twin(h), f = mesh.face(h), g = mesh.face(t);
      if (touched[f] || touched[g] || mesh.faceDegree(f) != 3 || mesh.faceDegree(g) != 3) continue;
      const Index a = mesh.tailVertex(h), b = mesh.tipVertex(h);
      const Index c = mesh.tailVertex(mesh.prev(h)), d = mesh.tailVertex(mesh.prev(t));
      if (c == d || edges.count(key(c, d))) continue;
      edges.erase(key(a, b));
      edges.insert(key(c, d));
      touched[f] = touched[g] = 1;
      faces[f] = {a, d, c};
      faces[g] = {b, c, d};
      ++flipped;
    }
    if (flipped == before) break;
    PolygonSoup next;
    next.positions = soup.positions;
    for (Index fi = 0; fi < mesh.nFaces(); ++fi) {
      if (touched[fi]) next.addFace({faces[fi][0], faces[fi][1], faces[fi][2]});
      else {
        std::vector<Index> vs(soup.faceVertices.begin() + soup.faceStart[fi], soup.faceVertices.begin() + soup.faceStart[fi + 1]);
        next.addFace(vs);
      }
    }
    soup = std::move(next);
  }
  return flipped;
}

}  // namespace ddg
