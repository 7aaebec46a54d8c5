#pragma once
//! Checks of connectivity shared by the tests and the fuzzer (no test framework): each returns what
//! it found wrong first, or an empty string.

#include <string>
#include <vector>

#include "mesh.h"
#include "tessellation.h"

namespace ddg::test {

//! Where the two meshes' connectivity first differs (faces, corner lists, edges, twins, faces of the
//! halfedges); empty where every array is the same.
inline std::string connectivityDifference(const SurfaceMesh& a, const SurfaceMesh& b) {
  if (a.nHalfedges() != b.nHalfedges())
    return "halfedge counts " + std::to_string(a.nHalfedges()) + " and " + std::to_string(b.nHalfedges());
  if (a.faceVertices() != b.faceVertices()) return "faceVertices";
  if (a.faceStart() != b.faceStart()) return "faceStart";
  if (a.cornerStart() != b.cornerStart()) return "cornerStart";
  if (a.corners() != b.corners()) return "corners";
  if (a.nEdges() != b.nEdges())
    return "edge counts " + std::to_string(a.nEdges()) + " and " + std::to_string(b.nEdges());
  for (Index h = 0; h < a.nHalfedges(); ++h) {
    if (a.twin(h) != b.twin(h)) return "the twin of halfedge " + std::to_string(h);
    if (a.face(h) != b.face(h)) return "the face of halfedge " + std::to_string(h);
  }
  return {};
}

//! Writes the ends of halfedges `written` of `mesh` at their slots of a line list kept by EdgeSlots,
//! as the app's wireframe is written after an edit.
inline void writeLines(const SurfaceMesh& mesh, const EdgeSlots& slots, const std::vector<Index>& written,
                       std::vector<Index>& lines) {
  for (Index h : written)
    lines[2 * slots.slot(h)] = mesh.tailVertex(h), lines[2 * slots.slot(h) + 1] = mesh.tipVertex(h);
}

//! What keeps `lines` from being the line list of `mesh`'s edges that `slots` describes: every edge
//! once, at the slot of its representative halfedge, and nothing else; empty where nothing does.
inline std::string lineListDifference(const SurfaceMesh& mesh, const EdgeSlots& slots,
                                      const std::vector<Index>& lines) {
  if (lines.size() != 2 * std::size_t(mesh.nEdges()))
    return "lines for " + std::to_string(lines.size() / 2) + " edges of " + std::to_string(mesh.nEdges());
  std::vector<bool> taken(mesh.nEdges(), false);
  for (Index h = 0; h < mesh.nHalfedges(); ++h) {
    const Index k = slots.slot(h);
    const std::string at = "halfedge " + std::to_string(h);
    if (!mesh.isEdgeRepresentative(h)) {
      if (k != kNone) return at + " represents no edge but has slot " + std::to_string(k);
      continue;
    }
    if (k >= mesh.nEdges()) return at + " has no slot in range";
    if (taken[k]) return "slot " + std::to_string(k) + " twice";
    taken[k] = true;
    if (lines[2 * k] != mesh.tailVertex(h) || lines[2 * k + 1] != mesh.tipVertex(h))
      return "slot " + std::to_string(k) + " does not hold " + at;
  }
  return {};
}

}  // namespace ddg::test
