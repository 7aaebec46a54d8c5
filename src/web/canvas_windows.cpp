#include "canvas_windows.h"

#include <algorithm>
#include <cstdio>
#include <string>

#include "app.h"
#include "browser.h"
#include "imgui.h"
#include "keys.h"
#include "picking.h"
#include "widgets.h"

namespace {

constexpr ImGuiWindowFlags kOverlay = ImGuiWindowFlags_NoDecoration | ImGuiWindowFlags_AlwaysAutoResize |
                                      ImGuiWindowFlags_NoSavedSettings | ImGuiWindowFlags_NoFocusOnAppearing |
                                      ImGuiWindowFlags_NoNav | ImGuiWindowFlags_NoMove;

Viewport viewOf(const App& app) { return viewportOf(app.width, app.height, app.panelRight); }

void errorLines(lab::Messages& m) {
  if (m.error.empty()) return;
  ImGui::PushStyleColor(ImGuiCol_Text, ImVec4(1.0f, 0.45f, 0.35f, 1));
  ImGui::TextWrapped("%s", m.error.c_str());
  ImGui::PopStyleColor();
  if (ImGui::SmallButton("dismiss")) m.error.clear();
}

void awaitedLines(App& app) {
  const auto& awaited = app.editor.awaited;
  if (!awaited) return;
  const std::size_t n = awaited->editCount;
  const std::string edits = n == 0   ? ""
                            : n == 1 ? " and the link's edit is replayed on it"
                                     : " and the link's " + std::to_string(n) + " edits are replayed on it";
  ImGui::TextWrapped(
      "This link is of %s, a file opened from disk: a link names it but cannot carry it. Open it here%s.",
      awaited->file.name.c_str(), edits.c_str());
  if (ImGui::SmallButton("Open it...")) browser::openFilePicker();
  ImGui::SameLine();
  if (ImGui::SmallButton("dismiss##awaited")) app.editor.awaited.reset();
}

}  // namespace

void messagesWindow(App& app) {
  lab::Messages& m = app.messages();
  const std::string& moved = app.editor.moved.text;
  if (!app.hasMessages()) return;
  const float k = app.uiPixels();
  const Viewport vp = viewOf(app);
  ImGui::SetNextWindowPos(ImVec2(vp.x0 + 10 * k, vp.height - 10 * k), ImGuiCond_Always, ImVec2(0, 1));
  ImGui::SetNextWindowSizeConstraints(ImVec2(0, 0), ImVec2(std::min(560 * k, vp.width - 20 * k), vp.height * 0.4f));
  ImGui::SetNextWindowBgAlpha(0.92f);
  if (ImGui::Begin("###messages", nullptr, kOverlay)) {
    ImGui::PushTextWrapPos(std::min(540 * k, vp.width - 40 * k));
    errorLines(m);
    if (!m.warning.empty()) ImGui::TextWrapped("%s", m.warning.c_str());
    awaitedLines(app);
    if (!moved.empty()) {
      ImGui::TextUnformatted(moved.c_str());
      if (ImGui::SmallButton("dismiss##moved")) app.editor.moved.text.clear();
    }
    ImGui::PopTextWrapPos();
  }
  ImGui::End();
}

void helpOverlay(App& app) {
  if (!app.help) return;
  const Viewport vp = viewOf(app);
  ImGui::SetNextWindowPos(ImVec2(vp.x0 + 0.5f * vp.width, 0.5f * vp.height), ImGuiCond_Always, ImVec2(0.5f, 0.5f));
  // As wide as its text wants up to the view's width, as tall as its rows (a 0 axis fits them).
  ImGui::SetNextWindowSize(ImVec2(std::min(720.0f * app.uiPixels(), 0.95f * vp.width), 0.0f), ImGuiCond_Always);
  if (!ImGui::Begin("Keys and mouse (? or F1 closes)###help", &app.help,
                    ImGuiWindowFlags_NoSavedSettings | ImGuiWindowFlags_NoMove | ImGuiWindowFlags_NoCollapse |
                        ImGuiWindowFlags_NoResize)) {
    ImGui::End();
    return;
  }
  if (ImGui::BeginTable("keys", 2, ImGuiTableFlags_RowBg)) {
    ImGui::TableSetupColumn("keys", ImGuiTableColumnFlags_WidthFixed);
    ImGui::TableSetupColumn("what", ImGuiTableColumnFlags_WidthStretch);
    for (const KeyBinding& b : keyBindings()) {
      ImGui::TableNextRow();
      ImGui::TableNextColumn(), ImGui::TextUnformatted(b.keys);
      ImGui::TableNextColumn(), ImGui::TextUnformatted(b.what);
    }
    for (const PointerAction& p : pointerActions()) {
      ImGui::TableNextRow();
      ImGui::TableNextColumn(), ImGui::TextUnformatted(p.how);
      ImGui::TableNextColumn(), ImGui::TextWrapped("%s", p.what);
    }
    ImGui::EndTable();
  }
  ImGui::End();
}

void captionWindow(App& app) {
  const float k = app.uiPixels();
  const Viewport vp = viewOf(app);
  const lab::Heatmap& heat = app.view.heat;
  const std::string what = app.view.heatmap
                               ? "angle between " + heatTargetName(heat.a) + " and " + heatTargetName(heat.b)
                               : schemeName(std::size_t(app.view.scheme)) + " normals";
  const std::string caption = lab::meshLabel(app.doc().id()) + ": " + what;
  // Sized here: a window sizing itself stays hidden on the frame it first shows, the only frame it has.
  const ImVec2 pad = ImGui::GetStyle().WindowPadding, text = ImGui::CalcTextSize(caption.c_str());
  ImGui::SetNextWindowPos(ImVec2(vp.x0 + 10 * k, vp.height - 10 * k), ImGuiCond_Always, ImVec2(0, 1));
  ImGui::SetNextWindowSize(ImVec2(text.x + 2 * pad.x, text.y + 2 * pad.y), ImGuiCond_Always);
  ImGui::SetNextWindowBgAlpha(0.85f);
  if (ImGui::Begin("###caption", nullptr, (kOverlay & ~ImGuiWindowFlags_AlwaysAutoResize) | ImGuiWindowFlags_NoInputs))
    ImGui::TextUnformatted(caption.c_str());
  ImGui::End();
}

void colourBarWindow(App& app) {
  if (!app.view.heatmap) return;
  const float k = app.uiPixels();
  const Viewport vp = viewOf(app);
  ImGui::SetNextWindowPos(ImVec2(vp.x0 + vp.width - 10 * k, 10 * k), ImGuiCond_Always, ImVec2(1, 0));
  ImGui::SetNextWindowSize(ImVec2(std::min(320 * k, vp.width - 20 * k), 0.0f), ImGuiCond_Always);
  ImGui::SetNextWindowBgAlpha(0.9f);
  if (ImGui::Begin("###colourBar", nullptr, kOverlay & ~ImGuiWindowFlags_AlwaysAutoResize)) {
    const lab::Heatmap& heat = app.view.heat;
    ImGui::PushTextWrapPos(0.0f);
    ImGui::TextWrapped("angle between %s and %s", heatTargetName(heat.a).c_str(), heatTargetName(heat.b).c_str());
    ImGui::PopTextWrapPos();
    colorBar(heat);
  }
  ImGui::End();
}

void demoSentence(App& app) {
  if (!app.demo || app.demoStep >= app.demo->steps.size()) return;
  const std::string& sentence = app.demo->steps[app.demoStep].sentence;
  const float k = app.uiPixels();
  const Viewport vp = viewOf(app);
  // Top left, clear of the colour bar (top right, 330 pixels) where the heatmap shows.
  const float width = std::max(std::min(app.view.heatmap ? vp.width - 350 * k : 0.6f * vp.width, 620 * k), 200 * k);
  ImGui::SetNextWindowPos(ImVec2(vp.x0 + 10 * k, 10 * k), ImGuiCond_Always);
  ImGui::SetNextWindowSize(ImVec2(width, 0.0f), ImGuiCond_Always);
  ImGui::SetNextWindowBgAlpha(0.9f);
  if (ImGui::Begin("###demo", nullptr, (kOverlay & ~ImGuiWindowFlags_AlwaysAutoResize) | ImGuiWindowFlags_NoInputs)) {
    ImGui::TextDisabled("%s, %zu of %zu", app.demo->title.c_str(), app.demoStep + 1, app.demo->steps.size());
    ImGui::PushTextWrapPos(0.0f);
    ImGui::TextUnformatted(sentence.c_str());
    ImGui::PopTextWrapPos();
  }
  ImGui::End();
}

void helpHint(App& app) {
  if (!app.hint || app.help || app.demo) return;
  const float k = app.uiPixels();
  const Viewport vp = viewOf(app);
  // Collapsed (a phone), the panel's title bar spans the top: below it.
  const float top = app.collapsedPanelBottom > 0.0f ? app.collapsedPanelBottom + 6 * k : 10 * k;
  ImGui::SetNextWindowPos(ImVec2(vp.x0 + 0.5f * vp.width, top), ImGuiCond_Always, ImVec2(0.5f, 0));
  ImGui::SetNextWindowBgAlpha(0.85f);
  if (ImGui::Begin("###hint", nullptr, kOverlay | ImGuiWindowFlags_NoInputs))
    ImGui::TextUnformatted("Press ? or F1 for the keys and mouse actions");
  ImGui::End();
}

void loadingWindow(App& app) {
  const auto progress = app.loadProgress();
  if (!progress) return;
  static constexpr const char* kStages[] = {"reading the file", "reading its lines", "reading its faces",
                                            "building the mesh", "setting it up: the normals"};
  // Where each stage starts on the bar, roughly by its share of a large file's load.
  static constexpr double kStart[] = {0.0, 0.25, 0.6, 0.75, 0.9, 1.0};
  const int s = std::clamp(progress->stage, 0, 4);
  const double f = std::clamp(progress->fraction, 0.0, 1.0);
  const float k = app.uiPixels();
  const Viewport vp = viewOf(app);
  const ImGuiStyle& style = ImGui::GetStyle();
  // Sized here: a window sizing itself stays hidden on the frame it first shows.
  const float w = std::min(460 * k, vp.width - 20 * k);
  const float h = ImGui::GetTextLineHeightWithSpacing() + ImGui::GetFrameHeight() + 2 * style.WindowPadding.y;
  ImGui::SetNextWindowPos(ImVec2(vp.x0 + 0.5f * vp.width, 0.5f * vp.height), ImGuiCond_Always, ImVec2(0.5f, 0.5f));
  ImGui::SetNextWindowSize(ImVec2(w, h), ImGuiCond_Always);
  ImGui::SetNextWindowBgAlpha(0.92f);
  if (ImGui::Begin("###loading", nullptr,
                   (kOverlay & ~ImGuiWindowFlags_AlwaysAutoResize) | ImGuiWindowFlags_NoInputs)) {
    ImGui::Text("Loading %s", progress->file.c_str());
    char label[96];
    std::snprintf(label, sizeof label, "step %d of 5: %s, %d%%", s + 1, kStages[s], int(100.0 * f));
    ImGui::ProgressBar(float(kStart[s] + f * (kStart[s + 1] - kStart[s])), ImVec2(-1, 0), label);
  }
  ImGui::End();
}
