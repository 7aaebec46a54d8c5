#include "document.h"

#include <algorithm>
#include <cmath>

#include "bench.h"
#include "clock.h"

namespace lab {

using S = ddg::Scheme;

// Every scheme's normals of `mesh` into the document's arrays, timed. A coarse clock (a page that is
// not cross-origin isolated ticks in tenths of a millisecond) cannot time a small mesh once: the
// recompute is made again, to the same result, until a millisecond has passed, and the mean kept.
void Document::recomputeAll(const ddg::SurfaceMesh& mesh) {
  const double t0 = nowMs();
  int calls = 0;
  double elapsed = 0.0;
  do {
    ddg::vertexNormalsInto(mesh,
                           {S::EquallyWeighted, S::AreaWeighted, S::AngleWeighted, S::MeanCurvature, S::SphereInscribed,
                            S::GaussCurvature},
                           workspace_, normals_, threads_);
    elapsed = nowMs() - t0, ++calls;
  } while (elapsed < 1.0 && calls < 1000);
  timings_.recomputeMs = elapsed / calls;
  timings_.recomputeThreads = mesh.isTriangleMesh() ? workspace_.threads : 1;  // fewer on a small mesh
}

// From here on nothing allocates: the new mesh replaces the old whole.
Change Document::commit(ddg::SurfaceMesh mesh, MeshId id, std::optional<ddg::VertexNormals> exact) {
  meanEdge_ = totals_.halfedgeLength / std::max<Index>(mesh.nHalfedges(), 1);
  exact_ = std::move(exact);
  mesh_ = std::move(mesh);
  id_ = std::move(id);
  timings_.moveMs = timings_.localUpdateMs = -1.0;  // this mesh's moves, not the last one's
  ++revision_;
  return Change{};
}

void Change::merge(Change next) noexcept {
  mesh = mesh || next.mesh, triangles = triangles || next.triangles, redraw = redraw || next.redraw;
  if (next.viewRadius) viewRadius = next.viewRadius;
  if (vertices.empty() && moved.empty()) {
    vertices = std::move(next.vertices), moved = std::move(next.moved);
    return;
  }
  try {
    for (auto [into, from] : {std::pair{&vertices, &next.vertices}, std::pair{&moved, &next.moved}}) {
      into->insert(into->end(), from->begin(), from->end());
      std::sort(into->begin(), into->end());
      into->erase(std::unique(into->begin(), into->end()), into->end());
    }
  } catch (const std::bad_alloc&) {
    redraw = true;
  }
}

// Out of memory, the mesh shown stays whole: what can run short runs before anything of it changes
// (the hierarchy into a copy, the stage), but the normals, which go into the shown mesh's arrays
// (fresh ones would hold both meshes' at once), and are computed again for it.
Change Document::show(ddg::SurfaceMesh mesh, MeshId id, std::optional<ddg::VertexNormals> exact, bool keepView) {
  const double setupStart = nowMs();
  Vec3 lo(INFINITY), hi(-INFINITY);
  for (const Vec3& p : mesh.positions()) lo = glm::min(lo, p), hi = glm::max(hi, p);
  const Vec3 origin = 0.5 * (lo + hi);
  ddg::MeshTotals totals = ddg::meshTotals(mesh);
  const double bvhStart = nowMs();
  // Other triangles on the same vertices: the hierarchy shown, copied and refitted, where it can be.
  std::optional<ddg::TriangleBvh> bvh;
  if (bvh_ && mesh_ && mesh_->positions() == mesh.positions()) bvh = *bvh_;
  if (!bvh || !bvh->refit(mesh)) bvh.emplace(mesh);
  const double bvhMs = nowMs() - bvhStart;
  try {
    // Where the arrays must grow, the first recompute writes fresh memory (on a million faces most
    // of its time): the second is the one timed.
    const bool grows = normals_[0].normal.capacity() < mesh.nVertices();
    recomputeAll(mesh);
    if (grows) recomputeAll(mesh);
    if (stage_) stage_(mesh, origin, nullptr);
  } catch (...) {
    if (mesh_) recomputeAll(*mesh_);  // into arrays that held them: no memory to find
    throw;
  }
  bvh_ = std::move(bvh);
  totals_ = totals;
  origin_ = origin;
  timings_.bvhMs = bvhMs;
  Change change = commit(std::move(mesh), std::move(id), std::move(exact));
  change.mesh = true;
  timings_.editMs = -1.0, timings_.editVertices = 0;
  if (!keepView) change.viewRadius = std::max(float(0.5 * glm::length(hi - lo)), 1e-6f);
  timings_.setupMs = nowMs() - setupStart;
  return change;
}

// Only the changed faces' vertices are recomputed (the same bits as a full recompute, tested), and
// only the changed faces' totals and picking boxes taken again.
Change Document::showEdited(ddg::SurfaceMesh mesh, MeshId id, std::optional<ddg::TriangleChange> triangles) {
  if (!triangles) {
    auto exact = exact_;
    return show(std::move(mesh), std::move(id), std::move(exact), true);
  }
  const double setupStart = nowMs();
  ddg::MeshTotals totals = totals_;
  for (Index f : triangles->faces) totals.add(*mesh_, f, -1.0), totals.add(mesh, f);
  const double t0 = nowMs();
  try {
    ddg::recomputeNormalsAt(mesh, triangles->vertices, normals_);
    if (stage_) stage_(mesh, origin_, &*triangles);
  } catch (...) {
    ddg::recomputeNormalsAt(*mesh_, triangles->vertices, normals_);
    throw;
  }
  const double editMs = nowMs() - t0;
  const double refitStart = nowMs();
  bvh_->refitFaces(mesh, triangles->faces);
  timings_.bvhMs = nowMs() - refitStart;
  totals_ = totals;
  auto exact = std::move(exact_);
  Change change = commit(std::move(mesh), std::move(id), std::move(exact));
  change.triangles = true;
  change.vertices = std::move(triangles->vertices);
  timings_.editMs = editMs, timings_.editVertices = Index(change.vertices.size());
  timings_.setupMs = nowMs() - setupStart;
  return change;
}

Change Document::moveVertex(Index v, const Vec3& p) {
  const double moveStart = nowMs();
  auto& m = *mesh_;
  ddg::MeshTotals totals = totals_;
  auto addFacesAround = [&](double sign) {
    for (const Index* c = m.cornersBegin(v); c != m.cornersEnd(v); ++c) totals.add(m, m.face(*c), sign);
  };
  Change change;
  change.vertices = ddg::verticesSharingAFace(m, v);  // what allocates, before the vertex moves
  change.moved = {v};
  const double areaAround = totals.area;
  addFacesAround(-1.0);
  const double removed = areaAround - totals.area;
  m.setPosition(v, p);  // throws ddg::MeshError where p is not finite, before it moves
  addFacesAround(1.0);
  // Faces that were far larger than the mesh is now (a vertex moved far out and back) leave the
  // running totals to rounding: they are summed anew.
  totals_ = removed > 1e3 * totals.area ? ddg::meshTotals(m) : totals;
  bvh_->refitAround(m, v);
  const double t0 = nowMs();
  ddg::recomputeNormalsAt(m, change.vertices, normals_);
  timings_.localUpdateMs = nowMs() - t0;
  timings_.moveMs = nowMs() - moveStart;
  ++revision_;
  return change;
}

std::string Document::bench(unsigned threads, int repeat) {
  return ddg::benchJson(*mesh_, threads, repeat, workspace_, normals_);
}

Normals Document::normalsAt(const std::vector<Index>& vertices) const {
  Normals out;
  for (std::size_t s = 0; s < ddg::kSchemeCount; ++s)
    for (Index v : vertices)
      out[s].normal.push_back(normals_[s].normal[v]), out[s].defined.push_back(normals_[s].defined[v]);
  return out;
}

}  // namespace lab
