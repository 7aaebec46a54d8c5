// libFuzzer target: bytes through the OBJ reader, mesh validation and every scheme. Any input must
// either be refused with an InputError or give normals that are unit where defined and zero where not.
#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <string_view>

#include "geometry.h"
#include "normals.h"
#include "obj_io.h"

namespace {
void check(bool ok) {
  if (!ok) std::abort();  // a finding: libFuzzer saves the input
}
}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  try {
    ddg::ObjReadReport report;
    const ddg::SurfaceMesh mesh = ddg::readObjFromBuffer(std::string_view(reinterpret_cast<const char*>(data), size), "fuzz.obj", &report);
    const auto all = ddg::allVertexNormals(mesh);
    for (std::size_t s = 0; s < ddg::kSchemeCount; ++s)
      for (ddg::Index v = 0; v < mesh.nVertices(); ++v) {
        const ddg::Vec3& n = all[s].normal[v];
        check(std::isfinite(n.x) && std::isfinite(n.y) && std::isfinite(n.z));
        if (all[s].defined[v]) check(std::abs(n.x * n.x + n.y * n.y + n.z * n.z - 1.0) < 1e-9);
        else check(n.x == 0.0 && n.y == 0.0 && n.z == 0.0);
      }
    // The per-vertex form agrees with the whole-mesh pass, and the gradients stay finite.
    for (ddg::Index v = 0; v < mesh.nVertices() && v < 64; ++v) {
      check(ddg::normalAngleWeighted(mesh, v).has_value() == bool(all[std::size_t(ddg::Scheme::AngleWeighted)].defined[v]));
      const ddg::Vec3 g = ddg::areaGradient(mesh, v);
      check(std::isfinite(g.x) && std::isfinite(g.y) && std::isfinite(g.z));
    }
    check(std::isfinite(ddg::totalArea(mesh)));
  } catch (const ddg::InputError&) {
    // refused, with a located message: fine
  }
  return 0;
}
