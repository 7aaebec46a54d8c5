// One frame of the app: input, the panel, what the GPU lacks, the drawing, and the link.

#include <GLES3/gl3.h>

#include <cstdio>
#define GLFW_INCLUDE_NONE
#include <GLFW/glfw3.h>

#include "app.h"
#include "browser.h"
#include "canvas_windows.h"
#include "clock.h"
#include "glyphs.h"
#include "imgui.h"
#include "imgui_impl_glfw.h"
#include "imgui_impl_opengl3.h"
#include "imgui_internal.h"  // ErrorCheckEndFrameRecover: a frame cut short by std::bad_alloc
#include "input.h"
#include "panel.h"
#include "panel_items.h"
#include "picking.h"
#include "widgets.h"

namespace {

// DejaVu Sans Mono (Debian's fonts-dejavu-core, embedded at build time) at 13 CSS pixels: a monospace
// face, so the panel's columns stay aligned, with the Greek and mathematical symbols of lab::kGlyphRanges.
constexpr const char* kPanelFontFile = "/fonts/DejaVuSansMono.ttf";  // --embed-file, src/web/CMakeLists.txt
constexpr const char* kPanelFontName = "DejaVu Sans Mono";
bool addPanelFont(float scale) {
  static_assert(sizeof(ImWchar) == sizeof(lab::kGlyphRanges[0]));
  if (std::FILE* f = std::fopen(kPanelFontFile, "rb")) std::fclose(f);
  else
    return false;
  ImFontConfig font;
  font.OversampleH = 2;
  std::snprintf(font.Name, sizeof font.Name, "%s", kPanelFontName);
  const auto* ranges = reinterpret_cast<const ImWchar*>(lab::kGlyphRanges);
  return ImGui::GetIO().Fonts->AddFontFromFileTTF(kPanelFontFile, 13.0f * scale, &font, ranges) != nullptr;
}

// The UI drawn at `scale` canvas pixels per CSS pixel: the font rasterised at that size and the
// style's sizes scaled with it. The atlas is rebuilt only when the scale passes an eighth;
// FontGlobalScale covers the rest. Between ImGui_ImplOpenGL3_NewFrame and ImGui::NewFrame.
void applyUiScale(App& app, float scale) {
  const float steps = std::max(1.0f, std::round(scale * 8.0f)) / 8.0f;
  ImGuiIO& io = ImGui::GetIO();
  if (steps != app.atlasScale || int(app.view.lightTheme) != app.themeApplied) {
    app.atlasScale = steps, app.themeApplied = int(app.view.lightTheme);
    io.Fonts->Clear();
    if (!addPanelFont(steps)) {  // ImGui's own bitmap font, where the site's TTF is missing
      ImFontConfig font;
      font.SizePixels = 13.0f * steps;  // ProggyClean's own size, 13 pixels, times the scale
      io.Fonts->AddFontDefault(&font);
    }
    ImGui_ImplOpenGL3_DestroyFontsTexture();
    ImGui_ImplOpenGL3_CreateFontsTexture();
    ImGuiStyle style;
    if (app.view.lightTheme) {
      ImGui::StyleColorsLight(&style);
      style.Colors[ImGuiCol_TextDisabled] = ImVec4(0.33f, 0.33f, 0.35f, 1.0f);  // 4.5:1 and more on its panel
    } else {
      ImGui::StyleColorsDark(&style);
    }
    style.ScaleAllSizes(steps);
    ImGui::GetStyle() = style;
  }
  io.FontGlobalScale = scale / app.atlasScale;
}

// The dragged vertex's gradients and their arrows, with the scene's own overlay.
void updateOverlay(App& app) {
  const lab::Document& doc = app.doc();
  std::vector<lab::Segment> segments;
  if (app.drag.vertex >= 0) {
    const ddg::Index v = ddg::Index(app.drag.vertex);
    app.drag.gradients = lab::dragGradients(doc.mesh(), v, doc.meanEdge());
    segments = lab::dragArrows(doc.mesh(), v, app.drag.gradients, doc.meanEdge(),
                               doc.normals(ddg::Scheme::AreaWeighted).at(v));
  }
  std::vector<lab::FilledTriangle> fills;
  if (const lab::Scene* scene = app.editor.scene()) {
    const auto more = lab::sceneOverlay(*scene, doc.mesh(), app.drag.q, doc.totals(), doc.meanEdge());
    segments.insert(segments.end(), more.begin(), more.end());
    fills = lab::sceneFills(*scene, doc.mesh(), app.drag.q);
  }
  app.gpu.setOverlay(segments, doc.origin());
  app.gpu.setFills(fills, doc.origin());
}

// FNV-1a over bytes: what a frame would draw, to tell a frame like the last one drawn.
struct Fingerprint {
  std::uint64_t h = 14695981039346656037ull;
  void add(const void* data, std::size_t n) {
    const auto* b = static_cast<const unsigned char*>(data);
    for (std::size_t i = 0; i < n; ++i) h = (h ^ b[i]) * 1099511628211ull;
  }
  template <class T>
  void add(const T& value) {
    add(&value, sizeof value);
  }
};

// The panel's draw lists: their vertices, indices and commands (textures, clip rectangles, counts).
void addDrawData(Fingerprint& f, const ImDrawData& d) {
  for (int i = 0; i < d.CmdListsCount; ++i) {
    const ImDrawList& list = *d.CmdLists[i];
    f.add(list.VtxBuffer.Data, std::size_t(list.VtxBuffer.Size) * sizeof(ImDrawVert));
    f.add(list.IdxBuffer.Data, std::size_t(list.IdxBuffer.Size) * sizeof(ImDrawIdx));
    for (const ImDrawCmd& c : list.CmdBuffer) {
      f.add(c.ClipRect), f.add(c.TextureId), f.add(c.VtxOffset), f.add(c.IdxOffset), f.add(c.ElemCount);
      f.add(c.UserCallback != nullptr);
    }
  }
}

// The frame's windows: the panel and what sits over the canvas; for a picture kept (a screenshot),
// only the caption and the colour bar, over a view as wide as the canvas.
void drawWindows(App& app, bool keeping) {
  if (keeping) {
    app.panelRight = 0.0f;
    captionWindow(app);
  } else {
    drawPanel(app);
    messagesWindow(app);
    helpOverlay(app);
    helpHint(app);
    hoverTooltip(app);
    loadingWindow(app);
  }
  demoSentence(app);
  colourBarWindow(app);
}

void draw(App& app, bool keeping) {
  ImGui::Render();
  DrawSettings s;
  s.flat = app.view.flat, s.heatmap = app.view.heatmap, s.glyphs = app.view.glyphs;
  s.wireframe = app.wireframeShown();
  s.glyphLength = float(app.view.glyphLength * app.doc().meanEdge());
  s.heatRange = glm::vec2(0.0f, app.view.heat.max);
  const Viewport vp = app.viewport();  // split: each half, the left one's size
  const glm::mat4 view = app.view.camera.view(), projection = app.view.camera.projection(vp.aspect());
  Fingerprint f;
  f.add(app.view.split.has_value()), f.add(app.view.schemeOf(1));
  f.add(app.renderer.generation()), f.add(view), f.add(projection), f.add(vp), f.add(app.width), f.add(app.height);
  f.add(s.flat), f.add(s.wireframe), f.add(s.heatmap), f.add(s.glyphs), f.add(s.heatRange), f.add(s.glyphLength);
  addDrawData(f, *ImGui::GetDrawData());
  if (f.h == app.lastDrawn && !keeping) return;          // as on the canvas already
  app.lastDrawn = keeping ? 0 : f.h, ++app.framesDrawn;  // after a picture kept, the next frame draws
  glViewport(0, 0, app.width, app.height);
  glClearColor(0.96f, 0.96f, 0.97f, 1.0f);
  glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
  for (int side = 0; side < (app.view.split ? 2 : 1); ++side) {  // one camera; each half its scheme
    const Viewport half = side == 0 ? vp : app.viewport(double(app.width));
    glViewport(GLint(half.x0), 0, GLsizei(half.width), GLsizei(half.height));
    app.renderer.draw(view, projection, s, side);
  }
  glViewport(0, 0, app.width, app.height);
  ImGui_ImplOpenGL3_RenderDrawData(ImGui::GetDrawData());
  if (keeping) browser::keepPicture(app.pictureName(), std::exchange(app.keepDownload, false));  // before it is shown
}

}  // namespace

void App::runFrame() {
  const double started = lab::nowMs();
  double loadMs = 0.0;
  glfwPollEvents();
  const browser::CanvasSize canvas = browser::fitCanvas({width, height, pixelRatio});
  width = canvas.width, height = canvas.height, pixelRatio = canvas.pixelRatio;
  ImGui_ImplOpenGL3_NewFrame();
  ImGui_ImplGlfw_NewFrame();
  ImGui::GetIO().DisplaySize = ImVec2(float(width), float(height));  // canvas pixels, as GLFW reports the mouse
  ImGui::GetIO().DisplayFramebufferScale = ImVec2(1.0f, 1.0f);
  applyUiScale(*this, uiPixels());
  beginItemFrame();
  ImGui::NewFrame();
  // Out of memory in a frame, what it edits is whole (edits are all-or-nothing); what it draws is
  // cut short: the panel's open windows closed, the arrows and the link as on the last frame.
  const bool keeping = std::exchange(keepRequested, false);
  try {
    const double loadStart = lab::nowMs();
    stepLoading();
    loadMs = lab::nowMs() - loadStart;
    handleInput(*this);
    drawWindows(*this, keeping);
    gpu.sync(doc(), view, messages());
    if (!gpu.syncGlyphs(doc(), view, messages())) view.glyphs = false;  // built when shown
    updateOverlay(*this);
    cotanLabels(*this);
  } catch (const std::bad_alloc&) {
    ImGui::ErrorCheckEndFrameRecover(nullptr);
    messages().error = "not enough memory to draw everything";
  }
  draw(*this, keeping);
  ++frame;
  messages().unlessOutOfMemory("to update the link", [&] {
    std::string hash = lab::formatLink(lab::linkOf(editor, view));
    if (hash == lastHash) return;
    browser::replaceHash(hash);
    lastHash = std::move(hash);
  });
  frameWorkMs = lab::nowMs() - started - loadMs;
  if (!readyReported) readyReported = true, browser::reportReady();
}
