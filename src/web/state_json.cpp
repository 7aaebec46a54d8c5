#include "state_json.h"

#include <algorithm>
#include <cmath>

#include "app.h"
#include "imgui.h"
#include "imgui_internal.h"  // the panel's window: collapsed, scrolled
#include "json.h"
#include "panel.h"

using ddg::JsonWriter;

namespace {

double finiteOr0(double x) { return std::isfinite(x) ? x : 0.0; }  // never NaN or an infinity in state()
void vec(JsonWriter& j, std::string_view k, const ddg::Vec3& v) {
  j.key(k).beginArray().value(finiteOr0(v.x)).value(finiteOr0(v.y)).value(finiteOr0(v.z)).endArray();
}
void orNull(JsonWriter& j, std::string_view k, double ms) { ms < 0.0 ? j.key(k).null() : j.field(k, finiteOr0(ms)); }
void orNull(JsonWriter& j, std::string_view k, int i) { i < 0 ? j.key(k).null() : j.field(k, i); }

// {"scheme": value(s), ...} over every scheme.
template <class F>
void perScheme(JsonWriter& j, std::string_view k, F&& value) {
  j.key(k).beginObject();
  for (std::size_t s = 0; s < ddg::kSchemeCount; ++s) value(j.key(ddg::schemeId(ddg::kSchemes[s])), s);
  j.endObject();
}

void meshFields(const App& app, JsonWriter& j) {
  const lab::Document& doc = app.doc();
  j.field("mesh", doc.empty() ? std::string() : lab::formatMeshId(doc.id()));
  j.field("label", doc.empty() ? std::string() : lab::meshLabel(doc.id()));
  j.field("generate", lab::formatBase(app.shape.base()));
  j.field("vertices", doc.empty() ? 0u : doc.mesh().nVertices()).field("faces", doc.empty() ? 0u : doc.mesh().nFaces());
}

void viewFields(const App& app, JsonWriter& j) {
  const lab::View& v = app.view;
  const ddg::AngleStatistics& s = v.heat.stats;
  j.field("scheme", ddg::schemeId(v.scheme)).field("wireframe", v.wireframe).field("flat", v.flat);
  j.field("wireframeShown", app.wireframeShown())
      .field("edgePixels",
             finiteOr0(lab::edgePixels(app.doc().meanEdge(), v.camera, float(app.height)) / app.pixelRatio));
  j.field("glyphs", v.glyphs).field("heatmap", v.heatmap);
  orNull(j, "hoverVertex", app.hoverVertex);
  j.field("hoverWidth", finiteOr0(app.hoverWidth));
  j.key("hoverBox").beginArray();  // CSS pixels of the canvas
  for (float x : app.hoverBox) j.value(finiteOr0(x / app.pixelRatio));
  j.endArray();
  j.key("stats").beginObject().field("a", lab::heatTargetId(v.heat.a)).field("b", lab::heatTargetId(v.heat.b));
  j.field("mean", finiteOr0(s.mean))
      .field("rms", finiteOr0(s.rms))
      .field("p95", finiteOr0(s.p95))
      .field("max", finiteOr0(s.max))
      .field("min", finiteOr0(s.min));
  j.field("oneValue", v.heat.oneValue()).field("rangeMax", finiteOr0(v.heat.max));
  j.field("count", s.count).field("undefined", s.undefined).endObject();
  j.field("undefined", app.doc().empty() ? std::size_t(0) : app.doc().normals(v.scheme).countUndefined());
  j.field("frame", app.frame)
      .field("framesDrawn", app.framesDrawn)
      .field("error", app.editor.messages.error)
      .field("warning", app.editor.messages.warning);
  if (const auto& a = app.editor.awaited)
    j.key("awaiting").beginObject().field("name", a->file.name).field("edits", a->editCount).endObject();
  else
    j.key("awaiting").null();
  j.field("tool", toolId(app.tool)).field("alongNormal", app.drag.alongNormal);
}

void dragFields(const App& app, JsonWriter& j) {
  const ddg::MeshTotals& t = app.doc().totals();
  j.field("area", finiteOr0(t.area)).field("volume", finiteOr0(t.volume));
  orNull(j, "dragVertex", app.drag.vertex);
  j.field("undoSteps", app.editor.undoSteps()).field("redoSteps", app.editor.redoSteps());
  vec(j, "areaGradient", app.drag.gradients.area), vec(j, "areaGradientFD", app.drag.gradients.areaFD);
  vec(j, "volumeGradient", app.drag.gradients.volume);
}

void panelFields(const App& app, JsonWriter& j) {
  const ImGuiWindow* drawn = panelWindow();
  const ImGuiIO& io = ImGui::GetIO();
  j.field("uiScale", finiteOr0(app.view.uiScale)).field("panelOpen", drawn && !drawn->Collapsed);
  j.field("panelScroll", finiteOr0(drawn ? drawn->Scroll.y : 0.0));
  j.field("font", io.Fonts->Fonts.empty() ? "" : io.Fonts->Fonts[0]->GetDebugName());
  j.field("fontPixels", finiteOr0(io.Fonts->Fonts.empty() ? 0.0 : io.Fonts->Fonts[0]->FontSize))
      .field("fontScale", finiteOr0(io.FontGlobalScale));
  j.field("help", app.help).field("hint", app.hint).field("presentation", app.view.presentation);
  j.field("theme", app.view.lightTheme ? "light" : "dark");
  if (const auto p = app.loadProgress()) {  // a file being loaded: its stage, and how much of it is done
    static constexpr const char* kStageIds[] = {"reading", "lines", "faces", "mesh", "setup"};
    j.key("progress").beginObject().field("file", p->file).field("stage", kStageIds[std::clamp(p->stage, 0, 4)]);
    j.field("fraction", finiteOr0(p->fraction)).endObject();
  } else {
    j.key("progress").null();
  }
  const Viewport vp = app.viewport();  // the 3-D view (split: its left half), CSS pixels
  j.key("view3d").beginArray().value(vp.x0 / app.pixelRatio).value(vp.width / app.pixelRatio);
  j.value(vp.height / app.pixelRatio).endArray();
  if (!app.view.split) j.key("split").null();
  else
    j.key("split").beginArray().value(ddg::schemeId(app.view.scheme)).value(ddg::schemeId(*app.view.split)).endArray();
  j.field("panelWidth", finiteOr0(drawn ? drawn->Size.x / app.pixelRatio : 0.0));
  if (!app.demo) j.key("demo").null();
  else
    j.key("demo")
        .beginObject()
        .field("id", app.demo->id)
        .field("step", app.demoStep)
        .field("steps", app.demo->steps.size())
        .field("link", app.demo->steps[app.demoStep].link)
        .endObject();
}

void speedFields(const App& app, JsonWriter& j) {
  const lab::Timings& t = app.doc().timings();
  perScheme(j, "moved", [&](JsonWriter& w, std::size_t s) { w.value(finiteOr0(app.editor.moved.max[s])); });
  perScheme(j, "movedMean", [&](JsonWriter& w, std::size_t s) { w.value(finiteOr0(app.editor.moved.mean[s])); });
  j.field("recomputeMs", finiteOr0(t.recomputeMs)).field("recomputeThreads", t.recomputeThreads);
  j.field("passThreads", app.passThreads).field("fineClock", app.fineClock);
  j.field("glyphMs", finiteOr0(app.gpu.glyphMs))
      .field("glyphLength", finiteOr0(app.view.glyphLength))
      .field("glyphBuilds", app.gpu.glyphBuilds);
  j.field("edgeListUploads", app.renderer.edgeListUploads()).field("meshesShown", app.editor.meshesShown);
  j.field("parseMs", finiteOr0(app.editor.parseMs))
      .field("setupMs", finiteOr0(t.setupMs))
      .field("bvhMs", finiteOr0(t.bvhMs));
  orNull(j, "moveMs", t.moveMs), orNull(j, "localUpdateMs", t.localUpdateMs), orNull(j, "editMs", t.editMs);
  j.field("editVertices", t.editVertices);
}

// The schemes ranked against the exact normal (none for a file or a scene): the panel's table.
void rankingFields(const App& app, JsonWriter& j) {
  j.key("ranking").beginArray();
  for (const lab::SchemeError& e : app.rankingNow()) {
    j.beginObject().field("scheme", ddg::schemeId(e.scheme)).field("rms", finiteOr0(e.rms));
    j.field("max", finiteOr0(e.max)).field("compared", e.compared).endObject();
  }
  j.endArray();
}

void laplacianFields(const App& app, JsonWriter& j) {
  const lab::LaplacianErrors& e = app.laplacianNow();
  j.key("laplacian").beginObject().field("level", std::get<lab::SceneBase>(app.doc().id().base).level);
  j.field("circumcentric", finiteOr0(e.circumcentric)).field("barycentric", finiteOr0(e.barycentric));
  j.field("worstBarycentricDegree", app.doc().mesh().vertexDegree(e.worstBarycentric)).endObject();
}

void tetrahedraFields(const App& app, JsonWriter& j) {
  const lab::Tetrahedra t = lab::tetrahedraFrom(app.doc().mesh(), app.drag.q);
  j.key("tetrahedra").beginObject().field("sum", finiteOr0(t.sum)).field("enclosed", finiteOr0(t.enclosed));
  j.field("positive", t.positive).field("negative", t.negative).field("flat", t.flat);
  const auto p = lab::vertexAtPoint(app.doc().mesh(), app.drag.q);
  p ? j.field("qVertex", *p) : j.key("qVertex").null();
  j.endObject();
}

void sceneFields(const App& app, JsonWriter& j) {
  const lab::Scene* scene = app.editor.scene();
  vec(j, "vectorArea", app.doc().totals().vectorArea);
  scene ? j.field("scene", scene->id) : j.key("scene").null();
  if (scene && lab::hasQ(*scene)) vec(j, "sceneQ", app.drag.q);
  if (scene && scene->kind == lab::SceneKind::SignedAreas) {
    const lab::SignedAreas areas = lab::signedAreas(app.doc().mesh(), app.drag.q);
    j.field("signedAreaSum", finiteOr0(areas.sum)).field("polygonArea", finiteOr0(areas.area));
  }
  if (scene && scene->kind == lab::SceneKind::CotanLaplacian) laplacianFields(app, j);
  if (scene && scene->kind == lab::SceneKind::Tetrahedra) tetrahedraFields(app, j);
}

}  // namespace

std::string stateJson(const App& app) {
  JsonWriter j;
  j.beginObject();
  meshFields(app, j);
  viewFields(app, j);
  dragFields(app, j);
  panelFields(app, j);
  speedFields(app, j);
  sceneFields(app, j);
  rankingFields(app, j);
  return j.endObject().text();
}

std::string studyJson(const ddg::Study& study) {
  JsonWriter j;
  j.beginObject()
      .field("shape", study.shape)
      .field("tessellation", ddg::tessellationId(study.tessellation))
      .key("levels")
      .beginArray();
  for (const auto& level : study.levels) {
    j.beginObject().field("resolution", level.resolution).field("vertices", level.vertices).field("faces", level.faces);
    j.field("h", finiteOr0(level.meanEdge));
    perScheme(j, "rms",
              [&](JsonWriter& w, std::size_t s) { level.error[s].count > 0 ? w.value(level.error[s].rms) : w.null(); });
    j.endObject();
  }
  j.endArray();
  perScheme(j, "order", [&](JsonWriter& w, std::size_t s) { w.value(study.order[s]); });  // null where not finite
  return j.endObject().text();
}
