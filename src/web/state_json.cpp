#include "state_json.h"

#include <cmath>

#include <nlohmann/json.hpp>

#include "app.h"
#include "imgui.h"
#include "imgui_internal.h"  // the panel's window: collapsed, scrolled
#include "panel.h"

using Json = nlohmann::ordered_json;

namespace {

double finiteOr0(double x) { return std::isfinite(x) ? x : 0.0; }  // never NaN or an infinity in state()
Json vec(const ddg::Vec3& v) { return Json::array({finiteOr0(v.x), finiteOr0(v.y), finiteOr0(v.z)}); }
Json orNull(double ms) { return ms < 0.0 ? Json(nullptr) : Json(finiteOr0(ms)); }
Json orNull(int i) { return i < 0 ? Json(nullptr) : Json(i); }

template <class F>
Json perScheme(F&& value) {
  Json out = Json::object();
  for (std::size_t s = 0; s < ddg::kSchemeCount; ++s) out[std::string(ddg::schemeId(ddg::kSchemes[s]))] = value(s);
  return out;
}

Json statsJson(const lab::Heatmap& heat) {
  const ddg::AngleStatistics& s = heat.stats;
  return {{"a", lab::heatTargetId(heat.a)}, {"b", lab::heatTargetId(heat.b)}, {"mean", finiteOr0(s.mean)}, {"rms", finiteOr0(s.rms)},
          {"p95", finiteOr0(s.p95)},          {"max", finiteOr0(s.max)},           {"count", s.count},        {"undefined", s.undefined}};
}

void meshFields(const App& app, Json& j) {
  const lab::Document& doc = app.doc();
  j["mesh"] = doc.empty() ? std::string() : lab::formatMeshId(doc.id());
  j["label"] = doc.empty() ? std::string() : lab::meshLabel(doc.id());
  j["generate"] = lab::formatBase(app.shape.base());
  j["vertices"] = doc.empty() ? 0 : doc.mesh().nVertices();
  j["faces"] = doc.empty() ? 0 : doc.mesh().nFaces();
}

void viewFields(const App& app, Json& j) {
  j["scheme"] = std::string(ddg::schemeId(app.view.scheme));
  j["wireframe"] = app.view.wireframe, j["flat"] = app.view.flat, j["glyphs"] = app.view.glyphs, j["heatmap"] = app.view.heatmap;
  j["hoverVertex"] = orNull(app.hoverVertex), j["hoverWidth"] = finiteOr0(app.hoverWidth);
  j["stats"] = statsJson(app.view.heat);
  j["undefined"] = app.doc().empty() ? 0 : app.doc().normals(app.view.scheme).countUndefined();
  j["frame"] = app.frame;
  j["error"] = app.editor.messages.error, j["warning"] = app.editor.messages.warning;
  const auto& awaited = app.editor.awaited;
  j["awaiting"] = awaited ? Json{{"name", awaited->file.name}, {"edits", awaited->editCount}} : Json(nullptr);
  j["tool"] = toolId(app.tool), j["alongNormal"] = app.drag.alongNormal;
}

void dragFields(const App& app, Json& j) {
  const ddg::MeshTotals& t = app.doc().totals();
  j["area"] = finiteOr0(t.area), j["volume"] = finiteOr0(t.volume), j["dragVertex"] = orNull(app.drag.vertex);
  j["areaGradient"] = vec(app.drag.gradients.area), j["areaGradientFD"] = vec(app.drag.gradients.areaFD), j["volumeGradient"] = vec(app.drag.gradients.volume);
}

void panelFields(const App& app, Json& j) {
  const ImGuiWindow* drawn = panelWindow();
  const ImGuiIO& io = ImGui::GetIO();
  j["uiScale"] = finiteOr0(app.view.uiScale);
  j["panelOpen"] = drawn && !drawn->Collapsed;
  j["panelScroll"] = finiteOr0(drawn ? drawn->Scroll.y : 0.0);
  j["fontPixels"] = finiteOr0(io.Fonts->Fonts.empty() ? 0.0 : io.Fonts->Fonts[0]->FontSize);
  j["fontScale"] = finiteOr0(io.FontGlobalScale);
}

void speedFields(const App& app, Json& j) {
  const lab::Timings& t = app.doc().timings();
  j["moved"] = perScheme([&](std::size_t s) { return finiteOr0(app.editor.moved.max[s]); });
  j["movedMean"] = perScheme([&](std::size_t s) { return finiteOr0(app.editor.moved.mean[s]); });
  j["recomputeMs"] = finiteOr0(t.recomputeMs), j["recomputeThreads"] = t.recomputeThreads, j["passThreads"] = app.passThreads, j["fineClock"] = app.fineClock;
  j["glyphMs"] = finiteOr0(app.gpu.glyphMs), j["glyphLength"] = finiteOr0(app.view.glyphLength), j["glyphBuilds"] = app.gpu.glyphBuilds;
  j["edgeListUploads"] = app.renderer.edgeListUploads(), j["meshesShown"] = app.editor.meshesShown;
  j["parseMs"] = finiteOr0(app.editor.parseMs), j["setupMs"] = finiteOr0(t.setupMs), j["bvhMs"] = finiteOr0(t.bvhMs);
  j["moveMs"] = orNull(t.moveMs), j["localUpdateMs"] = orNull(t.localUpdateMs), j["editMs"] = orNull(t.editMs), j["editVertices"] = t.editVertices;
}

void sceneFields(const App& app, Json& j) {
  const lab::Scene* scene = app.editor.scene();
  j["vectorArea"] = vec(app.doc().totals().vectorArea);
  j["scene"] = scene ? Json(scene->id) : Json(nullptr);
  if (!scene || scene->kind != lab::SceneKind::SignedAreas) return;
  const lab::SignedAreas areas = lab::signedAreas(app.doc().mesh(), app.drag.qPoint());
  j["sceneQ"] = Json::array({finiteOr0(app.drag.q[0]), finiteOr0(app.drag.q[1])});
  j["signedAreaSum"] = finiteOr0(areas.sum), j["polygonArea"] = finiteOr0(areas.area);
}

}  // namespace

std::string stateJson(const App& app) {
  Json j = Json::object();
  meshFields(app, j);
  viewFields(app, j);
  dragFields(app, j);
  panelFields(app, j);
  speedFields(app, j);
  sceneFields(app, j);
  return j.dump(-1, ' ', false, Json::error_handler_t::replace);
}

std::string studyJson(const ddg::Study& study) {
  Json levels = Json::array();
  for (const auto& level : study.levels)
    levels.push_back({{"resolution", level.resolution}, {"vertices", level.vertices}, {"faces", level.faces}, {"h", finiteOr0(level.meanEdge)},
                      {"rms", perScheme([&](std::size_t s) { return level.error[s].count > 0 ? Json(finiteOr0(level.error[s].rms)) : Json(nullptr); })}});
  const Json order = perScheme([&](std::size_t s) { return std::isfinite(study.order[s]) ? Json(study.order[s]) : Json(nullptr); });
  return Json{{"shape", study.shape}, {"tessellation", std::string(ddg::tessellationId(study.tessellation))}, {"levels", levels}, {"order", order}}.dump(
      -1, ' ', false, Json::error_handler_t::replace);
}
