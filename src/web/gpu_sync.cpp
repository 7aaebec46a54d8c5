#include "gpu_sync.h"

#include <glm/geometric.hpp>

#include "clock.h"
#include "palette.h"

using ddg::Index;

namespace {

glm::vec3 rgb(lab::Rgb c) { return {c.r, c.g, c.b}; }
bool glyphShown(const lab::View& view, std::size_t s, int side) {
  return view.allGlyphs || ddg::kSchemes[s] == view.schemeOf(side);
}
int sidesOf(const lab::View& view) { return view.split ? 2 : 1; }

// Glyphs sit in fixed slots, one per (shown scheme, every glyphStride-th vertex), so that a drag
// rewrites only the moved vertices' slots; an undefined normal's glyph has direction zero.
void glyphOf(const lab::Document& doc, std::size_t s, Index v, float (&out)[kGlyphFloats]) {
  const auto& n = doc.normals()[s];
  const glm::vec3 p(doc.mesh().position(v) - doc.origin());
  const glm::vec3 d = n.defined[v] ? glm::vec3(n.normal[v]) : glm::vec3(0.0f);
  const float ends[kGlyphFloats] = {p.x, p.y, p.z, d.x, d.y, d.z, p.x, p.y, p.z, d.x, d.y, d.z};
  std::copy(std::begin(ends), std::end(ends), out);
}

}  // namespace

void GpuSync::stage(const lab::Document& doc, const ddg::SurfaceMesh& next, const ddg::Vec3& origin,
                    const ddg::TriangleChange* change) {
  if (change) renderer_.setTriangles(doc.mesh(), next, *change);
  else
    renderer_.setMesh(next, origin);
}

void GpuSync::apply(const lab::Document& doc, const lab::Change& change, const lab::View& view) {
  if (change.mesh) attributesDirty = glyphsDirty = true;
  if (change.redraw) meshDirty = attributesDirty = glyphsDirty = true;
  for (Index v : change.moved) renderer_.updateVertex(v, glm::vec3(doc.mesh().position(v) - doc.origin()));
  updateAttributesOf(doc, change.vertices, view);
  updateGlyphsOf(doc, change.vertices, view);
  if (change.shown()) renderer_.setOverlay({}, {});
}

// In place, allocating nothing (a drag calls it after its vertex has moved).
void GpuSync::updateAttributesOf(const lab::Document& doc, const std::vector<Index>& vertices, const lab::View& view) {
  if (attributesDirty) return;  // uploaded in full before the next draw anyway
  for (int side = 0; side < sidesOf(view); ++side) {
    const auto& selected = doc.normals(view.schemeOf(side));
    for (Index u : vertices) {
      bool defined = false;
      const float value = view.heat.valueAt(doc, u, defined);
      renderer_.updateVertexAttributes(u, selected.normal[u], value,
                                       view.heatmap ? std::uint8_t(defined) : selected.defined[u], side);
    }
  }
}

void GpuSync::updateGlyphsOf(const lab::Document& doc, const std::vector<Index>& vertices, const lab::View& view) {
  if (!view.glyphs || glyphsDirty) return;  // rebuilt in full before the next draw anyway
  const Index stride = Index(view.glyphStride);
  const std::size_t perScheme = (doc.mesh().nVertices() + stride - 1) / stride;
  float glyph[kGlyphFloats];
  for (Index v : vertices) {
    if (v % stride) continue;
    for (int side = 0; side < sidesOf(view); ++side)
      for (std::size_t s = 0, run = 0; s < ddg::kSchemeCount; ++s)
        if (glyphShown(view, s, side))
          glyphOf(doc, s, v, glyph), renderer_.updateGlyph(run++ * perScheme + v / stride, glyph, side);
  }
}

void GpuSync::uploadAttributes(const lab::Document& doc, lab::View& view) {
  const ddg::VertexAngles angles = view.heat.update(doc);
  std::vector<float> values(angles.degrees.begin(), angles.degrees.end());
  for (int side = 0; side < sidesOf(view); ++side) {
    const auto& selected = doc.normals(view.schemeOf(side));
    renderer_.setVertexAttributes(selected.normal, values, view.heatmap ? angles.defined : selected.defined, side);
  }
  attributesDirty = statisticsDirty = false;
}

void GpuSync::uploadGlyphs(const lab::Document& doc, const lab::View& view) {
  const double t0 = lab::nowMs();
  float glyph[kGlyphFloats];
  for (int side = 0; side < sidesOf(view); ++side) {
    glyphData_.clear();
    std::vector<glm::vec3> colors;
    for (std::size_t s = 0; s < ddg::kSchemeCount; ++s) {
      if (!glyphShown(view, s, side)) continue;
      colors.push_back(rgb(lab::kSchemeColors[s]));
      for (Index v = 0; v < doc.mesh().nVertices(); v += Index(view.glyphStride)) {
        glyphOf(doc, s, v, glyph);
        glyphData_.insert(glyphData_.end(), std::begin(glyph), std::end(glyph));
      }
    }
    renderer_.setGlyphs(glyphData_, colors, side);
  }
  ++glyphBuilds;
  glyphsDirty = false;
  glyphMs = lab::nowMs() - t0;
}

void GpuSync::sync(const lab::Document& doc, lab::View& view, lab::Messages& messages) {
  if (meshDirty)
    messages.unlessOutOfMemory("to draw the mesh",
                               [&] { renderer_.setMesh(doc.mesh(), doc.origin()), meshDirty = false; });
  if (attributesDirty) messages.unlessOutOfMemory("to colour the mesh", [&] { uploadAttributes(doc, view); });
  else if (statisticsDirty)
    messages.unlessOutOfMemory("for the statistics", [&] { view.heat.update(doc), statisticsDirty = false; });
}

bool GpuSync::syncGlyphs(const lab::Document& doc, const lab::View& view, lab::Messages& messages) {
  return !glyphsDirty || !view.glyphs || messages.unlessOutOfMemory("for the glyphs", [&] { uploadGlyphs(doc, view); });
}

void GpuSync::setFills(const std::vector<lab::FilledTriangle>& triangles, const ddg::Vec3& origin) {
  std::vector<glm::vec3> points, colors;
  for (const lab::FilledTriangle& t : triangles) {
    for (const ddg::Vec3& p : t.corners) points.push_back(glm::vec3(p - origin));
    colors.push_back(rgb(t.colour));
  }
  renderer_.setFills(points, colors);
}

void GpuSync::setOverlay(const std::vector<lab::Segment>& segments, const ddg::Vec3& origin) {
  std::vector<glm::vec3> points, colors;
  for (const lab::Segment& s : segments) {
    points.push_back(glm::vec3(s.from - origin));
    points.push_back(glm::vec3(s.to - origin));
    colors.push_back(rgb(s.colour));
  }
  renderer_.setOverlay(points, colors);
}
