#include "widgets.h"

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "app.h"
#include "picking.h"

ImVec4 imColor(lab::Rgb c) { return ImVec4(c.r, c.g, c.b, 1.0f); }

std::string schemeName(std::size_t s) { return std::string(ddg::schemeName(ddg::kSchemes[s])); }

const char* schemeShortName(std::size_t s) {
  static const char* const kShort[ddg::kSchemeCount] = {"equal", "area", "angle", "mean curv.", "sphere", "Gauss"};
  return kShort[s];
}

namespace {

// One row of the hover table: the scheme, its normal, and each pair's angle once (to the schemes
// before it), or on a narrow screen the angle to the scheme shown alone.
void hoverRow(const App& app, ddg::Index v, std::size_t a, bool narrow) {
  ImGui::TableNextRow();
  ImGui::TableNextColumn();
  ImGui::TextColored(schemeColor(a), "%zu %s", a + 1, schemeShortName(a));
  ImGui::TableNextColumn();
  const auto na = app.doc().normals()[a].at(v);
  auto rounded = [](double x) {
    return std::abs(x) < 5e-4 ? 0.0 : x;
  };  // not "-0.000" for a component that rounds to zero
  if (na) ImGui::Text("% .3f % .3f % .3f", rounded(na->x), rounded(na->y), rounded(na->z));
  else
    ImGui::TextDisabled("undefined");
  for (std::size_t b = 0; b < ddg::kSchemeCount; ++b) {
    if (narrow ? ddg::kSchemes[b] != app.view.scheme : b + 1 == ddg::kSchemeCount) continue;
    ImGui::TableNextColumn();
    if (!narrow && b >= a) continue;  // the pair's angle is in its other row
    const auto nb = app.doc().normals()[b].at(v);
    if (na && nb && a != b) ImGui::Text("%.3f", ddg::angleBetween(*na, *nb) * 180.0 / M_PI);
    else
      ImGui::TextDisabled("-");
  }
}

}  // namespace

// The view's corner farthest from the pointer and from the vertex dragged (or hovered): the table
// hides neither, nor the ½u⊥ arrows about it; not along the top where something is drawn there (the
// colour bar, a demonstration's sentence, the first visit's hint, a collapsed panel's title bar),
// nor in the messages' corner (bottom left, where there are any).
ImVec2 hoverCorner(const App& app, ImVec2& pivot) {
  const Viewport vp = viewportOf(app.width, app.height, app.panelRight);
  const ImVec2 mouse = ImGui::GetIO().MousePos;
  const Picker picker{app.doc(), app.view.camera, app.viewport(mouse.x)};
  const int v = app.drag.vertex >= 0 ? app.drag.vertex : app.hoverVertex;
  const auto at = picker.project(app.doc().mesh().position(ddg::Index(v)));
  const ImVec2 vertex = at ? ImVec2(at->x, at->y) : mouse;
  const float margin = 10.0f * app.uiPixels();
  ImVec2 best(0, 0);
  float bestDistance = -1.0f;
  const bool messages = app.hasMessages();
  const bool topTaken = app.view.heatmap || app.demo || (app.hint && !app.help) || app.collapsedPanelBottom > 0.0f;
  for (const ImVec2 p : {ImVec2(1, 1), ImVec2(0, 1), ImVec2(1, 0), ImVec2(0, 0)}) {
    if ((p.y == 0 && topTaken) || (p.x == 0 && p.y == 1 && messages)) continue;
    const ImVec2 c(vp.x0 + margin + p.x * (vp.width - 2 * margin), margin + p.y * (vp.height - 2 * margin));
    const float d = std::min(std::hypot(c.x - mouse.x, c.y - mouse.y), std::hypot(c.x - vertex.x, c.y - vertex.y));
    if (d > bestDistance) bestDistance = d, best = c, pivot = p;
  }
  return best;
}

void hoverTooltip(App& app) {
  app.hoverWidth = 0.0f, app.hoverBox = {};
  if (app.hoverVertex < 0 || ImGui::GetIO().WantCaptureMouse) return;
  const ddg::Index v = ddg::Index(app.hoverVertex);
  const auto& m = app.doc().mesh();
  ImVec2 pivot;
  const ImVec2 corner = hoverCorner(app, pivot);
  ImGui::SetNextWindowPos(corner, ImGuiCond_Always, pivot);
  ImGui::SetNextWindowBgAlpha(0.88f);
  ImGui::Begin("###hover", nullptr,
               ImGuiWindowFlags_NoDecoration | ImGuiWindowFlags_AlwaysAutoResize | ImGuiWindowFlags_NoInputs |
                   ImGuiWindowFlags_NoSavedSettings | ImGuiWindowFlags_NoFocusOnAppearing | ImGuiWindowFlags_NoNav);
  ImGui::Text("vertex %u  (%s%s)", v + 1, lab::counted(m.vertexDegree(v), "face").c_str(),
              m.isBoundaryVertex(v) ? ", boundary" : "");
  if (app.view.split) {  // the two halves' normals here
    const auto a = app.doc().normals(app.view.schemeOf(0)).at(v), b = app.doc().normals(app.view.schemeOf(1)).at(v);
    if (a && b) ImGui::Text("between the halves: %.4f°", ddg::angleBetween(*a, *b) * 180.0 / M_PI);
    else
      ImGui::TextDisabled("between the halves: undefined");
  }
  // Every pair's angle where the table fits (about 500 CSS pixels); on a narrower screen (a phone)
  // only the angle to the scheme shown.
  const bool narrow = float(app.width) < 520.0f * app.uiPixels();
  const float k = app.uiPixels();
  ImGui::PushStyleVar(ImGuiStyleVar_CellPadding, ImVec2(3 * k, 1 * k));
  if (ImGui::BeginTable("hover", narrow ? 3 : 1 + int(ddg::kSchemeCount),
                        ImGuiTableFlags_BordersInnerV | ImGuiTableFlags_SizingFixedFit)) {
    ImGui::TableSetupColumn("scheme");
    ImGui::TableSetupColumn("normal");
    if (narrow) ImGui::TableSetupColumn(("° to " + std::to_string(std::size_t(app.view.scheme) + 1)).c_str());
    else  // the last scheme's pairs are in the others' rows
      for (std::size_t s = 0; s + 1 < ddg::kSchemeCount; ++s)
        ImGui::TableSetupColumn(("° " + std::to_string(s + 1)).c_str());
    ImGui::TableHeadersRow();
    for (std::size_t a = 0; a < ddg::kSchemeCount; ++a) hoverRow(app, v, a, narrow);
    ImGui::EndTable();
  }
  ImGui::PopStyleVar();
  app.hoverWidth = ImGui::GetWindowWidth();
  const ImVec2 p = ImGui::GetWindowPos(), s = ImGui::GetWindowSize();
  app.hoverBox = {p.x, p.y, p.x + s.x, p.y + s.y};
  ImGui::End();
}

void endLabels(float w, const char* left, const char* mid, const char* right) {
  const float x0 = ImGui::GetCursorPosX();
  ImGui::TextUnformatted(left);
  ImGui::SameLine(x0 + 0.5f * (w - ImGui::CalcTextSize(mid).x));
  ImGui::TextUnformatted(mid);
  ImGui::SameLine(x0 + w - ImGui::CalcTextSize(right).x);
  ImGui::TextUnformatted(right);
}

std::string heatTargetName(lab::HeatTarget t) {
  return t.scheme ? schemeName(std::size_t(*t.scheme)) : "the exact normal";
}

void colorBar(const lab::Heatmap& heat) {
  const float max = heat.max;
  ImDrawList* dl = ImGui::GetWindowDrawList();
  const ImVec2 p = ImGui::GetCursorScreenPos();
  const float w = ImGui::GetContentRegionAvail().x, h = ImGui::GetFrameHeight();
  const int n = 64;
  for (int i = 0; i < n; ++i)
    dl->AddRectFilled(ImVec2(p.x + w * i / n, p.y), ImVec2(p.x + w * (i + 1) / n + 1, p.y + h),
                      ImGui::ColorConvertFloat4ToU32(imColor(lab::viridis((i + 0.5f) / n))));
  ImGui::Dummy(ImVec2(w, h));
  if (heat.oneValue()) {  // its colours say nothing: say the value
    ImGui::Text("every vertex compared: %.4g°", heat.stats.max);
    return;
  }
  char mid[32], end[32];  // labels at the left end, the middle and the right end of the bar
  std::snprintf(mid, sizeof mid, "%.3g°", max * 0.5);
  std::snprintf(end, sizeof end, "%.3g°", max);
  endLabels(w, "0°", mid, end);
}

namespace {

// A scheme's error at one level as the panel writes it: "n/a" where no vertex was compared, "exact"
// below rounding (ddg::kExactDegrees).
std::string studyError(const ddg::AngleStatistics& e) {
  if (e.count == 0) return "n/a";
  if (!ddg::aboveRounding(e)) return "exact";
  char text[32];
  std::snprintf(text, sizeof text, "%.3g°", e.rms);
  return text;
}

void studyRows(const ddg::Study& study) {
  const auto& coarse = study.levels.front();
  const auto& fine = study.levels.back();
  ImGui::PushTextWrapPos(-1.0f);  // the panel wraps text at its edge; in the table's columns that would wrap every name
  if (ImGui::BeginTable("study", 4, ImGuiTableFlags_Borders | ImGuiTableFlags_SizingFixedFit)) {
    for (const char* column : {"scheme", "coarsest", "finest", "order"}) ImGui::TableSetupColumn(column);
    ImGui::TableHeadersRow();
    for (std::size_t s = 0; s < ddg::kSchemeCount; ++s) {
      ImGui::TableNextRow();
      ImGui::TableNextColumn();
      ImGui::TextColored(schemeColor(s), "%s", schemeName(s).c_str());
      ImGui::TableNextColumn();
      ImGui::TextUnformatted(studyError(coarse.error[s]).c_str());
      ImGui::TableNextColumn();
      ImGui::TextUnformatted(studyError(fine.error[s]).c_str());
      ImGui::TableNextColumn();
      if (std::isfinite(study.order[s])) ImGui::Text("%.2f", study.order[s]);
      else
        ImGui::TextDisabled("-");  // fewer than three levels above rounding
    }
    ImGui::EndTable();
  }
  ImGui::PopTextWrapPos();
}

// Each scheme's marker, so that coinciding lines stay apart: circle, square, triangle, diamond, cross, plus.
void marker(ImDrawList* dl, ImVec2 c, float r, ImU32 colour, std::size_t s) {
  switch (s) {
    case 0:
      dl->AddCircleFilled(c, r, colour);
      break;
    case 1:
      dl->AddRectFilled(ImVec2(c.x - r, c.y - r), ImVec2(c.x + r, c.y + r), colour);
      break;
    case 2:
      dl->AddTriangleFilled(ImVec2(c.x, c.y - r), ImVec2(c.x - r, c.y + r), ImVec2(c.x + r, c.y + r), colour);
      break;
    case 3:
      dl->AddQuadFilled(ImVec2(c.x, c.y - r), ImVec2(c.x + r, c.y), ImVec2(c.x, c.y + r), ImVec2(c.x - r, c.y), colour);
      break;
    case 4:
      dl->AddLine(ImVec2(c.x - r, c.y - r), ImVec2(c.x + r, c.y + r), colour, 2.0f);
      dl->AddLine(ImVec2(c.x - r, c.y + r), ImVec2(c.x + r, c.y - r), colour, 2.0f);
      break;
    default:
      dl->AddLine(ImVec2(c.x - r, c.y), ImVec2(c.x + r, c.y), colour, 2.0f);
      dl->AddLine(ImVec2(c.x, c.y - r), ImVec2(c.x, c.y + r), colour, 2.0f);
  }
}

struct LogBox {
  ImVec2 p;  // top left
  float w, h, margin;
  double hLo, hHi, eLo, eHi;
  ImVec2 at(double edge, double rms) const {
    const double x = std::log(edge / hLo) / std::log(hHi / hLo), y = std::log(rms / eLo) / std::log(eHi / eLo);
    return ImVec2(p.x + margin + float(x) * (w - 2 * margin), p.y + h - margin - float(y) * (h - 2 * margin));
  }
};

// Ticks and their labels on both log axes, and the reference slopes 1 and 2 from the top right.
void plotAxes(ImDrawList* dl, const LogBox& b, float k) {
  const ImU32 grid = ImGui::GetColorU32(ImGuiCol_Border), text = ImGui::GetColorU32(ImGuiCol_TextDisabled);
  char label[32];
  for (double t : lab::logTicks(b.hLo, b.hHi)) {
    const ImVec2 q = b.at(t, b.eLo);
    dl->AddLine(ImVec2(q.x, b.p.y + b.h), ImVec2(q.x, b.p.y + b.h - 5 * k), grid);
    std::snprintf(label, sizeof label, "%g", t);
    dl->AddText(ImVec2(q.x - 0.5f * ImGui::CalcTextSize(label).x, b.p.y + b.h + 2 * k), text, label);
  }
  for (double t : lab::logTicks(b.eLo, b.eHi)) {
    const ImVec2 q = b.at(b.hLo, t);
    dl->AddLine(ImVec2(b.p.x, q.y), ImVec2(b.p.x + 5 * k, q.y), grid);
    std::snprintf(label, sizeof label, "%g°", t);
    dl->AddText(ImVec2(b.p.x + 7 * k, q.y - 0.5f * ImGui::GetFontSize()), text, label);
  }
  for (double slope : {1.0, 2.0}) {  // e = eHi (h / hHi)^slope, down to where it leaves the box
    const double hEnd = std::max(b.hLo, b.hHi * std::pow(b.eLo / b.eHi, 1.0 / slope));
    const ImVec2 from = b.at(b.hHi, b.eHi), to = b.at(hEnd, b.eHi * std::pow(hEnd / b.hHi, slope));
    dl->AddLine(from, to, text, 1.0f * k);
    std::snprintf(label, sizeof label, "slope %g", slope);
    dl->AddText(ImVec2(to.x + 3 * k, to.y - ImGui::GetFontSize()), text, label);
  }
}

// log RMS against log h over the levels above rounding: ticks on both axes, slopes 1 and 2 for
// reference, each scheme's line with its own marker.
void studyPlot(const ddg::Study& study, float k) {
  double hLo = INFINITY, hHi = -INFINITY, eLo = INFINITY, eHi = -INFINITY;
  for (const auto& level : study.levels)
    for (const auto& e : level.error)
      if (ddg::aboveRounding(e))
        hLo = std::min(hLo, level.meanEdge), hHi = std::max(hHi, level.meanEdge), eLo = std::min(eLo, e.rms),
        eHi = std::max(eHi, e.rms);
  if (!(hHi > hLo) || !(eHi > eLo)) return;
  ImDrawList* dl = ImGui::GetWindowDrawList();
  const LogBox b{
      ImGui::GetCursorScreenPos(), ImGui::GetContentRegionAvail().x, 160.0f * k, 6.0f * k, hLo, hHi, eLo, eHi};
  dl->AddRect(b.p, ImVec2(b.p.x + b.w, b.p.y + b.h), ImGui::GetColorU32(ImGuiCol_Border));
  plotAxes(dl, b, k);
  for (std::size_t s = 0; s < ddg::kSchemeCount; ++s) {
    const ImU32 colour = ImGui::ColorConvertFloat4ToU32(schemeColor(s));
    std::vector<ImVec2> line;
    for (const auto& level : study.levels)
      if (ddg::aboveRounding(level.error[s])) line.push_back(b.at(level.meanEdge, level.error[s].rms));
    if (line.size() >= 2) dl->AddPolyline(line.data(), int(line.size()), colour, 0, 1.5f * k);
    for (const ImVec2& q : line)
      marker(dl, q, (5.0f - 0.5f * float(s)) * k, colour, s);  // later ones smaller: on top, both show
  }
  ImGui::Dummy(ImVec2(b.w, b.h + ImGui::GetTextLineHeightWithSpacing()));
  ImGui::TextDisabled("RMS angle to the exact normal against the mean edge h, both logarithmic");
  for (std::size_t s = 0; s < ddg::kSchemeCount; ++s) {  // the legend: each scheme's marker
    const ImVec2 c = ImGui::GetCursorScreenPos();
    marker(dl, ImVec2(c.x + 5 * k, c.y + 0.5f * ImGui::GetTextLineHeight()), 3.5f * k,
           ImGui::ColorConvertFloat4ToU32(schemeColor(s)), s);
    ImGui::Dummy(ImVec2(12 * k, ImGui::GetTextLineHeight()));
    ImGui::SameLine();
    ImGui::TextColored(schemeColor(s), "%s", schemeName(s).c_str());
    if (s % 2 == 0) ImGui::SameLine(ImGui::GetContentRegionAvail().x * 0.5f);
  }
}

}  // namespace

void studyTable(const ddg::Study& study, float k) {
  ImGui::Text("%s, %s: %u to %u vertices", study.shape.c_str(),
              std::string(ddg::tessellationId(study.tessellation)).c_str(), study.levels.front().vertices,
              study.levels.back().vertices);
  studyRows(study);
  studyPlot(study, k);
}

void cotanLabels(App& app) {
  const lab::Scene* scene = app.editor.scene();
  if (!scene || scene->kind != lab::SceneKind::CotanOneRing || app.drag.vertex < 0) return;
  const Picker picker{app.doc(), app.view.camera, app.viewport()};
  ImDrawList* dl = ImGui::GetForegroundDrawList();
  for (const lab::EdgeWeight& w : lab::cotanWeightsAround(app.doc().mesh(), ddg::Index(app.drag.vertex))) {
    const auto at = picker.project(w.midpoint);
    if (!at) continue;
    char text[32];
    std::snprintf(text, sizeof text, "%.3f", w.weight);
    dl->AddText(ImVec2(at->x, at->y), IM_COL32(20, 20, 30, 255), text);
  }
}
