// libFuzzer target: bytes through the OBJ reader, mesh validation and every scheme. Any input must
// either be refused with an InputError or give normals that are unit where defined and zero where not;
// and a triangle mesh edited as the app edits it must build like itself (SurfaceMesh(soup, like)) to
// the mesh, or the error, of a build anew, its wireframe's slots following the edit.
#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "../mesh_checks.h"
#include "geometry.h"
#include "normals.h"
#include "obj_io.h"
#include "tessellation.h"

namespace {
void check(bool ok) {
  if (!ok) std::abort();  // a finding: libFuzzer saves the input
}

// The wireframe's line list kept through the edit from `before` to `after` (EdgeSlots, as the app
// keeps it): rewritten where update says, it holds every edge of `after` once, at its representative's
// slot; where update declines, the edges are not as many.
void checkWireframeFollows(const ddg::SurfaceMesh& before, const ddg::SurfaceMesh& after) {
  ddg::EdgeSlots slots(before);
  std::vector<ddg::Index> lines = ddg::edgeEnds(before);
  const auto change = ddg::changedTriangles(before, after);
  check(change.has_value());
  const auto written = slots.update(before, after, *change);
  if (!written) return check(before.nEdges() != after.nEdges());
  ddg::test::writeLines(after, slots, *written, lines);
  check(ddg::test::lineListDifference(after, slots, lines).empty());
}

// Edge flips drawn from the input's size, and on some inputs one triangle replaced by vertices its
// first bytes name (modulo one more than the vertices: an index out of range among them), as any
// edit may: the mesh built like `mesh` is the mesh built anew, or both fail with the same message.
void checkEditedBuild(const ddg::SurfaceMesh& mesh, const std::uint8_t* data, std::size_t size) {
  ddg::PolygonSoup soup = mesh.soup();
  ddg::flipRandomEdges(soup, size, 1 + size % 7, &mesh);
  if (size % 3 == 0 && size >= 3) {
    const std::size_t f = (data[0] * 256u + data[1]) % mesh.nFaces();
    for (std::size_t j = 0; j < 3; ++j) soup.faceVertices[3 * f + j] = ddg::Index(data[j] % (mesh.nVertices() + 1));
  }
  std::optional<ddg::SurfaceMesh> anew;
  std::optional<std::string> anewError;
  try {
    anew.emplace(soup);
  } catch (const ddg::MeshError& e) {
    anewError = e.what();
  }
  try {
    const ddg::SurfaceMesh like(soup, mesh);
    check(anew && ddg::test::connectivityDifference(like, *anew).empty());
    checkWireframeFollows(mesh, like);
  } catch (const ddg::MeshError& e) {
    check(anewError && *anewError == e.what());
  }
}
}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  try {
    ddg::ObjReadReport report;
    const ddg::SurfaceMesh mesh =
        ddg::readObjFromBuffer(std::string_view(reinterpret_cast<const char*>(data), size), "fuzz.obj", &report);
    const auto all = ddg::allVertexNormals(mesh);
    for (std::size_t s = 0; s < ddg::kSchemeCount; ++s)
      for (ddg::Index v = 0; v < mesh.nVertices(); ++v) {
        const ddg::Vec3& n = all[s].normal[v];
        check(std::isfinite(n.x) && std::isfinite(n.y) && std::isfinite(n.z));
        if (all[s].defined[v]) check(std::abs(n.x * n.x + n.y * n.y + n.z * n.z - 1.0) < 1e-9);
        else
          check(n.x == 0.0 && n.y == 0.0 && n.z == 0.0);
      }
    // The per-vertex form agrees with the whole-mesh pass, and the gradients stay finite.
    for (ddg::Index v = 0; v < mesh.nVertices() && v < 64; ++v) {
      check(ddg::normalAngleWeighted(mesh, v).has_value() ==
            bool(all[std::size_t(ddg::Scheme::AngleWeighted)].defined[v]));
      const ddg::Vec3 g = ddg::areaGradient(mesh, v);
      check(std::isfinite(g.x) && std::isfinite(g.y) && std::isfinite(g.z));
    }
    check(std::isfinite(ddg::totalArea(mesh)));
    if (mesh.isTriangleMesh()) checkEditedBuild(mesh, data, size);
  } catch (const ddg::InputError&) {
    // refused, with a located message: fine
  }
  return 0;
}
