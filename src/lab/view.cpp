#include "view.h"

#include <algorithm>
#include <cmath>

#include <glm/trigonometric.hpp>

namespace lab {

void View::follow(const Change& change, const Document& doc) {
  if (!change.shown()) return;
  heat.fitRange = true;
  heat.fit(doc);
  if (change.viewRadius) camera.reset(*change.viewRadius);
}

std::vector<double> logTicks(double lo, double hi) {
  std::vector<double> powers, all;
  if (!(lo > 0.0) || !(hi > lo) || !std::isfinite(hi)) return all;
  for (int e = int(std::floor(std::log10(lo))); e <= int(std::ceil(std::log10(hi))); ++e)
    for (double m : {1.0, 2.0, 5.0}) {
      const double v = m * std::pow(10.0, e);
      if (v < lo * (1 - 1e-12) || v > hi * (1 + 1e-12)) continue;
      all.push_back(v);
      if (m == 1.0) powers.push_back(v);
    }
  return powers.size() >= 3 ? powers : all;
}

float edgePixels(double meanEdge, const OrbitCamera& camera, float height) {
  const double across = 2.0 * double(camera.distance) * std::tan(glm::radians(22.5));  // the view's height there
  return float(meanEdge / std::max(across, 1e-300) * double(height));
}

bool View::wireframeShown(double meanEdge, float height, float pixelRatio) const {
  return wireframe && edgePixels(meanEdge, camera, height) >= kMinEdgePixels * pixelRatio;
}

namespace {

void openLinksMesh(const std::string& v, Editor& editor, LinkOutcome& out) {
  const Document& doc = editor.document();
  if (!doc.empty() && v == formatMeshId(doc.id())) editor.awaited.reset();  // shown already
  else if (v.rfind("obj:", 0) == 0)
    editor.await(v);
  else if (v.rfind("file:", 0) == 0) {
    editor.awaited.reset();
    const std::size_t plus = std::min(v.find('+'), v.size());
    out.fetch.emplace(v.substr(5, plus - 5), v.substr(plus));  // the default shows until it arrives
  } else {
    editor.awaited.reset();
    editor.open(v, out.change);
  }
}

void applyViewFields(const Link& l, View& view, LinkOutcome& out) {
  if (l.scheme && *l.scheme != view.scheme) view.scheme = *l.scheme, out.attributes = out.glyphs = true;
  if (l.wireframe) view.wireframe = *l.wireframe;
  if (l.flat) view.flat = *l.flat;
  if (l.glyphs && *l.glyphs != view.glyphMode())
    view.glyphs = *l.glyphs != GlyphMode::Off, view.allGlyphs = *l.glyphs == GlyphMode::All, out.glyphs = true;
  if (l.heatmap && *l.heatmap != view.heatmap) view.heatmap = *l.heatmap, out.attributes = true;
  if (l.heatA && *l.heatA != view.heat.a) view.heat.a = *l.heatA, out.attributes = true;
  if (l.heatB && *l.heatB != view.heat.b) view.heat.b = *l.heatB, out.attributes = true;
  if (l.uiScale) view.uiScale = *l.uiScale;
  if (l.glyphLength) view.glyphLength = *l.glyphLength;
  if (l.presentation) view.presentation = *l.presentation;
  if (l.lightTheme) view.lightTheme = *l.lightTheme;
  if (l.split != view.split) view.split = l.split, out.attributes = out.glyphs = true;  // a link without one: single
}

}  // namespace

LinkOutcome openLink(std::string_view hash, Editor& editor, View& view) {
  const ParsedLink parsed = parseLink(hash);
  LinkOutcome out;
  if (parsed.link.mesh) openLinksMesh(*parsed.link.mesh, editor, out);
  applyViewFields(parsed.link, view, out);
  if (editor.document().empty()) {  // a link's mesh that failed, or waits for a file: the default meanwhile
    auto awaited = std::move(editor.awaited);
    editor.open(kDefaultMesh, out.change);
    editor.awaited = std::move(awaited);
  }
  view.follow(out.change, editor.document());
  out.change.viewRadius.reset();  // followed: the link's camera comes after
  view.heat.fit(editor.document());
  for (const LinkError& e : parsed.errors) {
    if (!editor.messages.error.empty()) editor.messages.error += '\n';
    editor.messages.error += describe(e);
  }
  if (const auto& c = parsed.link.camera)
    view.camera.set(c->yaw, c->pitch, c->distance, glm::vec3(c->target[0], c->target[1], c->target[2]));
  return out;
}

Link linkOf(const Editor& editor, const View& view) {
  Link l;
  l.mesh = editor.awaited ? editor.awaited->linkText : formatMeshId(editor.document().id());
  l.scheme = view.scheme;
  l.wireframe = view.wireframe, l.flat = view.flat, l.heatmap = view.heatmap;
  l.glyphs = view.glyphMode();
  l.heatA = view.heat.a, l.heatB = view.heat.b;
  const OrbitCamera& c = view.camera;
  l.camera = CameraView{c.yaw, c.pitch, c.distance, {c.target.x, c.target.y, c.target.z}};
  l.uiScale = view.uiScale, l.glyphLength = view.glyphLength;
  l.presentation = view.presentation, l.lightTheme = view.lightTheme, l.split = view.split;
  return l;
}

}  // namespace lab
