#pragma once
// What must hold of the lab's model after anything is done to it: its normals and totals are its
// mesh's built anew, no value is NaN, and its id reopens to the same mesh. The first difference
// said ("" when there is none); no test framework, for the soak program too.

#include <cmath>
#include <string>

#include "edits.h"
#include "normals.h"

namespace lab::test {

inline std::string normalsDifference(const Document& doc) {
  if (doc.empty()) return "";
  const ddg::SurfaceMesh fresh{doc.mesh().soup()};
  const auto full = ddg::allVertexNormals(fresh);
  for (std::size_t s = 0; s < ddg::kSchemeCount; ++s) {
    const auto& n = doc.normals()[s];
    if (n.normal != full[s].normal || n.defined != full[s].defined)
      return std::string(ddg::schemeId(ddg::kSchemes[s])) + " normals differ from a full recompute";
    for (const Vec3& v : n.normal)
      if (!std::isfinite(v.x) || !std::isfinite(v.y) || !std::isfinite(v.z))
        return std::string(ddg::schemeId(ddg::kSchemes[s])) + " has a value not finite";
  }
  const ddg::MeshTotals t = ddg::meshTotals(fresh), &d = doc.totals();
  const double scale = std::max(1.0, t.area);
  if (std::abs(d.area - t.area) > 1e-9 * scale ||
      std::abs(d.volume - t.volume) > 1e-9 * std::max(scale, std::abs(t.volume)))
    return "the totals differ from the mesh's";
  return "";
}

//! The id of a shape or scene reopens to the same positions and faces (an opened file's cannot).
inline std::string idDifference(const Document& doc) {
  if (doc.empty() || std::holds_alternative<OpenedFileBase>(doc.id().base) ||
      std::holds_alternative<ShippedBase>(doc.id().base))
    return "";
  Editor again;
  Change change;
  const std::string id = formatMeshId(doc.id());
  if (!again.open(id, change)) return "the id " + id + " does not open: " + again.messages.error;
  if (formatMeshId(again.document().id()) != id)
    return "the id " + id + " reopens as " + formatMeshId(again.document().id());
  if (again.document().mesh().positions() != doc.mesh().positions())
    return "the id " + id + " reopens with other positions";
  if (again.document().mesh().faceVertices() != doc.mesh().faceVertices())
    return "the id " + id + " reopens with other faces";
  return "";
}

inline std::string documentDifference(const Document& doc) {
  std::string d = normalsDifference(doc);
  return d.empty() ? idDifference(doc) : d;
}

}  // namespace lab::test
