#include "panel.h"

#include <algorithm>
#include <cctype>
#include <cfloat>
#include <cstdio>
#include <iterator>

#include "app.h"
#include "browser.h"
#include "imgui_internal.h"  // the panel's window: collapsed, scrolled, its title bar
#include "input.h"
#include "panel_items.h"
#include "prose.h"
#include "surfaces.h"
#include "widgets.h"

using lab::counted;

namespace {

// A duration read once on the page's clock: on a coarse clock, below one tick "< 0.1 ms"; on a fine
// one, below a millisecond to a microsecond.
std::string onceText(const App& app, double ms) {
  char text[32];
  if (app.fineClock && ms < 1.0) std::snprintf(text, sizeof text, "%.3f ms", ms);
  else if (ms < 0.1)
    return "< 0.1 ms";
  else
    std::snprintf(text, sizeof text, "%.1f ms", ms);
  return text;
}

// Text in a room of `lines` lines, whatever it says: what follows never moves because it changed
// (longer text is cut off; the panel is as wide as ever).
template <typename Draw>
void reservedLines(const char* id, int lines, Draw draw) {
  const float height = float(lines) * ImGui::GetTextLineHeightWithSpacing();
  ImGui::BeginChild(id, ImVec2(0.0f, height), false, ImGuiWindowFlags_NoScrollbar | ImGuiWindowFlags_NoScrollWithMouse);
  ImGui::PushTextWrapPos(0.0f);
  draw();
  ImGui::PopTextWrapPos();
  ImGui::EndChild();
}

// What the last operations cost: a lecturer shows that a flip costs its few vertices, not the mesh.
void performanceLine(const App& app) {
  const lab::Timings& t = app.doc().timings();
  const std::string edit = t.editMs < 0.0
                               ? ""
                               : "the last edit recomputed " + counted(t.editVertices, "vertex", "vertices") + ": " +
                                     onceText(app, t.editMs) + "; ";
  const std::string move =
      t.moveMs < 0.0 ? "no vertex moved yet"
                     : "a vertex move " + onceText(app, t.moveMs) + " (normals " + onceText(app, t.localUpdateMs) + ")";
  const std::string threads = t.recomputeThreads > 1 ? " on " + std::to_string(t.recomputeThreads) + " threads" : "";
  ImGui::PushStyleColor(ImGuiCol_Text, ImGui::GetStyleColorVec4(ImGuiCol_TextDisabled));
  ImGui::TextWrapped("six schemes: %.*f ms per recompute%s; %s%s; glyphs %s", t.recomputeMs < 1.0 ? 3 : 1,
                     t.recomputeMs, threads.c_str(), edit.c_str(), move.c_str(),
                     onceText(app, app.gpu.glyphMs).c_str());
  ImGui::PopStyleColor();
}

// The mesh shown (two lines) and what the last operations cost (three), in room kept for them.
void statusLines(const App& app) {
  const auto& m = app.doc().mesh();
  reservedLines("##label", 2, [&] {
    ImGui::TextWrapped("%s (%s, %s)", lab::meshLabel(app.doc().id()).c_str(),
                       counted(m.nVertices(), "vertex", "vertices").c_str(), counted(m.nFaces(), "face").c_str());
  });
  reservedLines("##performance", 3, [&] { performanceLine(app); });
}

void shapeControls(App& app) {
  ShapeControls& s = app.shape;
  std::vector<std::string> names(std::begin(ddg::kShapeIds), std::end(ddg::kShapeIds));
  std::vector<const char*> items;
  for (const auto& n : names) items.push_back(n.c_str());
  if (ImGui::Combo("shape", &s.kind, items.data(), int(items.size())))
    s.tessellation = 0, s.resolution = ddg::defaultResolution(ddg::kShapeIds[std::size_t(s.kind)]);
  const std::string_view kind = ddg::kShapeIds[std::size_t(s.kind)];
  const auto tessellations = ddg::tessellationsOf(kind);
  s.tessellation = std::min(s.tessellation, int(tessellations.size()) - 1);
  // Those that move the vertices say so: switching to them shows another mesh, not another cut.
  auto label = [&](ddg::Tessellation t) {
    return std::string(ddg::tessellationId(t)) + (ddg::keepsVertices(kind, t, s.resolution) ? "" : " (other vertices)");
  };
  if (ImGui::BeginCombo("tessellation", label(tessellations[std::size_t(s.tessellation)]).c_str())) {
    for (std::size_t t = 0; t < tessellations.size(); ++t)
      if (ImGui::Selectable(label(tessellations[t]).c_str(), int(t) == s.tessellation)) s.tessellation = int(t);
    ImGui::EndCombo();
  }
  ImGui::SliderInt(kind == "icosphere" ? "subdivisions" : "resolution", &s.resolution, 1, kind == "icosphere" ? 7 : 256,
                   "%d", ImGuiSliderFlags_Logarithmic);
  ImGui::InputInt("seed", &s.seed);
  ImGui::Checkbox("quads (regular, jitter)", &s.quads);
  if (ImGui::Button("Generate")) app.apply(app.editor.openProcedural(s.base()));
  ImGui::TextDisabled("%s", prose::kSameShape);
}

void meshSection(App& app) {
  if (!ImGui::CollapsingHeader("Mesh", ImGuiTreeNodeFlags_DefaultOpen)) return;
  ImGui::TextUnformatted(lab::shownMesh(app.doc().id()).c_str());  // one line, whatever is shown
  shapeControls(app);
  if (!app.shipped.empty()) {
    std::vector<const char*> names;
    for (const auto& n : app.shipped) names.push_back(n.c_str());
    // Narrow enough that its label and the Load button fit on the line at any UI scale.
    const ImGuiStyle& style = ImGui::GetStyle();
    const float load = ImGui::CalcTextSize("Load").x + 2 * style.FramePadding.x;
    ImGui::SetNextItemWidth(ImGui::GetContentRegionAvail().x - ImGui::CalcTextSize("teaching set").x -
                            style.ItemInnerSpacing.x - style.ItemSpacing.x - load);
    ImGui::Combo("teaching set", &app.shippedChoice, names.data(), int(names.size()));
    ImGui::SameLine();
    if (ImGui::Button("Load")) browser::loadShipped(app.shipped[std::size_t(app.shippedChoice)], "");
  }
  if (ImGui::Button("Open OBJ...")) browser::openFilePicker();
  ImGui::SameLine();
  ImGui::TextDisabled("or drop an .obj file onto the page");
}

// An instructor's own sequence: links pasted a line each, each followed by its sentence.
void ownDemonstration(App& app) {
  ImGui::InputTextMultiline("##own", app.ownDemoText.data(), app.ownDemoText.size(),
                            ImVec2(-1.0f, 4.0f * ImGui::GetTextLineHeightWithSpacing()));
  if (!ImGui::SmallButton("step through these links")) return;
  std::string why;
  app.ownDemo = lab::demonstrationFromText(app.ownDemoText.data(), &why);
  if (app.ownDemo) app.showDemoStep(*app.ownDemo, 0);
  else
    app.messages().error = "your sequence: " + why;
}

void demoStepButtons(App& app);

// Named sequences of prepared views, stepped with the arrow keys, each step a link and a sentence.
void demonstrationsSection(App& app) {
  if (!ImGui::CollapsingHeader("Demonstrations")) return;
  for (const lab::Demonstration& d : lab::demonstrations())
    if (ImGui::Selectable(d.title.c_str(), app.demo == &d)) app.showDemoStep(d, 0);
  ImGui::TextDisabled("or your own: a link a line (#mesh=...), each followed by its sentence");
  ownDemonstration(app);
  if (app.demo) demoStepButtons(app);
}

// The step shown, and the buttons that step (as the arrow keys do).
void demoStepButtons(App& app) {
  const lab::Demonstration& d = *app.demo;
  ImGui::BeginDisabled(app.demoStep == 0);
  if (ImGui::Button("<- previous")) app.showDemoStep(d, app.demoStep - 1);
  ImGui::EndDisabled();
  ImGui::SameLine();
  ImGui::BeginDisabled(app.demoStep + 1 >= d.steps.size());
  if (ImGui::Button("next ->")) app.showDemoStep(d, app.demoStep + 1);
  ImGui::EndDisabled();
  ImGui::SameLine();
  ImGui::Text("step %zu of %zu (the arrow keys step too)", app.demoStep + 1, d.steps.size());
  if (ImGui::SmallButton("end the demonstration")) app.demo = nullptr;
}

// The schemes to choose, with their colours; `full`: with the glyph legend's swatches and how many
// normals are undefined, else (presentation mode's narrow panel) short names alone.
void schemeList(App& app, float k, bool full = true) {
  for (std::size_t s = 0; s < ddg::kSchemeCount; ++s) {
    if (full) {  // the swatch is the glyph legend: each scheme's glyphs are drawn in its colour
      ImGui::ColorButton(("##swatch" + std::to_string(s)).c_str(), schemeColor(s), ImGuiColorEditFlags_NoTooltip,
                         ImVec2(ImGui::GetFrameHeight(), ImGui::GetFrameHeight()));
      ImGui::SameLine();
    }
    ImGui::PushStyleColor(ImGuiCol_CheckMark, schemeColor(s));
    const std::string label =
        std::to_string(s + 1) + (full ? "  " + schemeName(s) : std::string(" ") + schemeShortName(s));
    if (ImGui::RadioButton(label.c_str(), app.view.scheme == ddg::kSchemes[s])) app.selectScheme(ddg::kSchemes[s]);
    ImGui::PopStyleColor();
    if (!full) continue;
    ImGui::SameLine(270 * k);
    const std::size_t undefined = app.doc().normals()[s].countUndefined();
    if (undefined) ImGui::TextColored(ImVec4(1, 0.3f, 1, 1), "%zu undefined", undefined);
    else
      ImGui::TextDisabled("all defined");
  }
}

// The shown scheme's normals as the CLI's files: the mesh with them as vn lines, or a CSV.
void exportButtons(App& app) {
  auto save = [&](bool csv) {
    app.messages().unlessOutOfMemory("to export", [&] {
      browser::download(app.pictureName(csv ? "csv" : "obj"), app.exportText(app.view.scheme, csv),
                        csv ? "text/csv" : "model/obj");
    });
  };
  if (ImGui::SmallButton("save OBJ with these normals")) save(false);
  ImGui::SameLine();
  if (ImGui::SmallButton("save CSV")) save(true);
}

// A combo of the six schemes (and of the exact normal, `exactToo`): true where one was chosen.
bool schemeCombo(const char* label, lab::HeatTarget& target, bool exactToo) {
  std::vector<std::string> names;
  for (std::size_t s = 0; s < ddg::kSchemeCount; ++s) names.push_back(schemeName(s));
  if (exactToo) names.push_back("exact normal");
  std::vector<const char*> items;
  for (const auto& n : names) items.push_back(n.c_str());
  int index = target.scheme ? int(*target.scheme) : int(ddg::kSchemeCount);
  if (!ImGui::Combo(label, &index, items.data(), int(items.size()))) return false;
  target =
      index == int(ddg::kSchemeCount) ? lab::HeatTarget::exact() : lab::HeatTarget{ddg::kSchemes[std::size_t(index)]};
  return true;
}

// Side by side: the scheme shown on the left, another on the right, one camera.
void splitControls(App& app) {
  bool split = app.view.split.has_value();
  if (ImGui::Checkbox("side by side with", &split)) {
    const ddg::Scheme other =
        app.view.scheme == ddg::Scheme::AngleWeighted ? ddg::Scheme::EquallyWeighted : ddg::Scheme::AngleWeighted;
    app.setSplit(split ? std::optional(other) : std::nullopt);
  }
  if (!app.view.split) return;
  ImGui::SameLine();
  lab::HeatTarget right{*app.view.split};
  const bool chosen = schemeCombo("right half", right, false);
  noteItem("right half");  // the browser test opens it
  if (chosen) app.setSplit(*right.scheme);
}

void normalsSection(App& app, float k) {
  if (!ImGui::CollapsingHeader("Normals", ImGuiTreeNodeFlags_DefaultOpen)) return;
  schemeList(app, k);
  splitControls(app);
  ImGui::PushStyleColor(ImGuiCol_Text, ImGui::GetStyleColorVec4(ImGuiCol_TextDisabled));
  const std::size_t shown = std::size_t(app.view.scheme);
  ImGui::TextWrapped("%s: %s", schemeName(shown).c_str(), prose::kSchemeNotes[shown]);
  ImGui::TextWrapped("Exact or close on %s; thrown by %s.", prose::kGoodAt[shown], prose::kBrokenBy[shown]);
  ImGui::PopStyleColor();
  if (shown < 5 && ImGui::SmallButton("open a mesh where it does worst of the five"))
    app.applyLink(std::string("#mesh=") + lab::kWhereWorst[shown] +
                  "&scheme=" + std::string(ddg::schemeId(ddg::kSchemes[shown])));
  exportButtons(app);
  ImGui::Checkbox("wireframe (W)", &app.view.wireframe);
  ImGui::SameLine();
  ImGui::Checkbox("flat (F)", &app.view.flat);
  if (app.view.wireframe && !app.wireframeShown()) {  // on the same line: it pushes nothing down
    ImGui::SameLine();
    ImGui::TextDisabled("edges too close: zoom in");
  }
  if (ImGui::Checkbox("glyphs (G)", &app.view.glyphs)) app.gpu.glyphsDirty = true;
  ImGui::SameLine();
  if (ImGui::Checkbox("all schemes", &app.view.allGlyphs)) app.gpu.glyphsDirty = true;
  ImGui::SliderFloat("glyph length", &app.view.glyphLength, lab::kGlyphLength.lo, lab::kGlyphLength.hi, "%.1f edges",
                     ImGuiSliderFlags_Logarithmic);
  if (ImGui::SliderInt("every n-th vertex", &app.view.glyphStride, 1, 64)) app.gpu.glyphsDirty = true;
  ImGui::TextDisabled("magenta: undefined normal");
}

// "Do some definitions work better than others? When? Why?" for the shape shown: the schemes ranked
// by their angle to its exact normal, and why the best and the worst are so.
void rankingSection(App& app) {
  const auto& ranked = app.rankingNow();
  if (ranked.empty() || !ImGui::CollapsingHeader("Which scheme works best here?")) return;
  ImGui::TextDisabled("%s", prose::kRanking);
  ImGui::PushTextWrapPos(-1.0f);  // the cells' text on one line each
  if (ImGui::BeginTable("ranking", 4, ImGuiTableFlags_SizingFixedFit)) {
    for (const char* head : {"", "scheme", "RMS", "max"}) ImGui::TableSetupColumn(head);
    ImGui::TableHeadersRow();
    for (std::size_t r = 0; r < ranked.size(); ++r) {
      const std::size_t s = std::size_t(ranked[r].scheme);
      ImGui::TableNextRow();
      ImGui::TableNextColumn(), ImGui::Text("%zu", r + 1);
      ImGui::TableNextColumn(), ImGui::TextColored(schemeColor(s), "%s", schemeName(s).c_str());
      if (ranked[r].compared == 0) {
        ImGui::TableNextColumn(), ImGui::TextDisabled("no vertex to compare");
        continue;
      }
      if (ranked[r].max < 1e-9) {  // as the study says it: exact, below 1e-9 degrees
        ImGui::TableNextColumn(), ImGui::TextUnformatted("exact");
        ImGui::TableNextColumn();
        continue;
      }
      ImGui::TableNextColumn(), ImGui::Text("%.3g°", ranked[r].rms);
      ImGui::TableNextColumn(), ImGui::Text("%.3g°", ranked[r].max);
    }
    ImGui::EndTable();
  }
  ImGui::PopTextWrapPos();
  const std::size_t best = std::size_t(ranked.front().scheme);
  std::size_t worst = best;
  for (const auto& e : ranked)
    if (e.compared) worst = std::size_t(e.scheme);
  ImGui::TextWrapped("Best here: %s, exact or close on %s. Worst: %s, thrown by %s.", schemeName(best).c_str(),
                     prose::kGoodAt[best], schemeName(worst).c_str(), prose::kBrokenBy[worst]);
}

// A heatmap target's combo: the schemes, and the exact normal where the mesh has one.
void heatmapSection(App& app) {
  if (!ImGui::CollapsingHeader("Heatmap: angle between normals", ImGuiTreeNodeFlags_DefaultOpen)) return;
  lab::Heatmap& heat = app.view.heat;
  if (ImGui::Checkbox("show heatmap (H)", &app.view.heatmap)) app.gpu.attributesDirty = true;
  if (schemeCombo("scheme A", heat.a, false)) app.gpu.attributesDirty = heat.fitRange = true;
  if (schemeCombo("scheme B", heat.b, app.doc().exact().has_value())) app.gpu.attributesDirty = heat.fitRange = true;
  if (ImGui::SliderFloat("range max", &heat.max, 0.001f, 180.0f, "%.3f°", ImGuiSliderFlags_Logarithmic))
    app.gpu.attributesDirty = true;
  if (ImGui::SmallButton("fit to 95th percentile"))
    heat.max = float(std::max(heat.stats.p95, 1e-3)), app.gpu.attributesDirty = true;
  colorBar(heat);
  ImGui::Text("mean %.4f°  rms %.4f°", heat.stats.mean, heat.stats.rms);
  ImGui::Text("p95 %.4f°  max %.4f°", heat.stats.p95, heat.stats.max);
  ImGui::Text("compared %zu vertices, %zu undefined", heat.stats.count, heat.stats.undefined);
  ImGui::PlotHistogram("##histogram", heat.histogram.data(), int(heat.histogram.size()), 0, "vertices per bin", 0.0f,
                       FLT_MAX, ImVec2(0, 60));
  char end[32];  // its axis: the angle, 0 to the range's top
  std::snprintf(end, sizeof end, "%.3g°", heat.max);
  endLabels(ImGui::GetItemRectSize().x, "0°", "angle", end);
}

void signedAreasReadout(App& app) {
  const double lo = -3.0, hi = 5.0;
  ImGui::DragScalarN("q", ImGuiDataType_Double, &app.drag.q.x, 2, 0.01f, &lo, &hi, "%.3f");
  ImGui::TextDisabled("or grab q (where the triangles meet) on the canvas");
  const lab::SignedAreas areas = lab::signedAreas(app.doc().mesh(), app.drag.q);
  ImGui::Text("sum of signed areas %.12f", areas.sum);
  ImGui::Text("polygon area        %.12f", areas.area);
}

// Exercise 2.5: the level shown, and each level's worst errors (the shown one marked).
void laplacianReadout(App& app, const lab::Scene& scene) {
  const int level = std::get<lab::SceneBase>(app.doc().id().base).level;
  ImGui::BeginDisabled(level == 0);
  if (ImGui::Button("coarser")) app.apply(app.editor.openScene(scene, level - 1));
  ImGui::EndDisabled();
  ImGui::SameLine();
  ImGui::BeginDisabled(level == scene.maxLevel);
  if (ImGui::Button("refine")) app.apply(app.editor.openScene(scene, level + 1));
  ImGui::EndDisabled();
  ImGui::SameLine();
  ImGui::Text("level %d", level);
  if (!ImGui::BeginTable("laplacian", 4, ImGuiTableFlags_SizingFixedFit | ImGuiTableFlags_RowBg)) return;
  for (const char* head : {"level", "vertices", "circumcentric", "barycentric"}) ImGui::TableSetupColumn(head);
  ImGui::TableHeadersRow();
  const auto& table = lab::laplacianTable();
  for (std::size_t i = 0; i < table.size(); ++i) {
    ImGui::TableNextRow();
    ImGui::TableNextColumn();
    ImGui::Text(int(i) == level ? "> %zu" : "  %zu", i);
    ImGui::TableNextColumn();
    ImGui::Text("%u", unsigned(table[i].vertices));
    ImGui::TableNextColumn();
    ImGui::Text("%.2e", table[i].circumcentric);
    ImGui::TableNextColumn();
    ImGui::Text("%.2f%%", 100.0 * table[i].barycentric);
  }
  ImGui::EndTable();
  ImGui::TextDisabled("the worst relative error |Δp / A − 2HN| / |2HN| over the vertices");
}

// Exercise 2.6: q, the tetrahedra's volumes summed against the enclosed volume, q on a vertex.
void tetrahedraReadout(App& app) {
  const double lo = -3.0, hi = 3.0;
  ImGui::DragScalarN("q", ImGuiDataType_Double, &app.drag.q.x, 3, 0.01f, &lo, &hi, "%.3f");
  const ddg::SurfaceMesh& mesh = app.doc().mesh();
  const lab::Tetrahedra t = lab::tetrahedraFrom(mesh, app.drag.q);
  ImGui::Text("sum of signed volumes %.12f", t.sum);
  ImGui::Text("enclosed volume       %.12f", t.enclosed);
  ImGui::Text("tetrahedra: %zu positive, %zu negative, %zu flat", t.positive, t.negative, t.flat);
  if (ImGui::SliderInt("q on vertex", &app.qVertexPick, 1, int(mesh.nVertices())))
    app.drag.q = mesh.position(ddg::Index(std::clamp(app.qVertexPick, 1, int(mesh.nVertices())) - 1));
  const auto p = lab::vertexAtPoint(mesh, app.drag.q);
  if (p) app.qVertexPick = int(*p) + 1;
  if (p) {
    const ddg::Vec3 g = ddg::volumeGradient(mesh, *p);
    ImGui::Text("q is on vertex %u: ⅓ Σ A_i N_i = (% .5f, % .5f, % .5f)", unsigned(*p + 1), g.x, g.y, g.z);
  } else {
    ImGui::TextDisabled("drag q onto a vertex (or pick one) for the volume gradient there");
  }
}

void exercisesSection(App& app) {
  if (!ImGui::CollapsingHeader("Exercises", ImGuiTreeNodeFlags_DefaultOpen)) return;
  for (const lab::Scene& scene : lab::kScenes)
    if (ImGui::Selectable(scene.title, app.editor.scene() == &scene)) {
      app.apply(app.editor.openScene(scene));
      app.tool = scene.dragTool ? Tool::Drag : Tool::Orbit;
    }
  const lab::Scene* scene = app.editor.scene();
  if (!scene) return;
  ImGui::Separator();
  ImGui::TextWrapped("%s", scene->text);
  if (scene->kind == lab::SceneKind::SignedAreas) signedAreasReadout(app);
  if (scene->kind == lab::SceneKind::CotanLaplacian) laplacianReadout(app, *scene);
  if (scene->kind == lab::SceneKind::Tetrahedra) tetrahedraReadout(app);
  const ddg::Vec3& a = app.doc().totals().vectorArea;
  ImGui::Text("vector area (% .6f, % .6f, % .6f)", a.x, a.y, a.z);
}

void dragReadout(const App& app) {
  const lab::DragGradients& g = app.drag.gradients;
  ImGui::Text("vertex %d (numbered from 1, as the OBJ file and the link number it)", app.drag.vertex + 1);
  ImGui::Text("area gradient, %s: (% .6g, % .6g, % .6g)", app.doc().mesh().isTriangleMesh() ? "cotan" : "Σ ½ u⊥",
              g.area.x, g.area.y, g.area.z);
  ImGui::Text("by finite differences:    (% .6g, % .6g, % .6g)", g.areaFD.x, g.areaFD.y, g.areaFD.z);
  ImGui::Text("  angle between %.3g°, length ratio %.9f", ddg::angleBetween(g.area, g.areaFD) * 180.0 / M_PI,
              glm::length(g.areaFD) / std::max(glm::length(g.area), 1e-300));
  ImGui::Text("volume gradient ⅓ Σ A N: (% .6g, % .6g, % .6g)", g.volume.x, g.volume.y, g.volume.z);
  ImGui::Text("  vs finite differences: %.3g°", ddg::angleBetween(g.volume, g.volumeFD) * 180.0 / M_PI);
  ImGui::TextDisabled("%s", prose::kVolumeIdentity[std::size_t(g.identity)]);
}

// Undo and redo of every edit (moves, flips, regions), and undo of them all.
void historyButtons(App& app) {
  ImGui::BeginDisabled(app.editor.undoSteps() == 0);
  if (ImGui::Button("undo (Ctrl+Z)")) undo(app);
  ImGui::SameLine();
  if (ImGui::Button("undo all"))
    while (undo(app)) {}
  ImGui::EndDisabled();
  ImGui::SameLine();
  ImGui::BeginDisabled(app.editor.redoSteps() == 0);
  if (ImGui::Button("redo (Ctrl+Shift+Z)")) redo(app);
  ImGui::EndDisabled();
}

void dragSection(App& app) {
  if (!ImGui::CollapsingHeader("Drag a vertex: the area gradient", ImGuiTreeNodeFlags_DefaultOpen)) return;
  bool dragTool = app.tool == Tool::Drag;
  if (ImGui::Checkbox("drag tool (D)", &dragTool)) app.tool = dragTool ? Tool::Drag : Tool::Orbit;
  historyButtons(app);
  ImGui::Checkbox("along its normal (N, or hold Shift)", &app.drag.alongNormal);
  ImGui::TextWrapped("%s", prose::kDragTool);
  ImGui::Text("area %.9g   volume %.9g", app.doc().totals().area, app.doc().totals().volume);
  reservedLines("##dragReadout", 8, [&] {
    if (app.drag.vertex >= 0) dragReadout(app);
    else
      ImGui::TextDisabled("grab a vertex with the drag tool (D): its gradients are read here");
  });
}

void tessellationSection(App& app) {
  if (!ImGui::CollapsingHeader("Tessellation lab")) return;
  ImGui::TextWrapped("%s", prose::kTessellationLab);
  bool edgeTool = app.tool == Tool::Edge, regionTool = app.tool == Tool::Region;
  if (ImGui::Checkbox("edge tool (E): click an edge to flip it", &edgeTool))
    app.tool = edgeTool ? Tool::Edge : Tool::Orbit;
  int mode = app.flipMode == lab::FlipMode::KeepSurface ? 0 : 1;
  ImGui::RadioButton("keep the surface", &mode, 0);
  ImGui::SameLine();
  ImGui::RadioButton("any edge (the surface changes)", &mode, 1);
  app.flipMode = mode == 0 ? lab::FlipMode::KeepSurface : lab::FlipMode::AnyEdge;
  std::size_t flipped = 0;
  if (ImGui::Button("flip 10 random edges"))
    app.apply(app.editor.flipRandomEdges(std::uint64_t(app.flipSeed++), 10, flipped, app.flipMode));
  ImGui::SameLine();
  if (ImGui::Button("flip 10%"))
    app.apply(app.editor.flipRandomEdges(std::uint64_t(app.flipSeed++),
                                         std::max<std::size_t>(app.doc().mesh().nEdges() / 10, 1), flipped,
                                         app.flipMode));
  if (ImGui::Checkbox("region tool (T): click a face to retriangulate around it", &regionTool))
    app.tool = regionTool ? Tool::Region : Tool::Orbit;
  ImGui::SliderInt("rings around the face", &app.regionRings, 0, 8);
  ImGui::RadioButton("Delaunay", &app.regionMode, 0);
  ImGui::SameLine();
  ImGui::RadioButton("random flips", &app.regionMode, 1);
  ImGui::TextDisabled("%s", prose::kRegionNote);
  historyButtons(app);
}

void convergenceSection(App& app, float k) {
  if (app.studyJustRun) ImGui::SetNextItemOpen(true);
  if (!ImGui::CollapsingHeader("Convergence under refinement")) return;
  ImGui::TextWrapped("%s", prose::kConvergence);
  if (ImGui::Button("run the study")) app.runStudy();
  if (app.study) studyTable(*app.study, k);
  if (app.studyJustRun) ImGui::SetScrollHereY(1.0f), app.studyJustRun = false;
}

void viewSection(App& app) {
  if (!ImGui::CollapsingHeader("View")) return;
  // Applied on release: laid out anew mid-drag, the slider would move under the pointer.
  float scale = app.uiScalePending.value_or(app.view.uiScale);
  if (ImGui::SliderFloat("UI scale (projector)", &scale, lab::kUiScale.lo, lab::kUiScale.hi, "%.2f"))
    app.uiScalePending = scale;
  if (!ImGui::IsItemActive() && app.uiScalePending) app.view.uiScale = *app.uiScalePending, app.uiScalePending.reset();
  if (ImGui::Button("keys and mouse (? or F1)")) app.help = !app.help, app.hintSeen();
  ImGui::SameLine();
  if (ImGui::Button("Copy link to this view")) browser::copyLinkToClipboard();
  if (ImGui::Button("save a picture (P)")) app.keepPicture(true);
  ImGui::SameLine();
  ImGui::TextDisabled("the view, without the panel");
  ImGui::Checkbox("presentation mode (text twice as large)", &app.view.presentation);
  ImGui::Checkbox("light theme", &app.view.lightTheme);
  if (ImGui::Button("reset everything")) app.resetAll();
  ImGui::SameLine();
  ImGui::TextDisabled("the page as first opened");
}

}  // namespace

ImGuiWindow* panelWindow() { return ImGui::FindWindowByName("###panel"); }

namespace {

// Laid out at the UI scale (projector setting × device pixel ratio), as the font is. On a screen
// under 780 CSS pixels wide the panel starts collapsed: the mesh first. Collapsed, its title says
// how to open it. Returns whether it is open.
bool beginPanel(App& app, float k) {
  const ImGuiCond relayout = k != app.panelLaidOutFor ? ImGuiCond_Always : ImGuiCond_FirstUseEver;
  app.panelLaidOutFor = k;
  ImGui::SetNextWindowPos(ImVec2(10 * k, 10 * k), relayout);
  // In presentation mode a quarter of the canvas's width, whatever the text's size.
  if (app.view.presentation) ImGui::SetNextWindowSize(ImVec2(0.25f * float(app.width) - 10 * k, 0), ImGuiCond_Always);
  else
    ImGui::SetNextWindowSize(ImVec2(380 * k, 0), relayout);
  // Never past the canvas's bottom, where its last items could not be scrolled into view (a height
  // fitted to the content is held to the screen less ImGui's small margin, not to this one's).
  ImGui::SetNextWindowSizeConstraints(ImVec2(0, 0), ImVec2(FLT_MAX, std::max(float(app.height) - 20 * k, 60 * k)));
  const bool startCollapsed = app.firstPanelFrame && 390 * app.pixelRatio > 0.5f * float(app.width);
  if (app.firstPanelFrame) ImGui::SetNextWindowCollapsed(startCollapsed), app.firstPanelFrame = false;
  const ImGuiWindow* last = panelWindow();
  return ImGui::Begin((last ? last->Collapsed : startCollapsed) ? "Normals Lab: tap or click here to open###panel"
                                                                : "Normals Lab###panel");
}

// For a finger, which has no wheel and finds the title's arrow a small target: dragging the panel's
// background scrolls it (the title bar still moves it), and a tap anywhere on the title toggles it.
void touchPanel(bool open) {
  ImGuiWindow* window = ImGui::GetCurrentWindow();
  const ImGuiIO& io = ImGui::GetIO();
  if (open && ImGui::GetActiveID() == window->MoveId && !GImGui->MovingWindow && ImGui::IsMouseDragging(0, 0.0f))
    ImGui::SetScrollY(ImGui::GetScrollY() - io.MouseDelta.y);
  const ImRect title = window->TitleBarRect();
  const float pastArrow =
      title.Min.x + 2.0f * ImGui::GetStyle().FramePadding.x + ImGui::GetFontSize();  // the arrow toggles by itself
  if (ImGui::IsMouseReleased(0) && GImGui->HoveredWindow == window && title.Contains(io.MouseClickedPos[0]) &&
      title.Contains(io.MousePos) && io.MouseClickedPos[0].x > pastArrow &&
      io.MouseDragMaxDistanceSqr[0] < io.MouseDragThreshold * io.MouseDragThreshold)
    ImGui::SetWindowCollapsed(open);
}

}  // namespace

void endPanel(App& app, bool open) {
  app.panelRight =
      open ? ImGui::GetWindowPos().x + ImGui::GetWindowSize().x : 0.0f;  // collapsed, the view takes the width
  app.collapsedPanelBottom = open ? 0.0f : ImGui::GetWindowPos().y + ImGui::GetWindowSize().y;
  ImGui::PopItemWidth();
  ImGui::PopTextWrapPos();
  ImGui::End();
}

// Presentation mode's panel, a quarter of the width: the schemes, the mesh, the heatmap and the
// demonstration's step alone.
void presentationSections(App& app, float k) {
  ImGui::TextWrapped("%s", lab::meshLabel(app.doc().id()).c_str());
  schemeList(app, k, false);
  if (ImGui::Checkbox("heatmap (H)", &app.view.heatmap)) app.gpu.attributesDirty = true;
  lab::Heatmap& heat = app.view.heat;
  if (app.view.heatmap && schemeCombo("A", heat.a, false)) app.gpu.attributesDirty = heat.fitRange = true;
  if (app.view.heatmap && schemeCombo("B", heat.b, app.doc().exact().has_value()))
    app.gpu.attributesDirty = heat.fitRange = true;
  if (app.demo) demoStepButtons(app);
  ImGui::Checkbox("presentation mode", &app.view.presentation);
}

void drawPanel(App& app) {
  const float k = app.uiPixels();
  const bool open = beginPanel(app, k);
  touchPanel(open);
  // Text wraps at the panel's edge, and widgets leave room for their labels (the longest is the
  // region tool's): nothing is cut off at any UI scale.
  ImGui::PushTextWrapPos(0.0f);
  ImGui::PushItemWidth(app.view.presentation ? -ImGui::CalcTextSize("B ").x
                                             : -ImGui::CalcTextSize("rings around the face ").x);
  if (app.view.presentation) {
    presentationSections(app, k);
    return endPanel(app, open);
  }
  statusLines(app);
  meshSection(app);
  demonstrationsSection(app);
  normalsSection(app, k);
  rankingSection(app);
  heatmapSection(app);
  exercisesSection(app);
  dragSection(app);
  tessellationSection(app);
  convergenceSection(app, k);
  viewSection(app);
  endPanel(app, open);
}
